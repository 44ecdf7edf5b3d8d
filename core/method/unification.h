#pragma once
#include <optional>
#include <vector>

#include "model/robot_state.h"

namespace shoal {

/// Proximity sets (docs/method.md "Proximity sets and reunion"): robots whose proximity circles
/// of radius r_p overlap (centre distance < 2 r_p) are in one set, transitively (union-find). Lost
/// robots are left out. Returns, for each input robot, its set index (sets numbered by their first
/// member's position in the input), or -1 for a lost robot.
std::vector<int> proximity_sets(const std::vector<RobotState>& robots, double r_p);
int set_count(const std::vector<int>& sets);

/// The leader of a merged set: the smallest selection factor
/// f_j = (1/n)(d_j / max d + |wrap(theta_j - theta_to_target_j)| / pi), d_j the
/// robot's distance to the target; ties to the lower robot id. `members` index robots.
std::size_t elect_set_leader(const std::vector<RobotState>& robots,
                             const std::vector<std::size_t>& members, const Vec2& target);

/// Where a robot reuniting with its slot drives first when the straight way
/// from `from` to `slot` comes within `hard` (centre to centre) of a robot
/// standing at one of `parked`: the end of the first straight piece of a way
/// planned clear of them all (plan_clear_path, 2 cm grid).
/// None when the straight way is clear, or when no clear path is found (the
/// robot then steers for its slot as before; its safety layer stays on).
std::optional<Vec2> reunion_via(const Vec2& from, const Vec2& slot, const std::vector<Vec2>& parked,
                                double hard);

}  // namespace shoal
