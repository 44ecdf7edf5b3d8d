// reap_run (run_processes.h): a run's processes ended and judged once the
// simulator has exited.
#include <algorithm>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <set>

#include "exit_record.h"
#include "run_processes.h"
#include "shm_ports.h"
#include "text/number_text.h"

namespace shoal {
namespace {

using Stopped = std::set<const ChildProcess*>;

// The robots report.json lists as lost; none when there is no report.
std::set<RobotId> lost_in_report(const std::string& path) {
  std::set<RobotId> ids;
  try {
    std::ifstream f(path);
    if (!f) return ids;
    const nlohmann::json report = nlohmann::json::parse(f);
    for (const auto& l : report.at("summary").at("lost")) ids.insert(l.at("id").get<RobotId>());
  } catch (const std::exception&) {  // unreadable: read again, and said so, by the caller
  }
  return ids;
}

// Waits for the agents, terminating those still there after wait_s: the stopped ones.
Stopped stop_agents(const RunProcesses& p, double wait_s) {
  Stopped stopped;
  std::vector<ChildProcess*> all;
  all.reserve(p.agents.size());
  for (const auto& a : p.agents) all.push_back(a.get());
  for (ChildProcess* a : stop_all(all, wait_s, 2.0)) {
    std::cerr << "shoal run: " << a->label() << " did not exit after the run; terminated\n";
    stopped.insert(a);
  }
  return stopped;
}

// Whether an agent ended as it should not have (and says so).
bool agents_crashed(const RunProcesses& p, const RunEnd& end, bool sim_died) {
  bool crashed = false;
  // Robots the simulator declared lost: an agent paused past the loss timeout
  // wakes, sees its robots lost and exits 1, as one whose robots were --lose'd.
  const std::set<RobotId> reported_lost = lost_in_report(end.dir + "/report.json");
  for (const auto& a : p.agents) {
    const bool was_killed = std::any_of(end.faults.begin(), end.faults.end(), [&](const Fault& f) {
      return f.for_s == 0 && f.robot != 0 && p.host_of.at(f.robot) == a.get();
    });
    // An agent whose every robot was --lose'd exits 1 once it sees them lost
    // ("every robot of this agent is lost"), or 0 if the run ends first.
    std::size_t hosted = 0, lost_here = 0;
    for (const auto& [id, host] : p.host_of)
      if (host == a.get()) {
        ++hosted;
        lost_here += reported_lost.count(id) > 0 ||
                     std::any_of(end.losses.begin(), end.losses.end(),
                                 [id = id](const run::Loss& l) { return l.robot == id; });
      }
    const bool all_lost = hosted > 0 && lost_here == hosted && a->exit_code() == 1;
    if (a->exit_code() != 0 && !was_killed && !all_lost && !(sim_died && a->exit_code() == 1)) {
      std::cerr << "shoal run: " << a->label() << " exited with code " << a->exit_code()
                << " (see its log in " << end.dir << ")\n";
      crashed = true;
    }
  }
  return crashed;
}

bool coordinator_crashed(ChildProcess& c, const RunEnd& end, double wait_s, bool sim_died,
                         Stopped& stopped) {
  if (!c.wait_for(wait_s)) {
    std::cerr << "shoal run: shoal-coordinator did not exit after the run; terminating it\n";
    c.terminate(2.0);
    stopped.insert(&c);
  }
  const bool was_killed = std::any_of(end.faults.begin(), end.faults.end(), [](const Fault& f) {
    return f.for_s == 0 && f.robot == 0 && !f.simulator;
  });
  if (c.exit_code() != 0 && !was_killed && !(sim_died && c.exit_code() == 1)) {
    std::cerr << "shoal run: shoal-coordinator exited with code " << c.exit_code() << " (see "
              << end.dir << "/coordinator.log)\n";
    return true;
  }
  return false;
}

void write_exits(const RunProcesses& p, const std::string& dir, const Stopped& stopped) {
  std::vector<ProcessExit> exits;
  auto note = [&](const char* role, const ChildProcess* c) {
    exits.push_back({role, c->label(), static_cast<int>(c->pid()), c->exit_code(),
                     c->killed_by_signal(), stopped.count(c) > 0});
  };
  note("simulator", p.sim.get());
  if (p.coordinator) note("coordinator", p.coordinator.get());
  for (const auto& a : p.agents) note("agent", a.get());
  if (p.discovery_server) note("discovery-server", p.discovery_server.get());
  write_exit_record(dir, exits);
}

void report_sim_death(const RunProcesses& p, const RunEnd& end, const Stopped& stopped) {
  std::size_t own = 0;
  const std::size_t others = p.agents.size() + (p.coordinator ? 1 : 0);
  for (const auto& a : p.agents) own += !stopped.count(a.get()) && a->exit_code() == 1;
  if (p.coordinator) own += !stopped.count(p.coordinator.get()) && p.coordinator->exit_code() == 1;
  std::cerr << "shoal run: the simulator (pid " << p.sim->pid() << ") died of signal "
            << p.sim->exit_code() - 128
            << (end.run_clock >= 0
                    ? " after the run's clock reached " + text::general(end.run_clock) + " s"
                    : "")
            << ": no report; " << own << " of " << others
            << " agent and coordinator processes ended on their own (exit 1) within their "
            << text::general(silence_limit_s(end.loss_timeout_s))
            << " s silence limit; how each ended is in " << end.dir << "/exits.json\n";
}

}  // namespace

std::optional<int> reap_run(RunProcesses& p, const RunEnd& end, bool* crashed) {
  // A simulator that died leaves them waiting for a tick: they end on their own
  // within their silence limit, counted from its last tick.
  const double wait_s = silence_limit_s(end.loss_timeout_s) + 2.0;
  const bool sim_died = p.sim->killed_by_signal();
  Stopped stopped = stop_agents(p, wait_s);
  *crashed = agents_crashed(p, end, sim_died);
  if (p.coordinator && coordinator_crashed(*p.coordinator, end, wait_s, sim_died, stopped))
    *crashed = true;
  // The server must outlive the run: one that died under Shoal's announcements
  // (as Debian's 2.9 server did on XTypes TypeInformation) is a crash of the run.
  if (p.discovery_server && p.discovery_server->poll()) {
    std::cerr << "shoal run: fast-discovery-server exited with code "
              << p.discovery_server->exit_code() << " during the run (see " << end.dir
              << "/discovery-server.log)\n";
    *crashed = true;
  }
  if (p.discovery_server) p.discovery_server->terminate(2.0);
  // kill -9 leaves Fast DDS shared-memory files behind; remove those of dead
  // processes, then the closed ports of this run's domain (shm_ports.h),
  // sparing whatever a live process of any run or program still uses.
  remove_dead_shm_segments();
  remove_closed_shm_ports(static_cast<int>(end.domain));
  write_exits(p, end.dir, stopped);
  if (sim_died) {
    report_sim_death(p, end, stopped);
    return 1;
  }
  const int sim_rc = p.sim->exit_code();
  if (sim_rc != 0) {
    std::cerr << "shoal run: shoal-sim exited with code " << sim_rc << "; see " << end.dir
              << "/sim.log\n";
    return sim_rc == 2 ? 2 : (sim_rc == 3 ? 3 : 1);
  }
  return std::nullopt;
}

}  // namespace shoal
