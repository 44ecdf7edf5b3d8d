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
  ASSERT_EQ(run.report["schema"], "shoal.report/3");
  ASSERT_TRUE(run.report["summary"].contains("claims"));
  ASSERT_TRUE(run.report["summary"].contains("held_ticks"));
  EXPECT_EQ(shoal_cmd({"report", run.dir}).exit_code, 0);

  namespace fs = std::filesystem;
  // The same folder as version 2 wrote it: no held ticks, no nominal conflicts.
  const std::string v2dir = run.dir + "-v2";
  fs::create_directories(v2dir);
  auto report = run.report;
  report["schema"] = "shoal.report/2";
  report["summary"].erase("held_ticks");
  report["summary"]["claims"].erase("nominal_conflicts");
  for (auto& t : report["troops"]) t.erase("held_ticks");
  write(v2dir + "/report.json", report.dump(2));
  fs::copy_file(run.dir + "/recording.csv", v2dir + "/recording.csv");
  const auto v2 = shoal_cmd({"report", v2dir});
  EXPECT_EQ(v2.exit_code, 0) << v2.output;
  fs::remove_all(v2dir);

  // As version 1 wrote it: no claims, no recording schema line.
  const std::string old = run.dir + "-v1";
  fs::create_directories(old);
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
