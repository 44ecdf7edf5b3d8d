#pragma once
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <mutex>

namespace shoal {

/// A doorbell: DDS listener threads ring it when data arrives; the node's one
/// thread waits on it, then drains every reader. Spurious wake-ups are harmless.
class Wakeup {
 public:
  void ring() {
    {
      std::lock_guard lk(m_);
      ++rings_;
    }
    cv_.notify_all();
  }
  /// Waits until rung since the last wait, or until the deadline.
  template <class Clock, class Dur>
  void wait_until(std::chrono::time_point<Clock, Dur> deadline) {
    std::unique_lock lk(m_);
    cv_.wait_until(lk, deadline, [&] { return rings_ != seen_; });
    seen_ = rings_;
  }

 private:
  std::mutex m_;
  std::condition_variable cv_;
  std::uint64_t rings_ = 0, seen_ = 0;
};

}  // namespace shoal
