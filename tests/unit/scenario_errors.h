#pragma once
// Helpers of the scenario loader's unit tests: the errors parse_scenario
// reports for a YAML text.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "scenario/scenario_loader.h"

namespace shoal::test {

inline std::string joined(const std::vector<ScenarioError>& errors) {
  std::string out;
  for (const auto& e : errors) out += e.format() + "\n";
  return out;
}

/// Every error parse_scenario reports for `yaml` (a failure when it accepts it).
inline std::vector<ScenarioError> errors_of(const std::string& yaml) {
  try {
    parse_scenario(yaml, "t.yaml");
  } catch (const ScenarioInvalid& e) {
    EXPECT_FALSE(e.errors().empty());
    return e.errors();
  }
  ADD_FAILURE() << "accepted:\n" << yaml;
  return {};
}

/// The single error reported for `yaml`.
inline ScenarioError only_error(const std::string& yaml) {
  const auto errors = errors_of(yaml);
  EXPECT_EQ(errors.size(), 1u) << joined(errors);
  return errors.empty() ? ScenarioError{} : errors.front();
}

/// `base` with the first occurrence of `from` replaced by `to` (a failure when
/// `from` is not in it): how a test breaks one value of a valid scenario.
inline std::string replaced_once(std::string base, const std::string& from, const std::string& to) {
  const auto at = base.find(from);
  if (at == std::string::npos) {
    ADD_FAILURE() << "'" << from << "' not in the base scenario";
    return base;
  }
  return base.replace(at, from.size(), to);
}

inline bool contains(const std::string& s, const std::string& part) {
  return s.find(part) != std::string::npos;
}

}  // namespace shoal::test

#define EXPECT_CONTAINS(s, part) EXPECT_TRUE(::shoal::test::contains((s), (part))) << (s)
