#include "shm_ports.h"

#include <fcntl.h>
#include <semaphore.h>
#include <sys/file.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <system_error>
#include <utility>
#include <vector>

#include "mapped_files.h"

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

/// A port that may be removed: its segment and mutex files as they were seen.
struct Candidate {
  std::string name;  ///< fastrtps_portN
  FileId segment;
  std::optional<FileId> mutex;
};

// A listener holds an flock on its port's "_el" (exclusive) or "_sl"
// (shared) file for as long as it lives: a lock file nobody holds is a
// killed listener's. Opened read-only, never created (`fastdds shm clean`
// opens it for appending, which recreates one a listener just removed).
bool lock_held(const fs::path& file) {
  const int fd = ::open(file.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return false;
  const bool held = ::flock(fd, LOCK_EX | LOCK_NB) != 0;
  ::close(fd);  // releases the lock just taken, if any
  return held;
}

bool has_live_listener(const fs::path& dir, const std::string& name) {
  return lock_held(dir / (name + "_el")) || lock_held(dir / (name + "_sl"));
}

// A participant's data segment: "fastrtps_" and 16 hex digits (no std::regex:
// GCC 12 warns inside <regex> under ASan, and CI builds with -Werror).
bool is_segment_name(const std::string& name) {
  const std::string prefix = "fastrtps_";
  if (name.size() != prefix.size() + 16 || name.compare(0, prefix.size(), prefix) != 0)
    return false;
  return std::all_of(name.begin() + static_cast<long>(prefix.size()), name.end(),
                     [](char ch) { return std::isxdigit(static_cast<unsigned char>(ch)) != 0; });
}

void remove_lock_files(const fs::path& dir, const std::string& name) {
  std::error_code ec;
  fs::remove(dir / (name + "_el"), ec);
  fs::remove(dir / (name + "_sl"), ec);
}

// In use: a live process maps the segment (a writer has it open; a listener
// too) or the mutex (it is opening or closing the port right now; this
// process's own mapping, of the mutex it holds, does not count).
bool in_use(const Candidate& c, const MappedFiles& maps) {
  return maps.mapped(c.segment) || (c.mutex && maps.mapped_by_other(*c.mutex, ::getpid()));
}

std::set<FileId> files_of(const std::vector<Candidate>& cs) {
  std::set<FileId> out;
  for (const auto& c : cs) {
    out.insert(c.segment);
    if (c.mutex) out.insert(*c.mutex);
  }
  return out;
}

}  // namespace

std::size_t remove_closed_shm_ports(int domain, const std::string& dir_name) {
  if (domain < 0) return 0;
  const fs::path dir(dir_name);
  const int first = 7400 + 250 * domain;
  std::vector<Candidate> candidates;
  for (int port = first; port < first + 250; ++port) {
    const std::string name = "fastrtps_port" + std::to_string(port);
    const auto segment = file_id(dir / name);
    if (!segment || has_live_listener(dir, name)) continue;
    candidates.push_back({name, *segment, file_id(dir / ("sem." + name + "_mutex"))});
  }
  if (candidates.empty()) return 0;
  // First without the mutexes, to leave alone the ports in use (most of them
  // while anything runs on the domain), then again holding the mutexes of the
  // rest: no process can open one of those ports until it is released.
  const MappedFiles before = MappedFiles::scan(dir, files_of(candidates));
  if (!before.complete()) return 0;
  std::vector<Candidate> unused;
  std::vector<std::unique_ptr<PortMutex>> held;
  for (const auto& c : candidates) {
    if (in_use(c, before)) continue;
    auto mutex = std::make_unique<PortMutex>(dir, c.name + "_mutex");
    if (!mutex->free()) continue;  // a listener is creating it, or someone holds it
    unused.push_back(c);
    held.push_back(std::move(mutex));
  }
  const MappedFiles now = MappedFiles::scan(dir, files_of(unused));
  if (!now.complete()) return 0;
  std::size_t removed = 0;
  for (const auto& c : unused) {
    if (in_use(c, now) || has_live_listener(dir, c.name) || file_id(dir / c.name) != c.segment)
      continue;
    std::error_code ec;
    if (!fs::remove(dir / c.name, ec)) continue;
    remove_lock_files(dir, c.name);
    if (c.mutex && file_id(dir / ("sem." + c.name + "_mutex")) == c.mutex)
      fs::remove(dir / ("sem." + c.name + "_mutex"), ec);
    ++removed;
  }
  return removed;
}

std::size_t remove_dead_shm_segments(const std::string& dir_name) {
  const fs::path dir(dir_name);
  std::vector<std::pair<std::string, FileId>> dead;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    const std::string name = e.path().filename().string();
    if (!is_segment_name(name)) continue;
    // A segment's owner holds the flock on its "_el" file for life.
    if (!fs::exists(dir / (name + "_el"), ec) || lock_held(dir / (name + "_el"))) continue;
    if (const auto id = file_id(e.path())) dead.emplace_back(name, *id);
  }
  if (dead.empty()) return 0;
  std::set<FileId> ids;
  for (const auto& d : dead) ids.insert(d.second);
  const MappedFiles maps = MappedFiles::scan(dir, ids);
  if (!maps.complete()) return 0;
  std::size_t removed = 0;
  for (const auto& [name, id] : dead) {
    // Another process may still read a dead writer's segment (its samples).
    if (maps.mapped(id) || lock_held(dir / (name + "_el")) || file_id(dir / name) != id) continue;
    if (!fs::remove(dir / name, ec)) continue;
    fs::remove(dir / (name + "_el"), ec);
    ++removed;
  }
  return removed;
}

}  // namespace shoal
