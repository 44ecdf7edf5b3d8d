// What a crashed run leaves (its test killed before its teardown: namespaces
// with processes still in them) is removed by the next run on its domain
// before it starts.
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <sstream>

#include "command.h"
#include "host_lan.h"
#include "test_domain.h"

using namespace shoal::test;

namespace {

// Gone, or a zombie its new parent has yet to reap: it runs no more.
bool not_running(long pid) {
  std::ifstream status("/proc/" + std::to_string(pid) + "/status");
  std::string line;
  while (std::getline(status, line))
    if (line.rfind("State:", 0) == 0) return line.find('Z') != std::string::npos;
  return true;
}

}  // namespace

TEST(HostLanLeftovers, ACrashedRunsNamespacesAndProcessesAreRemoved) {
  const std::string prefix = "shoal-h" + std::to_string(test_domain_id());
  HostLan::remove_leftovers(prefix);
  // Leaked on purpose, as a crash would: its destructor never runs.
  auto* crashed = new HostLan(prefix, test_domain_id(), {"sim"});
  const std::string ns = crashed->namespace_of("sim");
  // A process that outlived its test: detached, nobody's child here.
  ASSERT_EQ(std::system(
                ("/usr/sbin/ip netns exec " + ns + " setsid sleep 600 >/dev/null 2>&1 &").c_str()),
            0);
  long pid = 0;
  ASSERT_TRUE(wait_for(
      [&] {
        std::istringstream pids(run_command({"/usr/sbin/ip", "netns", "pids", ns}).output);
        return static_cast<bool>(pids >> pid);
      },
      std::chrono::seconds(10)));

  EXPECT_EQ(HostLan::remove_leftovers(prefix), 2);  // the bridge's namespace and the host's
  EXPECT_EQ(run_command({"/usr/sbin/ip", "netns", "list"}).output.find(prefix + "-"),
            std::string::npos);
  EXPECT_TRUE(wait_for([&] { return not_running(pid); }, std::chrono::seconds(10)))
      << "pid " << pid << " still runs";
}
