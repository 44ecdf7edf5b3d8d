#pragma once
#include <atomic>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "convert.h"
#include "coordinator_state.h"
#include "method/troop_brain.h"
#include "node_main.h"
#include "node_rounds.h"
#include "participant.h"
#include "run_control.h"
#include "run_protocol.h"
#include "topics.h"
#include "wiring.h"

namespace shoal {

struct AgentOptions {
  std::vector<RobotId> robots;  ///< robots hosted on this one participant
  DdsOptions dds;
  std::string scenario_file;    ///< optional: checked against the published hash
  double scenario_wait_s = 60;  ///< how long to wait for the simulator's Scenario
  double idle_timeout_s = 30;   ///< no data this long: the simulator is gone
  Peers peers;                  ///< the run's processes, when the launcher says
  std::string run;              ///< the run to join; empty: the only one on the domain
};

/// Thrown for a problem the user caused (wrong robot id, scenario mismatch).
class AgentUsageError : public UserError {
 public:
  using UserError::UserError;
};

/// One agent process: hosts one or more robots, each with its own TroopBrain
/// and InputBook, on one DomainParticipant, and runs the tick protocol. The
/// robots share the process's readers and writers: one per topic and
/// partition, so a sample of a troop arrives once and is filed in the book of
/// every robot of that troop that the process hosts.
class AgentNode {
 public:
  explicit AgentNode(AgentOptions o);
  ~AgentNode();
  /// Runs until the simulator says the run is over (0), or is gone (1).
  int run();
  void stop() { request_stop(stop_, wake_); }

 private:
  struct Robot;
  struct TroopLink;
  void join_domain();
  bool rejoin_needed() const;
  void rejoin();
  void receive_scenario();
  void build_robots();
  void make_global_writers();
  std::vector<MatchCheck> wiring() const;
  bool publish_ready();
  void send_report();
  void drain();
  bool try_step(Robot& r);
  Round round();

  AgentOptions opt_;
  Wakeup wake_;
  std::atomic<bool> stop_{false};
  std::unique_ptr<Participant> part_;
  int joins_ = 0;                               ///< participants made so far (rejoin_needed)
  std::optional<topics::RunPartitions> parts_;  ///< the joined run's, once its Scenario is in
  RunControl control_;
  std::unique_ptr<Writer<msg::AgentReport>> report_out_;  ///< rejects, once the run is over
  std::optional<run::ReceivedScenario> scenario_;
  RejectCounter rejects_;
  WireContext ctx_;
  std::vector<std::unique_ptr<Robot>> robots_;
  std::map<TroopId, std::unique_ptr<TroopLink>> troops_;  ///< the troops hosted here
  std::shared_ptr<Reader<msg::GroupInfo>> groups_in_;
  std::unique_ptr<Writer<msg::GroupInfo>> group_out_;
  std::unique_ptr<Writer<msg::WheelCommand>> command_out_;
  std::map<RobotId, Tick> lost_at_;
  std::map<RobotId, Vec2> wrecks_;  ///< where each lost robot stands
  std::set<RobotId> silent_;        ///< those lost for silence
  run::Phase phase_ = run::Phase::waiting;
  // More than two troops: the coordinator's answers, and where leaders publish
  // their fallback's decisions when no coordinator is live.
  std::shared_ptr<Reader<msg::Arbitration>> arbitration_in_;
  std::shared_ptr<Reader<msg::CoordinatorTick>> coordinator_tick_in_;
  std::unique_ptr<Writer<msg::Arbitration>> arbitration_out_;
  CoordinatorState coordinator_ = CoordinatorState::none;
  Tick coordinator_lost_ = 0;
};

}  // namespace shoal
