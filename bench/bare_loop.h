#pragma once
// shoal-bench-bare: Shoal's control loop with the computation taken out (see
// bare_loop_main.cpp). Shared by the null simulator and the null agents.
#include <atomic>
#include <cstdint>
#include <set>
#include <string>
#include <vector>

#include "participant.h"
#include "robot_state_payload.h"
#include "shoal.h"
#include "wiring.h"

namespace bare {

struct Options {
  std::string role = "sim";
  int domain = -1;
  std::uint32_t robots = 7;
  std::uint32_t troop_size = 7;
  std::uint32_t per_process = 1;
  std::string mode = "lockstep";
  std::uint64_t ticks = 1000;
  double rate_hz = 20;
  std::string profile;
  /// simple, server, or auto (the simulator resolves it as `shoal run` does:
  /// server from shoal::kServerFromProcesses agent processes on).
  std::string discovery = "auto";
  double startup_timeout_s = 120;
  double tick_timeout_s = 10;
  std::string log_level;
  // Agent only: the processes' share of robots, and the run it belongs to.
  std::uint32_t first = 0;
  std::string run_id;
  int notify_fd = -1;  ///< written to and closed once the agent's endpoints exist
  // Simulator: agents started at a time (each batch once the last one's
  // endpoints exist), because 99 processes opening their shared-memory ports at
  // once on 2 cores hit Fast DDS's 1 s interprocess mutex timeout (an abort).
  std::uint32_t spawn_batch = 8;
};

/// The participant options of either role: domain, profile file, discovery.
shoal::DdsOptions dds_options(const Options& o, const std::string& name);

/// Who is where: robots 1..N, troop t holds robots (t-1)S+1..tS and its first
/// robot leads; process p hosts robots pK+1..(p+1)K. Both roles derive the
/// match counts they wait for at start-up from it.
struct Layout {
  std::uint32_t n, s, k;
  std::uint32_t troops() const { return (n + s - 1) / s; }
  std::uint32_t processes() const { return (n + k - 1) / k; }
  std::uint32_t troop_of(std::uint32_t robot) const { return (robot - 1) / s + 1; }
  std::uint32_t leader_of(std::uint32_t troop) const { return (troop - 1) * s + 1; }
  std::uint32_t troop_size(std::uint32_t troop) const {
    return std::min(n, troop * s) - (troop - 1) * s;
  }
  bool is_leader(std::uint32_t robot) const { return (robot - 1) % s == 0; }
  std::uint32_t process_of(std::uint32_t robot) const { return (robot - 1) / k; }
  std::vector<std::uint32_t> robots_of_process(std::uint32_t p) const;
  std::set<std::uint32_t> processes_of_troop(std::uint32_t troop) const;
  /// The leader and its successor (shoal::kStandingLeaders): as in Shoal,
  /// their processes make a GroupInfo writer before the run, only leaders write.
  bool is_standing(std::uint32_t robot) const { return (robot - 1) % s < shoal::kStandingLeaders; }
  /// Processes hosting at least one standing robot: each has one GroupInfo writer.
  std::uint32_t standing_processes() const;
};

// Payloads as Shoal fills them (comm/convert.cpp to_msg), same sizes.
shoal::msg::WheelCommand make_command(std::uint32_t robot, std::uint64_t tick);
shoal::msg::LocalInfo make_local(const Layout& l, std::uint32_t troop, std::uint64_t tick);
shoal::msg::GroupInfo make_group(const Layout& l, std::uint32_t troop, std::uint64_t tick);
shoal::msg::RunStatus make_status(std::uint64_t tick, std::uint8_t phase);

// Run phases as Shoal's RunStatus carries them (run_protocol.h).
inline constexpr std::uint8_t kRunning = 1, kFinished = 2, kFailed = 3;

extern std::atomic<bool> g_stop;

int run_agent(const Options& o);
int run_sim(const Options& o);

}  // namespace bare
