#include "shm_ports.h"

#include <fcntl.h>
#include <semaphore.h>

#include <filesystem>
#include <system_error>

namespace shoal {
namespace {

namespace fs = std::filesystem;

/// The port's mutex (a POSIX named semaphore, sem.NAME in /dev/shm), taken
/// without waiting; released and closed on destruction. Not held when the
/// mutex is missing (nothing to wait for) or busy.
class PortMutex {
 public:
  PortMutex(const fs::path& dir, const std::string& name) : file_(dir / ("sem." + name)) {
    std::error_code ec;
    if (!fs::exists(file_, ec)) {
      free_ = true;
      return;
    }
    // Only /dev/shm holds named semaphores: elsewhere (tests) the file stands for one.
    if (dir != "/dev/shm") {
      free_ = true;
      return;
    }
    sem_ = ::sem_open(("/" + name).c_str(), 0);
    if (sem_ == SEM_FAILED) {
      sem_ = nullptr;
      return;
    }
    free_ = held_ = ::sem_trywait(sem_) == 0;
  }
  ~PortMutex() {
    if (!sem_) return;
    if (held_) ::sem_post(sem_);
    ::sem_close(sem_);
  }
  PortMutex(const PortMutex&) = delete;
  PortMutex& operator=(const PortMutex&) = delete;

  bool free() const { return free_; }
  const fs::path& file() const { return file_; }

 private:
  fs::path file_;
  sem_t* sem_ = nullptr;
  bool free_ = false, held_ = false;
};

}  // namespace

std::size_t remove_closed_shm_ports(int domain, const std::string& dir_name) {
  if (domain < 0) return 0;
  const fs::path dir(dir_name);
  const int first = 7400 + 250 * domain;
  std::size_t removed = 0;
  for (int port = first; port < first + 250; ++port) {
    const std::string name = "fastrtps_port" + std::to_string(port);
    const fs::path segment = dir / name;
    std::error_code ec;
    if (!fs::exists(segment, ec)) continue;
    const PortMutex mutex(dir, name + "_mutex");
    if (!mutex.free()) continue;  // a listener is creating it, or someone holds it
    if (fs::exists(dir / (name + "_el"), ec) || fs::exists(dir / (name + "_sl"), ec)) continue;
    if (!fs::remove(segment, ec)) continue;
    fs::remove(mutex.file(), ec);
    ++removed;
  }
  return removed;
}

}  // namespace shoal
