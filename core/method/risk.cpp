// Congestion risk between troops and the priority group (docs/method.md
// "Virtual circles and risk", "Priority"): virtual circles, their closest approach, the meeting
// angle and the priority score.
#include "method/risk.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "geometry/angle.h"

namespace shoal {
namespace {

/// Below this speed (m/s) a troop counts as not moving.
constexpr double kStillSpeed = 1e-6;

/// The positions of a troop's hull robots; the leader's when the hull is empty.
std::vector<Vec2> hull_points(const GroupInfo& g) {
  std::vector<Vec2> pts;
  pts.reserve(std::max<std::size_t>(g.hull.size(), 1));
  for (const Posture& p : g.hull) pts.push_back(p.pose.position());
  if (pts.empty()) pts.push_back(g.leader_pose.position());
  return pts;
}

/// a / b, or 0 when b is not positive (a missing or meaningless normaliser).
double ratio_or_zero(double a, double b) {
  return b > 0 ? a / b : 0.0;
}

}  // namespace

VirtualCircle virtual_circle(const GroupInfo& g, double r_g) {
  VirtualCircle c;
  c.centre = g.centroid;
  c.radius = g.hull_radius + r_g;
  c.velocity = g.leader_twist.v * g.leader_pose.heading();
  return c;
}

Approach closest_approach(const VirtualCircle& a, const VirtualCircle& b, double horizon) {
  // d(t) = d0 + t w; |d(t)|^2 is smallest at t* = -d0.w / |w|^2, clamped to
  // [0, horizon]. With no relative velocity the distance is constant: t = 0.
  const Vec2 d0 = b.centre - a.centre;
  const Vec2 w = b.velocity - a.velocity;
  const double ww = w.squaredNorm();
  const double t_end = std::max(horizon, 0.0);
  double t = 0;
  if (ww > 0) t = std::clamp(-d0.dot(w) / ww, 0.0, t_end);
  return {t, (d0 + t * w).norm()};
}

bool circles_overlap(const VirtualCircle& a, const VirtualCircle& b) {
  return (b.centre - a.centre).norm() < a.radius + b.radius;
}

bool approaching(const VirtualCircle& a, const VirtualCircle& b) {
  // d/dt |d| = d.w / |d| < 0.
  return (b.centre - a.centre).dot(b.velocity - a.velocity) < 0;
}

Approach closest_approach_with_stops(const VirtualCircle& a, double stop_a, const VirtualCircle& b,
                                     double stop_b, double horizon) {
  // Piecewise constant velocities: each centre moves until its stop time, then
  // stands. On each piece the closest approach is the clamped quadratic minimum.
  const double h = std::max(horizon, 0.0);
  double cuts[4] = {0.0, std::clamp(stop_a, 0.0, h), std::clamp(stop_b, 0.0, h), h};
  std::sort(cuts, cuts + 4);
  Approach best{0, (b.centre - a.centre).norm()};
  Vec2 pa = a.centre, pb = b.centre;
  for (int i = 0; i < 3; ++i) {
    const double t0 = cuts[i], t1 = cuts[i + 1];
    if (t1 <= t0) continue;
    const double mid = 0.5 * (t0 + t1);
    const Vec2 va = mid < stop_a ? a.velocity : Vec2::Zero();
    const Vec2 vb = mid < stop_b ? b.velocity : Vec2::Zero();
    VirtualCircle ca{pa, a.radius, va}, cb{pb, b.radius, vb};
    const Approach piece = closest_approach(ca, cb, t1 - t0);
    if (piece.distance < best.distance) best = {t0 + piece.t, piece.distance};
    pa += (t1 - t0) * va;
    pb += (t1 - t0) * vb;
  }
  return best;
}

std::pair<VirtualCircle, VirtualCircle> risk_circles(const GroupInfo& a, const GroupInfo& b,
                                                     const RiskParams& p) {
  // R_g is the margin for two troops whose motions are both uncertain; next to
  // a troop standing still (arrived, or halted), which is an obstacle of known
  // extent, both keep only half the clearance.
  const bool still = std::abs(a.leader_twist.v) < 1e-6 || std::abs(b.leader_twist.v) < 1e-6;
  const double margin = still ? p.clearance / 2 : p.r_g;
  return {virtual_circle(a, margin), virtual_circle(b, margin)};
}

bool risk_raised(const GroupInfo& a, const GroupInfo& b, const RiskParams& p) {
  const auto stop_time = [](const GroupInfo& g) {
    const double v = std::abs(g.leader_twist.v);
    return v > 1e-6 ? g.remaining_distance / v : 0.0;
  };
  const auto [ca, cb] = risk_circles(a, b, p);
  if (!approaching(ca, cb)) return false;
  if (circles_overlap(ca, cb)) return true;
  return closest_approach_with_stops(ca, stop_time(a), cb, stop_time(b), p.horizon).distance <
         ca.radius + cb.radius;
}

bool risk_cleared(const GroupInfo& a, const GroupInfo& b, const RiskParams& p) {
  const auto [ca, cb] = risk_circles(a, b, p);
  return !circles_overlap(ca, cb) && !approaching(ca, cb);
}

GroupInfo as_resumed(const GroupInfo& n) {
  GroupInfo r = n;
  const Vec2 to_target = n.target - n.centroid;
  if (n.mode == TroopMode::arrived || to_target.norm() < 1e-9) return r;
  r.leader_pose.theta = std::atan2(to_target.y(), to_target.x());
  r.leader_twist = {n.cruise_speed, 0.0};
  r.remaining_distance = to_target.norm();
  return r;
}

bool priority_has_passed(const GroupInfo& p, const GroupInfo& n, double clearance) {
  const Vec2 v = p.leader_twist.v * p.leader_pose.heading();
  const double speed = v.norm();
  if (!(speed > kStillSpeed)) return false;
  const Vec2 u = v / speed;
  double p_rear = std::numeric_limits<double>::infinity();
  for (const Vec2& q : hull_points(p)) p_rear = std::min(p_rear, u.dot(q));
  double n_front = -std::numeric_limits<double>::infinity();
  for (const Vec2& q : hull_points(n)) n_front = std::max(n_front, u.dot(q));
  return p_rear >= n_front + clearance;
}

double meeting_angle(const GroupInfo& i, const GroupInfo& j) {
  return wrap_2pi(j.leader_pose.theta - i.leader_pose.theta);
}

double priority_score(const GroupInfo& g, double v_ceiling, double e0, const PriorityWeights& w) {
  const double speed_term = ratio_or_zero(g.cruise_speed, v_ceiling);
  const double distance_term = ratio_or_zero(g.remaining_distance, g.initial_distance);
  const double energy_term =
      g.size > 0 ? ratio_or_zero(g.energy, static_cast<double>(g.size) * e0) : 0.0;
  return w.w_v * speed_term + w.w_d * distance_term + w.w_e * energy_term;
}

TroopId priority_troop(const GroupInfo& a, const GroupInfo& b, double v_ceiling, double e0,
                       const PriorityWeights& w) {
  const double fa = priority_score(a, v_ceiling, e0, w);
  const double fb = priority_score(b, v_ceiling, e0, w);
  if (fa > fb) return a.troop;
  if (fb > fa) return b.troop;
  return std::min(a.troop, b.troop);
}

}  // namespace shoal
