#include "run_support.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>

#include "command.h"
#include "test_domain.h"

namespace fs = std::filesystem;

namespace shoal::test {
namespace {

std::string fresh_dir(const std::string& tag) {
  static std::atomic<int> counter = 0;  // two runs may start from two threads
  const fs::path d = fs::temp_directory_path() / ("shoal-test-" + std::to_string(getpid()) + "-" +
                                                  tag + "-" + std::to_string(counter++));
  fs::remove_all(d);
  fs::create_directories(d);
  return d.string();
}

RunResult execute(const std::vector<std::string>& args, const std::string& dir) {
  std::string cmd = shell_quote(std::string(SHOAL_BINARY_DIR) + "/shoal");
  for (const auto& a : args) cmd += " " + shell_quote(a);
  RunResult r;
  r.dir = dir;
  const CommandResult c = run_shell(cmd + " 2>&1");
  r.output = c.output;
  r.exit_code = c.exit_code;
  if (!dir.empty() && fs::exists(dir + "/report.json"))
    r.report = nlohmann::json::parse(read_file(dir + "/report.json"));
  return r;
}

/// What tells one invocation of the test runner from another: its pid and
/// its start time (a pid alone may be reused).
std::string runner_identity() {
  const pid_t parent = getppid();
  std::string stat = read_file("/proc/" + std::to_string(parent) + "/stat");
  // Field 22 (starttime) counts from after the command's closing parenthesis.
  std::istringstream rest(stat.substr(stat.rfind(')') + 1));
  std::string field;
  for (int i = 3; i <= 22; ++i) rest >> field;
  return std::to_string(parent) + "-" + field;
}

/// Held for the life of the object: an exclusive lock on the file `path`.
class FileLock {
 public:
  explicit FileLock(const std::string& path) : fd_(::open(path.c_str(), O_CREAT | O_RDWR, 0600)) {
    if (fd_ >= 0) ::flock(fd_, LOCK_EX);
  }
  ~FileLock() {
    if (fd_ >= 0) ::close(fd_);  // closing releases the lock
  }
  FileLock(const FileLock&) = delete;
  FileLock& operator=(const FileLock&) = delete;

 private:
  int fd_;
};

}  // namespace

RunResult shared_run(const std::vector<std::string>& args) {
  std::string key = runner_identity();
  for (const auto& a : args) key += "\n" + a;
  const fs::path dir =
      fs::temp_directory_path() / ("shoal-test-shared-" + std::to_string(getuid()) + "-" +
                                   std::to_string(std::hash<std::string>{}(key)));
  const FileLock lock(dir.string() + ".lock");
  const fs::path kept = dir / "kept-run.txt";
  if (fs::exists(kept)) {
    RunResult r;
    r.exit_code = 0;
    r.dir = (dir / "run").string();
    r.output = read_file(kept.string());
    r.report = nlohmann::json::parse(read_file(r.dir + "/report.json"));
    return r;
  }
  RunResult r = shoal_run(args);
  if (r.exit_code != 0 || r.report.is_null()) return r;
  fs::remove_all(dir);
  fs::create_directories(dir);
  fs::rename(r.dir, dir / "run");
  r.dir = (dir / "run").string();
  std::ofstream(kept) << r.output;
  return r;
}

RunResult shoal_run(const std::vector<std::string>& args) {
  const std::string dir = fresh_dir("run");
  std::vector<std::string> full = {"run"};
  full.insert(full.end(), args.begin(), args.end());
  full.insert(full.end(), {"--domain", std::to_string(test_domain_id()), "--out", dir, "-q"});
  // Tests share two cores: unless a test is about losses, a slow tick must not
  // pass for a lost robot.
  if (std::find(args.begin(), args.end(), "--loss-timeout") == args.end())
    full.insert(full.end(), {"--loss-timeout", "20"});
  return execute(full, dir);
}

RunResult shoal_cmd(const std::vector<std::string>& args) {
  return execute(args, "");
}

std::string write_temp_file(const std::string& name, const std::string& text) {
  const std::string path = fresh_dir("file") + "/" + name;
  std::ofstream(path) << text;
  return path;
}

std::string read_file(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  std::ostringstream s;
  s << f.rdbuf();
  return s.str();
}

std::string source_path(const std::string& relative) {
  return std::string(SHOAL_SOURCE_DIR) + "/" + relative;
}

nlohmann::json deterministic_part(nlohmann::json report) {
  report.erase("wall_clock");
  report.erase("meta");
  return report;
}

std::string recording_difference(const std::string& dir_a, const std::string& dir_b) {
  const std::string a = read_file(dir_a + "/recording.csv"),
                    b = read_file(dir_b + "/recording.csv");
  if (a == b) return "";
  std::size_t line = 1, at = 0;
  while (at < a.size() && at < b.size() && a[at] == b[at])
    if (a[at++] == '\n') ++line;
  const auto line_of = [&](const std::string& s) {
    const std::size_t from = s.rfind('\n', at ? at - 1 : 0);
    const std::size_t start = from == std::string::npos || at == 0 ? 0 : from + 1;
    return s.substr(start, s.find('\n', start) - start);
  };
  return "recording.csv of " + dir_a + " and " + dir_b + " part at line " + std::to_string(line) +
         ":\n  " + line_of(a) + "\n  " + line_of(b);
}

std::string report_difference(const nlohmann::json& a, const nlohmann::json& b) {
  const nlohmann::json patch = nlohmann::json::diff(deterministic_part(a), deterministic_part(b));
  if (patch.empty()) return "";
  std::string out = std::to_string(patch.size()) + " difference(s):";
  for (std::size_t i = 0; i < patch.size() && i < 12; ++i) {
    std::string op = patch[i].dump();
    if (op.size() > 300) op = op.substr(0, 300) + "...";
    out += "\n  " + op;
  }
  return out;
}

std::set<std::string> shm_files_of(int domain) {
  std::set<std::string> out;
  const int first = 7400 + 250 * domain;
  for (const auto& e : std::filesystem::directory_iterator("/dev/shm")) {
    const std::string name = e.path().filename().string();
    const auto at = name.find("fastrtps_port");
    if (at == std::string::npos) continue;
    const int port = std::atoi(name.c_str() + at + 13);
    if (port >= first && port < first + 250) out.insert(name);
  }
  return out;
}

}  // namespace shoal::test
