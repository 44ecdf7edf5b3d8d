// Fast DDS 2.9 programs that are not Shoal, on a run's domain: a publisher and
// a subscriber of Shoal's types generated without TypeObjects, and a pair of a
// type of their own (tests/interop). A Fast DDS 2.9 process crashed when it
// discovered endpoints announcing XTypes TypeInformation for types it had not
// registered that way; Shoal announces none, and none of them may die because
// Shoal is there. The subscriber reads what Shoal publishes.
#include <gtest/gtest.h>

#include <unistd.h>

#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "child_process.h"
#include "run_support.h"
#include "test_domain.h"

namespace {

using shoal::test::read_file;
using shoal::test::shoal_run;
using shoal::test::source_path;

TEST(ForeignPrograms, PlainFastDdsProgramsBesideARunSurviveItAndReadIt) {
  const std::string bin = SHOAL_BINARY_DIR;
  const std::string domain = std::to_string(shoal::test::test_domain_id());
  const std::string dir = testing::TempDir();
  std::map<std::string, std::unique_ptr<shoal::ChildProcess>> foreign;
  for (const char* role : {"state-sub", "state-pub", "hello-sub", "hello-pub"})
    foreign[role] = std::make_unique<shoal::ChildProcess>(
        role, std::vector<std::string>{bin + "/shoal-test-foreign-fastdds", role, domain},
        dir + "/foreign-" + role + ".log", true);

  const auto run = shoal_run({source_path("scenarios/paper-head-on.yaml")});
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const auto alone = shoal_run({source_path("scenarios/paper-head-on.yaml"), "--in-process"});
  EXPECT_EQ(run.report["recording_digest"], alone.report["recording_digest"]);

  std::map<std::string, nlohmann::json> said;
  for (auto& [role, p] : foreign) {
    EXPECT_FALSE(p->poll()) << role << " died beside the run, exit " << p->exit_code() << ":\n"
                            << read_file(dir + "/foreign-" + role + ".log");
    p->terminate(10);
    EXPECT_EQ(p->exit_code(), 0) << role;
    std::string out;
    char buf[4096];
    ssize_t n;
    while ((n = ::read(p->stdout_fd(), buf, sizeof buf)) > 0)
      out.append(buf, static_cast<std::size_t>(n));
    said[role] = nlohmann::json::parse(out, nullptr, false);
    ASSERT_FALSE(said[role].is_discarded()) << role << " printed: " << out;
  }
  // Troop 1 of paper-head-on, from Shoal's own writer, in the run's partition.
  EXPECT_GT(said["state-sub"]["read"].get<int>(), 0);
  for (unsigned id : said["state-sub"]["ids"].get<std::vector<unsigned>>())
    EXPECT_TRUE(id >= 1 && id <= 4) << "robot " << id << " is not in troop 1";
  EXPECT_GT(said["state-pub"]["written"].get<int>(), 0);
  EXPECT_GT(said["hello-sub"]["read"].get<int>(), 0);
  EXPECT_GT(said["hello-pub"]["written"].get<int>(), 0);
  // What the foreign publisher wrote in its own partition reached nobody in the run.
  EXPECT_EQ(run.report["meta"]["rejected_samples"].size(), 0u) << run.report["meta"];
}

}  // namespace
