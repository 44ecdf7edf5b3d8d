#include "paths.h"

#include <algorithm>
#include <cstdlib>
#include <filesystem>

#ifndef SHOAL_SCENARIOS_DIR
#define SHOAL_SCENARIOS_DIR "scenarios"
#endif

namespace fs = std::filesystem;

namespace shoal {

std::string executable_dir() {
  return fs::read_symlink("/proc/self/exe").parent_path().string();
}

std::string scenarios_dir() {
  if (const char* env = std::getenv("SHOAL_SCENARIOS"); env && *env) return env;
  return SHOAL_SCENARIOS_DIR;
}

std::string resolve_scenario(const std::string& name_or_path) {
  if (fs::exists(name_or_path)) return name_or_path;
  for (const std::string& candidate :
       {scenarios_dir() + "/" + name_or_path, scenarios_dir() + "/" + name_or_path + ".yaml"})
    if (fs::exists(candidate)) return candidate;
  return name_or_path;  // the loader reports it as unreadable, with its name
}

std::string default_scenario() {
  return scenarios_dir() + "/paper-head-on.yaml";
}

std::vector<std::string> builtin_scenarios() {
  std::vector<std::string> names;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(scenarios_dir(), ec))
    if (e.path().extension() == ".yaml") names.push_back(e.path().stem().string());
  std::sort(names.begin(), names.end());
  return names;
}

}  // namespace shoal
