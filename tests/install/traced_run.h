#pragma once
// Runs a command under strace and reads back every file it and its children
// opened or executed, to show what an installed Shoal reaches for.
#include <string>
#include <vector>

namespace shoal::test {

struct TracedRun {
  int exit_code = -1;
  std::string output;                 ///< stdout and stderr of the command
  std::vector<std::string> opened;    ///< openat paths, tried or opened, made absolute
  std::vector<std::string> executed;  ///< execve paths
  std::string trace_error;            ///< non-empty when strace itself could not run
};

/// Runs argv in `cwd` under `strace -f -e trace=openat,execve` (untraced when
/// `trace` is false), with the variables that redirect Shoal's data lookup
/// (SHOAL_DATA_DIR, SHOAL_SCENARIOS, SHOAL_PROFILE) removed, so only the
/// executable's own place is used, then `env` ("NAME=value") added.
TracedRun traced_run(const std::vector<std::string>& argv, const std::string& cwd,
                     const std::vector<std::string>& env = {}, bool trace = true);

/// The paths of `paths` that are `root` or under it; each root is made absolute
/// and symlink-free first, and so is each path.
std::vector<std::string> paths_under(const std::vector<std::string>& paths,
                                     const std::vector<std::string>& roots);

}  // namespace shoal::test
