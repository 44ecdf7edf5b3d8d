// spawn_self (self_exec.h).
#include "self_exec.h"

#include <sys/prctl.h>
#include <unistd.h>

#include <stdexcept>

namespace bare {

pid_t spawn_self(std::vector<std::string> args, int death_signal, const char* fork_error) {
  std::vector<char*> argv;
  argv.reserve(args.size() + 1);
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  const pid_t parent = getpid();
  const pid_t pid = fork();
  if (pid < 0) throw std::runtime_error(fork_error);
  if (pid == 0) {
    prctl(PR_SET_PDEATHSIG, death_signal);
    if (getppid() != parent) _exit(1);
    execv("/proc/self/exe", argv.data());
    _exit(127);
  }
  return pid;
}

}  // namespace bare
