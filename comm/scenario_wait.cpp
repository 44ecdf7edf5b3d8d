#include "scenario_wait.h"

#include <spdlog/spdlog.h>

#include <chrono>
#include <stdexcept>
#include <string>

namespace shoal {

std::optional<run::ReceivedScenario> wait_for_scenario(Reader<msg::ScenarioText>& in, Wakeup& wake,
                                                       double wait_s, int domain,
                                                       const std::atomic<bool>& stop) {
  using Clock = std::chrono::steady_clock;
  const auto deadline = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                           std::chrono::duration<double>(wait_s));
  std::optional<run::ReceivedScenario> got;
  while (!got && !stop) {
    in.take([&](const msg::ScenarioText& m) {
      try {
        got = run::from_msg(m);
      } catch (const std::exception& e) {
        spdlog::error("ignored a Scenario sample: {}", e.what());
      }
    });
    if (got) break;
    if (Clock::now() > deadline)
      throw std::runtime_error("no Scenario from the simulator on domain " +
                               std::to_string(domain) + " after " + std::to_string(wait_s) + " s");
    wake.wait_until(std::min(deadline, Clock::now() + std::chrono::milliseconds(200)));
  }
  return got;
}

}  // namespace shoal
