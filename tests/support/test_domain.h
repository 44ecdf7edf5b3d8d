#pragma once
// Test support shared by the DDS tests: a domain id of the test process's own,
// and a bounded wait for a condition that another thread makes true.
#include <unistd.h>

#include <chrono>
#include <thread>

namespace shoal::test {

/// A DDS domain id in [1, 200] derived from the process id, never 0 (the
/// default domain of every Shoal process and of most DDS tools), so that test
/// processes running in parallel (ctest -j runs each discovered test as its own
/// process) and a demo running beside them never hear each other. Constant for
/// the life of the process.
inline int test_domain_id() {
  static const int id = 1 + static_cast<int>(::getpid() % 200);
  return id;
}

/// Polls `done()` every `poll` until it returns true or `timeout` has passed.
/// Returns the last value of `done()` (checked once more at the deadline).
template <class Pred>
bool wait_for(Pred&& done, std::chrono::milliseconds timeout,
              std::chrono::milliseconds poll = std::chrono::milliseconds(10)) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (std::chrono::steady_clock::now() < deadline) {
    if (done()) return true;
    std::this_thread::sleep_for(poll);
  }
  return done();
}

}  // namespace shoal::test
