// four-way in podman containers, one per process of the run, on an internal
// network, driven from the compose file `shoal compose` wrote: its report
// equals the in-process run's outside wall_clock and meta.
#include <gtest/gtest.h>

#include <filesystem>
#include <sstream>

#include "container_support.h"
#include "run_support.h"
#include "test_domain.h"

namespace fs = std::filesystem;
using namespace shoal::test;

namespace {

// Debian's podman 4.3: crun fails on this host class's hybrid cgroups.
const std::vector<std::string> kRuntime = {"--runtime", "runc"};

std::string last_line(const std::string& text) {
  std::istringstream in(text);
  std::string line, last;
  while (std::getline(in, line))
    if (!line.empty()) last = line;
  return last;
}

class ContainerRun : public ::testing::Test {
 protected:
  void SetUp() override {
    for (const char* p : {"podman", "mmdebstrap", "runc"})
      if (!have_program(p)) GTEST_SKIP() << p << " not installed (deploy/install-deps.sh)";
    prefix_ = "shoal-test-" + std::to_string(test_domain_id());
    clean();  // a run of this domain killed before its TearDown
    char tmpl[] = "/tmp/shoal-containers-XXXXXX";
    ASSERT_NE(::mkdtemp(tmpl), nullptr);
    dir_ = tmpl;
  }
  void TearDown() override {
    if (prefix_.empty()) return;
    clean();
    std::error_code ec;  // a TearDown must not throw: what it cannot remove stays
    if (!dir_.empty()) fs::remove_all(dir_, ec);
  }
  // Every container of this test's label, then its network (and with them
  // their network namespaces): nothing of a run is left, pass or fail.
  void clean() {
    const CommandResult ids =
        run_command({"podman", "ps", "-aq", "--filter", "label=shoal.test=" + prefix_});
    std::vector<std::string> rm = {"podman", "rm", "-f", "-t", "1"};
    std::istringstream in(ids.output);
    for (std::string id; in >> id;) rm.push_back(id);
    if (rm.size() > 5) run_command(rm);
    run_command({"podman", "network", "rm", "-f", network()});
  }
  std::string network() const { return prefix_ + "-net"; }
  std::string container(const std::string& service) const { return prefix_ + "-" + service; }

  // `podman run -d` for one service of the compose file, as podman-compose
  // would start it, with the flags Debian's podman 4.3 needs here.
  CommandResult start(const std::string& name, const YAML::Node& svc) {
    std::vector<std::string> argv = {
        "podman", "run", "-d", "--name", container(name), "--label", "shoal.test=" + prefix_};
    argv.insert(argv.end(), kRuntime.begin(), kRuntime.end());
    argv.insert(argv.end(),
                {"--network", network(), "--hostname", svc["hostname"].as<std::string>()});
    if (svc["networks"].IsMap())
      argv.insert(argv.end(), {"--ip", svc["networks"]["shoal"]["ipv4_address"].as<std::string>()});
    for (const auto& u : svc["ulimits"])
      argv.insert(argv.end(), {"--ulimit", u.first.as<std::string>() + "=" +
                                               u.second["soft"].as<std::string>() + ":" +
                                               u.second["hard"].as<std::string>()});
    for (const auto& v : svc["volumes"]) {
      std::string spec = v.as<std::string>();  // ./run:/shoal/run, relative to the file
      if (spec.rfind("./", 0) == 0) spec = dir_ + "/" + spec.substr(2);
      argv.insert(argv.end(), {"-v", spec});
    }
    argv.push_back(svc["image"].as<std::string>());
    for (const auto& a : svc["command"]) argv.push_back(a.as<std::string>());
    return run_command(argv);
  }
  // The container's exit code, as `podman wait` prints it on stdout (its
  // warnings go to a file); -1 when it says none.
  int exit_code(const std::string& name, int wait_s = 60) {
    const CommandResult c = run_command(
        {"timeout", std::to_string(wait_s), "podman", "wait", container(name)}, dir_ + "/wait.err");
    int code = -1;
    std::istringstream(c.output) >> code;
    return c.exit_code == 0 ? code : -1;
  }

  std::string prefix_, dir_;
};

TEST_F(ContainerRun, FourWayInOneContainerPerProcessEqualsInProcess) {
  const CommandResult image =
      run_command({source_path("deploy/containers/build-image.sh"), std::string(SHOAL_BUILD_DIR)});
  ASSERT_EQ(image.exit_code, 0) << image.output;
  const std::string tag = last_line(image.output);  // the script prints the image last
  // Every program of the image starts: its libraries are all there.
  for (const char* program : {"shoal", "shoal-sim", "shoal-agent", "shoal-coordinator"}) {
    const CommandResult help =
        run_command({"podman", "run", "--rm", "--runtime", "runc", "--ulimit", "nofile=4096:4096",
                     "--ulimit", "nproc=4096:4096", "--network", "none", tag,
                     std::string("/usr/bin/") + program, "--help"});
    EXPECT_EQ(help.exit_code, 0) << program << " in " << tag << ":\n" << help.output;
  }
  const CommandResult list =
      run_command({"podman", "run", "--rm", "--runtime", "runc", "--ulimit", "nofile=4096:4096",
                   "--ulimit", "nproc=4096:4096", "--network", "none", tag, "shoal", "list"});
  EXPECT_NE(list.output.find("four-way"), std::string::npos) << list.output;

  CommandResult c;
  const auto parsed = compose(
      source_path("scenarios/four-way.yaml"), dir_,
      {"--domain", std::to_string(test_domain_id()), "--image", tag, "--loss-timeout", "20"}, &c);
  ASSERT_TRUE(parsed) << c.output;
  const YAML::Node doc = *parsed;
  const std::string subnet =
      doc["networks"]["shoal"]["ipam"]["config"][0]["subnet"].as<std::string>();
  const CommandResult net =
      run_command({"podman", "network", "create", "--internal", "--subnet", subnet, network()});
  ASSERT_EQ(net.exit_code, 0) << net.output;
  // The simulator last: it starts the clock once every process is Ready.
  std::vector<std::string> order;
  for (const auto& kv : doc["services"])
    if (kv.first.as<std::string>() != "simulator") order.push_back(kv.first.as<std::string>());
  order.push_back("simulator");
  for (const auto& name : order) {
    const CommandResult s = start(name, doc["services"][name]);
    ASSERT_EQ(s.exit_code, 0) << name << ": " << s.output;
  }
  ASSERT_EQ(order.size(), 14u);

  // The run's own limits end it (time_limit, --ready-timeout); this is a backstop.
  EXPECT_EQ(exit_code("simulator", 600), 0)
      << run_command({"podman", "logs", "--tail", "40", container("simulator")}).output;
  for (const auto& name : order)
    EXPECT_EQ(exit_code(name), 0)
        << name << ": " << run_command({"podman", "logs", "--tail", "20", container(name)}).output;

  const std::string report_file = dir_ + "/run/report.json";
  ASSERT_TRUE(fs::exists(report_file)) << "the simulator wrote no " << report_file;
  const auto in_containers = nlohmann::json::parse(read_file(report_file));
  const RunResult in_process = shoal_run({"four-way", "--in-process"});
  ASSERT_FALSE(in_process.report.is_null()) << in_process.output;
  // `shoal run` adds the priority troop's figures and each troop's cost after
  // the run, from its recording and the troops' solo runs (priority_check.h,
  // troop_cost.h); no launcher runs in the containers, so the simulator's
  // report has none. The recording they come from is compared whole.
  nlohmann::json expected = in_process.report;
  for (const char* k :
       {"priority_troop", "priority_deviation", "priority_delay", "max_delay", "max_turn_back"})
    expected["summary"].erase(k);
  for (auto& t : expected["troops"])
    for (const char* k : {"delay", "extra_path", "max_turn_back"}) t.erase(k);
  for (auto& r : expected["robots"]) r.erase("extra_path");
  EXPECT_EQ(report_difference(expected, in_containers), "");
  EXPECT_EQ(recording_difference(in_process.dir, dir_ + "/run"), "");
  std::cout << "recording_digest in containers " << in_containers.value("recording_digest", "")
            << ", in-process " << in_process.report.value("recording_digest", "") << "\n";
}

}  // namespace
