#pragma once
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <mutex>

namespace shoal {

/// A doorbell: DDS listener threads ring it when data arrives; the node's one
/// thread waits on it, then drains every reader. Spurious wake-ups are harmless.
/// A ring while the node is busy draining only counts: the node sees it at its
/// next wait and does not sleep, so no notify (a futex call) is spent on it.
class Wakeup {
 public:
  void ring() {
    bool wake;
    {
      std::lock_guard lk(m_);
      ++rings_;
      wake = waiting_;
    }
    if (wake) cv_.notify_one();
  }
  /// Waits until rung since the last wait, or until the deadline.
  template <class Clock, class Dur>
  void wait_until(std::chrono::time_point<Clock, Dur> deadline) {
    std::unique_lock lk(m_);
    waiting_ = true;
    cv_.wait_until(lk, deadline, [&] { return rings_ != seen_; });
    waiting_ = false;
    seen_ = rings_;
  }

 private:
  std::mutex m_;
  std::condition_variable cv_;
  std::uint64_t rings_ = 0, seen_ = 0;
  bool waiting_ = false;
};

}  // namespace shoal
