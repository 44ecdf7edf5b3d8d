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
/// Room kept between one troop's formation disc at its start and every other
/// troop's at its target (m): clearance(body_radius) (control/clearance.h), the robots'
/// clearance. A troop still at its start (or waiting near it) then stands clear
/// of where another troop parks, and a parked troop clear of where another
/// starts: no body of the one within 2 body radii + 0.05 m of the other's
/// bodies' surfaces, out of reach of their proximity rays (0.10 m), so neither
/// sits on the other's way in or out. kRandomTroopGap is not used here: with
/// it, a troop's start and target both keep 0.5 m from every other troop's,
/// which doubles the room a troop takes, and 4 of the seeds 1-200 of eight
/// troops in 4 m x 4 m, 81 of twelve in 5 m x 5 m, find no placement in
/// kRandomMaxDraws draws (and the others reject tens of thousands of draws,
/// against about 150 on average with this gap). The start-to-start and target-to-target 0.5 m keep
/// troops resting at the same time (all at tick 0, all parked at the end) out
/// of each other's avoidance; a start and another troop's target are occupied
/// at once only while one troop waits and the other has arrived.
double random_start_target_gap(double body_radius);
/// Shortest route drawn (m), so that every troop travels far enough to meet others.
inline constexpr double kRandomMinRoute = 1.5;
/// Troops drawn in all before giving up (a rejected draw counts).
inline constexpr std::size_t kRandomMaxDraws = 100000;

/// Radius (m) of the disc around the axles' centroid that holds every body of
/// a wedge of `robots` robots with this spacing.
double random_troop_radius(const RandomTroops& p, double body_radius);

/// What generate_random_troops drew: the troops, and how many draws it took.
struct RandomTroopsDraw {
  std::vector<TroopSpec> troops;
  std::size_t draws = 0;     ///< troops drawn in all, accepted or not
  std::size_t rejected = 0;  ///< of them, the ones a check rejected
  std::size_t restarts = 0;  ///< times 1000 rejections in a row dropped the troops placed so far
};

/// Draws the troops from s.seed with the formation geometry of s (body
/// radius, control point d) by rejection sampling: start and target inside the
/// arena with the whole formation, routes of at least kRandomMinRoute through
/// the arena's middle, formation discs kRandomTroopGap apart at the start and
/// at the target, and each troop's start disc random_start_target_gap apart
/// from every other troop's target disc. The troops are as the loader would
/// read them written out (heading from the route, wedge formation). nullopt
/// when kRandomMaxDraws draws do not place them all. One stream of draws from
/// the seed: the same seed gives the same troops, and the same counts, on
/// every machine.
std::optional<RandomTroopsDraw> generate_random_troops(const RandomTroops& p, const Scenario& s);

}  // namespace shoal
