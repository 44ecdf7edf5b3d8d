#pragma once
#include <CLI/CLI.hpp>
#include <atomic>
#include <functional>
#include <optional>
#include <string>
#include <thread>

#include "participant.h"

namespace shoal {

/// One logger per process, named for it, to stderr; level from the flag, else
/// $SHOAL_LOG_LEVEL, else info. An unknown level name is an error (exit 2).
void setup_logging(const std::string& process, const std::string& level_flag);

/// Handles a CLI11 parse error as Shoal's executables do: --help prints usage
/// and returns 0; anything else prints the error and the usage and returns 2.
int usage_exit(const CLI::App& app, const CLI::ParseError& e);

/// Parses argv into `app`'s options, then runs `check` (a CLI::ParseError it
/// throws is the command line's too). None when the process goes on, else the
/// exit usage_exit chose.
std::optional<int> parse_command_line(CLI::App& app, int argc, char** argv,
                                      const std::function<void()>& check = {});

/// --domain ID, a DDS domain id; -1 when not given. `otherwise` says which
/// domain the process takes when neither the flag nor $SHOAL_DOMAIN is set.
void add_domain_option(CLI::App& app, int& domain, const std::string& otherwise);

/// --log-level NAME, checked; empty when not given (setup_logging).
void add_log_level_option(CLI::App& app, std::string& level);

/// --run-agents N and --run-global-writers N: how many agent processes the
/// run has, and how many of them write GroupInfo before Ready (wiring.h);
/// `shoal run` sets them, and Ready waits until the process is wired to them.
void add_run_size_options(CLI::App& app, std::size_t& agents, std::size_t& global_writers);

/// --discovery simple|server and --discovery-address IPv4:PORT, the same in
/// every Shoal process (and in `shoal run`, which passes them on).
void add_discovery_options(CLI::App& app, DdsOptions& dds);

/// --participant-name NAME: the name the process's participant announces in
/// discovery (monitoring tools show it); by default the process's own, e.g.
/// "shoal-sim", "shoal-agent robot 4" (comm/participant_names.h). --statistics:
/// the participant publishes Fast DDS's statistics topics (DdsOptions::statistics).
void add_monitoring_options(CLI::App& app, DdsOptions& dds);

/// --run ID (and its old name --run-id): the run whose partitions the process
/// uses (topics.h RunPartitions), checked against run_id.h's rule. `what` says
/// what an empty one means for this process.
void add_run_option(CLI::App& app, std::string& run, const std::string& what);

/// Calls `stop` once SIGINT or SIGTERM arrives. The handler only sets a flag
/// (the one thing a signal handler may safely do); a watcher thread calls stop,
/// which may lock and notify. Handlers stay installed for the process's life.
class StopOnSignal {
 public:
  explicit StopOnSignal(std::function<void()> stop);
  ~StopOnSignal();
  StopOnSignal(const StopOnSignal&) = delete;
  StopOnSignal& operator=(const StopOnSignal&) = delete;

 private:
  std::atomic<bool> done_{false};
  std::thread watcher_;
};

}  // namespace shoal
