// `shoal compose`: the services a user gets, and both compose tools accepting them.
#include <gtest/gtest.h>

#include <filesystem>

#include "container_support.h"
#include "run_support.h"
#include "test_domain.h"

namespace fs = std::filesystem;
using namespace shoal::test;

namespace {

class ComposeFile : public ::testing::Test {
 protected:
  void SetUp() override {
    char tmpl[] = "/tmp/shoal-compose-XXXXXX";
    ASSERT_NE(::mkdtemp(tmpl), nullptr);
    dir_ = tmpl;
  }
  void TearDown() override {
    fs::remove_all(dir_);
    // podman-compose --dry-run still creates the project's network.
    if (have_program("podman"))
      run_command({"podman", "network", "rm", "-f", project() + "_shoal"});
  }
  std::string project() const { return "shoal-test-" + std::to_string(test_domain_id()); }
  YAML::Node write(const std::vector<std::string>& args) {
    std::vector<std::string> all = {"--domain", std::to_string(test_domain_id())};
    all.insert(all.end(), args.begin(), args.end());
    CommandResult c;
    const auto doc = compose(source_path("scenarios/four-way.yaml"), dir_, all, &c);
    EXPECT_EQ(c.exit_code, 0) << c.output;
    return doc.value_or(YAML::Node());
  }
  std::string dir_;
};

std::vector<std::string> command_of(const YAML::Node& service) {
  return service["command"].as<std::vector<std::string>>();
}

bool has(const std::vector<std::string>& argv, const std::string& a, const std::string& b) {
  for (std::size_t i = 0; i + 1 < argv.size(); ++i)
    if (argv[i] == a && argv[i + 1] == b) return true;
  return false;
}

TEST_F(ComposeFile, FourWayHasTheSimulatorTheCoordinatorAndOneAgentPerRobot) {
  const YAML::Node doc = write({});
  ASSERT_TRUE(doc.IsMap()) << "no compose.yaml in " << dir_;
  const YAML::Node s = doc["services"];
  EXPECT_EQ(s.size(), 14u);  // 12 robots, the simulator, the coordinator (4 troops > 2)
  EXPECT_FALSE(s["discovery-server"]);
  for (int troop = 1; troop <= 4; ++troop)
    for (int r = 1; r <= 3; ++r) {
      const std::string id = std::to_string(troop * 100 + r);
      const YAML::Node a = s["agent-" + id];
      ASSERT_TRUE(a) << "no service agent-" << id;
      const auto argv = command_of(a);
      EXPECT_EQ(argv.front(), "/usr/bin/shoal-agent");
      EXPECT_TRUE(has(argv, "--robot", id));
      EXPECT_TRUE(has(argv, "--run-agents", "12"));
      EXPECT_TRUE(has(argv, "--troop-agents", "3"));
      EXPECT_TRUE(has(argv, "--scenario", "/shoal/run/scenario.yaml"));
      EXPECT_EQ(a["hostname"].as<std::string>(), "agent-" + id);
    }
  const auto sim = command_of(s["simulator"]);
  EXPECT_EQ(sim.front(), "/usr/bin/shoal-sim");
  EXPECT_TRUE(has(sim, "--profile", "/usr/share/shoal/profiles/udp.xml"));
  EXPECT_TRUE(has(sim, "--out", "/shoal/run"));
  EXPECT_TRUE(has(sim, "--domain", std::to_string(test_domain_id())));
  EXPECT_EQ(command_of(s["coordinator"]).front(), "/usr/bin/shoal-coordinator");
  for (const auto& kv : s) {
    EXPECT_EQ(kv.second["ulimits"]["nofile"]["soft"].as<int>(), 4096);
    EXPECT_EQ(kv.second["ulimits"]["nproc"]["hard"].as<int>(), 4096);
  }
  EXPECT_TRUE(doc["networks"]["shoal"]["internal"].as<bool>());
  // The scenario the services read, beside the compose file.
  EXPECT_EQ(read_file(dir_ + "/run/scenario.yaml"),
            read_file(source_path("scenarios/four-way.yaml")));
}

TEST_F(ComposeFile, AgentPerTroopMakesFourAgentServices) {
  const YAML::Node s = write({"--agent-per-troop"})["services"];
  ASSERT_TRUE(s.IsMap());
  EXPECT_EQ(s.size(), 6u);
  const auto argv = command_of(s["agent-201"]);
  EXPECT_TRUE(has(argv, "--robots", "201,202,203"));
  EXPECT_TRUE(has(argv, "--troop-agents", "1"));
}

TEST_F(ComposeFile, ServerDiscoveryAddsTheServerAtAFixedAddress) {
  const YAML::Node s = write({"--discovery", "server"})["services"];
  ASSERT_TRUE(s.IsMap());
  const YAML::Node ds = s["discovery-server"];
  ASSERT_TRUE(ds.IsMap());
  const std::string ip = ds["networks"]["shoal"]["ipv4_address"].as<std::string>();
  const std::string port = std::to_string(11811 + test_domain_id());
  const auto argv = command_of(ds);
  EXPECT_EQ(argv.front(), "/usr/bin/fast-discovery-server");
  EXPECT_TRUE(has(argv, "-l", ip));
  EXPECT_TRUE(has(argv, "-p", port));
  EXPECT_TRUE(has(argv, "-x", "/usr/share/shoal/profiles/discovery-server.xml"));
  for (const char* name : {"simulator", "coordinator", "agent-101"})
    EXPECT_TRUE(has(command_of(s[name]), "--discovery-address", ip + ":" + port)) << name;
}

TEST_F(ComposeFile, ShmSharesTheSimulatorsIpcAndNetwork) {
  const YAML::Node s = write({"--transport", "shm"})["services"];
  ASSERT_TRUE(s.IsMap());
  EXPECT_EQ(s["simulator"]["ipc"].as<std::string>(), "shareable");
  EXPECT_EQ(s["simulator"]["shm_size"].as<std::string>(), "1g");
  EXPECT_TRUE(
      has(command_of(s["simulator"]), "--profile", "/usr/share/shoal/profiles/default.xml"));
  for (const char* name : {"coordinator", "agent-101", "agent-403"}) {
    EXPECT_EQ(s[name]["ipc"].as<std::string>(), "service:simulator") << name;
    EXPECT_EQ(s[name]["network_mode"].as<std::string>(), "service:simulator") << name;
  }
}

// docker-compose reads every variant. Debian's podman-compose 1.0.3 reads the
// simple-discovery UDP ones; it implements neither ipv4_address (it fails on
// a network given as a map) nor ipc, nor network_mode service:NAME, which the
// server and shm variants need (docs/containers.md).
TEST_F(ComposeFile, PodmanComposeAndDockerComposeAcceptIt) {
  const bool podman_compose = have_program("podman-compose");
  const bool docker_compose = have_program("docker-compose");
  if (!podman_compose && !docker_compose)
    GTEST_SKIP() << "neither podman-compose nor docker-compose installed (deploy/install-deps.sh)";
  struct Variant {
    std::vector<std::string> args;
    bool podman_compose_reads;
  };
  for (const Variant& v : {Variant{{}, true}, Variant{{"--agent-per-troop"}, true},
                           Variant{{"--discovery", "server"}, false},
                           Variant{{"--transport", "shm", "--discovery", "server"}, false}}) {
    ASSERT_TRUE(write(v.args).IsMap());
    const std::string file = dir_ + "/compose.yaml";
    if (podman_compose && v.podman_compose_reads) {
      // podman-compose 1.0.3 has no `config`: --dry-run reads the whole file
      // and prints the podman commands it would run.
      const CommandResult c = run_command(
          {"podman-compose", "-p", project(), "-f", file, "--dry-run", "up", "--no-start"});
      EXPECT_EQ(c.exit_code, 0) << "podman-compose --dry-run up: " << c.output;
      EXPECT_NE(c.output.find("--ulimit nofile=4096:4096"), std::string::npos) << c.output;
      EXPECT_NE(c.output.find("/usr/bin/shoal-agent --robot"), std::string::npos) << c.output;
    }
    if (docker_compose) {
      const CommandResult c = run_command({"docker-compose", "-f", file, "config", "-q"});
      EXPECT_EQ(c.exit_code, 0) << "docker-compose config: " << c.output;
    }
  }
}

TEST_F(ComposeFile, AMissingScenarioIsRefusedWithItsName) {
  CommandResult c;
  EXPECT_FALSE(compose(dir_ + "/no-such.yaml", dir_ + "/out", {}, &c).has_value());
  EXPECT_EQ(c.exit_code, 2);
  EXPECT_NE(c.output.find("no-such.yaml"), std::string::npos) << c.output;
  EXPECT_FALSE(fs::exists(dir_ + "/out/compose.yaml"));
}

}  // namespace
