// Formation geometry checks (formation_checks.h).
#include "scenario/formation_checks.h"

#include <numeric>
#include <string>
#include <utility>

namespace shoal::scenario_yaml {
namespace {

/// Pairs of robots (indices) whose axles are closer than min_gap.
std::vector<std::pair<std::size_t, std::size_t>> overlapping(const std::vector<Vec2>& axles,
                                                             double min_gap) {
  std::vector<std::pair<std::size_t, std::size_t>> out;
  for (std::size_t i = 0; i < axles.size(); ++i)
    for (std::size_t j = i + 1; j < axles.size(); ++j)
      if ((axles[i] - axles[j]).norm() < min_gap) out.emplace_back(i, j);
  return out;
}

/// Robots (indices) not linked to the leader (index 0), two robots being linked
/// when their axles are closer than link.
std::vector<std::size_t> cut_off(const std::vector<Vec2>& axles, double link) {
  std::vector<std::size_t> parent(axles.size());
  std::iota(parent.begin(), parent.end(), std::size_t{0});
  const auto find = [&](std::size_t i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  };
  for (std::size_t i = 0; i < axles.size(); ++i)
    for (std::size_t j = i + 1; j < axles.size(); ++j)
      if ((axles[i] - axles[j]).norm() < link) parent[find(i)] = find(j);
  std::vector<std::size_t> out;
  for (std::size_t i = 1; i < axles.size(); ++i)
    if (find(i) != find(0)) out.push_back(i);
  return out;
}

}  // namespace

void check_geometry(Checker& c, const Scenario& s, const TroopSpec& t, const Value& shape_at,
                    const std::vector<Value>& slots_at, const Value& slots_list) {
  const std::vector<Vec2> axles = formation_axles(t.formation, s.sbc.d);
  const auto robot = [&](std::size_t i) { return std::to_string(t.robots.at(i)); };
  const double min_gap = 2 * s.drive.body_radius + 2 * s.avoidance.d_avoid;
  const std::string rule =
      "axles must be at least 2*body_radius + 2*d_avoid = " + num(min_gap) + " m apart";
  const auto pairs = overlapping(axles, min_gap);
  if (!slots_at.empty()) {
    for (const auto& [i, j] : pairs)
      c.error(slots_at.at(j - 1), "robots " + robot(i) + " and " + robot(j) + " overlap: axles " +
                                      num((axles[i] - axles[j]).norm()) + " m apart, " + rule);
  } else if (!pairs.empty()) {
    std::vector<std::string> names;
    names.reserve(pairs.size());
    for (const auto& [i, j] : pairs)
      names.push_back("robots " + robot(i) + " and " + robot(j) + " (" +
                      num((axles[i] - axles[j]).norm()) + " m)");
    c.error(shape_at, "slots overlap: " + join(names, ", ") + "; " + rule);
  }
  const double link = 2 * s.method.r_proximity;
  const auto lost = cut_off(axles, link);
  if (!lost.empty()) {
    std::vector<std::string> names;
    names.reserve(lost.size());
    for (std::size_t i : lost) names.push_back(robot(i));
    c.error(slots_at.empty() ? shape_at : slots_list,
            "formation is not connected: robot" + std::string(lost.size() > 1 ? "s " : " ") +
                join(names, ", ") + (lost.size() > 1 ? " are" : " is") + " cut off from leader " +
                robot(0) + " (robots are linked when their axles are closer than 2*r_proximity = " +
                num(link) + " m)");
  }
}

}  // namespace shoal::scenario_yaml
