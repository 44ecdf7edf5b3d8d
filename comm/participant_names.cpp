#include "participant_names.h"

#include <algorithm>

namespace shoal {

std::string robots_label(std::vector<std::uint32_t> robots) {
  if (robots.size() == 1) return "robot " + std::to_string(robots.front());
  std::sort(robots.begin(), robots.end());
  const bool consecutive =
      !robots.empty() &&
      std::adjacent_find(robots.begin(), robots.end(), [](std::uint32_t a, std::uint32_t b) {
        return b != a + 1;
      }) == robots.end();
  if (consecutive)
    return "robots " + std::to_string(robots.front()) + "-" + std::to_string(robots.back());
  std::string label = "robots ";
  for (std::size_t i = 0; i < robots.size(); ++i)
    label += (i ? "," : "") + std::to_string(robots[i]);
  return label;
}

std::string agent_participant_name(const std::vector<std::uint32_t>& robots) {
  return "shoal-agent " + robots_label(robots);
}

std::string troop_participant_name(std::uint32_t troop) {
  return "shoal-agent troop " + std::to_string(troop);
}

}  // namespace shoal
