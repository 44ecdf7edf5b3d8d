// `shoal report` on a run folder, of this schema and of the one before it.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "run_support.h"

using shoal::test::read_file;
using shoal::test::shoal_cmd;
using shoal::test::shoal_run;

namespace {

void write(const std::string& path, const std::string& text) {
  std::ofstream(path) << text;
}

}  // namespace

TEST(Report, ReadsARunFolderOfThisSchemaAndOfTheOneBefore) {
  const auto run = shoal_run({"one-troop", "--in-process"});
  ASSERT_EQ(run.exit_code, 0) << run.output;
  ASSERT_EQ(run.report["schema"], "shoal.report/2");
  ASSERT_TRUE(run.report["summary"].contains("claims"));
  EXPECT_EQ(shoal_cmd({"report", run.dir}).exit_code, 0);

  // The same folder as version 1 wrote it: no claims, no recording schema line.
  namespace fs = std::filesystem;
  const std::string old = run.dir + "-v1";
  fs::create_directories(old);
  auto report = run.report;
  report["schema"] = "shoal.report/1";
  report["summary"].erase("claims");
  report["summary"].erase("claim_violations");
  report.erase("claims");
  write(old + "/report.json", report.dump(2));
  const std::string rec = read_file(run.dir + "/recording.csv");
  ASSERT_EQ(rec.rfind("# shoal.recording/2\n", 0), 0u);
  write(old + "/recording.csv", rec.substr(rec.find('\n') + 1));
  const auto v1 = shoal_cmd({"report", old});
  EXPECT_EQ(v1.exit_code, 0) << v1.output;

  // A failed run reads as one: exit 1, not a crash.
  report["summary"]["collisions"] = 2;
  write(old + "/report.json", report.dump(2));
  EXPECT_EQ(shoal_cmd({"report", old}).exit_code, 1);
  fs::remove_all(old);
}
