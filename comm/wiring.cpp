#include "wiring.h"

#include <chrono>

namespace shoal {

bool writes_global_from_start(const Scenario& s, const std::vector<RobotId>& robots) {
  for (RobotId id : robots) {
    std::size_t index = 0;
    if (s.troop_of(id, &index) && index < kStandingLeaders) return true;
  }
  return false;
}

std::size_t global_writers_from_start(const Scenario& s,
                                      const std::vector<std::vector<RobotId>>& groups) {
  std::size_t n = 0;
  for (const auto& g : groups) n += writes_global_from_start(s, g) ? 1 : 0;
  return n;
}

std::vector<std::string> wait_matched(const std::vector<MatchCheck>& checks, Wakeup& wake,
                                      double timeout_s, const std::atomic<bool>& stop,
                                      const std::function<bool()>& give_up) {
  using Clock = std::chrono::steady_clock;
  const auto deadline = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                           std::chrono::duration<double>(timeout_s));
  for (;;) {
    std::vector<std::string> failing;
    for (const auto& c : checks)
      if (!c.holds()) failing.push_back(c.what);
    if (failing.empty() || stop || Clock::now() > deadline || (give_up && give_up()))
      return failing;
    wake.wait_until(std::min(deadline, Clock::now() + std::chrono::milliseconds(100)));
  }
}

}  // namespace shoal
