#pragma once
// What `shoal monitor` knows of a domain: participants, runs, troops, topic
// rates and the control loop's latency. Plain C++, no DDS: monitor_node.cpp
// feeds it from discovery and samples, the renderers read snapshots of it.
#include <cstdint>
#include <deque>
#include <map>
#include <mutex>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace shoal::monitor {

/// Seconds on the monitor's own steady clock. Every event is stamped by the
/// caller, so that the state can be driven by a test's clock.
using Seconds = double;

/// A partition name split into its run and what it is ("troop/2", "global",
/// "actuation", "run"); nullopt when it is not a Shoal run's partition.
struct RunPartition {
  std::string run, part;
};
std::optional<RunPartition> split_partition(const std::string& partition);

/// Shoal's participant names are "shoal-sim", "shoal-coordinator",
/// "shoal-agent robot 4" (older builds: "shoal-agent-4"), "shoal-monitor": the
/// role is the program without "shoal-", the rest says which robots or troop.
struct Role {
  std::string role, of;
};
Role role_of(const std::string& participant_name);
/// The pid in fastdds.physical_data.process ("shoal-agent:1234", or "1234").
std::string pid_of(const std::string& process);

struct ParticipantView {
  std::string guid, name, role, of, host, user;
  std::string process;         ///< as announced: Shoal's say "<program>:<pid>"
  std::string pid;             ///< the digits after the process's last ':', or all of it
  std::set<std::string> runs;  ///< runs it writes into (from its writers' partitions)
};

struct TroopView {
  std::uint32_t id = 0;
  std::uint32_t leader = 0;
  std::string mode = "-";        ///< the leader's LocalInfo mode, else GroupInfo's
  std::string maneuver = "-";    ///< the leader's LocalInfo maneuver
  std::optional<bool> priority;  ///< two troops: the leader's LocalInfo priority
  std::uint32_t rank = 0;        ///< more than two: GroupInfo plan_rank (0: in no cluster)
  std::string cluster_role;      ///< Arbitration: priority, active or standby; empty: none
  std::uint32_t robots = 0;      ///< the scenario's, else the robots heard
  std::uint32_t arrived = 0, lost = 0;
  std::uint64_t tick = 0;  ///< the newest RobotState tick of the troop
};

struct TopicRate {
  std::string topic, partition;
  std::size_t writers = 0;  ///< writers discovered now
  bool reading = false;     ///< the monitor has a reader on it
  std::size_t samples = 0;  ///< samples received in the window
  double rate_hz = 0;       ///< samples / window
  std::uint64_t total = 0;  ///< samples received since the reader was made
};

/// RobotState(k) received → that robot's WheelCommand(k) received, both on
/// the monitor's clock: the simulator's loop_latency_us, seen from a third
/// process (it leaves out the simulator's own publish time).
struct Latency {
  std::size_t samples = 0;
  double median_us = 0, p99_us = 0, max_us = 0;
};

struct RunView {
  std::string run, scenario, mode;
  double rate_hz = 0;  ///< the scenario's nominal rate (realtime)
  std::string phase = "unknown";
  std::uint64_t tick = 0;
  /// RunStatus ticks received in the window: the first, the last, how many.
  std::optional<std::uint64_t> window_first_tick, window_last_tick;
  std::size_t window_ticks = 0;
  double tick_rate_hz = 0;  ///< RunStatus samples / window
  std::vector<TroopView> troops;
  std::vector<TopicRate> topics;
  Latency latency;
};

struct Snapshot {
  std::uint32_t domain = 0;
  double window_s = 1;
  std::vector<RunView> runs;
  std::vector<ParticipantView> participants;
};

/// "waiting", "running", "finished", "failed" (RunStatus.phase), else "unknown".
std::string phase_name(std::uint8_t phase);

class MonitorState {
 public:
  /// `run`: the only run kept (empty: every run); `window_s`: how far back rates
  /// and latency look.
  MonitorState(std::uint32_t domain, std::string run, double window_s);

  bool wants(const std::string& run) const { return run_.empty() || run == run_; }
  double window_s() const { return window_s_; }

  // Discovery.
  void participant(const std::string& guid, const std::string& name,
                   const std::map<std::string, std::string>& properties);
  void participant_gone(const std::string& guid);
  /// A writer on `topic` in `partitions`, of participant `participant_guid`.
  void writer(const std::string& guid, const std::string& participant_guid,
              const std::string& topic, const std::vector<std::string>& partitions);
  void writer_gone(const std::string& guid);
  /// Whether anything of Shoal has been seen, even if it has gone since: a
  /// shoal-* participant or a writer in a Shoal partition.
  bool saw_shoal() const;

  // What the run's own samples say.
  void scenario(const std::string& run, const std::string& name, const std::string& mode,
                double rate_hz, const std::vector<std::pair<std::uint32_t, std::uint32_t>>& troops);
  void run_status(const std::string& run, std::uint64_t tick, std::uint8_t phase, Seconds at);
  void robot_state(const std::string& run, std::uint32_t troop, std::uint32_t robot,
                   std::uint64_t tick, bool arrived, bool lost, Seconds at);
  void wheel_command(const std::string& run, std::uint32_t robot, std::uint64_t tick, Seconds at);
  void local_info(const std::string& run, std::uint32_t troop, std::uint32_t leader,
                  const std::string& mode, bool priority, const std::string& maneuver);
  void group_info(const std::string& run, std::uint32_t troop, std::uint32_t leader,
                  const std::string& mode, std::uint32_t rank);
  void arbitration(const std::string& run, std::uint32_t cluster, std::uint32_t priority,
                   std::uint32_t active, const std::vector<std::uint32_t>& standby);

  // Rates.
  /// The monitor made a reader on (topic, partition): its samples count from now.
  void reading(const std::string& topic, const std::string& partition);
  void sample(const std::string& topic, const std::string& partition, Seconds at);

  /// The runs whose phase is running or later: the monitor reads their data
  /// topics only then, so that its readers cannot count as a peer that a
  /// process waits to be matched with before Ready (comm/wiring.h).
  std::set<std::string> started_runs() const;
  std::set<std::string> runs() const;

  /// Everything, rates and latency over (at - window_s, at].
  Snapshot snapshot(Seconds at) const;

 private:
  struct Troop {
    std::uint32_t leader = 0, rank = 0, expected = 0;
    std::string mode = "-", maneuver = "-", cluster_role;
    std::optional<bool> priority;
    std::uint64_t tick = 0;
  };
  struct Robot {
    std::uint32_t troop = 0;
    bool arrived = false, lost = false;
    std::deque<std::pair<std::uint64_t, Seconds>> states;  ///< recent (tick, received)
  };
  struct Run {
    std::string scenario, mode;
    double rate_hz = 0;
    std::uint8_t phase = 255;
    std::uint64_t tick = 0;
    std::deque<std::pair<Seconds, std::uint64_t>> statuses;  ///< (received, tick)
    std::map<std::uint32_t, Troop> troops;
    std::map<std::uint32_t, Robot> robots;
    std::deque<std::pair<Seconds, double>> latencies;  ///< (received, µs)
  };
  struct Topic {
    bool reading = false;
    std::uint64_t total = 0;
    std::deque<Seconds> received;
  };
  struct Writer {
    std::string participant, topic;
    std::vector<std::string> partitions;
  };

  Run& run(const std::string& id);
  void forget_before(std::deque<Seconds>& d, Seconds at) const;
  template <class T>
  void forget_before(std::deque<std::pair<Seconds, T>>& d, Seconds at) const;

  const std::uint32_t domain_;
  const std::string run_;
  const double window_s_;
  mutable std::mutex m_;
  std::map<std::string, ParticipantView> participants_;
  bool saw_shoal_ = false;  ///< participants_ forgets those that went
  std::map<std::string, Writer> writers_;
  std::map<std::string, Run> runs_;
  std::map<std::pair<std::string, std::string>, Topic> topics_;
};

}  // namespace shoal::monitor
