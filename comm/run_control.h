#pragma once
// A node's endpoints of the run's control (topics.h): the simulator's
// Scenario and RunStatus in, its own Ready out. The agent and the
// coordinator hold one each.
#include <memory>
#include <string>

#include "participant.h"
#include "topics.h"

namespace shoal {

struct RunControl {
  std::shared_ptr<Reader<msg::ScenarioText>> scenario_in;  ///< from the start
  std::shared_ptr<Reader<msg::RunStatus>> status_in;       ///< once the run is known
  std::unique_ptr<Writer<msg::Ready>> ready_out;           ///< once the run is known

  /// The Scenario reader of `run` (empty: the only run on the domain).
  void listen(Participant& p, const std::string& run, Wakeup* wake) {
    scenario_in = p.reader<msg::ScenarioText>(topics::kScenario, topics::scenario_partition(run),
                                              "run_reader", wake);
  }
  /// The RunStatus reader and the Ready writer of the run its Scenario named.
  void join(Participant& p, const topics::RunPartitions& parts, Wakeup* wake) {
    status_in = p.reader<msg::RunStatus>(topics::kRunStatus, parts.control(), "run_reader", wake);
    ready_out = p.writer<msg::Ready>(topics::kReady, parts.control(), "run_writer");
  }
};

}  // namespace shoal
