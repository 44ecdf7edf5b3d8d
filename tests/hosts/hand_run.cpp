#include "hand_run.h"

#include <algorithm>
#include <cstdio>

#include "wiring.h"

namespace shoal::test {
namespace {

std::string bin(const char* program) {
  return std::string(SHOAL_BINARY_DIR) + "/" + program;
}

// As the launcher prints doubles it passes on: they read back exactly.
std::string exact(double x) {
  char b[32];
  std::snprintf(b, sizeof b, "%.17g", x);
  return b;
}

std::size_t agent_count(const Scenario& s) {
  return s.robot_count();
}

std::vector<std::vector<RobotId>> one_robot_per_agent(const Scenario& s) {
  std::vector<std::vector<RobotId>> groups;
  for (const auto& t : s.troops)
    for (RobotId id : t.robots) groups.push_back({id});
  return groups;
}

std::vector<std::string> common(const HandRun& r) {
  std::vector<std::string> c = {"--domain", std::to_string(r.domain), "--run", r.run_id};
  if (!r.discovery_server.empty())
    c.insert(c.end(), {"--discovery", "server", "--discovery-address", r.discovery_server});
  c.insert(c.end(), {"--profile", r.profile});
  return c;
}

void append(std::vector<std::string>& to, const std::vector<std::string>& more) {
  to.insert(to.end(), more.begin(), more.end());
}

}  // namespace

double ready_timeout_for(std::size_t agents) {
  return 60.0 + static_cast<double>(std::max<std::size_t>(agents, 20) - 20);
}

std::vector<std::string> sim_command(const HandRun& r, const Scenario& s) {
  std::vector<std::string> a = {bin("shoal-sim"),
                                "--scenario",
                                r.scenario_file,
                                "--out",
                                r.out_dir,
                                "--mode",
                                r.mode,
                                "--rate",
                                exact(r.rate),
                                "--loss-timeout",
                                exact(r.loss_timeout_s),
                                "--ready-timeout",
                                exact(ready_timeout_for(agent_count(s)))};
  append(a, common(r));
  if (wants_coordinator(s)) a.push_back("--coordinator");
  return a;
}

std::vector<std::string> coordinator_command(const HandRun& r, const Scenario& s) {
  if (!wants_coordinator(s)) return {};
  std::vector<std::string> a = {bin("shoal-coordinator")};
  append(a, common(r));
  append(a, {"--run-agents", std::to_string(agent_count(s)), "--run-global-writers",
             std::to_string(global_writers_from_start(s, one_robot_per_agent(s)))});
  return a;
}

std::vector<std::string> agent_command(const HandRun& r, const Scenario& s, RobotId robot) {
  const TroopSpec* troop = s.troop_of(robot);
  std::vector<std::string> a = {
      bin("shoal-agent"),
      "--robot",
      std::to_string(robot),
      "--scenario",
      r.scenario_file,
      "--scenario-wait",
      exact(ready_timeout_for(agent_count(s))),
      "--run-agents",
      std::to_string(agent_count(s)),
      "--troop-agents",
      std::to_string(troop ? troop->robots.size() : 0),
      "--run-global-writers",
      std::to_string(global_writers_from_start(s, one_robot_per_agent(s)))};
  if (wants_coordinator(s)) a.push_back("--run-coordinator");
  append(a, common(r));
  return a;
}

std::vector<std::string> discovery_server_command(const HandRun& r) {
  const auto colon = r.discovery_server.rfind(':');
  return {"/usr/bin/fast-discovery-server",
          "-i",
          "0",
          "-l",
          r.discovery_server.substr(0, colon),
          "-p",
          r.discovery_server.substr(colon + 1),
          "-x",
          std::string(SHOAL_SOURCE_DIR) + "/deploy/profiles/discovery-server.xml"};
}

}  // namespace shoal::test
