#include "monitor_command.h"

#include <chrono>
#include <condition_variable>
#include <ctime>
#include <iostream>
#include <mutex>
#include <thread>

#include "cli_checks.h"
#include "keystore.h"
#include "monitor_node.h"
#include "process_setup.h"
#include "render.h"
#include "scenario/scenario.h"
#include "security_options.h"

// Last: it pulls in <resolv.h>, whose _res macro breaks Eigen's headers.
#include <httplib.h>

namespace shoal {

namespace {

using monitor::MonitorNode;
using monitor::MonitorState;

std::string wall_clock_now() {
  const std::time_t t = std::time(nullptr);
  char buf[32];
  std::strftime(buf, sizeof buf, "%H:%M:%S", std::localtime(&t));
  return buf;
}

/// Sleeps in short steps, making readers as discovery asks, until `until`
/// returns true, `seconds` have passed or a signal came; returns until().
template <class Pred>
bool poll_until(MonitorNode& node, const std::atomic<bool>& stop, double seconds, Pred until) {
  const double end = node.now() + seconds;
  while (!stop && node.now() < end) {
    node.poll();
    if (until()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  node.poll();
  return until();
}

// --once: a running run (the --run, or any), its readers matched with every
// writer seen, then one whole window of traffic.
int once(MonitorNode& node, MonitorState& state, const MonitorOptions& o,
         const std::atomic<bool>& stop) {
  const auto running = [&] { return !state.started_runs().empty(); };
  if (!poll_until(node, stop, o.timeout_s, running)) {
    if (stop) return 0;
    if (!state.saw_shoal()) {
      std::cerr << "shoal monitor: nothing of Shoal on domain " << o.dds.domain << " within "
                << o.timeout_s
                << " s (no shoal-* participant, no writer in a shoal/<run>/ partition); "
                   "expected a swarm on that domain (--domain, SHOAL_DOMAIN)\n";
      return 1;
    }
    if (!o.run.empty() && !state.runs().count(o.run)) {
      std::string seen;
      for (const auto& r : state.runs()) seen += (seen.empty() ? "" : ", ") + r;
      std::cerr << "shoal monitor: no run " << o.run << " on domain " << o.dds.domain << " within "
                << o.timeout_s << " s; runs seen: " << (seen.empty() ? "none" : seen) << "\n";
      return 1;
    }
    // Shoal is there, no run is running: what it sees is the answer.
  }
  // Readers are made as writers are discovered; each must match them all
  // before the window opens, or its first second would count short. A
  // loaded host announces a participant's endpoints seconds apart: the
  // writers seen must also have stopped growing for a second.
  std::size_t seen = node.writers_discovered();
  double settled_since = node.now();
  poll_until(node, stop, o.timeout_s, [&] {
    if (node.writers_discovered() != seen) {
      seen = node.writers_discovered();
      settled_since = node.now();
    }
    return node.now() - settled_since >= 1.0 && node.data_readers() > 0 &&
           node.data_readers_matched() == node.data_readers();
  });
  poll_until(node, stop, 0.5, [] { return false; });  // matched writers' first samples come in
  poll_until(node, stop, o.window_s, [] { return false; });
  const auto snap = state.snapshot(node.now());
  if (o.json)
    std::cout << monitor::render_json(snap).dump(2) << "\n";
  else
    std::cout << monitor::render_table(snap, wall_clock_now());
  return 0;
}

// The live view: the table redrawn every second (ANSI home + clear) until a
// signal.
void live(MonitorNode& node, MonitorState& state, const std::atomic<bool>& stop) {
  while (!stop) {
    poll_until(node, stop, 1.0, [] { return false; });
    if (stop) break;
    std::cout << "\033[H\033[2J"
              << monitor::render_table(state.snapshot(node.now()), wall_clock_now()) << std::flush;
  }
}

}  // namespace

CLI::App* add_monitor_command(CLI::App& app, MonitorOptions& o) {
  auto* m = app.add_subcommand(
      "monitor",
      "a live view of the swarms on a domain: troops, topic rates, loop latency, "
      "participants (it writes nothing, the runs go on as without it)");
  add_domain_option(*m, o.domain, "42");
  add_run_option(*m, o.run, "default: every run on the domain, each in its own block");
  m->add_flag("--once", o.once,
              "wait for a running run, watch one window of traffic, print it and exit");
  m->add_flag("--json", o.json, "with --once: print one JSON document (docs/monitor.md)");
  m->add_option("--window", o.window_s, "seconds the rates and latency are taken over (default 1)")
      ->check(cli::number_in(0.1, 60, false, "a number of seconds", ""));
  m->add_option("--timeout", o.timeout_s,
                "with --once: seconds to wait for a running run (default 30)")
      ->check(cli::wait_seconds());
  m->add_option("--prometheus", o.prometheus_port,
                "serve the Prometheus text format on http://0.0.0.0:PORT/metrics")
      ->check(cli::integer_in(1, 65535, "a TCP port"));
  m->add_option("--profile", o.profile, "Fast DDS XML profiles file")->check(CLI::ExistingFile);
  m->add_option("--log-level", o.log_level, "log level (default $SHOAL_LOG_LEVEL, else warn)")
      ->check(cli::log_level());
  add_discovery_options(*m, o.dds);
  add_security_options(*m, o.dds, keystore::kMonitor);
  return m;
}

int run_monitor(MonitorOptions o) {
  if (o.json && !o.once) {
    std::cerr << "shoal monitor: --json prints one document: use it with --once (or use "
                 "--prometheus PORT for a live feed)\n";
    return 2;
  }
  try {
    o.dds.domain = resolve_domain(o.domain, kDefaultDomain);
  } catch (const DdsError& e) {
    std::cerr << "shoal monitor: " << e.what() << "\n";
    return 2;
  }
  setup_logging("shoal-monitor",
                o.log_level.empty() && !std::getenv("SHOAL_LOG_LEVEL") ? "warn" : o.log_level);
  o.dds.profile_file = o.profile;
  MonitorState state(o.dds.domain, o.run, o.window_s);
  std::atomic<bool> stop{false};
  StopOnSignal on_signal([&] { stop = true; });
  std::unique_ptr<MonitorNode> node;
  try {
    node = std::make_unique<MonitorNode>(o.dds, state);
  } catch (const std::exception& e) {  // DdsError, or a profile that is not there
    std::cerr << "shoal monitor: " << e.what() << "\n";
    return 3;
  }
  httplib::Server http;
  std::thread server;
  if (o.prometheus_port > 0) {
    http.Get("/metrics", [&](const httplib::Request&, httplib::Response& res) {
      res.set_content(monitor::render_prometheus(state.snapshot(node->now())),
                      "text/plain; version=0.0.4; charset=utf-8");
    });
    if (!http.bind_to_port("0.0.0.0", o.prometheus_port)) {
      std::cerr << "shoal monitor: --prometheus " << o.prometheus_port
                << ": cannot listen on TCP port " << o.prometheus_port
                << " (in use, or below 1024 without the right); expected a free port\n";
      return 2;
    }
    server = std::thread([&] { http.listen_after_bind(); });
  }
  int rc = 0;
  try {
    if (o.once)
      rc = once(*node, state, o, stop);
    else
      live(*node, state, stop);
  } catch (const DdsError& e) {
    std::cerr << "shoal monitor: " << e.what() << "\n";
    rc = 3;
  }
  if (server.joinable()) {
    http.stop();
    server.join();
  }
  return rc;
}

}  // namespace shoal
