#pragma once
#include <stdexcept>
#include <string>
#include <vector>

#include "scenario/scenario.h"

namespace shoal {

/// One thing wrong with a scenario file, located where a user can find it.
struct ScenarioError {
  std::string file;
  int line = 0, column = 0;  ///< 1-based; 0 when unknown
  std::string key;           ///< dotted path, e.g. troops[1].formation.spacing
  std::string message;       ///< what was expected
  /// "file:line:col: key: message" (":line:col" left out when line is 0, "key: "
  /// when key is empty, as for errors about the whole file).
  std::string format() const;
};

/// Thrown with every error found (the whole file is checked, not only the first).
class ScenarioInvalid : public std::runtime_error {
 public:
  explicit ScenarioInvalid(std::vector<ScenarioError> errors);
  const std::vector<ScenarioError>& errors() const { return errors_; }

 private:
  std::vector<ScenarioError> errors_;
};

/// Parses and validates YAML text; `file` names it in errors. Throws ScenarioInvalid.
Scenario parse_scenario(const std::string& text, const std::string& file);
/// Reads and parses a file; an unreadable file is a ScenarioInvalid too.
Scenario load_scenario_file(const std::string& path);
/// The file's text (throws ScenarioInvalid when unreadable).
std::string read_text_file(const std::string& path);

}  // namespace shoal
