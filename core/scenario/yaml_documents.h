#pragma once
// The documents of a scenario file's YAML (internal to core/scenario).
#include <yaml-cpp/yaml.h>

#include <string>
#include <vector>

namespace shoal::scenario_yaml {

/// The first document of a YAML text, and where each one after it starts.
struct Documents {
  YAML::Node first;                ///< Null when the text holds no document
  std::vector<YAML::Mark> others;  ///< a scenario file must have none
};

/// YAML::LoadAll, without its endless loop: yaml-cpp 0.7 (Debian 12) never
/// returns from LoadAll on a text whose first token is a ',' (found by
/// tests/fuzz fuzz_scenario; jbeder/yaml-cpp#1040, fixed upstream after 0.8):
/// its parser yields an empty document without consuming a token, again and
/// again, each one appended to the result until memory runs out. This reads
/// the first document with YAML::Load and counts the others with an event
/// handler that stops at the first empty document, as upstream's fix does.
/// Throws YAML::Exception on a syntax error, as LoadAll.
Documents load_documents(const std::string& text);

}  // namespace shoal::scenario_yaml
