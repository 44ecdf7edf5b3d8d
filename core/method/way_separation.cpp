#include "method/way_separation.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace shoal {
namespace {

/// A troop's hull robots moving together: from `points` at velocity `v` until
/// `stop` s, then standing.
struct Carried {
  std::vector<Vec2> points;
  Vec2 v = Vec2::Zero();
  double stop = 0;
};

std::vector<Vec2> hull_of(const GroupInfo& g) {
  std::vector<Vec2> pts;
  for (const Posture& h : g.hull) pts.push_back(h.pose.position());
  if (pts.empty()) pts.push_back(g.leader_pose.position());
  return pts;
}

/// Along a straight line at `speed` toward `to` from the leader's position.
Carried toward(const GroupInfo& g, const Vec2& to, double speed) {
  Carried c{hull_of(g), Vec2::Zero(), 0};
  const Vec2 way = to - g.leader_pose.position();
  if (way.norm() < 1e-9 || !(speed > 0)) return c;
  c.v = speed * way.normalized();
  c.stop = way.norm() / speed;
  return c;
}

/// The smallest |d + w t| over t in [0, span].
double closest(const Vec2& d, const Vec2& w, double span) {
  const double ww = w.squaredNorm();
  const double t = ww > 0 ? std::clamp(-d.dot(w) / ww, 0.0, span) : 0.0;
  return (d + t * w).norm();
}

}  // namespace

double predicted_separation(const GroupInfo& n, const GroupInfo& p, double horizon) {
  const Carried a = toward(n, n.target, n.cruise_speed);
  const double p_speed = std::max(std::abs(p.leader_twist.v), p.cruise_speed);
  const Vec2 p_heading = p.leader_pose.heading() * (p.leader_twist.v < 0 ? -1.0 : 1.0);
  // P stops at its target's station along its heading.
  Carried b{hull_of(p), p_speed * p_heading, 0};
  const double p_left = p_heading.dot(p.target - p.leader_pose.position());
  b.stop = p.mode == TroopMode::arrived || !(p_speed > 0) ? 0.0 : std::max(0.0, p_left) / p_speed;
  if (b.stop == 0) b.v = Vec2::Zero();
  // Piecewise constant velocities between the times either troop stops.
  std::vector<double> times = {0.0, std::min(a.stop, horizon), std::min(b.stop, horizon), horizon};
  std::sort(times.begin(), times.end());
  double best = std::numeric_limits<double>::infinity();
  for (const Vec2& qa : a.points)
    for (const Vec2& qb : b.points)
      for (std::size_t i = 0; i + 1 < times.size(); ++i) {
        const double t0 = times[i], t1 = times[i + 1];
        const auto at = [](const Carried& c, const Vec2& q, double t) {
          return Vec2(q + std::min(t, c.stop) * c.v);
        };
        const Vec2 d = at(a, qa, t0) - at(b, qb, t0);
        const Vec2 w = (t0 < a.stop ? a.v : Vec2::Zero()) - (t0 < b.stop ? b.v : Vec2::Zero());
        best = std::min(best, closest(d, w, t1 - t0));
      }
  return best;
}

bool ways_part(const GroupInfo& n, const GroupInfo& p, double clearance) {
  const double keep = clearance + kWaysMargin;
  if ((n.target - p.target).norm() < n.hull_radius + p.hull_radius + keep) return false;
  return predicted_separation(n, p, kWaysHorizon) >= keep;
}

}  // namespace shoal
