#include "wiring.h"

#include <chrono>

namespace shoal {

std::vector<std::string> wait_matched(const std::vector<MatchCheck>& checks, Wakeup& wake,
                                      double timeout_s, const std::atomic<bool>& stop) {
  using Clock = std::chrono::steady_clock;
  const auto deadline = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                           std::chrono::duration<double>(timeout_s));
  for (;;) {
    std::vector<std::string> failing;
    for (const auto& c : checks)
      if (!c.holds()) failing.push_back(c.what);
    if (failing.empty() || stop || Clock::now() > deadline) return failing;
    wake.wait_until(std::min(deadline, Clock::now() + std::chrono::milliseconds(100)));
  }
}

}  // namespace shoal
