#include "mapped_files.h"

#include <sys/stat.h>
#include <sys/sysmacros.h>

#include <cerrno>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

namespace shoal {
namespace {

namespace fs = std::filesystem;

// A line of /proc/PID/maps: "start-end perms offset MAJOR:MINOR INODE [path]",
// device numbers in hex.
std::optional<FileId> mapped_file(const std::string& line) {
  unsigned major_no = 0, minor_no = 0;
  unsigned long inode = 0;
  if (std::sscanf(line.c_str(), "%*s %*s %*s %x:%x %lu", &major_no, &minor_no, &inode) != 3 ||
      inode == 0)
    return std::nullopt;
  return FileId{makedev(major_no, minor_no), static_cast<ino_t>(inode)};
}

// The pids holding (or waiting for) a lock on a file of device `dev`, from
// /proc/locks: "N: FLOCK ADVISORY WRITE PID MAJOR:MINOR:INODE START END", a
// waiter's line with "->" after the number. Pid 0 (a holder this PID
// namespace cannot name) comes back as 0.
std::set<pid_t> lock_holders(dev_t dev, bool& readable) {
  std::set<pid_t> out;
  std::ifstream locks("/proc/locks");
  readable = static_cast<bool>(locks);
  std::string line;
  while (std::getline(locks, line)) {
    std::istringstream f(line);
    std::string number, kind, advisory, mode, where;
    long pid = -1;
    f >> number >> kind;
    if (kind == "->") f >> kind;
    f >> advisory >> mode >> pid >> where;
    unsigned major_no = 0, minor_no = 0;
    unsigned long inode = 0;
    if (!f || std::sscanf(where.c_str(), "%x:%x:%lu", &major_no, &minor_no, &inode) != 3) continue;
    if (makedev(major_no, minor_no) == dev) out.insert(static_cast<pid_t>(pid));
  }
  return out;
}

}  // namespace

std::optional<FileId> file_id(const fs::path& file) {
  struct stat st {};
  if (::stat(file.c_str(), &st) != 0) return std::nullopt;
  return FileId{st.st_dev, st.st_ino};
}

MappedFiles MappedFiles::scan(const fs::path& dir, const std::set<FileId>& wanted) {
  MappedFiles out;
  const auto where = file_id(dir);
  bool readable = false;
  const std::set<pid_t> holders = where ? lock_holders(where->dev, readable) : std::set<pid_t>{};
  if (!where || !readable) {
    out.complete_ = false;
    return out;
  }
  for (const pid_t pid : holders) {
    if (pid <= 0) {
      out.complete_ = false;
      continue;
    }
    std::ifstream maps("/proc/" + std::to_string(pid) + "/maps");
    if (!maps) {
      // A process that has just exited is gone; one we may not look at could map anything.
      if (errno != ENOENT && errno != ESRCH) out.complete_ = false;
      continue;
    }
    std::string line;
    while (std::getline(maps, line))
      if (const auto f = mapped_file(line); f && wanted.count(*f)) out.by_file_[*f].insert(pid);
  }
  return out;
}

bool MappedFiles::mapped_by_other(const FileId& f, pid_t except) const {
  const auto it = by_file_.find(f);
  if (it == by_file_.end()) return false;
  return it->second.size() > 1 || !it->second.count(except);
}

}  // namespace shoal
