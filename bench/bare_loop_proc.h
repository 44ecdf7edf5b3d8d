#pragma once
// Child processes of shoal-bench-bare: the null agents, started before any DDS
// thread exists, dying with the simulator, always reaped.
#include <sys/types.h>

#include <string>
#include <vector>

namespace bare {

class Children {
 public:
  Children() = default;
  ~Children();  ///< kills and reaps whatever is still running
  Children(const Children&) = delete;
  Children& operator=(const Children&) = delete;

  /// fork + exec of this very binary with `args` (argv[1..]).
  void spawn(const std::vector<std::string>& args);
  /// Spawns every one of `batch`, the value after "--notify-fd" set to one
  /// pipe's write end, and waits until all of them closed it (started or
  /// died); false when that takes longer than within_s.
  bool spawn_batch(std::vector<std::vector<std::string>> batch, double within_s);
  /// A child that already exited (a failed start), as "pid N exited with C"; empty if none.
  std::string exited_early();
  /// Waits up to within_s for every child, then SIGKILLs the rest; the number
  /// that did not exit with 0.
  int reap(double within_s);
  /// CPU seconds (user + system) the live children have used so far (/proc).
  double cpu_s() const;
  std::size_t size() const { return pids_.size(); }

 private:
  std::vector<pid_t> pids_;
  std::vector<bool> done_;
  int failed_ = 0;
};

/// CPU seconds of this process plus its reaped children (getrusage).
double own_and_reaped_cpu_s();

}  // namespace bare
