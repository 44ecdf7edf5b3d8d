#pragma once
#include <optional>
#include <vector>

#include "geometry/polyline.h"

namespace shoal {

/// How a robot's own path among robots that stand still is planned.
struct ClearPathParams {
  double hard = 0.08;  ///< m, centre to centre: never closer to a standing robot
  double soft = 0.13;  ///< m: closer than this costs extra, so the path keeps to gaps' middles
  double soft_weight = 4.0;  ///< extra cost per metre at the hard distance
  double cell = 0.005;       ///< m, the grid's resolution
  double margin = 0.3;       ///< m the grid extends beyond start and goal (its box)
};

/// A path from start to goal that keeps `hard` from every disc centre in
/// `standing` (robots that do not move: a parked troop), preferring `soft`:
/// A* on a grid, the cells' path shortened where a straight piece is no
/// closer to any centre than the cells it replaces, then corners cut.
/// An obstacle already closer than `hard` to the start or the goal only
/// blocks what is closer still (a robot may leave or reach a tight spot,
/// never go deeper). Empty when the goal cannot be reached.
std::optional<Polyline> plan_clear_path(const Vec2& start, const Vec2& goal,
                                        const std::vector<Vec2>& standing,
                                        const ClearPathParams& p = {});

/// The smallest distance from any point of `path` to any of `centres`
/// (sampled every `step` m); infinity without centres.
double path_clearance(const Polyline& path, const std::vector<Vec2>& centres, double step = 0.002);

}  // namespace shoal
