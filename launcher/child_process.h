#pragma once
#include <sys/types.h>

#include <optional>
#include <string>
#include <vector>

namespace shoal {

/// A child process started by the launcher, with its output sent to a log file
/// (or, for the simulator, stdout to a pipe the launcher reads).
class ChildProcess {
 public:
  /// Starts argv[0] (a path) with stderr (and stdout unless pipe_stdout) appended to log.
  ChildProcess(std::string label, std::vector<std::string> argv, const std::string& log,
               bool pipe_stdout = false);
  ~ChildProcess();
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  pid_t pid() const { return pid_; }
  const std::string& label() const { return label_; }
  int stdout_fd() const { return out_fd_; }
  /// Non-blocking: true once it has exited (reaped).
  bool poll();
  /// Blocks up to timeout_s; true when exited.
  bool wait_for(double timeout_s);
  void signal(int sig);
  /// SIGTERM, then SIGKILL after grace_s if still running.
  void terminate(double grace_s);
  bool exited() const { return status_.has_value(); }
  /// Exit code, or 128 + signal number when killed by a signal.
  int exit_code() const;
  bool killed_by_signal() const;

 private:
  std::string label_;
  pid_t pid_ = -1;
  int out_fd_ = -1;
  std::optional<int> status_;
};

/// Waits up to wait_s in all for every one of `children` to exit, then sends
/// SIGTERM to those still running, SIGKILL after grace_s; returns those that
/// had to be stopped. One deadline for all: a hundred agents left hanging by
/// a run that failed to start were reaped one after another, 12 s each.
std::vector<ChildProcess*> stop_all(const std::vector<ChildProcess*>& children, double wait_s,
                                    double grace_s);

}  // namespace shoal
