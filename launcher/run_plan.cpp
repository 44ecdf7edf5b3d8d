// plan_run (run_command.h): every process of a run and its argv, for
// `shoal run` to start and `shoal compose` to put in services.
#include <algorithm>

#include "participant.h"
#include "participant_names.h"
#include "run_command.h"
#include "text/number_text.h"
#include "wiring.h"

namespace shoal {
namespace {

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
                                            text::round_trip(silence_limit_s(o.loss_timeout_s))};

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
                                       text::round_trip(ready_timeout)};
  sim_args.insert(sim_args.end(), common.begin(), common.end());
  for (const auto& d : o.tracking_delays) sim_args.insert(sim_args.end(), {"--tracking-delay", d});
  if (with_coordinator) sim_args.push_back("--coordinator");
  // Faults land on the run's clock, not the wall's: the simulator says when.
  for (const Fault& f : faults)
    sim_args.insert(sim_args.end(), {"--mark-at", text::round_trip(f.at_s)});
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
             {"--scenario", at.scenario, "--scenario-wait", text::round_trip(ready_timeout)});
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

}  // namespace shoal
