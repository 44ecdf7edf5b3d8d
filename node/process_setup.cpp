#include "process_setup.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <stdexcept>

#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include "cli_checks.h"
#include "run_id.h"
#include "scenario/scenario_bounds.h"

#include <chrono>
#include <csignal>
#include <cstdlib>
#include <iostream>

namespace shoal {

void setup_logging(const std::string& process, const std::string& level_flag) {
  std::string level = level_flag;
  if (level.empty())
    if (const char* env = std::getenv("SHOAL_LOG_LEVEL")) level = env;
  if (level.empty()) level = "info";
  const auto lvl = spdlog::level::from_str(level);
  if (lvl == spdlog::level::off && level != "off") {
    std::cerr << process << ": log level '" << level
              << "': expected trace, debug, info, warn, error or off\n";
    std::exit(2);
  }
  auto logger = spdlog::stderr_color_mt(process);
  logger->set_pattern("[%H:%M:%S.%e] [%n] [%l] %v");
  logger->set_level(lvl);
  spdlog::set_default_logger(logger);
}

int usage_exit(const CLI::App& app, const CLI::ParseError& e) {
  if (e.get_exit_code() == 0) {
    std::cout << app.help();
    return 0;
  }
  std::cerr << app.get_name() << ": " << e.what() << "\n\n" << app.help();
  return 2;
}

std::optional<int> parse_command_line(CLI::App& app, int argc, char** argv,
                                      const std::function<void()>& check) {
  try {
    app.parse(argc, argv);
    if (check) check();
  } catch (const CLI::ParseError& e) {
    return usage_exit(app, e);
  }
  return std::nullopt;
}

void add_domain_option(CLI::App& app, int& domain, const std::string& otherwise) {
  app.add_option("--domain", domain,
                 "DDS domain id (default $SHOAL_DOMAIN, else " + otherwise + ")")
      ->check(cli::domain_id());
}

void add_log_level_option(CLI::App& app, std::string& level) {
  app.add_option("--log-level", level, "trace|debug|info|warn|error (default $SHOAL_LOG_LEVEL)")
      ->check(cli::log_level());
}

void add_run_size_options(CLI::App& app, std::size_t& agents, std::size_t& global_writers) {
  app.add_option("--run-agents", agents,
                 "agent processes in the run (shoal run sets it): Ready waits until wired to all")
      ->check(cli::integer_in(0, kMaxScenarioRobots, "agent processes"));
  app.add_option("--run-global-writers", global_writers,
                 "agent processes with GroupInfo writers before Ready (shoal run sets it)")
      ->check(cli::integer_in(0, kMaxScenarioRobots, "agent processes"));
}

namespace {
// The handler writes a byte into a pipe (write is async-signal-safe); the
// watcher thread blocks reading it, so an idle process spends no wake-ups on
// waiting for a signal (a hundred agents polling add up on two cores).
int g_stop_pipe[2] = {-1, -1};
extern "C" void on_stop_signal(int) {
  const char b = 's';
  [[maybe_unused]] const auto n = ::write(g_stop_pipe[1], &b, 1);
}
}  // namespace

StopOnSignal::StopOnSignal(std::function<void()> stop) {
  if (g_stop_pipe[0] < 0 && ::pipe2(g_stop_pipe, O_CLOEXEC) != 0)
    throw std::runtime_error("cannot create the signal pipe");
  std::signal(SIGINT, on_stop_signal);
  std::signal(SIGTERM, on_stop_signal);
  watcher_ = std::thread([this, stop = std::move(stop)] {
    char b = 0;
    while (!done_) {
      if (::read(g_stop_pipe[0], &b, 1) != 1) {
        if (errno == EINTR) continue;
        return;
      }
      if (b == 's') {
        stop();
        return;
      }
    }
  });
}

StopOnSignal::~StopOnSignal() {
  done_ = true;
  const char b = 'q';  // wakes the watcher if no signal came
  [[maybe_unused]] const auto n = ::write(g_stop_pipe[1], &b, 1);
  watcher_.join();
}

void add_run_option(CLI::App& app, std::string& run, const std::string& what) {
  app.add_option("--run,--run-id", run, "the run's id, its partitions shoal/ID/...; " + what)
      ->check(CLI::Validator(
          [](std::string& v) {
            return valid_run_id(v) ? std::string()
                                   : "not a run id; expected " + std::string(kRunIdRule);
          },
          "ID"));
}

void add_discovery_options(CLI::App& app, DdsOptions& dds) {
  app.add_option_function<std::string>(
         "--discovery", [&dds](const std::string& s) { dds.discovery = parse_discovery(s); },
         "simple (default): multicast announcements; server: a Fast DDS Discovery Server")
      ->check(CLI::IsMember({"simple", "server"}));
  app.add_option("--discovery-address", dds.discovery_address,
                 "the Discovery Server's IPv4:PORT (default 127.0.0.1:11811+domain)")
      ->check(cli::ipv4_port());
}

void add_monitoring_options(CLI::App& app, DdsOptions& dds) {
  app.add_option("--participant-name", dds.name,
                 "the participant name monitoring tools show (default: the process's own)");
  app.add_flag("--statistics", dds.statistics,
               "publish Fast DDS statistics (latency, throughput, discovery, physical data) for "
               "Fast DDS Monitor");
}

}  // namespace shoal
