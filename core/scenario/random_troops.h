#pragma once
#include <cstddef>
#include <optional>
#include <vector>

#include "scenario/scenario.h"

namespace shoal {

/// A scenario's `random_troops` section (docs/scenario.md): troops drawn from
/// the scenario's seed instead of written out.
struct RandomTroops {
  std::size_t count = 0;   ///< troops, ids 1..count
  std::size_t robots = 0;  ///< per troop; troop t's robots are t*100+1 .. t*100+robots
  double width = 0;        ///< arena, centred on the origin (m)
  double height = 0;       ///< (m)
  double speed_min = 0;    ///< cruise speeds are drawn from [speed_min, speed_max] (m/s)
  double speed_max = 0;    ///< (m/s)
  double spacing = 0;      ///< wedge spacing (m)
};

/// Room kept between two troops' formation discs, at the start and at the
/// target (m): far more than the 2 body radii + 0.05 m that robots of two
/// troops need not to collide, so that no troop starts or ends inside another's
/// avoidance.
inline constexpr double kRandomTroopGap = 0.5;
/// Shortest route drawn (m), so that every troop travels far enough to meet others.
inline constexpr double kRandomMinRoute = 1.5;
/// Troops drawn in all before giving up (a rejected draw counts).
inline constexpr std::size_t kRandomMaxDraws = 100000;

/// Radius (m) of the disc around the axles' centroid that holds every body of
/// a wedge of `robots` robots with this spacing.
double random_troop_radius(const RandomTroops& p, double body_radius);

/// Draws the troops from s.seed with the formation geometry of s (body
/// radius, control point d): start and target inside the arena with the whole
/// formation, routes of at least kRandomMinRoute through the arena's middle,
/// formation discs kRandomTroopGap apart at the start and at the target. The
/// troops are as the loader would read them written out (heading from the
/// route, wedge formation). nullopt when kRandomMaxDraws draws do not place
/// them all. The same seed gives the same troops on every machine.
std::optional<std::vector<TroopSpec>> generate_random_troops(const RandomTroops& p,
                                                             const Scenario& s);

}  // namespace shoal
