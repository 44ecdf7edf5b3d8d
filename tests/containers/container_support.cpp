#include "container_support.h"

#include <filesystem>

#include "run_support.h"

namespace shoal::test {

bool have_program(const std::string& program) {
  return run_command({"sh", "-c", "command -v " + shell_quote(program)}).exit_code == 0;
}

std::optional<YAML::Node> compose(const std::string& scenario, const std::string& dir,
                                  const std::vector<std::string>& args, CommandResult* result) {
  std::vector<std::string> argv = {std::string(SHOAL_BINARY_DIR) + "/shoal", "compose", scenario,
                                   "--out", dir};
  argv.insert(argv.end(), args.begin(), args.end());
  const CommandResult c = run_command(argv);
  if (result) *result = c;
  if (c.exit_code != 0 || !std::filesystem::exists(dir + "/compose.yaml")) return std::nullopt;
  return YAML::LoadFile(dir + "/compose.yaml");
}

}  // namespace shoal::test
