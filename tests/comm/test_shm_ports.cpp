// remove_closed_shm_ports on a scratch directory laid out as Fast DDS leaves
// /dev/shm: closed ports of the domain go, live ones and other domains' stay.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "shm_ports.h"

namespace fs = std::filesystem;

namespace {

void touch(const fs::path& p) {
  std::ofstream(p) << "x";
}

TEST(ShmPorts, ClosedPortsOfTheDomainGoLiveOnesAndOtherDomainsStay) {
  const fs::path dir = fs::temp_directory_path() / ("shoal-shm-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  // Domain 3: ports 8150..8399. 8160 closed, 8161 live (lock file), 8399 closed
  // (the range's last); 8400 is domain 4's first port.
  for (int port : {8160, 8161, 8399, 8400}) {
    touch(dir / ("fastrtps_port" + std::to_string(port)));
    touch(dir / ("sem.fastrtps_port" + std::to_string(port) + "_mutex"));
  }
  touch(dir / "fastrtps_port8161_el");
  touch(dir / "fastrtps_0123456789abcdef");  // a data segment: not a port
  EXPECT_EQ(shoal::remove_closed_shm_ports(3, dir.string()), 2u);
  EXPECT_FALSE(fs::exists(dir / "fastrtps_port8160"));
  EXPECT_FALSE(fs::exists(dir / "sem.fastrtps_port8160_mutex"));
  EXPECT_FALSE(fs::exists(dir / "fastrtps_port8399"));
  EXPECT_TRUE(fs::exists(dir / "fastrtps_port8161"));
  EXPECT_TRUE(fs::exists(dir / "sem.fastrtps_port8161_mutex"));
  EXPECT_TRUE(fs::exists(dir / "fastrtps_port8161_el"));
  EXPECT_TRUE(fs::exists(dir / "fastrtps_port8400"));
  EXPECT_TRUE(fs::exists(dir / "sem.fastrtps_port8400_mutex"));
  EXPECT_TRUE(fs::exists(dir / "fastrtps_0123456789abcdef"));
  EXPECT_EQ(shoal::remove_closed_shm_ports(3, dir.string()), 0u);
  fs::remove_all(dir);
}

}  // namespace
