#pragma once
// Commands the container tests run (podman, the compose tools, the image
// script) and the compose file `shoal compose` writes, read back.
#include <yaml-cpp/yaml.h>

#include <optional>
#include <string>
#include <vector>

#include "command.h"

namespace shoal::test {

/// True when `program` is on PATH.
bool have_program(const std::string& program);
/// `shoal compose SCENARIO --out DIR ARGS...`; the compose file, parsed (none on failure).
std::optional<YAML::Node> compose(const std::string& scenario, const std::string& dir,
                                  const std::vector<std::string>& args,
                                  CommandResult* result = nullptr);

}  // namespace shoal::test
