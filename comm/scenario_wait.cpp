#include "scenario_wait.h"

#include <spdlog/spdlog.h>

#include <chrono>
#include <map>
#include <string>

namespace shoal {

std::optional<run::ReceivedScenario> wait_for_scenario(Reader<msg::ScenarioText>& in, Wakeup& wake,
                                                       const ScenarioWait& w,
                                                       const std::atomic<bool>& stop) {
  using Clock = std::chrono::steady_clock;
  const auto after = [](double s) {
    return Clock::now() +
           std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(s));
  };
  auto deadline = after(w.wait_s);
  std::map<std::string, run::ReceivedScenario> runs;  // by run id
  bool settling = false;
  while (!stop) {
    in.take([&](const msg::ScenarioText& m) {
      try {
        auto got = run::from_msg(m);
        if (w.run.empty() || got.run_id == w.run) runs.try_emplace(got.run_id, std::move(got));
      } catch (const std::exception& e) {
        spdlog::error("ignored a Scenario sample: {}", e.what());
      }
    });
    if (!runs.empty() && !w.run.empty()) break;
    if (runs.empty() && w.give_up && w.give_up()) return std::nullopt;
    if (!runs.empty() && !settling) {
      settling = true;
      deadline = after(w.settle_s);
    }
    if (Clock::now() > deadline) {
      if (settling) break;
      throw std::runtime_error("no Scenario from the simulator on domain " +
                               std::to_string(w.domain) +
                               (w.run.empty() ? std::string() : " for run " + w.run) + " after " +
                               std::to_string(w.wait_s) + " s");
    }
    wake.wait_until(std::min(deadline, after(0.2)));
  }
  if (runs.empty()) return std::nullopt;  // stopped
  if (runs.size() > 1) {
    std::string list;
    for (const auto& [id, r] : runs)
      list += (list.empty() ? "" : ", ") + id + " (scenario " + r.scenario.name + ")";
    throw SeveralRuns("domain " + std::to_string(w.domain) + " has " + std::to_string(runs.size()) +
                      " runs: " + list + "; say which to join with --run ID");
  }
  return std::move(runs.begin()->second);
}

}  // namespace shoal
