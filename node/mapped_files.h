#pragma once
// Which files live Fast DDS processes have mapped. A process that writes to a
// shared-memory port maps the port's segment and takes no lock file (only a
// listener does): its mapping, in /proc/PID/maps, is the one sign that the
// port is still in use. Only the processes that hold a flock on a file of the
// shared-memory directory are read: every live Fast DDS participant with the
// shared-memory transport holds some (its own ports' and segment's lock
// files), and /proc/locks, which lists them, is readable by anyone, where
// another user's maps are not.
#include <sys/types.h>

#include <compare>
#include <filesystem>
#include <map>
#include <optional>
#include <set>

namespace shoal {

/// A file as the kernel knows it: a name can be unlinked and made again, an
/// inode cannot.
struct FileId {
  dev_t dev = 0;
  ino_t ino = 0;
  auto operator<=>(const FileId&) const = default;
};

/// The file's id, or none when it does not exist.
std::optional<FileId> file_id(const std::filesystem::path& file);

/// The mappings of the files of interest by the processes that hold a lock
/// in a directory, read once.
class MappedFiles {
 public:
  /// Reads /proc/locks for the processes holding a lock on a file of `dir`'s
  /// file system, then their /proc/PID/maps, keeping only the files in `wanted`.
  static MappedFiles scan(const std::filesystem::path& dir, const std::set<FileId>& wanted);

  /// False when a lock holder's maps could not be read (another user's,
  /// without the privilege to see them, or one in another PID namespace):
  /// then nothing is proven unmapped.
  bool complete() const { return complete_; }
  /// True when a process other than `except` maps the file.
  bool mapped_by_other(const FileId& f, pid_t except) const;
  /// True when any process maps the file.
  bool mapped(const FileId& f) const { return by_file_.count(f) > 0; }

 private:
  std::map<FileId, std::set<pid_t>> by_file_;
  bool complete_ = true;
};

}  // namespace shoal
