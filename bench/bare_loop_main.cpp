// shoal-bench-bare: the bare-loop baseline. The fastest plain Fast DDS program
// with the shape of Shoal's control loop and no computation in it, so that
// Shoal's loop rate can be given as a ratio to it.
//
// The main process is a null simulator; it fork+execs itself as `--role agent`
// null agents, K robots each, N robots in troops of S. Same XML profile file,
// topics, partitions, QoS profiles, IDL types and payload sizes as Shoal. Per
// tick: RunStatus(k), one RobotState(k) per robot in its troop's partition;
// each agent answers WheelCommand(k) per hosted robot, LocalInfo(k) and
// GroupInfo(k) per hosted leader, as soon as it holds all its troop's states
// of k. Agents have one reader per topic and partition and wait on a WaitSet
// (no listeners). Prints one JSON object on stdout; logs go to stderr.
#include <spdlog/spdlog.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <csignal>
#include <fastdds/dds/log/Log.hpp>
#include <fastdds/dds/log/StdoutErrConsumer.hpp>

#include "bare_loop.h"
#include "process_setup.h"

namespace bare {
std::atomic<bool> g_stop{false};
}

namespace {
void on_signal(int) {
  bare::g_stop = true;
}
}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "shoal-bench-bare: Shoal's control loop over Fast DDS with no computation (null\n"
      "simulator + null agents); prints JSON on stdout."};
  bare::Options o;
  app.add_option("--role", o.role, "sim (default: spawns the agents) or agent")
      ->check(CLI::IsMember({"sim", "agent"}));
  app.add_option("--domain", o.domain, "DDS domain id, own to this run (not 0)")
      ->required()
      ->check(CLI::Range(1, 232));
  app.add_option("--robots", o.robots, "robots N (default 7)")->check(CLI::Range(1, 4096));
  app.add_option("--troop-size", o.troop_size, "robots per troop S (default 7)")
      ->check(CLI::Range(1, 64));
  app.add_option("--per-process", o.per_process, "robots per agent process K (default 1)")
      ->check(CLI::Range(1, 4096));
  app.add_option("--mode", o.mode, "lockstep (default) or realtime")
      ->check(CLI::IsMember({"lockstep", "realtime"}));
  app.add_option("--ticks", o.ticks, "ticks to run (default 1000)")->check(CLI::PositiveNumber);
  app.add_option("--rate", o.rate_hz, "realtime tick rate in Hz (default 20)")
      ->check(CLI::PositiveNumber);
  app.add_option("--profile", o.profile, "Fast DDS XML profiles file (default: Shoal's)")
      ->check(CLI::ExistingFile);
  app.add_option("--discovery", o.discovery,
                 "simple, server (a Fast DDS Discovery Server started by the simulator) or "
                 "auto (default: server from " +
                     std::to_string(shoal::kServerFromProcesses) +
                     " agent processes on, as shoal run)")
      ->check(CLI::IsMember({"simple", "server", "auto"}));
  app.add_option("--startup-timeout", o.startup_timeout_s,
                 "seconds for every agent to match and be Ready (default 120)")
      ->check(CLI::PositiveNumber);
  app.add_option("--tick-timeout", o.tick_timeout_s,
                 "lockstep: seconds for a tick's answers before the run fails (default 10)")
      ->check(CLI::PositiveNumber);
  app.add_option("--log-level", o.log_level, "trace|debug|info|warn|error");
  app.add_option("--first", o.first, "agent: the first robot it hosts (set by the simulator)");
  app.add_option("--run-id", o.run_id, "agent: the run it belongs to (set by the simulator)");
  app.add_option("--notify-fd", o.notify_fd,
                 "agent: pipe to close once started (set by the simulator)");
  app.add_option("--spawn-batch", o.spawn_batch,
                 "agent processes started at a time, each batch once the previous one's "
                 "endpoints exist (default 8)")
      ->check(CLI::Range(1, 1024));
  try {
    app.parse(argc, argv);
    if (o.role == "agent" && (o.first < 1 || o.first > o.robots))
      throw CLI::ValidationError("--first", "an agent needs --first in 1..--robots");
  } catch (const CLI::ParseError& e) {
    return shoal::usage_exit(app, e);
  }
  if (o.role == "sim") o.run_id = "bare-" + std::to_string(getpid());
  shoal::setup_logging("shoal-bench-bare-" + o.role, o.log_level);
  // Fast DDS logs to stdout by default, and every agent shares the simulator's
  // stdout: all of it goes to stderr so that stdout holds the JSON alone.
  {
    namespace dds = eprosima::fastdds::dds;
    auto c = std::make_unique<dds::StdoutErrConsumer>();
    c->stderr_threshold(dds::Log::Kind::Info);
    dds::Log::ClearConsumers();
    dds::Log::RegisterConsumer(std::move(c));
  }
  if (o.role == "agent") dup2(STDERR_FILENO, STDOUT_FILENO);
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  try {
    return o.role == "agent" ? bare::run_agent(o) : bare::run_sim(o);
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    return 1;
  }
}
