// spawn_run and supervise_run (run_processes.h): a run's processes started,
// and watched while the simulator runs.
#include <poll.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <iostream>
#include <stdexcept>
#include <utility>

#include "run_processes.h"
#include "text/number_text.h"

namespace shoal {
namespace {

volatile std::sig_atomic_t g_interrupted = 0;
void on_signal(int) {
  g_interrupted = 1;
}

using Clock = std::chrono::steady_clock;

// The simulator's output so far: lines logged and shown, marks read.
struct SimOutput {
  std::string pending;    ///< an unfinished line
  double run_clock = -1;  ///< the last mark the simulator printed (s)
};

void pump_sim_output(RunProcesses& p, SimOutput& out, int timeout_ms, bool quiet) {
  pollfd fd{p.sim->stdout_fd(), POLLIN, 0};
  if (::poll(&fd, 1, timeout_ms) <= 0) return;
  char buf[4096];
  ssize_t n;
  while ((n = ::read(p.sim->stdout_fd(), buf, sizeof buf)) > 0)
    out.pending.append(buf, static_cast<std::size_t>(n));
  std::size_t nl;
  while ((nl = out.pending.find('\n')) != std::string::npos) {
    const std::string line = out.pending.substr(0, nl);
    out.pending.erase(0, nl + 1);
    p.sim_log << line << "\n" << std::flush;
    if (line.rfind("mark: ", 0) == 0) {
      try {
        out.run_clock = std::max(out.run_clock, std::stod(line.substr(6)));
      } catch (const std::logic_error&) {  // not a mark of ours: nothing to fire on
      }
    }
    if (!quiet) std::cout << "  " << line << "\n" << std::flush;
  }
}

// Stalled processes and when to let each go on (wall clock).
using Stalls = std::vector<std::pair<ChildProcess*, Clock::time_point>>;

void resume_stalled(Stalls& stalled, bool all) {
  const auto now = Clock::now();
  for (auto it = stalled.begin(); it != stalled.end();) {
    if (!all && it->second > now) {
      ++it;
      continue;
    }
    it->first->signal(SIGCONT);
    it = stalled.erase(it);
  }
}

void fire(const Fault& f, RunProcesses& p, Stalls& stalled, bool quiet) {
  ChildProcess* victim =
      f.simulator ? p.sim.get() : (f.robot == 0 ? p.coordinator.get() : p.host_of.at(f.robot));
  if (!quiet)
    std::cout << "  fault injection: " << (f.for_s > 0 ? "stall " : "kill -9 ") << victim->label()
              << " (pid " << victim->pid() << ")"
              << (f.for_s > 0 ? " for " + text::general(f.for_s) + " s" : "") << "\n";
  if (f.for_s > 0) {
    victim->signal(SIGSTOP);
    stalled.emplace_back(victim,
                         Clock::now() + std::chrono::duration_cast<std::chrono::nanoseconds>(
                                            std::chrono::duration<double>(f.for_s)));
  } else {
    victim->signal(SIGKILL);
  }
}

}  // namespace

void catch_interrupts() {
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
}

RunProcesses spawn_run(const RunPlan& plan, const std::string& dir,
                       const std::string& discovery_address, bool quiet) {
  RunProcesses p;
  p.sim_log.open(dir + "/sim.log", std::ios::app);
  auto start = [&](const PlannedProcess& pp, bool piped = false) {
    return std::make_unique<ChildProcess>(pp.label, pp.argv, dir + "/" + pp.log, piped);
  };
  if (plan.discovery_server) {
    if (!quiet) std::cout << "  discovery server on " << discovery_address << "\n";
    p.discovery_server = start(*plan.discovery_server);
  }
  p.sim = start(plan.sim, true);
  if (plan.coordinator) p.coordinator = start(*plan.coordinator);
  for (const PlannedProcess& a : plan.agents) {
    p.agents.push_back(start(a));
    for (RobotId id : a.robots) p.host_of[id] = p.agents.back().get();
  }
  return p;
}

double supervise_run(RunProcesses& p, const std::vector<Fault>& faults, bool quiet) {
  SimOutput out;
  std::vector<bool> fired(faults.size(), false);
  Stalls stalled;
  while (!p.sim->poll()) {
    pump_sim_output(p, out, stalled.empty() ? 100 : 10, quiet);
    if (g_interrupted) {
      std::cerr << "shoal run: interrupted; stopping the simulator (it writes the report)\n";
      p.sim->signal(SIGTERM);
      g_interrupted = 0;
    }
    for (std::size_t i = 0; i < faults.size(); ++i) {
      if (fired[i] || faults[i].at_s > out.run_clock) continue;
      fire(faults[i], p, stalled, quiet);
      fired[i] = true;
    }
    resume_stalled(stalled, false);
  }
  resume_stalled(stalled, true);  // a run that ends during a stall: its processes must exit
  pump_sim_output(p, out, 0, quiet);
  return out.run_clock;
}

}  // namespace shoal
