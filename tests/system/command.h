#pragma once
// Runs a helper program (shoal, ip, tshark, podman, strace) to its end and keeps
// what it printed: the tests drive the tools a user has, as a user would.
#include <string>
#include <vector>

namespace shoal::test {

/// `s` as one word for /bin/sh, in single quotes.
std::string shell_quote(const std::string& s);

struct CommandResult {
  int exit_code = -1;  ///< or 128 + signal
  std::string output;  ///< stdout and stderr together, unless told otherwise
};

/// Runs a /bin/sh command line to its end; output is what it printed on stdout
/// (with `2>&1` in it, stderr too).
CommandResult run_shell(const std::string& command_line);

/// Runs argv (argv[0] a path or a name on PATH) through /bin/sh with every
/// argument quoted, and waits for it. With `stderr_file`, stderr goes there and
/// output holds stdout alone (tshark run as root warns on stderr).
CommandResult run_command(const std::vector<std::string>& argv,
                          const std::string& stderr_file = "");

/// run_command, and a std::runtime_error naming the command and its output
/// when it exits non-zero: a LAN that cannot be made is not a test result.
std::string run_or_throw(const std::vector<std::string>& argv);

}  // namespace shoal::test
