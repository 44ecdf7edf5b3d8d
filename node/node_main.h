#pragma once
// What the main of every node process (shoal-agent, shoal-coordinator,
// shoal-sim) shares: its parsed command line, the run of its node under
// SIGINT and SIGTERM, and the exit code for what went wrong. Nothing escapes
// main: an error no one expected is said on stderr and the process exits 1.
#include <cstdio>
#include <exception>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>

#include "cli_checks.h"
#include "participant.h"
#include "process_setup.h"
#include "scenario/scenario.h"
#include "security_options.h"

namespace shoal {

/// A process's command line, parsed and checked.
template <class Options>
struct CommandLine {
  Options options;
  int domain = -1;          ///< --domain; -1: not given (resolve_domain)
  std::string log_level;    ///< --log-level; empty: not given (setup_logging)
  std::optional<int> exit;  ///< set when the process is done: --help (0), a bad line (2)
};

/// A problem the user caused (a wrong robot id, a scenario that does not
/// match): the node's run ends with exit code 2.
class UserError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The options of a node that joins a run the simulator announces
/// (shoal-agent, shoal-coordinator): discovery, monitoring, security (`role`:
/// its default identity), --run, --scenario-wait and --idle-timeout (`idle`:
/// what it waits for, "progress").
template <class Options>
void add_join_options(CLI::App& app, Options& o, const std::string& role, const std::string& idle) {
  add_discovery_options(app, o.dds);
  add_monitoring_options(app, o.dds);
  add_security_options(app, o.dds, role);
  add_run_option(app, o.run, "default: the only run on the domain");
  app.add_option("--scenario-wait", o.scenario_wait_s, "seconds to wait for the simulator")
      ->check(cli::wait_seconds());
  app.add_option("--idle-timeout", o.idle_timeout_s,
                 "seconds without " + idle + " before giving up")
      ->check(cli::wait_seconds());
}

/// The exit code for what a node threw, which it logs: 2 for the user's
/// fault (UserError, SeveralRuns, a scenario invalid here), else 1.
int node_failure_exit(const std::exception_ptr& e);

/// Makes the node from `options` and runs it; SIGINT or SIGTERM stops it.
template <class Node, class Options>
int run_node(Options options) {
  try {
    Node node(std::move(options));
    const StopOnSignal on_signal([&] { node.stop(); });
    return node.run();
  } catch (...) {
    return node_failure_exit(std::current_exception());
  }
}

/// main's body, `body()`, with nothing escaping it.
template <class Body>
int guarded_main(const char* process, Body&& body) noexcept {
  try {
    return body();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: %s\n", process, e.what());
  } catch (...) {
    std::fprintf(stderr, "%s: an unknown error\n", process);
  }
  return 1;
}

/// The main of a node on the run's domain (shoal-agent, shoal-coordinator):
/// `parse(argc, argv)` gives its CommandLine, then its logger, its domain
/// (--domain, else $SHOAL_DOMAIN, else Shoal's default) and its node's run.
template <class Node, class Parse>
int node_main(const char* process, Parse parse, int argc, char** argv) noexcept {
  return guarded_main(process, [&] {
    auto cl = parse(argc, argv);
    if (cl.exit) return *cl.exit;
    setup_logging(process, cl.log_level);
    cl.options.dds.domain = resolve_domain(cl.domain, kDefaultDomain);
    return run_node<Node>(std::move(cl.options));
  });
}

}  // namespace shoal
