// An installed Shoal is whole and relocatable: `cmake --install` into a
// scratch prefix, then the programs, started from a folder outside the source
// and build trees, run a scenario and touch neither tree (strace shows every
// file opened and program executed), before and after the prefix is moved.
#include <gtest/gtest.h>

#include <filesystem>
#include <regex>

#include "installed_tree.h"
#include "run_support.h"
#include "shm_ports.h"
#include "test_domain.h"
#include "traced_run.h"

namespace fs = std::filesystem;
using namespace shoal::test;

namespace {

// The run's DDS test leaves its domain's closed shared-memory ports behind
// (Fast DDS does): removed once every test of this process has run.
class ShmCleanup : public ::testing::Environment {
 public:
  void TearDown() override { shoal::remove_closed_shm_ports(test_domain_id()); }
};
const auto* const registered = ::testing::AddGlobalTestEnvironment(new ShmCleanup);

bool contains(const std::vector<std::string>& v, const std::string& s) {
  return std::find(v.begin(), v.end(), s) != v.end();
}

std::string listed(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += "\n  " + x;
  return s;
}

class InstalledShoal : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_TRUE(fs::exists(SHOAL_STRACE))
        << "strace not found at configure time; deploy/install-deps.sh installs it";
    scratch_ = scratch_dir("tree");
    prefix_ = scratch_ + "/prefix";
    work_ = scratch_ + "/work";
    fs::create_directories(work_);
    const std::string failed = install_into(prefix_);
    ASSERT_EQ(failed, "");
  }
  void TearDown() override { fs::remove_all(scratch_); }

  // Moves the installed tree elsewhere; the old place no longer exists.
  void move_prefix() {
    const std::string to = scratch_ + "/moved/opt/shoal";
    fs::create_directories(fs::path(to).parent_path());
    fs::rename(prefix_, to);
    old_prefix_ = prefix_;
    prefix_ = to;
  }

  // What the run must not reach: the trees it was built from, and the place
  // it was installed to before it moved.
  void expect_only_own_files(const TracedRun& r) {
    ASSERT_EQ(r.trace_error, "");
    std::vector<std::string> roots = {SHOAL_SOURCE_DIR, SHOAL_BUILD_DIR};
    if (!old_prefix_.empty()) roots.push_back(old_prefix_);
    EXPECT_EQ(listed(paths_under(r.opened, roots)), "") << "opened under " << listed(roots);
    EXPECT_EQ(listed(paths_under(r.executed, roots)), "") << "executed under " << listed(roots);
  }

  // `shoal validate` of a built-in scenario by name and `shoal run
  // --in-process` of the default one, as from the installed tree's bin/.
  void validate_and_run_in_process() {
    const std::string shoal = prefix_ + "/bin/shoal";
    const auto v = traced_run({shoal, "validate", "one-troop"}, work_);
    EXPECT_EQ(v.exit_code, 0) << v.output;
    EXPECT_TRUE(contains(v.opened, prefix_ + "/share/shoal/scenarios/one-troop.yaml"))
        << "not read from the installed tree:" << listed(v.opened);
    expect_only_own_files(v);

    const std::string out = work_ + "/run-" + std::to_string(runs_++);
    const auto r =
        traced_run({shoal, "run", "paper-head-on", "--in-process", "--out", out, "-q"}, work_);
    EXPECT_EQ(r.exit_code, 0) << r.output;
    expect_only_own_files(r);
    ASSERT_TRUE(fs::exists(out + "/report.json")) << r.output;
    const auto report = nlohmann::json::parse(read_file(out + "/report.json"));
    // The build tree's shoal, from its own share/shoal, runs the same scenario
    // to the same report.
    const auto built = shoal_run({"paper-head-on", "--in-process"});
    fs::remove_all(built.dir);
    ASSERT_EQ(built.exit_code, 0) << built.output;
    EXPECT_EQ(report_difference(built.report, report), "");
  }

  std::string scratch_, prefix_, old_prefix_, work_;
  int runs_ = 0;
};

TEST_F(InstalledShoal, HoldsTheFourProgramsTheirDataAndTheDocs) {
  EXPECT_EQ(file_names(prefix_ + "/bin"),
            (std::vector<std::string>{"shoal", "shoal-agent", "shoal-coordinator", "shoal-sim"}));
  EXPECT_EQ(file_names(prefix_ + "/share/shoal/profiles"),
            file_names(std::string(SHOAL_SOURCE_DIR) + "/deploy/profiles"));
  EXPECT_EQ(file_names(prefix_ + "/share/shoal/scenarios"),
            file_names(std::string(SHOAL_SOURCE_DIR) + "/scenarios"));
  EXPECT_TRUE(fs::exists(prefix_ + "/share/doc/shoal/README.md"));
  for (const auto& doc : file_names(std::string(SHOAL_SOURCE_DIR) + "/docs"))
    EXPECT_TRUE(fs::exists(prefix_ + "/share/doc/shoal/docs/" + doc)) << doc;

  // `shoal list` names what the installed tree holds.
  const auto l = traced_run({prefix_ + "/bin/shoal", "list"}, work_, {}, false);
  EXPECT_EQ(l.exit_code, 0) << l.output;
  std::vector<std::string> names;
  for (const auto& f : file_names(prefix_ + "/share/shoal/scenarios"))
    names.push_back(fs::path(f).stem().string());
  std::sort(names.begin(), names.end());
  std::string expected;
  for (const auto& n : names) expected += n + "\n";
  EXPECT_EQ(l.output, expected);
}

TEST_F(InstalledShoal, RunsFromOutsideTheTreesTouchingNeither) {
  validate_and_run_in_process();
}

// The check is not blind: pointed at the build tree's data, the installed
// shoal reads the source tree's scenario, and the check names it.
TEST_F(InstalledShoal, TheTreeCheckSeesAProgramReadingTheBuildTree) {
  const auto v = traced_run({prefix_ + "/bin/shoal", "validate", "one-troop"}, work_,
                            {"SHOAL_DATA_DIR=" + std::string(SHOAL_BUILD_DIR) + "/share/shoal"});
  EXPECT_EQ(v.exit_code, 0) << v.output;
  ASSERT_EQ(v.trace_error, "");
  const auto hits = paths_under(v.opened, {SHOAL_SOURCE_DIR, SHOAL_BUILD_DIR});
  EXPECT_TRUE(
      contains(hits, (fs::canonical(SHOAL_SOURCE_DIR) / "scenarios/one-troop.yaml").string()))
      << listed(hits);
}

TEST_F(InstalledShoal, MovedElsewhereRunsFromItsNewPlace) {
  move_prefix();
  validate_and_run_in_process();
}

// Over DDS the launcher starts its sibling programs and every process loads
// the shipped Fast DDS profile: both from the moved tree.
TEST_F(InstalledShoal, MovedElsewhereRunsOverDdsWithItsOwnProgramsAndProfile) {
  move_prefix();
  const std::string out = work_ + "/dds-run";
  const auto r =
      traced_run({prefix_ + "/bin/shoal", "run", "one-troop", "--agent-per-troop", "--domain",
                  std::to_string(test_domain_id()), "--out", out, "-q", "--loss-timeout", "20"},
                 work_);
  EXPECT_EQ(r.exit_code, 0) << r.output;
  expect_only_own_files(r);
  EXPECT_TRUE(contains(r.executed, prefix_ + "/bin/shoal-sim")) << listed(r.executed);
  EXPECT_TRUE(contains(r.executed, prefix_ + "/bin/shoal-agent")) << listed(r.executed);
  EXPECT_TRUE(contains(r.opened, prefix_ + "/share/shoal/profiles/default.xml"))
      << "the profile was not read from the moved tree";
  ASSERT_TRUE(fs::exists(out + "/report.json")) << r.output;
  const auto report = nlohmann::json::parse(read_file(out + "/report.json"));
  EXPECT_EQ(report["summary"]["all_arrived"], true) << report["summary"].dump();
  // Lockstep over DDS gives the in-process run's report: the build tree's.
  const auto built = shoal_run({"one-troop", "--in-process"});
  fs::remove_all(built.dir);
  ASSERT_EQ(built.exit_code, 0) << built.output;
  EXPECT_EQ(report_difference(built.report, report), "");
}

// Programs copied without their share/shoal say where they looked and what to
// set, and exit non-zero; SHOAL_DATA_DIR then points them at the data.
TEST_F(InstalledShoal, WithoutItsDataSaysWhereItLookedAndWhatToSet) {
  const std::string data = scratch_ + "/data";
  fs::rename(prefix_ + "/share/shoal", data);

  const auto v = traced_run({prefix_ + "/bin/shoal", "validate", "one-troop"}, work_, {}, false);
  EXPECT_EQ(v.exit_code, 2) << v.output;
  EXPECT_NE(v.output.find(prefix_ + "/share/shoal/scenarios/one-troop.yaml: cannot read"),
            std::string::npos)
      << v.output;

  const auto a = traced_run(
      {prefix_ + "/bin/shoal-agent", "--robot", "1", "--domain", std::to_string(test_domain_id())},
      work_, {}, false);
  EXPECT_EQ(a.exit_code, 1) << a.output;
  EXPECT_NE(a.output.find("tried " + prefix_ + "/share/shoal/profiles/default.xml"),
            std::string::npos)
      << a.output;
  EXPECT_NE(a.output.find("set SHOAL_DATA_DIR"), std::string::npos) << a.output;

  // The launcher's own lookups (the Discovery Server's profile, the
  // monitor's): a message and exit 2 or 3, not an abort.
  const std::string scenario = data + "/scenarios/one-troop.yaml";
  for (const std::vector<std::string>& argv :
       {std::vector<std::string>{"run", scenario, "--discovery", "server"},
        {"compose", scenario, "--discovery", "server", "--out", scratch_ + "/compose"},
        {"monitor", "--once", "--timeout", "1"}}) {
    std::vector<std::string> cmd = {prefix_ + "/bin/shoal"};
    cmd.insert(cmd.end(), argv.begin(), argv.end());
    cmd.insert(cmd.end(), {"--domain", std::to_string(test_domain_id())});
    const auto r = traced_run(cmd, work_, {}, false);
    EXPECT_TRUE(r.exit_code == 2 || r.exit_code == 3) << argv[0] << ": " << r.exit_code << "\n"
                                                      << r.output;
    EXPECT_NE(r.output.find("tried " + prefix_ + "/share/shoal/profiles/"), std::string::npos)
        << argv[0] << ":\n"
        << r.output;
  }

  const auto d = traced_run({prefix_ + "/bin/shoal", "validate", "one-troop"}, work_,
                            {"SHOAL_DATA_DIR=" + data}, false);
  EXPECT_EQ(d.exit_code, 0) << d.output;
}

}  // namespace
