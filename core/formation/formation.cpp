#include "formation/formation.h"

#include <cmath>
#include <stdexcept>

namespace shoal {

namespace {
// Axle offset of follower i (1-based) in the leader's frame (x forward, y left):
// rank r = (i + 1) / 2, odd i on the left, even i on the right.
Vec2 axle_offset(const std::string& shape, std::size_t i, double spacing) {
  const std::size_t rank = (i + 1) / 2;  // whole ranks: 1, 1, 2, 2, ...
  const double r = static_cast<double>(rank);
  const double side = (i % 2 == 1) ? 1.0 : -1.0;
  if (shape == "wedge") return {-r * spacing, side * r * spacing};
  if (shape == "line") return {0.0, side * r * spacing};
  if (shape == "column") return {-static_cast<double>(i) * spacing, 0.0};
  throw std::invalid_argument("make_formation: unknown shape '" + shape +
                              "' (wedge, line or column; custom slots come from the scenario)");
}

Slot polar(const Vec2& v) {
  return {v.norm(), std::atan2(v.y(), v.x())};
}
}  // namespace

Formation make_formation(const std::string& shape, std::size_t n_followers, double spacing,
                         double d) {
  Formation f;
  f.shape = shape;
  f.slots.reserve(n_followers);
  if (n_followers == 0) axle_offset(shape, 1, spacing);  // still reject unknown shapes
  for (std::size_t i = 1; i <= n_followers; ++i)
    f.slots.push_back(polar(axle_offset(shape, i, spacing) + Vec2(d, 0.0)));
  return f;
}

std::vector<Vec2> formation_axles(const Formation& f, double d) {
  std::vector<Vec2> axles;
  axles.reserve(f.slots.size() + 1);
  axles.push_back(Vec2::Zero());
  for (const Slot& s : f.slots)
    axles.push_back(Vec2(s.l * std::cos(s.psi), s.l * std::sin(s.psi)) - Vec2(d, 0.0));
  return axles;
}

Slot slot_relative(const Formation& f, std::size_t leader, std::size_t follower, double d) {
  return slot_relative(formation_axles(f, d), leader, follower, d);
}

Slot slot_relative(const std::vector<Vec2>& axles, std::size_t leader, std::size_t follower,
                   double d) {
  if (leader >= axles.size() || follower >= axles.size())
    throw std::out_of_range("slot_relative: robot index outside the formation");
  return polar(axles[follower] - axles[leader] + Vec2(d, 0.0));
}

}  // namespace shoal
