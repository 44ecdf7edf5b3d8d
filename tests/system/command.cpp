#include "command.h"

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <stdexcept>

namespace shoal::test {
std::string shell_quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

namespace {

std::string joined(const std::vector<std::string>& argv) {
  std::string cmd;
  for (const auto& a : argv) cmd += (cmd.empty() ? "" : " ") + shell_quote(a);
  return cmd;
}

}  // namespace

CommandResult run_shell(const std::string& command_line) {
  CommandResult r;
  FILE* p = ::popen(command_line.c_str(), "r");
  if (!p) return r;
  std::array<char, 4096> buf;
  std::size_t n;
  while ((n = std::fread(buf.data(), 1, buf.size(), p)) > 0) r.output.append(buf.data(), n);
  const int st = ::pclose(p);
  r.exit_code = WIFEXITED(st) ? WEXITSTATUS(st) : 128 + WTERMSIG(st);
  return r;
}

CommandResult run_command(const std::vector<std::string>& argv, const std::string& stderr_file) {
  const std::string redirect = stderr_file.empty() ? " 2>&1" : " 2>" + shell_quote(stderr_file);
  return run_shell(joined(argv) + redirect);
}

std::string run_or_throw(const std::vector<std::string>& argv) {
  const CommandResult r = run_command(argv);
  if (r.exit_code != 0)
    throw std::runtime_error(joined(argv) + " exited with " + std::to_string(r.exit_code) + ": " +
                             r.output);
  return r.output;
}

}  // namespace shoal::test
