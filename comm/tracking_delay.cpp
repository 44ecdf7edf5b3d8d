// --tracking-delay values (tracking_delay.h).
#include "tracking_delay.h"

#include <charconv>
#include <cstdint>
#include <limits>
#include <stdexcept>

namespace shoal::run {
namespace {

/// All of t as an unsigned decimal integer no larger than hi.
bool whole(const std::string& t, std::uint64_t hi, std::uint64_t* out) {
  const auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), *out);
  return !t.empty() && ec == std::errc() && end == t.data() + t.size() && *out <= hi;
}

}  // namespace

std::map<RobotId, unsigned> parse_tracking_delays(const std::vector<std::string>& values,
                                                  const Scenario* s) {
  std::map<RobotId, unsigned> out;
  for (const std::string& d : values) {
    const std::string where = "--tracking-delay " + d + ": ";
    const auto eq = d.find('=');
    std::uint64_t robot = 0, ticks = 0;
    if (eq == std::string::npos ||
        !whole(d.substr(0, eq), std::numeric_limits<RobotId>::max(), &robot) || robot == 0 ||
        !whole(d.substr(eq + 1), kMaxTrackingDelay, &ticks))
      throw std::invalid_argument(where + "expected ROBOT=TICKS, ROBOT a robot id (>= 1) and " +
                                  "TICKS an integer in [0, " + std::to_string(kMaxTrackingDelay) +
                                  "], e.g. 3=2");
    if (s && !s->troop_of(static_cast<RobotId>(robot)))
      throw std::invalid_argument(where + "robot " + std::to_string(robot) +
                                  " is not in scenario " + s->name);
    if (!out.emplace(static_cast<RobotId>(robot), static_cast<unsigned>(ticks)).second)
      throw std::invalid_argument(where + "robot " + std::to_string(robot) +
                                  " has a tracking delay already; expected one per robot");
  }
  return out;
}

}  // namespace shoal::run
