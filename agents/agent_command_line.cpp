#include "agent_command_line.h"

#include <cstdint>
#include <limits>

#include "cli_checks.h"
#include "keystore.h"
#include "scenario/scenario_bounds.h"

namespace shoal {
namespace {

constexpr std::uint64_t kMaxRobotId = std::numeric_limits<std::uint32_t>::max();

// The launcher's view of the run, which Ready waits for (wiring.h).
void add_peer_options(CLI::App& app, Peers& peers) {
  add_run_size_options(app, peers.agents, peers.global_writers);
  app.add_option("--troop-agents", peers.troop_hosts,
                 "agent processes hosting this agent's troop (shoal run sets it)")
      ->check(cli::integer_in(0, kMaxTroopRobots, "agent processes"));
  app.add_flag("--run-coordinator", peers.coordinator,
               "a shoal-coordinator takes part (shoal run sets it)");
}

}  // namespace

CommandLine<AgentOptions> agent_command_line(int argc, char** argv) {
  CLI::App app{
      "shoal-agent: runs one robot's controller (or several, with --robots) over DDS.\n"
      "It needs nothing but its robot id: the scenario comes from the simulator."};
  CommandLine<AgentOptions> cl;
  AgentOptions& o = cl.options;
  std::vector<std::uint32_t> robots;
  std::uint32_t robot = 0;
  auto* one = app.add_option("--robot", robot, "the robot this process runs")
                  ->check(cli::integer_in(1, kMaxRobotId, "a robot id"));
  auto* many = app.add_option("--robots", robots, "several robots on one participant (comma list)")
                   ->delimiter(',')
                   ->check(cli::integer_in(1, kMaxRobotId, "a robot id"))
                   ->excludes(one);
  add_domain_option(app, cl.domain, "42");
  app.add_option("--scenario", o.scenario_file, "check the simulator's scenario against this file")
      ->check(CLI::ExistingFile);
  app.add_option("--profile", o.dds.profile_file, "Fast DDS XML profiles file")
      ->check(CLI::ExistingFile);
  add_peer_options(app, o.peers);
  add_join_options(app, o, "", "progress");
  add_log_level_option(app, cl.log_level);
  cl.exit = parse_command_line(app, argc, argv, [&] {
    if (one->count() == 0 && many->count() == 0) throw CLI::RequiredError("--robot or --robots");
  });
  if (cl.exit) return cl;
  o.robots = many->count() ? robots : std::vector<std::uint32_t>{robot};
  default_identity(o.dds, keystore::robots_identity(o.robots));
  return cl;
}

}  // namespace shoal
