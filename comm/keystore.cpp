#include "keystore.h"

#include <algorithm>

namespace shoal::keystore {

std::string robots_identity(const std::vector<std::uint32_t>& robots) {
  std::string name = robots.size() == 1 ? "robot" : "robots";
  for (std::uint32_t id : robots) name += "-" + std::to_string(id);
  return name;
}

std::string troop_identity(std::uint32_t troop) {
  return "troop-" + std::to_string(troop);
}

bool valid_identity(const std::string& name) {
  return !name.empty() && name.size() <= 64 && std::all_of(name.begin(), name.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '-' ||
           c == '_';
  });
}

}  // namespace shoal::keystore
