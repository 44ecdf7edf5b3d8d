#include "container_support.h"

#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>

#include "run_support.h"

namespace shoal::test {
namespace {

std::string quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

}  // namespace

Command run_command(const std::vector<std::string>& argv) {
  std::string cmd;
  for (const auto& a : argv) cmd += (cmd.empty() ? "" : " ") + quote(a);
  cmd += " 2>&1";
  Command r;
  FILE* p = ::popen(cmd.c_str(), "r");
  std::array<char, 4096> buf;
  std::size_t n;
  while (p && (n = std::fread(buf.data(), 1, buf.size(), p)) > 0) r.output.append(buf.data(), n);
  const int st = p ? ::pclose(p) : -1;
  r.exit_code = WIFEXITED(st) ? WEXITSTATUS(st) : 128 + WTERMSIG(st);
  return r;
}

bool have_program(const std::string& program) {
  return run_command({"sh", "-c", "command -v " + quote(program)}).exit_code == 0;
}

std::optional<YAML::Node> compose(const std::string& scenario, const std::string& dir,
                                  const std::vector<std::string>& args, Command* result) {
  std::vector<std::string> argv = {std::string(SHOAL_BINARY_DIR) + "/shoal", "compose", scenario,
                                   "--out", dir};
  argv.insert(argv.end(), args.begin(), args.end());
  const Command c = run_command(argv);
  if (result) *result = c;
  if (c.exit_code != 0 || !std::filesystem::exists(dir + "/compose.yaml")) return std::nullopt;
  return YAML::LoadFile(dir + "/compose.yaml");
}

}  // namespace shoal::test
