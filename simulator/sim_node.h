#pragma once
#include <atomic>
#include <chrono>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "command_binding.h"
#include "command_watchdog.h"
#include "convert.h"
#include "coordinator_state.h"
#include "node_rounds.h"
#include "participant.h"
#include "run_protocol.h"
#include "wiring.h"
#include "world/run_recorder.h"
#include "world/world.h"

namespace shoal {

struct SimOptions {
  std::string scenario_file;
  DdsOptions dds;
  std::string out_dir = ".";
  run::Mode mode = run::Mode::lockstep;
  double rate_hz = 20;                         ///< realtime tick rate
  double ready_timeout_s = 60;                 ///< wait for every agent's Ready
  double loss_timeout_s = 3;                   ///< a robot silent this long is lost
  std::map<RobotId, unsigned> tracking_delay;  ///< robot -> ticks of camera delay
  std::string run_id;
  double progress_every_s = 1.0;
  bool coordinator = false;  ///< a shoal-coordinator takes part: wait for its Ready
  /// Run-clock times (s) at which to print "mark: SECONDS" once the run's
  /// clock (tick x dt) reaches them: the launcher's fault injection waits on
  /// them, so that a kill lands at the same tick however loaded the machine.
  std::vector<double> marks_s;
  /// --lose: robots declared lost at a given tick, before its RunStatus goes
  /// out (run::Loss); their commands are not heard from then on.
  std::vector<run::Loss> losses;
};

/// shoal-sim: owns the World, is the clock and the failure detector, records
/// every tick and writes the run report.
class SimNode {
 public:
  SimNode(SimOptions o, Scenario s, std::string scenario_text);
  ~SimNode();
  /// 0: the run went to its end and the report is written (whatever it says);
  /// 3: the run could not start (agents missing).
  int run();
  void stop() { request_stop(stop_, wake_); }

 private:
  bool wait_for_ready();
  bool matched_with_agents(std::chrono::steady_clock::time_point deadline);
  void publish_tick();
  msg::RunStatus status_of_tick() const;
  void check_coordinator();
  void drain_side_channels();
  /// The troops whose leader computed tick j (and so published its samples).
  std::vector<TroopId> publishers_at(Tick j) const;
  /// Whether the recorder holds every publisher's samples of ticks from..to.
  bool samples_in(Tick from, Tick to) const;
  void lockstep_tick();
  void realtime_tick(std::chrono::steady_clock::time_point deadline);
  /// Files the commands waiting; returns how many robots it brought their first command of this
  /// tick.
  std::size_t take_commands(std::map<std::size_t, WheelCommand>& into);
  void print_marks();
  void declare_losses();
  void finish(EndReason why);
  /// The rejects of this process and of every live agent's AgentReport, by cause.
  std::map<std::string, std::uint64_t> run_rejects(bool wait);
  RobotState tracked(std::size_t i) const;

  SimOptions opt_;
  Scenario scenario_;
  std::string text_, hash_;
  World world_;
  RunRecorder recorder_;
  std::vector<std::vector<RobotState>> history_;  ///< for tracking delay
  Wakeup wake_;
  std::atomic<bool> stop_{false};
  RejectCounter rejects_;
  WireContext ctx_;

  std::unique_ptr<Participant> part_;
  std::unique_ptr<Writer<msg::ScenarioText>> scenario_out_;
  std::unique_ptr<Writer<msg::RunStatus>> status_out_;
  std::map<TroopId, std::unique_ptr<Writer<msg::RobotState>>> state_out_;
  std::shared_ptr<Reader<msg::WheelCommand>> commands_in_;
  std::shared_ptr<Reader<msg::Ready>> ready_in_;
  std::shared_ptr<Reader<msg::AgentReport>> reports_in_;
  // What the agents and the coordinator publish for each other: the recording
  // keeps the samples, and the coordinator's ticks say it is live.
  std::shared_ptr<Reader<msg::LocalInfo>> local_in_;
  std::shared_ptr<Reader<msg::GroupInfo>> group_in_;
  std::shared_ptr<Reader<msg::Arbitration>> arbitration_in_;
  std::shared_ptr<Reader<msg::CoordinatorTick>> coordinator_tick_in_;
  // The coordinator (when one takes part): live until it falls silent for half
  // the robots' loss timeout (coordinator_silence.h).
  CoordinatorState coordinator_ = CoordinatorState::none;
  std::optional<Tick> coordinator_stamp_;
  Tick coordinator_lost_ = 0;
  std::chrono::steady_clock::time_point coordinator_answered_;  ///< its newest stamp came
  std::chrono::steady_clock::time_point coordinator_heard_;     ///< any sample of it came

  std::map<std::size_t, WheelCommand> pending_;  ///< newest command per robot index
  std::map<std::size_t, std::chrono::steady_clock::time_point> last_heard_;
  nlohmann::json processes_ = nlohmann::json::array();
  std::map<RobotId, nlohmann::json> robot_process_;
  CommandBinding binding_;  ///< who may command each robot: its Ready's participant
  std::uint64_t held_ = 0, late_ = 0;
  // Control-loop latency: RobotState(k) published -> WheelCommand(k) received.
  std::map<Tick, std::chrono::steady_clock::time_point> published_at_;  ///< recent ticks
  std::set<std::size_t> silent_;             ///< robots lost for silence (not --lose'd)
  std::optional<CommandWatchdog> watchdog_;  ///< realtime only
  std::vector<double> latency_us_;
  /// created_: the simulator's participant exists; started_: every process is Ready.
  std::chrono::steady_clock::time_point created_, started_, last_progress_;
};

}  // namespace shoal
