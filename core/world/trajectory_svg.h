#pragma once
#include <string>

#include "method/claim.h"
#include "scenario/scenario.h"
#include "world/world.h"

namespace shoal {

/// A phase marker on the picture: `cls` is its class name (split, apogee,
/// reunion), so tools and tests can count them.
struct SvgMark {
  std::string cls;
  Vec2 at = Vec2::Zero();
  std::string label;
};

/// A troop's claim at one tick (docs/method.md "Claims"), drawn faintly under
/// the paths as one group of class `claim` with a polygon per entry.
struct SvgClaim {
  TroopId troop = 0;
  Tick tick = 0;
  Claim claim;
};

/// trajectories.svg: every robot's path (from the recording's poses), coloured
/// by troop, its start (circle) and goal (cross), lost robots marked.
/// `poses[i]` is the sequence of robot i's positions, in World setup order.
std::string trajectory_svg(const Scenario& s, const World& w,
                           const std::vector<std::vector<Vec2>>& poses,
                           const std::vector<SvgMark>& marks = {},
                           const std::vector<SvgClaim>& claims = {});

}  // namespace shoal
