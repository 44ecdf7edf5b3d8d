#include "paths.h"

#include <algorithm>
#include <filesystem>

#include "data_dirs.h"

namespace fs = std::filesystem;

namespace shoal {

std::string executable_dir() {
  return fs::read_symlink("/proc/self/exe").parent_path().string();
}

std::string scenarios_dir() {
  return data_dir("scenarios").path;
}

std::string resolve_scenario(const std::string& name_or_path) {
  if (fs::exists(name_or_path)) return name_or_path;
  for (const std::string& candidate :
       {scenarios_dir() + "/" + name_or_path, scenarios_dir() + "/" + name_or_path + ".yaml"})
    if (fs::exists(candidate)) return candidate;
  // A bare name is one of the built-in scenarios: the loader then reports the
  // path it was looked for at (a missing or moved share/shoal shows there).
  if (name_or_path.find('/') == std::string::npos && !name_or_path.ends_with(".yaml"))
    return scenarios_dir() + "/" + name_or_path + ".yaml";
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
