#pragma once
// Test support shared by the DDS tests: a domain id of the test process's own,
// and a bounded wait for a condition that another thread makes true.
#include <sys/socket.h>
#include <sys/un.h>
#include <unistd.h>

#include <chrono>
#include <cstddef>
#include <cstdio>
#include <thread>

namespace shoal::test {

/// A DDS domain id in [1, 200] of the test process's own, never 0 (the domain
/// of ROS 2 and most DDS tools) nor 42 (Shoal's default: a `make demo` or a
/// hand-started agent lives there), so that test
/// processes running in parallel (ctest -j runs each discovered test as its own
/// process) and a demo running beside them never hear each other. Constant for
/// the life of the process.
///
/// The process id picks where to start; the id is then reserved by binding an
/// abstract Unix socket named for it, which the kernel releases when the
/// process ends (nothing is left behind). Two test processes whose pids are
/// 200 apart would otherwise share a domain, and one's agents would join the
/// other's simulator.
inline int test_domain_id() {
  constexpr int kShoalDefaultDomain = 42;  // core/scenario/scenario.h kDefaultDomain
  static const int id = [] {
    const int start = static_cast<int>(::getpid() % 200);
    for (int i = 0; i < 200; ++i) {
      const int candidate = 1 + (start + i) % 200;
      if (candidate == kShoalDefaultDomain) continue;
      const int fd = ::socket(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0);
      if (fd < 0) break;
      sockaddr_un addr{};
      addr.sun_family = AF_UNIX;
      // Abstract namespace: a leading NUL, no file.
      const int n = std::snprintf(addr.sun_path + 1, sizeof(addr.sun_path) - 1,
                                  "shoal-test-domain-%d", candidate);
      const auto len = static_cast<socklen_t>(offsetof(sockaddr_un, sun_path) + 1 + n);
      if (::bind(fd, reinterpret_cast<const sockaddr*>(&addr), len) == 0)
        return candidate;  // the socket stays open, holding the id, until exit
      ::close(fd);
    }
    return 1 + (start == kShoalDefaultDomain - 1 ? start + 1 : start);
  }();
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
