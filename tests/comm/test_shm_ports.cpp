// remove_closed_shm_ports: on a scratch directory laid out as Fast DDS leaves
// /dev/shm (closed ports of the domain go; live ones, other domains' and data
// segments stay), and on /dev/shm itself with a real named semaphore (a port
// whose mutex is held stays).
#include <fcntl.h>
#include <gtest/gtest.h>
#include <semaphore.h>
#include <sys/file.h>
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

// A lock file as a live listener holds it (an flock, for this process's life
// or until closed).
int held_lock(const fs::path& p, int how) {
  touch(p);
  const int fd = ::open(p.c_str(), O_RDONLY);
  EXPECT_EQ(::flock(fd, how | LOCK_NB), 0) << p;
  return fd;
}

void port_files(const fs::path& dir, int port) {
  touch(dir / ("fastrtps_port" + std::to_string(port)));
  touch(dir / ("sem.fastrtps_port" + std::to_string(port) + "_mutex"));
}

TEST(ShmPorts, ClosedPortsOfTheDomainGoLiveOnesAndOtherDomainsStay) {
  const fs::path dir = fs::temp_directory_path() / ("shoal-shm-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  // Domain 3: ports 8150..8399. 8150 and 8399 (the range's ends) and 8160 are
  // closed; 8161 has a live listener's _el lock, 8162 an _sl one; 8164's
  // listener was killed (its lock file is held by nobody); 8149 and 8400 are
  // domains 2 and 4's.
  for (int port : {8149, 8150, 8160, 8161, 8162, 8164, 8399, 8400}) port_files(dir, port);
  const int el = held_lock(dir / "fastrtps_port8161_el", LOCK_EX);
  const int sl = held_lock(dir / "fastrtps_port8162_sl", LOCK_SH);
  touch(dir / "fastrtps_port8164_el");
  touch(dir / "fastrtps_port8163");          // a segment whose mutex has gone
  touch(dir / "fastrtps_0123456789abcdef");  // a data segment: not a port
  EXPECT_EQ(shoal::remove_closed_shm_ports(3, dir.string()), 5u);
  EXPECT_FALSE(fs::exists(dir / "fastrtps_port8164_el"));
  for (int port : {8150, 8160, 8164, 8399}) {
    EXPECT_FALSE(fs::exists(dir / ("fastrtps_port" + std::to_string(port)))) << port;
    EXPECT_FALSE(fs::exists(dir / ("sem.fastrtps_port" + std::to_string(port) + "_mutex"))) << port;
  }
  EXPECT_FALSE(fs::exists(dir / "fastrtps_port8163"));
  for (int port : {8149, 8161, 8162, 8400}) {
    EXPECT_TRUE(fs::exists(dir / ("fastrtps_port" + std::to_string(port)))) << port;
    EXPECT_TRUE(fs::exists(dir / ("sem.fastrtps_port" + std::to_string(port) + "_mutex"))) << port;
  }
  EXPECT_TRUE(fs::exists(dir / "fastrtps_port8161_el"));
  EXPECT_TRUE(fs::exists(dir / "fastrtps_port8162_sl"));
  EXPECT_TRUE(fs::exists(dir / "fastrtps_0123456789abcdef"));
  EXPECT_EQ(shoal::remove_closed_shm_ports(3, dir.string()), 0u);
  ::close(el);
  ::close(sl);
  fs::remove_all(dir);
}

TEST(ShmPorts, DeadProcessesDataSegmentsGoLiveOnesStay) {
  const fs::path dir = fs::temp_directory_path() / ("shoal-seg-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  touch(dir / "fastrtps_00000000000000aa");  // a killed participant's: its lock held by nobody
  touch(dir / "fastrtps_00000000000000aa_el");
  touch(dir / "fastrtps_00000000000000bb");  // a live one's
  const int live = held_lock(dir / "fastrtps_00000000000000bb_el", LOCK_EX);
  touch(dir / "fastrtps_00000000000000cc");  // no lock file at all: not Fast DDS's to judge
  touch(dir / "fastrtps_port8150");          // a port: remove_closed_shm_ports's
  touch(dir / "fastrtps_port8150_el");
  EXPECT_EQ(shoal::remove_dead_shm_segments(dir.string()), 1u);
  EXPECT_FALSE(fs::exists(dir / "fastrtps_00000000000000aa"));
  EXPECT_FALSE(fs::exists(dir / "fastrtps_00000000000000aa_el"));
  for (const char* f : {"fastrtps_00000000000000bb", "fastrtps_00000000000000bb_el",
                        "fastrtps_00000000000000cc", "fastrtps_port8150", "fastrtps_port8150_el"})
    EXPECT_TRUE(fs::exists(dir / f)) << f;
  ::close(live);
  fs::remove_all(dir);
}

TEST(ShmPorts, APortWhoseMutexIsHeldStays) {
  // Domain 231 (no Shoal run uses it), a port of this process's own.
  const int domain = 231;
  const int port = 7400 + 250 * domain + 10 + static_cast<int>(::getpid() % 200);
  const std::string name = "fastrtps_port" + std::to_string(port);
  const fs::path segment = fs::path("/dev/shm") / name;
  touch(segment);
  // Value 0: held, as by a listener creating the port.
  sem_t* mutex = ::sem_open(("/" + name + "_mutex").c_str(), O_CREAT, 0644, 0);
  ASSERT_NE(mutex, SEM_FAILED);
  EXPECT_EQ(shoal::remove_closed_shm_ports(domain), 0u);
  EXPECT_TRUE(fs::exists(segment));
  ::sem_post(mutex);  // released: the port is closed now
  EXPECT_EQ(shoal::remove_closed_shm_ports(domain), 1u);
  EXPECT_FALSE(fs::exists(segment));
  EXPECT_FALSE(fs::exists(fs::path("/dev/shm") / ("sem." + name + "_mutex")));
  ::sem_close(mutex);
  ::sem_unlink(("/" + name + "_mutex").c_str());
  fs::remove(segment);
}

}  // namespace
