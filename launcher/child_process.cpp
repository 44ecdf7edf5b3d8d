#include "child_process.h"

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstring>
#include <stdexcept>
#include <thread>

namespace shoal {

ChildProcess::ChildProcess(std::string label, std::vector<std::string> argv, const std::string& log,
                           bool pipe_stdout)
    : label_(std::move(label)) {
  const int log_fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
  if (log_fd < 0) throw std::runtime_error("cannot open log " + log + ": " + std::strerror(errno));
  int pipe_fds[2] = {-1, -1};
  if (pipe_stdout && ::pipe2(pipe_fds, O_CLOEXEC) != 0)
    throw std::runtime_error(std::string("pipe: ") + std::strerror(errno));
  std::vector<char*> args;
  args.reserve(argv.size() + 1);
  for (auto& a : argv) args.push_back(a.data());
  args.push_back(nullptr);
  pid_ = ::fork();
  if (pid_ < 0) throw std::runtime_error(std::string("fork: ") + std::strerror(errno));
  if (pid_ == 0) {
    ::dup2(pipe_stdout ? pipe_fds[1] : log_fd, STDOUT_FILENO);
    ::dup2(log_fd, STDERR_FILENO);
    ::setpgid(0, 0);  // its own group: a Ctrl-C in the terminal reaches the launcher only
    ::execv(args[0], args.data());
    std::fprintf(stderr, "cannot start %s: %s\n", args[0], std::strerror(errno));
    ::_exit(127);
  }
  ::close(log_fd);
  if (pipe_stdout) {
    ::close(pipe_fds[1]);
    out_fd_ = pipe_fds[0];
    ::fcntl(out_fd_, F_SETFL, ::fcntl(out_fd_, F_GETFL) | O_NONBLOCK);
  }
}

ChildProcess::~ChildProcess() {
  if (!exited()) terminate(2.0);
  if (out_fd_ >= 0) ::close(out_fd_);
}

bool ChildProcess::poll() {
  if (exited()) return true;
  int st = 0;
  const pid_t r = ::waitpid(pid_, &st, WNOHANG);
  if (r == pid_) status_ = st;
  return exited();
}

bool ChildProcess::wait_for(double timeout_s) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  while (!poll()) {
    if (std::chrono::steady_clock::now() > deadline) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return true;
}

void ChildProcess::signal(int sig) {
  if (!exited()) ::kill(pid_, sig);
}

void ChildProcess::terminate(double grace_s) {
  signal(SIGTERM);
  if (!wait_for(grace_s)) {
    signal(SIGKILL);
    wait_for(5.0);
  }
}

int ChildProcess::exit_code() const {
  if (!status_) return -1;
  if (WIFEXITED(*status_)) return WEXITSTATUS(*status_);
  if (WIFSIGNALED(*status_)) return 128 + WTERMSIG(*status_);
  return -1;
}

bool ChildProcess::killed_by_signal() const {
  return status_ && WIFSIGNALED(*status_);
}

namespace {

// Polls until every child has exited or the deadline passes.
void wait_all(const std::vector<ChildProcess*>& children, double timeout_s) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  for (;;) {
    bool all = true;
    for (ChildProcess* c : children) all = c->poll() && all;
    if (all || std::chrono::steady_clock::now() > deadline) return;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
}

}  // namespace

std::vector<ChildProcess*> stop_all(const std::vector<ChildProcess*>& children, double wait_s,
                                    double grace_s) {
  wait_all(children, wait_s);
  std::vector<ChildProcess*> stopped;
  for (ChildProcess* c : children)
    if (!c->poll()) {
      c->signal(SIGTERM);
      stopped.push_back(c);
    }
  wait_all(stopped, grace_s);
  for (ChildProcess* c : stopped) c->signal(SIGKILL);
  wait_all(stopped, 5.0);
  return stopped;
}

}  // namespace shoal
