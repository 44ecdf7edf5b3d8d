#include "run_id.h"

#include <unistd.h>

#include <cctype>
#include <ctime>

#include "wire_limits.h"

namespace shoal {

bool valid_run_id(const std::string& id) {
  if (id.empty() || id.size() > wire::kMaxRunId) return false;
  for (const char c : id)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '.' && c != '_' && c != '-')
      return false;
  return true;
}

std::string new_run_id() {
  return std::to_string(::getpid()) + "-" + std::to_string(std::time(nullptr));
}

}  // namespace shoal
