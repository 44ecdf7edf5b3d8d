#include "lan_run.h"

namespace shoal::test {

std::string troop_host(TroopId t) {
  return "troop" + std::to_string(t);
}

std::vector<std::string> run_hosts(const Scenario& s) {
  std::vector<std::string> hosts = {"sim"};
  for (const auto& t : s.troops) hosts.push_back(troop_host(t.id));
  return hosts;
}

LanRunEnd run_on_lan(HostLan& lan, const HandRun& r, const Scenario& s, double bound_s,
                     std::vector<std::unique_ptr<ChildProcess>>& processes) {
  auto start = [&](const std::string& label, const std::vector<std::string>& argv,
                   const std::string& log) -> ChildProcess& {
    processes.push_back(std::make_unique<ChildProcess>(label, argv, log));
    return *processes.back();
  };
  ChildProcess& sim = start("shoal-sim", lan.on("sim", sim_command(r, s)), r.out_dir + "/sim.log");
  std::vector<ChildProcess*> others;
  if (const auto c = coordinator_command(r, s); !c.empty())
    others.push_back(&start("shoal-coordinator", lan.on("sim", c), r.out_dir + "/coordinator.log"));
  for (const auto& t : s.troops)
    for (RobotId id : t.robots)
      others.push_back(&start("shoal-agent " + std::to_string(id),
                              lan.on(troop_host(t.id), agent_command(r, s, id)),
                              r.out_dir + "/agent-" + std::to_string(id) + ".log"));
  LanRunEnd out;
  if (!sim.wait_for(bound_s)) {
    out.error = "shoal-sim did not end within " + std::to_string(bound_s) + " s; see " + r.out_dir +
                "/sim.log";
    sim.terminate(2.0);
  }
  for (ChildProcess* p : stop_all(others, 20.0, 2.0))
    if (out.error.empty()) out.error = p->label() + " did not exit after the run; see " + r.out_dir;
  out.exit_codes[sim.label()] = sim.exit_code();
  for (ChildProcess* p : others) out.exit_codes[p->label()] = p->exit_code();
  return out;
}

}  // namespace shoal::test
