#include "method/lobe_yield.h"

#include <algorithm>
#include <cmath>

#include "geometry/polyline.h"

namespace shoal {
namespace {

// m beyond two bodies: the margin a run's success asks between troops.
constexpr double kLobeMargin = 0.02;
// m: a spot this close to the path's end is the apogee itself.
constexpr double kAtEnd = 1e-3;

Vec2 end_direction(const Bypass& b) {
  const auto& q = b.points;
  if (q.size() < 2) return Vec2::Zero();
  const Vec2 d = q.back() - q[q.size() - 2];
  return d.norm() > 0 ? Vec2(d.normalized()) : Vec2::Zero();
}

}  // namespace

bool lobe_holds_up(const GroupInfo& p, const std::vector<Pose2>& lobe, const DriveLimits& d) {
  std::vector<Pose2> theirs;
  for (const Posture& h : p.hull) theirs.push_back(h.pose);
  if (theirs.empty()) theirs.push_back(p.leader_pose);
  const double ahead = kLobeLookahead * d.v_max;
  const double keep = 2 * d.body_radius + kLobeMargin;
  for (const Pose2& q : theirs) {
    const Vec2 from = q.position();
    const Vec2 to = from + ahead * Vec2(std::cos(q.theta), std::sin(q.theta));
    for (const Pose2& mine : lobe)
      if (distance_to_segment(mine.position(), from, to) < keep) return true;
  }
  return false;
}

bool lobe_in_corridor(const GroupInfo& p, const Corridor& c, const std::vector<Pose2>& lobe,
                      const DriveLimits& d) {
  std::vector<Vec2> theirs;
  for (const Posture& h : p.hull) theirs.push_back(h.pose.position());
  if (theirs.empty()) theirs.push_back(p.leader_pose.position());
  const double ahead = 2 * kLobeLookahead * d.v_max;
  const double keep = 2 * d.body_radius + kLobeMargin;
  for (const Vec2& from : theirs)
    for (const Pose2& mine : lobe)
      if (distance_to_segment(mine.position(), from, from + ahead * c.dir) < keep) return true;
  return false;
}

Vec2 pushed_on(const Bypass& b, const Vec2& spot, double step, double max_push) {
  if (b.points.empty()) return spot;
  const Vec2 end = b.points.back();
  const Vec2 dir = end_direction(b);
  const double done = std::max(0.0, dir.dot(spot - end));
  return end + std::min(done + step, max_push) * dir;
}

Polyline lobe_way(const Bypass& b, const Vec2& spot) {
  std::vector<Vec2> q = b.points;
  if (!q.empty() && (spot - q.back()).norm() > kAtEnd) q.push_back(spot);
  return Polyline(std::move(q));
}

}  // namespace shoal
