// Shoal's clean-up of closed shared-memory ports beside a live program that is
// not Shoal (tests/interop, shoal-test-foreign-fastdds). A publisher keeps
// every port it has written to mapped, with no lock file; when the subscriber
// behind one of them leaves, the port looks closed. Removed then, the next
// subscriber to take that port makes a new segment while the publisher goes
// on writing into the old one: it hears nothing, ever (docs/interop.md
// "Sharing a domain"). The clean-up must leave such a port alone, and the
// publisher must still reach the next subscriber.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/types.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "child_process.h"
#include "shm_ports.h"
#include "test_domain.h"

namespace {

using Inode = std::pair<std::string, unsigned long>;  // device, inode

// The port segments of `domain` that process `pid` maps, as (device, inode):
// a segment removed and made again under the same name is another one.
std::set<Inode> mapped_ports(pid_t pid, int domain) {
  std::set<Inode> out;
  std::ifstream maps("/proc/" + std::to_string(pid) + "/maps");
  std::string line;
  const int first = 7400 + 250 * domain;
  while (std::getline(maps, line)) {
    const auto at = line.find("/dev/shm/fastrtps_port");
    if (at == std::string::npos) continue;
    const int port = std::atoi(line.c_str() + at + 22);
    if (port < first || port >= first + 250) continue;
    std::istringstream f(line);
    std::string range, perms, offset, dev;
    unsigned long inode = 0;
    f >> range >> perms >> offset >> dev >> inode;
    out.insert({dev, inode});
  }
  return out;
}

std::set<Inode> shared(const std::set<Inode>& a, const std::set<Inode>& b) {
  std::set<Inode> out;
  for (const auto& x : a)
    if (b.count(x)) out.insert(x);
  return out;
}

// Waits until the publisher maps, besides the domain's multicast port they
// both listen on, the subscriber's two unicast ports (discovery and data):
// it has written to the subscriber. Bounded: if it never does, the read count
// below says so.
void wait_until_written_to(pid_t pub, pid_t sub, int domain) {
  shoal::test::wait_for(
      [&] { return shared(mapped_ports(pub, domain), mapped_ports(sub, domain)).size() >= 3; },
      std::chrono::seconds(10), std::chrono::milliseconds(100));
  std::this_thread::sleep_for(std::chrono::seconds(1));  // a few samples at 20 Hz
}

nlohmann::json said(shoal::ChildProcess& p) {
  std::string out;
  char buf[4096];
  ssize_t n;
  while ((n = ::read(p.stdout_fd(), buf, sizeof buf)) > 0)
    out.append(buf, static_cast<std::size_t>(n));
  return nlohmann::json::parse(out, nullptr, false);
}

TEST(ForeignShmPort, ACleanUpLeavesAForeignWritersPortsAndItStillReachesTheNextReader) {
  const int domain = shoal::test::test_domain_id();
  const std::string ff = std::string(SHOAL_BINARY_DIR) + "/shoal-test-foreign-fastdds";
  const std::string dir = testing::TempDir();
  const auto start = [&](const std::string& role, const std::string& tag) {
    return std::make_unique<shoal::ChildProcess>(
        tag, std::vector<std::string>{ff, role, std::to_string(domain)},
        dir + "/foreign-shm-" + tag + ".log", true);
  };
  auto pub = start("hello-pub", "pub");
  auto first = start("hello-sub", "first");
  wait_until_written_to(pub->pid(), first->pid(), domain);
  const std::set<Inode> first_ports = mapped_ports(first->pid(), domain);
  first->terminate(10);
  ASSERT_EQ(first->exit_code(), 0);
  const auto first_said = said(*first);
  ASSERT_GT(first_said.value("read", 0), 0) << first_said;

  // The first reader's ports are closed now, but the publisher maps them.
  const std::set<Inode> held = shared(mapped_ports(pub->pid(), domain), first_ports);
  ASSERT_GE(held.size(), 3u);
  shoal::remove_closed_shm_ports(domain);
  EXPECT_EQ(shared(mapped_ports(pub->pid(), domain), held), held);
  std::size_t linked = 0;  // of those, still in /dev/shm under their names
  for (const auto& e : std::filesystem::directory_iterator("/dev/shm")) {
    struct stat st {};
    if (e.path().filename().string().rfind("fastrtps_port", 0) != 0 ||
        ::stat(e.path().c_str(), &st) != 0)
      continue;
    for (const auto& [dev, inode] : held) linked += inode == st.st_ino;
  }
  EXPECT_EQ(linked, held.size()) << "the clean-up removed ports the publisher still writes to";

  // The next reader takes the first one's ports, and hears the publisher.
  auto next = start("hello-sub", "next");
  wait_until_written_to(pub->pid(), next->pid(), domain);
  next->terminate(10);
  ASSERT_EQ(next->exit_code(), 0);
  const auto next_said = said(*next);
  EXPECT_GT(next_said.value("read", 0), 0) << next_said;
  EXPECT_FALSE(pub->poll()) << "the publisher died";
  pub->terminate(10);
  EXPECT_EQ(pub->exit_code(), 0);

  // With every process gone, nothing maps the ports: all of them go.
  shoal::remove_closed_shm_ports(domain);
  std::set<std::string> left;
  const int lo = 7400 + 250 * domain;
  for (const auto& e : std::filesystem::directory_iterator("/dev/shm")) {
    const std::string name = e.path().filename().string();
    const auto at = name.find("fastrtps_port");
    if (at == std::string::npos) continue;
    const int port = std::atoi(name.c_str() + at + 13);
    if (port >= lo && port < lo + 250) left.insert(name);
  }
  EXPECT_TRUE(left.empty()) << left.size() << " files of domain " << domain << " left, e.g. "
                            << *left.begin();
}

}  // namespace
