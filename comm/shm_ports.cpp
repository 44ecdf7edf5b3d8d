#include "shm_ports.h"

#include <filesystem>
#include <system_error>

namespace shoal {

std::size_t remove_closed_shm_ports(int domain, const std::string& dir) {
  namespace fs = std::filesystem;
  if (domain < 0) return 0;
  const int first = 7400 + 250 * domain;
  std::size_t removed = 0;
  for (int port = first; port < first + 250; ++port) {
    const fs::path base = fs::path(dir) / ("fastrtps_port" + std::to_string(port));
    std::error_code ec;
    if (!fs::exists(base, ec)) continue;
    const fs::path el = base.string() + "_el", sl = base.string() + "_sl";
    if (fs::exists(el, ec) || fs::exists(sl, ec)) continue;  // a listener may hold it
    fs::remove(base, ec);
    fs::remove(fs::path(dir) / ("sem.fastrtps_port" + std::to_string(port) + "_mutex"), ec);
    ++removed;
  }
  return removed;
}

}  // namespace shoal
