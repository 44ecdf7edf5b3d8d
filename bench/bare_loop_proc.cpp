#include "bare_loop_proc.h"

#include "self_exec.h"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <thread>

namespace bare {

Children::~Children() {
  for (std::size_t i = 0; i < pids_.size(); ++i)
    if (!done_[i]) kill(pids_[i], SIGKILL);
  reap(0);
}

void Children::spawn(const std::vector<std::string>& args) {
  std::vector<std::string> a = args;
  a.insert(a.begin(), "shoal-bench-bare");
  // A simulator killed with -9 takes its agents along.
  const pid_t pid = spawn_self(std::move(a), SIGKILL, "fork failed: too many processes?");
  pids_.push_back(pid);
  done_.push_back(false);
}

bool Children::spawn_batch(std::vector<std::vector<std::string>> batch, double within_s) {
  int fds[2];
  // The read end stays here (close-on-exec); the write end is the children's.
  if (pipe2(fds, O_CLOEXEC) != 0) throw std::runtime_error("pipe failed");
  fcntl(fds[1], F_SETFD, 0);
  for (auto& args : batch) {
    for (std::size_t i = 0; i + 1 < args.size(); ++i)
      if (args[i] == "--notify-fd") args[i + 1] = std::to_string(fds[1]);
    spawn(args);
  }
  close(fds[1]);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(within_s);
  bool ok = false;
  for (;;) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
        deadline - std::chrono::steady_clock::now());
    if (left.count() <= 0) break;
    pollfd p{fds[0], POLLIN, 0};
    const int ready = poll(&p, 1, static_cast<int>(left.count()));
    if (ready < 0 && errno != EINTR) break;
    if (ready <= 0) continue;
    char buf[64];
    const auto n = read(fds[0], buf, sizeof buf);
    if (n == 0) {  // every child of the batch closed it
      ok = true;
      break;
    }
    if (n < 0 && errno != EINTR) break;
  }
  close(fds[0]);
  return ok;
}

std::string Children::exited_early() {
  for (std::size_t i = 0; i < pids_.size(); ++i) {
    if (done_[i]) continue;
    int status = 0;
    if (waitpid(pids_[i], &status, WNOHANG) != pids_[i]) continue;
    done_[i] = true;
    ++failed_;
    std::ostringstream o;
    o << "agent process " << pids_[i] << " exited with "
      << (WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status));
    return o.str();
  }
  return {};
}

int Children::reap(double within_s) {
  using Clock = std::chrono::steady_clock;
  const auto deadline = Clock::now() + std::chrono::duration<double>(within_s);
  for (;;) {
    bool left = false;
    for (std::size_t i = 0; i < pids_.size(); ++i) {
      if (done_[i]) continue;
      int status = 0;
      if (waitpid(pids_[i], &status, WNOHANG) == pids_[i]) {
        done_[i] = true;
        if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) ++failed_;
      } else {
        left = true;
      }
    }
    if (!left) return failed_;
    if (Clock::now() > deadline) break;
    // Reaping, not the loop: a plain sleep costs nothing here.
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  for (std::size_t i = 0; i < pids_.size(); ++i) {
    if (done_[i]) continue;
    kill(pids_[i], SIGKILL);
    waitpid(pids_[i], nullptr, 0);
    done_[i] = true;
    ++failed_;
  }
  return failed_;
}

double Children::cpu_s() const {
  const double hz = static_cast<double>(sysconf(_SC_CLK_TCK));
  double s = 0;
  for (std::size_t i = 0; i < pids_.size(); ++i) {
    if (done_[i]) continue;
    std::ifstream f("/proc/" + std::to_string(pids_[i]) + "/stat");
    std::string line;
    std::getline(f, line);
    // Fields after the ")" of the command name: state is field 3, utime 14, stime 15.
    std::istringstream in(line.substr(line.rfind(')') + 2));
    std::string field;
    double utime = 0, stime = 0;
    for (int n = 3; n <= 15 && in >> field; ++n) {
      if (n == 14) utime = std::stod(field);
      if (n == 15) stime = std::stod(field);
    }
    s += (utime + stime) / hz;
  }
  return s;
}

double own_and_reaped_cpu_s() {
  const auto secs = [](const rusage& u) {
    return static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
           static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec) * 1e-6;
  };
  rusage self{}, kids{};
  getrusage(RUSAGE_SELF, &self);
  getrusage(RUSAGE_CHILDREN, &kids);
  return secs(self) + secs(kids);
}

}  // namespace bare
