// The scenario loader's errors about the file as a whole: their format, an
// empty, unreadable or malformed file, a second document, the file's name in
// every error, and every error reported in file order.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "scenario/scenario_loader.h"
#include "valid_scenario.h"

namespace shoal {
namespace {

using test::joined;
using test::kBase;
using test::only_error;
using test::with;

// ------------------------------------------------------------ error format ---

TEST(ScenarioLoader, ErrorFormat) {
  ScenarioError e{"a.yaml", 3, 7, "troops[1].formation.spacing", "expected a number > 0 (m)"};
  EXPECT_EQ(e.format(), "a.yaml:3:7: troops[1].formation.spacing: expected a number > 0 (m)");
  ScenarioInvalid all({e, ScenarioError{"a.yaml", 4, 1, "dt", "x"}});
  EXPECT_STREQ(all.what(),
               "a.yaml:3:7: troops[1].formation.spacing: expected a number > 0 (m)\n"
               "a.yaml:4:1: dt: x");
  EXPECT_EQ(all.errors().size(), 2u);
}

// --------------------------------------------------------- the whole file ---

TEST(ScenarioLoader, EmptyFileIsAnErrorAt1_1) {
  for (const std::string text : {"", "\n\n", "# only a comment\n", "~\n"}) {
    const auto e = only_error(text);
    EXPECT_EQ(e.line, 1) << text;
    EXPECT_EQ(e.column, 1) << text;
    EXPECT_CONTAINS(e.format(), "t.yaml:1:1: empty scenario: expected a map");
  }
}

TEST(ScenarioLoader, NonMapTopLevelIsAnErrorAt1_1) {
  const auto list = only_error("\n- name: t\n- troops: []\n");
  EXPECT_EQ(list.line, 1);
  EXPECT_EQ(list.column, 1);
  EXPECT_CONTAINS(list.message, "at the top level, got a list");
  const auto scalar = only_error("hello\n");
  EXPECT_EQ(scalar.format(),
            "t.yaml:1:1: expected a map with at least the keys name and troops (see "
            "docs/scenario.md) at the top level, got 'hello'");
}

TEST(ScenarioLoader, YamlSyntaxErrorIsLocated) {
  const auto e = only_error("name: t\ntroops: [1, 2\n");
  EXPECT_EQ(e.line, 3);
  EXPECT_EQ(e.column, 1);
  EXPECT_TRUE(e.key.empty());
  EXPECT_CONTAINS(e.message, "YAML syntax error: end of sequence flow not found");
  const auto indent = only_error("name: t\n  dt: 1\n");
  EXPECT_EQ(indent.line, 2);
  EXPECT_CONTAINS(indent.message, "YAML syntax error");
}

TEST(ScenarioLoader, DeepNestingIsASyntaxErrorNotACrash) {
  const auto e = only_error("name: " + std::string(100000, '['));
  EXPECT_CONTAINS(e.message, "YAML syntax error");
}

TEST(ScenarioLoader, SecondDocumentIsRejected) {
  const auto e = only_error(kBase + "---\nname: other\n");
  EXPECT_EQ(e.line, 10);
  EXPECT_CONTAINS(e.message, "a single YAML document");
}

TEST(ScenarioLoader, UnreadableFile) {
  const std::string missing = "/nonexistent-shoal-dir/none.yaml";
  try {
    load_scenario_file(missing);
    FAIL() << "loaded a missing file";
  } catch (const ScenarioInvalid& e) {
    ASSERT_EQ(e.errors().size(), 1u);
    EXPECT_EQ(e.errors()[0].file, missing);
    EXPECT_EQ(e.errors()[0].line, 0);
    EXPECT_EQ(e.errors()[0].format(),
              missing + ": cannot read the file: No such file or directory");
  }
  const std::string dir = testing::TempDir();
  try {
    read_text_file(dir);
    FAIL() << "read a directory";
  } catch (const ScenarioInvalid& e) {
    EXPECT_CONTAINS(std::string(e.what()), "it is a directory");
  }
}

TEST(ScenarioLoader, FileNameAppearsInErrors) {
  const std::string path = testing::TempDir() + "/shoal_bad_scenario_" +
                           std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
                           ".yaml";
  {
    std::ofstream out(path);
    out << with("cruise_speed: 0.08", "cruise_speed: 0");
  }
  try {
    load_scenario_file(path);
    FAIL() << "accepted cruise_speed 0";
  } catch (const ScenarioInvalid& e) {
    ASSERT_EQ(e.errors().size(), 1u);
    EXPECT_EQ(e.errors()[0].format(),
              path +
                  ":7:19: troops[0].cruise_speed: expected a number > 0 and <= v_max (m/s), "
                  "got 0");
  }
  std::filesystem::remove(path);
}

TEST(ScenarioLoader, MultipleErrorsAreAllReportedInFileOrder) {
  const std::string text = R"(name: t
dt: -1
troops:
  - id: 1
    robots: [1, 2, 3]
    start: {x: 0, y: 0}
    target: {x: 1, y: 0}
    cruise_speed: fast
    formation: {shape: wedge, spacing: 0.12, colour: red}
colour: blue
)";
  try {
    parse_scenario(text, "t.yaml");
    FAIL() << "accepted";
  } catch (const ScenarioInvalid& e) {
    const auto& errors = e.errors();
    ASSERT_EQ(errors.size(), 4u) << joined(errors);
    EXPECT_EQ(errors[0].format(), "t.yaml:2:5: dt: expected a number in [0.001, 1] (s), got -1");
    EXPECT_EQ(errors[1].format(),
              "t.yaml:8:19: troops[0].cruise_speed: expected a number > 0 and <= v_max (m/s), "
              "got 'fast'");
    EXPECT_EQ(errors[2].key, "troops[0].formation.colour");
    EXPECT_EQ(errors[2].line, 9);
    EXPECT_EQ(errors[2].column, 46);
    EXPECT_EQ(errors[3].key, "colour");
    EXPECT_EQ(errors[3].line, 10);
    EXPECT_EQ(std::string(e.what()), joined(errors).substr(0, joined(errors).size() - 1));
  }
}

}  // namespace
}  // namespace shoal
