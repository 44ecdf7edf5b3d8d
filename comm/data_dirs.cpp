#include "data_dirs.h"

#include <cstdlib>
#include <filesystem>
#include <system_error>

namespace fs = std::filesystem;

namespace shoal {
namespace {

std::string env(const char* name) {
  const char* v = std::getenv(name);
  return v ? v : "";
}

// /proc/self/exe, not argv[0]: it holds for a program started through $PATH
// or a symlink, and names the real file, whose tree holds the data.
fs::path executable() {
  std::error_code ec;
  fs::path p = fs::read_symlink("/proc/self/exe", ec);
  return ec ? fs::path() : p;
}

}  // namespace

DataDir data_dir(const std::string& kind) {
  if (kind == "scenarios")
    if (const std::string s = env("SHOAL_SCENARIOS"); !s.empty()) return {s, "$SHOAL_SCENARIOS"};
  if (const std::string d = env("SHOAL_DATA_DIR"); !d.empty())
    return {(fs::path(d) / kind).string(), "$SHOAL_DATA_DIR"};
  const fs::path exe = executable();
  const fs::path dir = (exe.parent_path().parent_path() / "share" / "shoal" / kind);
  return {dir.string(), "beside the executable " + exe.string()};
}

std::string data_file(const std::string& kind, const std::string& name) {
  const DataDir d = data_dir(kind);
  std::string path = (fs::path(d.path) / name).string();
  std::error_code ec;
  if (fs::is_regular_file(path, ec)) return path;
  std::string hint =
      "set SHOAL_DATA_DIR to the folder holding profiles/ and scenarios/ "
      "(an installed tree's share/shoal)";
  if (kind == "scenarios") hint += ", or SHOAL_SCENARIOS to a folder of scenarios";
  if (kind == "profiles") hint += ", or SHOAL_PROFILE to a Fast DDS profile file";
  throw DataFileMissing(kind + " file " + name + " not found: tried " + path + " (from " +
                        d.source + "); expected it there; " + hint);
}

}  // namespace shoal
