#include "compose_command.h"

#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <fstream>
#include <iostream>

#include "cli_checks.h"
#include "input_errors.h"
#include "participant.h"
#include "paths.h"
#include "process_setup.h"
#include "run_command.h"
#include "run_id.h"
#include "scenario/scenario_bounds.h"
#include "scenario/scenario_loader.h"

namespace fs = std::filesystem;

namespace shoal {
namespace {

// Where the image holds things (the installed tree under /usr), and where
// every service mounts the compose folder's run/ (scenario in, report out).
constexpr const char* kBin = "/usr/bin";
constexpr const char* kProfiles = "/usr/share/shoal/profiles";
constexpr const char* kRunDir = "/shoal/run";
constexpr const char* kSim = "simulator";

// The compose network of a domain: its own /24, so that the Discovery Server
// can have a fixed address (Fast DDS 2.9 takes an IPv4 there, not a name).
std::string subnet(std::uint32_t domain) {
  return "10.77." + std::to_string(domain) + ".0/24";
}
std::string server_ip(std::uint32_t domain) {
  return "10.77." + std::to_string(domain) + ".2";
}

// One service of the plan. Every argv item is double-quoted: compose wants
// strings there, and "4096" or "on" unquoted would read as a number or a bool.
void emit_service(YAML::Emitter& y, const ComposeOptions& o, const std::string& name,
                  const std::vector<std::string>& argv, bool shm, const std::string& ip = "") {
  y << YAML::Key << name << YAML::Value << YAML::BeginMap;
  y << YAML::Key << "image" << YAML::Value << o.image;
  y << YAML::Key << "command" << YAML::Value << YAML::Flow << YAML::BeginSeq;
  for (const auto& a : argv) y << YAML::DoubleQuoted << a;
  y << YAML::EndSeq;
  y << YAML::Key << "volumes" << YAML::Value << YAML::BeginSeq << "./run:" + std::string(kRunDir)
    << YAML::EndSeq;
  // Debian's podman 4.3 gives containers nofile 1024 (and runc fails to set
  // more than the host allows): a Fast DDS participant of a 100-process run
  // holds hundreds of sockets, and its threads count against nproc.
  y << YAML::Key << "ulimits" << YAML::Value << YAML::BeginMap;
  for (const char* k : {"nofile", "nproc"})
    y << YAML::Key << k << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key << "soft"
      << YAML::Value << 4096 << YAML::Key << "hard" << YAML::Value << 4096 << YAML::EndMap;
  y << YAML::EndMap;
  if (shm && name != kSim) {
    // Fast DDS 2.9 uses SHM only with participants of its own host id, an MD5
    // of the host's IPv4 addresses (SHMLocator, utils/Host.hpp): a container
    // with an address of its own is another host. So every service shares the
    // simulator's network namespace (and thus its hostname) and its IPC.
    y << YAML::Key << "ipc" << YAML::Value << "service:" + std::string(kSim);
    y << YAML::Key << "network_mode" << YAML::Value << "service:" + std::string(kSim);
    y << YAML::Key << "depends_on" << YAML::Value << YAML::Flow << YAML::BeginSeq << kSim
      << YAML::EndSeq;
  } else {
    y << YAML::Key << "hostname" << YAML::Value << name;
    y << YAML::Key << "networks" << YAML::Value;
    if (ip.empty())
      y << YAML::Flow << YAML::BeginSeq << "shoal" << YAML::EndSeq;
    else
      y << YAML::BeginMap << YAML::Key << "shoal" << YAML::Value << YAML::BeginMap << YAML::Key
        << "ipv4_address" << YAML::Value << ip << YAML::EndMap << YAML::EndMap;
  }
  if (shm && name == kSim) {
    y << YAML::Key << "ipc" << YAML::Value << "shareable";
    // Fast DDS's SHM segments (a 1 MiB segment a participant, a port queue of
    // 8192 descriptors each: deploy/profiles/default.xml) outgrow podman's 64 MB.
    y << YAML::Key << "shm_size" << YAML::Value << "1g";
  }
  y << YAML::EndMap;
}

}  // namespace

CLI::App* add_compose_command(CLI::App& app, ComposeOptions& o) {
  auto* c = app.add_subcommand(
      "compose", "write a compose file running a scenario in containers of the Shoal image");
  c->add_option("scenario", o.scenario, "scenario file or built-in name")->required();
  c->add_option("--out", o.out, "folder for compose.yaml and run/")->required();
  c->add_flag("--agent-per-troop", o.agent_per_troop, "one agent service per troop");
  c->add_option("--robots-per-agent", o.robots_per_agent, "robots hosted per agent service")
      ->check(cli::integer_in(1, kMaxTroopRobots, "robots per agent service"));
  c->add_option("--discovery", o.discovery,
                "simple (multicast, default) or server (a fast-discovery-server service)")
      ->check(CLI::IsMember({"simple", "server"}));
  c->add_option("--transport", o.transport,
                "udp (default: deploy/profiles/udp.xml) or shm (one IPC and network namespace)")
      ->check(CLI::IsMember({"udp", "shm"}));
  c->add_option("--image", o.image, "image of every service (default localhost/shoal:latest)")
      ->check(cli::non_empty("an image name"));
  c->add_option("--mode", o.mode, "lockstep (default) or realtime")
      ->check(CLI::IsMember({"lockstep", "realtime"}));
  c->add_option("--domain", o.domain, "DDS domain id (default $SHOAL_DOMAIN, else the scenario's)")
      ->check(cli::domain_id());
  add_run_option(*c, o.run, "default: one of its own");
  c->add_option("--ready-timeout", o.ready_timeout_s, "seconds to wait for every process")
      ->check(cli::wait_seconds());
  c->add_option("--loss-timeout", o.loss_timeout_s, "seconds of silence before a robot is lost")
      ->check(cli::wait_seconds());
  return c;
}

int compose_scenario(const ComposeOptions& o) {
  const std::string given = resolve_scenario(o.scenario);
  Scenario s;
  std::string text;
  std::uint32_t domain = 0;
  if (const auto rc = read_input_or_2("compose", [&] {
        text = read_text_file(given);
        s = parse_scenario(text, given);
        domain = resolve_domain(o.domain, s.domain);
      }))
    return *rc;
  const std::string run_dir = o.out + "/run";
  std::error_code ec;
  fs::create_directories(run_dir, ec);
  if (ec || !fs::is_directory(run_dir)) {
    std::cerr << "shoal compose: --out " << o.out << ": cannot make " << run_dir << " ("
              << (ec ? ec.message() : "not a directory") << "); expected a writable folder\n";
    return 2;
  }
  if (!(std::ofstream(run_dir + "/scenario.yaml") << text)) {
    std::cerr << "shoal compose: cannot write " << run_dir << "/scenario.yaml\n";
    return 2;
  }

  const bool shm = o.transport == "shm";
  RunOptions ro;
  ro.mode = o.mode;
  ro.agent_per_troop = o.agent_per_troop;
  ro.robots_per_agent = o.robots_per_agent;
  ro.discovery = o.discovery;
  ro.ready_timeout_s = o.ready_timeout_s;
  ro.loss_timeout_s = o.loss_timeout_s;
  ro.profile = std::string(kProfiles) + (shm ? "/default.xml" : "/udp.xml");
  const std::string port = std::to_string(11811 + domain);
  // With shm every service is in the simulator's network namespace: the server too.
  const std::string address = (shm ? "127.0.0.1" : server_ip(domain)) + ":" + port;
  const RunPlan plan = plan_run(s, ro, domain, o.run.empty() ? new_run_id() : o.run,
                                {kBin, std::string(kRunDir) + "/scenario.yaml", kRunDir, address});

  YAML::Emitter y;
  y << YAML::BeginMap;
  // Quoted: docker-compose 1.29 wants a string, and reads a file without one as version 1.
  y << YAML::Key << "version" << YAML::Value << YAML::DoubleQuoted << "3.8";
  y << YAML::Key << "services" << YAML::Value << YAML::BeginMap;
  if (plan.discovery_server) {
    std::vector<std::string> argv = plan.discovery_server->argv;
    // The same command as `shoal run`'s, with the profile where the image has it.
    argv.back() = std::string(kProfiles) + "/" + fs::path(argv.back()).filename().string();
    emit_service(y, o, "discovery-server", argv, shm, shm ? "" : server_ip(domain));
  }
  emit_service(y, o, kSim, plan.sim.argv, shm);
  if (plan.coordinator) emit_service(y, o, "coordinator", plan.coordinator->argv, shm);
  for (const PlannedProcess& a : plan.agents)
    emit_service(y, o, "agent-" + std::to_string(a.robots.front()), a.argv, shm);
  y << YAML::EndMap;
  // Internal: the run needs no way out, and nothing from outside reaches it.
  y << YAML::Key << "networks" << YAML::Value << YAML::BeginMap << YAML::Key << "shoal"
    << YAML::Value << YAML::BeginMap << YAML::Key << "internal" << YAML::Value << true << YAML::Key
    << "ipam" << YAML::Value << YAML::BeginMap << YAML::Key << "config" << YAML::Value
    << YAML::BeginSeq << YAML::BeginMap << YAML::Key << "subnet" << YAML::Value << subnet(domain)
    << YAML::EndMap << YAML::EndSeq << YAML::EndMap << YAML::EndMap << YAML::EndMap;
  y << YAML::EndMap;
  const std::string file = o.out + "/compose.yaml";
  std::ofstream f(file);
  if (!(f << "# shoal compose " << s.name << ": " << plan.agents.size() << " agent service(s), "
          << o.discovery << " discovery, " << o.transport << ", domain " << domain << "\n"
          << y.c_str() << "\n")) {
    std::cerr << "shoal compose: cannot write " << file << "\n";
    return 2;
  }
  std::cout << file << "\n";
  return 0;
}

}  // namespace shoal
