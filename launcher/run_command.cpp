#include "run_command.h"

#include <poll.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <regex>
#include <set>

#include "child_process.h"
#include "command_watchdog.h"
#include "exit_record.h"
#include "faults.h"
#include "in_process.h"
#include "participant.h"
#include "participant_names.h"
#include "paths.h"
#include "priority_check.h"
#include "run_id.h"
#include "run_secure.h"
#include "scenario/scenario_loader.h"
#include "shm_ports.h"
#include "summary.h"
#include "tracking_delay.h"
#include "wire_limits.h"
#include "wiring.h"
#include "world/recording.h"

namespace fs = std::filesystem;

namespace shoal {
namespace {

volatile std::sig_atomic_t g_interrupted = 0;
void on_signal(int) {
  g_interrupted = 1;
}

/// x as printf's `fmt` writes it ("%g" for messages; "%.17g" reads back exactly).
std::string number(double x, const char* fmt = "%g") {
  char b[32];
  std::snprintf(b, sizeof b, fmt, x);
  return b;
}

std::string run_folder(const RunOptions& o, const std::string& name) {
  if (!o.out.empty()) return o.out;
  char stamp[32];
  const std::time_t t = std::time(nullptr);
  std::strftime(stamp, sizeof stamp, "%Y%m%d-%H%M%S", std::localtime(&t));
  std::string base = "runs/" + name + "-" + stamp;
  std::string dir = base;
  for (int n = 2; fs::exists(dir); ++n) dir = base + "-" + std::to_string(n);
  return dir;
}

// Robots grouped into agent processes, never across troops.
std::vector<std::vector<RobotId>> agent_groups(const Scenario& s, const RunOptions& o) {
  std::vector<std::vector<RobotId>> groups;
  for (const auto& t : s.troops) {
    const std::size_t per = o.agent_per_troop ? t.robots.size() : std::max(1u, o.robots_per_agent);
    for (std::size_t i = 0; i < t.robots.size(); i += per)
      groups.emplace_back(t.robots.begin() + static_cast<long>(i),
                          t.robots.begin() + static_cast<long>(std::min(i + per, t.robots.size())));
  }
  return groups;
}

std::string join_ids(const std::vector<RobotId>& ids) {
  std::string s;
  for (RobotId id : ids) s += (s.empty() ? "" : ",") + std::to_string(id);
  return s;
}

// The text with its top-level `key:` line set to `key: value` (appended when absent).
std::string with_top_level(const std::string& text, const std::string& key,
                           const std::string& value) {
  const std::regex line("^" + key + ":.*$", std::regex::multiline);
  if (std::regex_search(text, line)) return std::regex_replace(text, line, key + ": " + value);
  return text + (text.empty() || text.back() == '\n' ? "" : "\n") + key + ": " + value + "\n";
}

// The scenario text as run: with --strategy, --seed or --no-catch-up, the file's key replaced.
std::string scenario_text_for_run(std::string text, const RunOptions& o) {
  if (!o.strategy.empty()) text = with_top_level(text, "strategy", o.strategy);
  if (o.seed) text = with_top_level(text, "seed", std::to_string(*o.seed));
  if (o.no_catch_up) text = with_top_level(text, "catch_up", "false");
  return text;
}

// Adds the priority troop's deviation and delay and every troop's cost (from
// each troop's solo run) and rewrites report.json.
void finish_report(nlohmann::json& report, const Scenario& s, const std::string& dir) {
  add_solo_figures(report, s, read_text_file(dir + "/recording.csv"));
  std::ofstream(dir + "/report.json") << report.dump(2) << "\n";
}

// Prints the summary and gives the exit code for a finished run's report.
int conclude(const nlohmann::json& report, const std::string& dir, bool quiet, bool crashed) {
  if (!quiet) {
    std::cout << "\n";
    print_summary(std::cout, report);
    std::cout << "  report              " << dir << "/report.json\n";
  }
  return report_succeeded(report) && !crashed ? 0 : 1;
}

// The robots report.json lists as lost; none when there is no report.
std::set<RobotId> lost_in_report(const std::string& path) {
  std::set<RobotId> ids;
  try {
    std::ifstream f(path);
    if (!f) return ids;
    const nlohmann::json report = nlohmann::json::parse(f);
    for (const auto& l : report.at("summary").at("lost")) ids.insert(l.at("id").get<RobotId>());
  } catch (const std::exception&) {  // unreadable: read again, and said so, below
  }
  return ids;
}

int run_in_process(const Scenario& s, const std::string& path, const std::string& dir,
                   bool with_coordinator, const std::vector<run::Loss>& losses, bool quiet) {
  if (!quiet)
    std::cout << "shoal run " << s.name << " in-process: " << s.robot_count() << " robots in "
              << s.troops.size() << " troop(s)"
              << (with_coordinator ? ", with the coordinator" : "") << ", no DDS\n  run folder "
              << dir << "\n";
  InProcessRun run(s, fnv1a64_hex(read_text_file(path)), with_coordinator, losses);
  try {
    run.run();
  } catch (const std::exception& e) {
    std::cerr << "shoal run --in-process: the run failed at tick " << run.world().tick() << ": "
              << e.what() << "\n";
    return 1;
  }
  nlohmann::json report = run.report();
  run.recorder().write(dir, run.world(), report);
  finish_report(report, s, dir);
  return conclude(report, dir, quiet, false);
}

}  // namespace

RunPlan plan_run(const Scenario& s, const RunOptions& o, std::uint32_t domain,
                 const std::string& run_id, const PlanPlaces& at, const std::vector<Fault>& faults,
                 const std::vector<run::Loss>& losses) {
  const bool with_coordinator = wants_coordinator(s) && !o.no_coordinator;
  std::vector<std::string> common = {"--domain", std::to_string(domain), "--run", run_id};
  const auto groups = agent_groups(s, o);
  const bool server =
      o.discovery == "server" || (o.discovery == "auto" && groups.size() >= kServerFromProcesses);
  if (server)
    common.insert(common.end(),
                  {"--discovery", "server", "--discovery-address", at.discovery_address});
  const double ready_timeout =
      o.ready_timeout_s > 0
          ? o.ready_timeout_s
          : 60.0 + 1.0 * static_cast<double>(std::max<std::size_t>(groups.size(), 20) - 20);
  if (!o.profile.empty()) common.insert(common.end(), {"--profile", o.profile});
  if (!o.log_level.empty()) common.insert(common.end(), {"--log-level", o.log_level});
  if (o.statistics) common.push_back("--statistics");
  // The simulator's death ends them all within this (--kill sim@S).
  const std::vector<std::string> silence = {"--idle-timeout",
                                            number(silence_limit_s(o.loss_timeout_s), "%.17g")};

  RunPlan plan;
  if (server)
    plan.discovery_server = PlannedProcess{"fast-discovery-server",
                                           "discovery-server.log",
                                           discovery_server_command(at.discovery_address),
                                           {}};
  std::vector<std::string> sim_args = {at.bin + "/shoal-sim",
                                       "--scenario",
                                       at.scenario,
                                       "--out",
                                       at.dir,
                                       "--mode",
                                       o.mode,
                                       "--rate",
                                       std::to_string(o.rate_hz),
                                       "--loss-timeout",
                                       std::to_string(o.loss_timeout_s),
                                       "--ready-timeout",
                                       number(ready_timeout, "%.17g")};
  sim_args.insert(sim_args.end(), common.begin(), common.end());
  for (const auto& d : o.tracking_delays) sim_args.insert(sim_args.end(), {"--tracking-delay", d});
  if (with_coordinator) sim_args.push_back("--coordinator");
  // Faults land on the run's clock, not the wall's: the simulator says when.
  for (const Fault& f : faults)
    sim_args.insert(sim_args.end(), {"--mark-at", number(f.at_s, "%.17g")});
  for (const run::Loss& l : losses)
    sim_args.insert(sim_args.end(),
                    {"--lose", std::to_string(l.robot) + "@" + std::to_string(l.tick)});
  plan.sim = {"shoal-sim", "sim.log", sim_args, {}};

  const std::size_t global_writers = global_writers_from_start(s, groups);
  if (with_coordinator) {
    std::vector<std::string> c = {at.bin + "/shoal-coordinator"};
    c.insert(c.end(), common.begin(), common.end());
    c.insert(c.end(), silence.begin(), silence.end());
    c.insert(c.end(), {"--run-agents", std::to_string(groups.size()), "--run-global-writers",
                       std::to_string(global_writers)});
    plan.coordinator = PlannedProcess{"shoal-coordinator", "coordinator.log", c, {}};
  }
  for (const auto& g : groups) {
    std::vector<std::string> a = {at.bin + "/shoal-agent"};
    if (g.size() == 1)
      a.insert(a.end(), {"--robot", std::to_string(g.front())});
    else
      a.insert(a.end(), {"--robots", join_ids(g)});
    a.insert(a.end(),
             {"--scenario", at.scenario, "--scenario-wait", number(ready_timeout, "%.17g")});
    // Every agent hosts one troop (agent_groups): the processes it must be wired to.
    const TroopId troop = s.troop_of(g.front())->id;
    const auto troop_hosts = std::count_if(groups.begin(), groups.end(), [&](const auto& h) {
      return s.troop_of(h.front())->id == troop;
    });
    a.insert(a.end(),
             {"--run-agents", std::to_string(groups.size()), "--troop-agents",
              std::to_string(troop_hosts), "--run-global-writers", std::to_string(global_writers)});
    if (with_coordinator) a.push_back("--run-coordinator");
    if (o.agent_per_troop) a.insert(a.end(), {"--participant-name", troop_participant_name(troop)});
    a.insert(a.end(), common.begin(), common.end());
    a.insert(a.end(), silence.begin(), silence.end());
    plan.agents.push_back(
        {"shoal-agent " + join_ids(g), "agent-" + std::to_string(g.front()) + ".log", a, g});
  }
  return plan;
}

int run_scenario(const RunOptions& o) {
  const std::string given = resolve_scenario(o.scenario.empty() ? default_scenario() : o.scenario);
  std::string path = given;
  Scenario s;
  std::string text;
  std::vector<Fault> faults;
  std::vector<run::Loss> losses;
  std::uint32_t domain = 0;
  try {
    if (!o.strategy.empty() && !parse_strategy(o.strategy))
      throw std::invalid_argument("--strategy " + o.strategy +
                                  ": expected lorenz, none or keep-right");
    // The overrides first: a new seed draws other random troops, which the
    // checks below (--kill's robots) must see, and which may not fit at all.
    text = scenario_text_for_run(read_text_file(given), o);
    s = parse_scenario(text, given);
    if (text.size() > wire::kMaxScenarioText)
      throw std::invalid_argument(path + ": " + std::to_string(text.size()) +
                                  " bytes; a scenario file must be at most " +
                                  std::to_string(wire::kMaxScenarioText) + " bytes");
    const std::string why_not = o.no_coordinator ? " with --no-coordinator" : "";
    const bool coordinator_runs = wants_coordinator(s) && !o.no_coordinator;
    for (const auto& k : o.kills)
      faults.push_back(parse_fault(k, false, s, coordinator_runs, why_not));
    for (const auto& k : o.stalls)
      faults.push_back(parse_fault(k, true, s, coordinator_runs, why_not));
    losses = run::parse_losses(o.losses, s);
    if (const auto e = watchdog_range_error(given, s.command_watchdog, o.loss_timeout_s);
        !e.empty())
      throw std::invalid_argument(e);
    run::parse_tracking_delays(o.tracking_delays, &s);
    domain = resolve_domain(o.domain, s.domain);
  } catch (const ScenarioInvalid& e) {
    std::cerr << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "shoal run: " << e.what() << "\n";
    return 2;
  }

  const std::string dir = run_folder(o, s.name);
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec || !fs::is_directory(dir)) {
    std::cerr << "shoal run: --out " << dir << ": cannot use it as the run folder ("
              << (ec ? ec.message() : "not a directory") << "); expected a folder path\n";
    return 2;
  }
  // Every process reads the run folder's copy, so --strategy and --seed reach them all.
  path = dir + "/scenario.yaml";
  if (!(std::ofstream(path) << text)) {
    std::cerr << "shoal run: cannot write " << path << "; expected a writable run folder\n";
    return 2;
  }
  s = load_scenario_file(path);
  // More than two troops (or `coordinator: on`): a coordinator arbitrates clusters.
  const bool with_coordinator = wants_coordinator(s) && !o.no_coordinator;
  if (o.in_process) return run_in_process(s, path, dir, with_coordinator, losses, o.quiet);
  // Every process of the run is told it: their partitions are shoal/<run>/...
  const std::string run_id = o.run.empty() ? new_run_id() : o.run;
  RunPlan plan =
      plan_run(s, o, domain, run_id,
               {executable_dir(), path, dir, default_discovery_address(domain)}, faults, losses);
  if (o.secure_on)
    if (const std::string why = secure_plan(plan, s, o, dir); !why.empty()) {
      std::cerr << "shoal run: " << why << "\n";
      return 2;
    }

  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  if (!o.quiet)
    std::cout << "shoal run " << s.name << ": " << s.robot_count() << " robots in "
              << s.troops.size() << " troop(s), " << o.mode << ", domain " << domain << ", run "
              << run_id << (with_coordinator ? ", with shoal-coordinator" : "") << "\n"
              << "  run folder " << dir << "\n";
  std::ofstream sim_log(dir + "/sim.log", std::ios::app);
  auto start = [&](const PlannedProcess& p, bool piped = false) {
    return std::make_unique<ChildProcess>(p.label, p.argv, dir + "/" + p.log, piped);
  };
  // The server first: clients retry until it answers, but each retry is a wait.
  std::unique_ptr<ChildProcess> discovery_server;
  if (plan.discovery_server) {
    if (!o.quiet)
      std::cout << "  discovery server on " << default_discovery_address(domain) << "\n";
    discovery_server = start(*plan.discovery_server);
  }
  auto sim = start(plan.sim, true);
  std::unique_ptr<ChildProcess> coordinator;
  if (plan.coordinator) coordinator = start(*plan.coordinator);
  std::vector<std::unique_ptr<ChildProcess>> agents;
  std::map<RobotId, ChildProcess*> host_of;
  for (const PlannedProcess& p : plan.agents) {
    agents.push_back(start(p));
    for (RobotId id : p.robots) host_of[id] = agents.back().get();
  }

  std::string pending;
  std::vector<bool> fired(faults.size(), false);
  // Stalled processes and when to let each go on (wall clock).
  std::vector<std::pair<ChildProcess*, std::chrono::steady_clock::time_point>> stalled;
  double run_clock = -1;  ///< the last mark the simulator printed (s)
  auto pump_sim_output = [&](int timeout_ms) {
    pollfd p{sim->stdout_fd(), POLLIN, 0};
    if (::poll(&p, 1, timeout_ms) <= 0) return;
    char buf[4096];
    ssize_t n;
    while ((n = ::read(sim->stdout_fd(), buf, sizeof buf)) > 0)
      pending.append(buf, static_cast<std::size_t>(n));
    std::size_t nl;
    while ((nl = pending.find('\n')) != std::string::npos) {
      const std::string line = pending.substr(0, nl);
      pending.erase(0, nl + 1);
      sim_log << line << "\n" << std::flush;
      if (line.rfind("mark: ", 0) == 0) {
        try {
          run_clock = std::max(run_clock, std::stod(line.substr(6)));
        } catch (const std::logic_error&) {  // not a mark of ours: nothing to fire on
        }
      }
      if (!o.quiet) std::cout << "  " << line << "\n" << std::flush;
    }
  };
  auto resume_stalled = [&](bool all) {
    const auto now = std::chrono::steady_clock::now();
    for (auto it = stalled.begin(); it != stalled.end();) {
      if (!all && it->second > now) {
        ++it;
        continue;
      }
      it->first->signal(SIGCONT);
      it = stalled.erase(it);
    }
  };
  while (!sim->poll()) {
    pump_sim_output(stalled.empty() ? 100 : 10);
    if (g_interrupted) {
      std::cerr << "shoal run: interrupted; stopping the simulator (it writes the report)\n";
      sim->signal(SIGTERM);
      g_interrupted = 0;
    }
    for (std::size_t i = 0; i < faults.size(); ++i) {
      if (fired[i] || faults[i].at_s > run_clock) continue;
      const Fault& f = faults[i];
      ChildProcess* victim =
          f.simulator ? sim.get() : (f.robot == 0 ? coordinator.get() : host_of.at(f.robot));
      if (!o.quiet)
        std::cout << "  fault injection: " << (f.for_s > 0 ? "stall " : "kill -9 ")
                  << victim->label() << " (pid " << victim->pid() << ")"
                  << (f.for_s > 0 ? " for " + number(f.for_s) + " s" : "") << "\n";
      if (f.for_s > 0) {
        victim->signal(SIGSTOP);
        stalled.emplace_back(victim, std::chrono::steady_clock::now() +
                                         std::chrono::duration_cast<std::chrono::nanoseconds>(
                                             std::chrono::duration<double>(f.for_s)));
      } else {
        victim->signal(SIGKILL);
      }
      fired[i] = true;
    }
    resume_stalled(false);
  }
  resume_stalled(true);  // a run that ends during a stall: its processes must exit
  pump_sim_output(0);

  bool crashed = false;
  // A simulator that died leaves them waiting for a tick: they end on their own
  // within their silence limit, counted from its last tick.
  const double wait_s = silence_limit_s(o.loss_timeout_s) + 2.0;
  const bool sim_died = sim->killed_by_signal();
  std::set<const ChildProcess*> stopped;
  {
    std::vector<ChildProcess*> all;
    for (auto& a : agents) all.push_back(a.get());
    for (ChildProcess* a : stop_all(all, wait_s, 2.0)) {
      std::cerr << "shoal run: " << a->label() << " did not exit after the run; terminated\n";
      stopped.insert(a);
    }
  }
  // Robots the simulator declared lost: an agent paused past the loss timeout
  // wakes, sees its robots lost and exits 1, as one whose robots were --lose'd.
  const std::set<RobotId> reported_lost = lost_in_report(dir + "/report.json");
  for (auto& a : agents) {
    const bool was_killed = std::any_of(faults.begin(), faults.end(), [&](const Fault& f) {
      return f.for_s == 0 && f.robot != 0 && host_of.at(f.robot) == a.get();
    });
    // An agent whose every robot was --lose'd exits 1 once it sees them lost
    // ("every robot of this agent is lost"), or 0 if the run ends first.
    std::size_t hosted = 0, lost_here = 0;
    for (const auto& [id, host] : host_of)
      if (host == a.get()) {
        ++hosted;
        lost_here += reported_lost.count(id) > 0 ||
                     std::any_of(losses.begin(), losses.end(),
                                 [id = id](const run::Loss& l) { return l.robot == id; });
      }
    const bool all_lost = hosted > 0 && lost_here == hosted && a->exit_code() == 1;
    if (a->exit_code() != 0 && !was_killed && !all_lost && !(sim_died && a->exit_code() == 1)) {
      std::cerr << "shoal run: " << a->label() << " exited with code " << a->exit_code()
                << " (see its log in " << dir << ")\n";
      crashed = true;
    }
  }
  if (coordinator) {
    if (!coordinator->wait_for(wait_s)) {
      std::cerr << "shoal run: shoal-coordinator did not exit after the run; terminating it\n";
      coordinator->terminate(2.0);
      stopped.insert(coordinator.get());
    }
    const bool was_killed = std::any_of(faults.begin(), faults.end(), [](const Fault& f) {
      return f.for_s == 0 && f.robot == 0 && !f.simulator;
    });
    if (coordinator->exit_code() != 0 && !was_killed &&
        !(sim_died && coordinator->exit_code() == 1)) {
      std::cerr << "shoal run: shoal-coordinator exited with code " << coordinator->exit_code()
                << " (see " << dir << "/coordinator.log)\n";
      crashed = true;
    }
  }
  // The server must outlive the run: one that died under Shoal's announcements
  // (as Debian's 2.9 server did on XTypes TypeInformation) is a crash of the run.
  if (discovery_server && discovery_server->poll()) {
    std::cerr << "shoal run: fast-discovery-server exited with code "
              << discovery_server->exit_code() << " during the run (see " << dir
              << "/discovery-server.log)\n";
    crashed = true;
  }
  if (discovery_server) discovery_server->terminate(2.0);
  // kill -9 leaves Fast DDS shared-memory files behind; remove those of dead
  // processes, then the closed ports of this run's domain (shm_ports.h),
  // sparing whatever a live process of any run or program still uses.
  remove_dead_shm_segments();
  remove_closed_shm_ports(static_cast<int>(domain));
  {
    std::vector<ProcessExit> exits;
    auto note = [&](const char* role, const ChildProcess* c) {
      exits.push_back({role, c->label(), static_cast<int>(c->pid()), c->exit_code(),
                       c->killed_by_signal(), stopped.count(c) > 0});
    };
    note("simulator", sim.get());
    if (coordinator) note("coordinator", coordinator.get());
    for (const auto& a : agents) note("agent", a.get());
    if (discovery_server) note("discovery-server", discovery_server.get());
    write_exit_record(dir, exits);
  }
  if (sim_died) {
    std::size_t own = 0, others = agents.size() + (coordinator ? 1 : 0);
    for (const auto& a : agents) own += !stopped.count(a.get()) && a->exit_code() == 1;
    if (coordinator) own += !stopped.count(coordinator.get()) && coordinator->exit_code() == 1;
    std::cerr << "shoal run: the simulator (pid " << sim->pid() << ") died of signal "
              << sim->exit_code() - 128
              << (run_clock >= 0 ? " after the run's clock reached " + number(run_clock) + " s"
                                 : "")
              << ": no report; " << own << " of " << others
              << " agent and coordinator processes ended on their own (exit 1) within their "
              << number(silence_limit_s(o.loss_timeout_s))
              << " s silence limit; how each ended is in " << dir << "/exits.json\n";
    return 1;
  }

  const int sim_rc = sim->exit_code();
  if (sim_rc != 0) {
    std::cerr << "shoal run: shoal-sim exited with code " << sim_rc << "; see " << dir
              << "/sim.log\n";
    return sim_rc == 2 ? 2 : (sim_rc == 3 ? 3 : 1);
  }
  nlohmann::json report;
  try {
    std::ifstream f(dir + "/report.json");
    report = nlohmann::json::parse(f);
  } catch (const std::exception& e) {
    std::cerr << "shoal run: cannot read " << dir << "/report.json: " << e.what() << "\n";
    return 1;
  }
  finish_report(report, s, dir);
  return conclude(report, dir, o.quiet, crashed);
}

}  // namespace shoal
