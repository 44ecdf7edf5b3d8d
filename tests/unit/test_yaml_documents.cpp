// The scenario loader reads a file's YAML documents without yaml-cpp 0.7's
// LoadAll, which never returned on a text starting with ',' (found by
// tests/fuzz fuzz_scenario): such a text is an error, at once; a second
// document, empty or not, is still reported where it starts.
#include <gtest/gtest.h>

#include <string>

#include "scenario_errors.h"

namespace shoal {
namespace {

using test::contains;
using test::only_error;

const std::string kOneRobot =
    "name: t\ntroops:\n  - id: 1\n    robots: [1]\n    start: {x: 0, y: 0}\n"
    "    target: {x: 1, y: 0}\n    cruise_speed: 0.05\n";

TEST(YamlDocuments, ALeadingCommaIsAnErrorNotAnEndlessLoad) {
  EXPECT_TRUE(contains(only_error(",\n").message, "empty scenario"));
  EXPECT_TRUE(contains(only_error("# a comment\n, troops\nname: x\n").message, "empty scenario"));
}

TEST(YamlDocuments, AnEmptySecondDocumentIsReported) {
  const auto e = only_error(kOneRobot + "---\n");
  EXPECT_TRUE(contains(e.message, "a single YAML document"));
}

TEST(YamlDocuments, EveryFurtherDocumentIsReported) {
  const auto errors = test::errors_of(kOneRobot + "---\nname: b\n---\nname: c\n");
  ASSERT_EQ(errors.size(), 2u);
  EXPECT_EQ(errors[0].line, 9);
  EXPECT_EQ(errors[1].line, 11);
}

}  // namespace
}  // namespace shoal
