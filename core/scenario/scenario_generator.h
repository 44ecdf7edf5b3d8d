#pragma once
// A scenario's `generate` section (docs/scenario.md): blocks that stand for
// many troops (`lanes`, `head_on_pairs`), expanded into ordinary troop maps
// that the loader then reads exactly like troops written out under `troops`.
#include <cstdint>
#include <optional>
#include <vector>

#include "formation/formation.h"
#include "scenario/scenario.h"
#include "scenario/scenario_bounds.h"
#include "scenario/yaml_checks.h"

namespace shoal {

/// Robots the whole `generate` section may add: twice the largest bench
/// scenario, so that a typo (20000 for 2000) fails at once instead of
/// building a swarm that would take hours to simulate.
inline constexpr std::uint64_t kMaxGeneratedRobots = 4096;
/// Default lane spacing of head_on_pairs (m), for troops of up to 12 robots
/// in the default wedge: two pairs of such troops meeting head-on swung at
/// most 1.6 m off their lane (docs/scenario.md, "generate"), so neighbouring
/// lanes' swings stay 1.8 m apart, more than a whole troop's width.
inline constexpr double kHeadOnPairSpacing = 5.0;

/// The ids the first generated troop and robot take: one more than the
/// largest written out, 1 when there are none.
struct GeneratedIds {
  std::uint64_t troop = 1;
  std::uint64_t robot = 1;
};

/// One block expanded: troop maps as they would be written under `troops`.
/// Their `cruise_speed` and `formation` are the block's own nodes, so errors
/// in them point into the file; everything else has no place in the file, and
/// errors about it belong at `at`.
struct GeneratedBlock {
  scenario_yaml::Value at;  ///< the block's map, e.g. generate[0].lanes
  std::vector<YAML::Node> troops;
  scenario_yaml::Value spacing;  ///< the lane spacing, where lanes too close are reported
  std::uint64_t lanes = 0;
  double lane_spacing = 0;  ///< (m)
};

/// Reads the `generate` list and expands every block whose own keys are
/// valid; `first` numbers the troops and robots, in block order.
std::vector<GeneratedBlock> expand_generate(scenario_yaml::Checker& c,
                                            const scenario_yaml::Value& v, GeneratedIds first);

/// Reports, at `b.spacing`, lanes too close for two troops of formation `t`
/// to stand side by side with teammates' clearance between them.
void check_lane_room(scenario_yaml::Checker& c, const Scenario& s, const TroopSpec& t,
                     const GeneratedBlock& b);

}  // namespace shoal
