#pragma once
#include <atomic>
#include <chrono>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "convert.h"
#include "method/cluster_order.h"
#include "node_rounds.h"
#include "participant.h"
#include "run_control.h"
#include "run_protocol.h"
#include "wiring.h"

namespace shoal {

struct CoordinatorOptions {
  DdsOptions dds;
  double scenario_wait_s = 60;     ///< how long to wait for the simulator's Scenario
  double idle_timeout_s = 30;      ///< no new tick this long: the run is gone
  std::size_t agents = 0;          ///< agent processes in the run (0: unknown); see wiring.h
  std::size_t global_writers = 0;  ///< of them, those with GroupInfo writers before Ready
  std::string run;                 ///< the run to join; empty: the only one on the domain
};

/// shoal-coordinator (docs/architecture.md "Processes"): reads every leader's
/// GroupInfo on shoal/<run>/global, runs the Arbiter on each tick's complete set of
/// live troops' samples, and publishes, for that tick, one Arbitration per
/// risk cluster of three or more troops. Restarted, it inherits the
/// arbitrations last published (transient local) and goes on from the newest
/// tick whose samples it has.
class CoordinatorNode {
 public:
  explicit CoordinatorNode(CoordinatorOptions o);
  ~CoordinatorNode();
  /// Runs until the simulator says the run is over (0), or is gone (1).
  int run();
  void stop() { request_stop(stop_, wake_); }

 private:
  void receive_scenario();
  void join(const std::string& run);
  void publish_ready();
  void drain();
  bool try_step();
  Round round();
  /// The troops whose samples of `stamp` to wait for (published_at).
  std::vector<TroopId> live_troops(Tick stamp) const;

  CoordinatorOptions opt_;
  Wakeup wake_;
  std::atomic<bool> stop_{false};
  std::unique_ptr<Participant> part_;
  RunControl control_;
  // The leaders' samples in, a predecessor's answers (transient local), its own out.
  std::shared_ptr<Reader<msg::GroupInfo>> groups_in_;
  std::shared_ptr<Reader<msg::Arbitration>> inherited_in_;
  std::unique_ptr<Writer<msg::Arbitration>> arbitration_out_;
  std::unique_ptr<Writer<msg::CoordinatorTick>> tick_out_;
  std::optional<run::ReceivedScenario> scenario_;
  RejectCounter rejects_;
  WireContext ctx_;
  std::optional<Arbiter> arbiter_;
  std::map<Tick, std::map<TroopId, GroupInfo>> samples_;  ///< by tick, by troop
  std::map<RobotId, Tick> lost_at_;
  std::set<RobotId> silent_;  ///< robots lost for silence (published_at)
  Tick status_tick_ = 0;
  std::optional<Tick> next_;                         ///< the tick of samples it arbitrates next
  std::optional<msg::CoordinatorTick> last_answer_;  ///< sent again while it waits
  std::chrono::steady_clock::time_point last_answer_at_;
  run::Phase phase_ = run::Phase::waiting;
};

}  // namespace shoal
