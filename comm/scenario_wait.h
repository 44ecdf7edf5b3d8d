#pragma once
#include <atomic>
#include <functional>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>

#include "participant.h"
#include "run_protocol.h"

namespace shoal {

/// Thrown when a process told no run sees several on its domain: which one it
/// belongs to is the user's to say (--run).
class SeveralRuns : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// How an agent or the coordinator waits for its run's Scenario.
struct ScenarioWait {
  double wait_s = 60;   ///< none by then: throw, naming the domain
  int domain = 0;       ///< for the messages
  std::string run;      ///< the run to join; empty: the only one on the domain
  double settle_s = 1;  ///< told no run: how long to listen for others after the first
  /// Checked while no Scenario is in: true gives the wait up (nothing
  /// returned), for a caller that can do better than wait on (a dead handshake).
  std::function<bool()> give_up = nullptr;
};

/// Waits for the simulator's Scenario on `in` (a reader of the run's control
/// partition, or of every run's when w.run is empty): the first valid sample
/// of run w.run, or, with none given, of the only run heard within w.settle_s
/// of the first (SeveralRuns, listing them, when there are more). Nothing once
/// `stop` is set or w.give_up holds. Invalid samples are logged and ignored.
std::optional<run::ReceivedScenario> wait_for_scenario(Reader<msg::ScenarioText>& in, Wakeup& wake,
                                                       const ScenarioWait& w,
                                                       const std::atomic<bool>& stop);

}  // namespace shoal
