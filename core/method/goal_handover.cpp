#include "method/goal_handover.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <numbers>
#include <stdexcept>

namespace shoal {
namespace {

// m beyond `keep`: a displaced goal lies clear of the wreck, not on the
// boundary every planner tests with `<`.
constexpr double kClear = 0.01;
// Where a displaced goal may go: on circles about the wrecks near it, every
// kStep round, and a few larger circles when those are all taken.
constexpr double kStep = std::numbers::pi / 36;
constexpr int kWider = 4;
constexpr double kWiderBy = 0.05;

bool blocked(const Vec2& g, const std::vector<Vec2>& wrecks, double keep) {
  return std::any_of(wrecks.begin(), wrecks.end(),
                     [&](const Vec2& w) { return (w - g).norm() < keep; });
}

// The nearest point to `g.position()` at `keep` + kClear from every wreck and
// `apart` from each of `others`; `g` itself when there is none in reach.
Pose2 displaced(const Pose2& g, const std::vector<Vec2>& wrecks, const std::vector<Vec2>& others,
                double keep, double apart) {
  const Vec2 at = g.position();
  const double clear = keep + kClear;
  const auto fits = [&](const Vec2& p) {
    for (const Vec2& w : wrecks)
      if ((w - p).norm() < clear - 1e-9) return false;
    for (const Vec2& q : others)
      if ((q - p).norm() < apart) return false;
    return true;
  };
  std::vector<Vec2> candidates;
  for (int m = 0; m <= kWider; ++m) {
    const double r = clear + m * kWiderBy;
    for (const Vec2& w : wrecks) {
      const Vec2 off = at - w;
      if (off.norm() >= r + clear) continue;  // too far to matter at this radius
      // From the side the goal lies on; a goal right on the wreck backs off
      // along its own heading, the side its robot comes from.
      const double a0 =
          off.norm() > 1e-9 ? std::atan2(off.y(), off.x()) : g.theta + std::numbers::pi;
      for (int j = 0; j <= 36; ++j)
        for (const int s : {1, -1}) {
          if (j == 0 && s < 0) continue;
          const double a = a0 + s * j * kStep;
          candidates.push_back(w + r * Vec2(std::cos(a), std::sin(a)));
        }
    }
    const Vec2* best = nullptr;
    for (const Vec2& p : candidates)
      if (fits(p) && (!best || (p - at).norm() < (*best - at).norm() - 1e-12)) best = &p;
    if (best) return {best->x(), best->y(), g.theta};
    candidates.clear();
  }
  return g;
}

}  // namespace

double wreck_keep(const DriveLimits& d) {
  return 2 * d.body_radius + 2 * d.half_axle + 0.02;
}

double goal_apart(const DriveLimits& d) {
  return 2 * d.body_radius + 0.02;
}

std::vector<Pose2> goals_given_wrecks(const std::vector<Pose2>& own, const std::vector<bool>& lost,
                                      const std::vector<Vec2>& wrecks, double keep, double apart) {
  const std::size_t n = own.size();
  if (lost.size() != n) throw std::invalid_argument("goals_given_wrecks: one loss per goal");
  std::vector<Pose2> out = own;
  const auto at = [&](std::size_t i) { return out[i].position(); };
  std::vector<std::size_t> vacant;
  for (std::size_t i = 0; i < n; ++i)
    if (lost[i] && !blocked(own[i].position(), wrecks, keep)) vacant.push_back(i);
  for (std::size_t i = 0; i < n && !vacant.empty(); ++i) {
    if (lost[i] || !blocked(own[i].position(), wrecks, keep)) continue;
    std::size_t best = 0;
    for (std::size_t v = 1; v < vacant.size(); ++v)
      if ((own[vacant[v]].position() - own[i].position()).norm() <
          (own[vacant[best]].position() - own[i].position()).norm())
        best = v;
    out[i] = own[vacant[best]];
    vacant.erase(vacant.begin() + static_cast<std::ptrdiff_t>(best));
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (lost[i] || !blocked(at(i), wrecks, keep)) continue;
    std::vector<Vec2> others;
    for (std::size_t j = 0; j < n; ++j)
      if (j != i && !lost[j]) others.push_back(at(j));
    out[i] = displaced(out[i], wrecks, others, keep, apart);
  }
  return out;
}

std::vector<Pose2> goals_given_wrecks(const std::vector<Pose2>& own,
                                      const std::vector<RobotState>& troop,
                                      const std::vector<Vec2>& wrecks, const DriveLimits& d) {
  std::vector<bool> lost;
  lost.reserve(troop.size());
  for (const RobotState& s : troop) lost.push_back(s.lost);
  return goals_given_wrecks(own, lost, wrecks, wreck_keep(d), goal_apart(d));
}

}  // namespace shoal
