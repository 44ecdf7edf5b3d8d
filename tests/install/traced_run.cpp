#include "traced_run.h"

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <regex>

#include "command.h"

namespace fs = std::filesystem;

namespace shoal::test {
namespace {

// A path as the kernel would see it: relative ones against the cwd the command
// ran in (Shoal's programs do not chdir), ".." and symlinks resolved as far as
// they exist.
std::string absolute_in(const std::string& path, const std::string& cwd) {
  fs::path p(path);
  if (p.is_relative()) p = fs::path(cwd) / p;
  std::error_code ec;
  const fs::path c = fs::weakly_canonical(p, ec);
  return (ec ? p.lexically_normal() : c).string();
}

}  // namespace

TracedRun traced_run(const std::vector<std::string>& argv, const std::string& cwd,
                     const std::vector<std::string>& env, bool trace) {
  TracedRun r;
  const std::string log = (fs::path(cwd) / "strace.log").string();
  fs::remove(log);
  std::string cmd =
      "cd " + shell_quote(cwd) + " && env -u SHOAL_DATA_DIR -u SHOAL_SCENARIOS -u SHOAL_PROFILE";
  for (const auto& e : env) cmd += " " + shell_quote(e);
  // --seccomp-bpf stops the children only at the traced calls: a DDS run under
  // it keeps nearly its own pace.
  if (trace)
    cmd += " " + shell_quote(SHOAL_STRACE) + " -f -qq --seccomp-bpf -e trace=openat,execve -o " +
           shell_quote(log);
  for (const auto& a : argv) cmd += " " + shell_quote(a);
  const CommandResult c = run_shell(cmd + " 2>&1");
  r.output = c.output;
  r.exit_code = c.exit_code;

  if (!trace) return r;
  std::ifstream in(log);
  if (!in) {
    r.trace_error = "no strace log at " + log + "; strace said: " + r.output;
    return r;
  }
  // `1234 openat(AT_FDCWD, "/x", O_RDONLY) = 3`, `1234 execve("/x", [...` and
  // their `<unfinished ...>` halves: the path is the first string argument.
  static const std::regex call(R"(\b(openat|execve)\((?:[^",]*, )?\"((?:[^\"\\]|\\.)*)\")");
  std::string line;
  std::smatch m;
  while (std::getline(in, line)) {
    if (!std::regex_search(line, m, call)) continue;
    (m[1] == "execve" ? r.executed : r.opened).push_back(absolute_in(m[2], cwd));
  }
  return r;
}

std::vector<std::string> paths_under(const std::vector<std::string>& paths,
                                     const std::vector<std::string>& roots) {
  std::vector<fs::path> canonical_roots;
  for (const auto& root : roots) {
    std::error_code ec;
    const fs::path c = fs::weakly_canonical(fs::absolute(root), ec);
    canonical_roots.push_back(ec ? fs::path(root) : c);
  }
  std::vector<std::string> hits;
  for (const auto& path : paths) {
    const fs::path p(path);
    for (const auto& root : canonical_roots) {
      const auto [r_end, p_at] = std::mismatch(root.begin(), root.end(), p.begin(), p.end());
      if (r_end == root.end()) {
        hits.push_back(path);
        break;
      }
    }
  }
  return hits;
}

}  // namespace shoal::test
