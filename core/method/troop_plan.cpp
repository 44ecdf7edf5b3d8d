#include "method/troop_plan.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "control/clearance.h"
#include "control/drive.h"
#include "control/flocking.h"
#include "geometry/angle.h"
#include "method/bypass_lane.h"
#include "method/lobe_succession.h"
#include "method/lorenz.h"
#include "method/way_separation.h"

namespace shoal {

namespace {

const RobotState& live_leader(const std::vector<RobotState>& troop) {
  for (const RobotState& st : troop)
    if (!st.lost) return st;
  return troop.front();
}

}  // namespace

RiskParams risk_params(const Scenario& s) {
  RiskParams r;
  r.clearance = clearance(s.drive.body_radius);
  return r;
}

Corridor corridor_of(const GroupInfo& p, double body_radius) {
  Corridor c;
  c.centre = p.centroid;
  c.speed = std::abs(p.leader_twist.v);
  const double th = p.leader_pose.theta + (p.leader_twist.v < 0 ? kPi : 0.0);
  c.dir = {std::cos(th), std::sin(th)};
  const Vec2 n(-c.dir.y(), c.dir.x());
  double front = -std::numeric_limits<double>::infinity(), rear = -front, half = 0;
  auto take = [&](const Vec2& q) {
    const Vec2 rel = q - c.centre;
    front = std::max(front, c.dir.dot(rel));
    rear = std::min(rear, c.dir.dot(rel));
    half = std::max(half, std::abs(n.dot(rel)));
  };
  for (const auto& h : p.hull) take(h.pose.position());
  if (p.hull.empty()) take(p.leader_pose.position());
  c.half_width = half + body_radius;
  c.front = c.dir.dot(c.centre) + front + body_radius;
  c.rear = c.dir.dot(c.centre) + rear - body_radius;
  return c;
}

double synchronised_speed(double remaining_arc, double ceiling, const Corridor& c,
                          const Vec2& apogee, double floor) {
  const double gap = c.dir.dot(apogee) - c.front;
  if (c.speed < 1e-6 || gap <= 0) return ceiling;
  const double time_left = gap / c.speed;
  return std::clamp(remaining_arc / time_left, std::min(floor, ceiling), ceiling);
}

BypassCandidate plan_troop_bypass(const Scenario& s, const TroopSpec& t,
                                  const std::vector<RobotState>& troop, const GroupInfo& p,
                                  double alpha, const BypassSettings& settings) {
  BypassCandidate out;
  const double r = s.drive.body_radius;
  const Corridor c = corridor_against(s, p);
  // f runs along P's line, the way N heads: sign(v_N . v_P) v_P; N heads as
  // its leader, the first robot not lost.
  const double n_heading = live_leader(troop).pose.theta;
  const Vec2 vn(std::cos(n_heading), std::sin(n_heading));
  out.forward = vn.dot(c.dir) >= 0 ? c.dir : Vec2(-c.dir);
  const Vec2 n(-out.forward.y(), out.forward.x());
  out.sigma = sigma_of_alpha(alpha);

  // Sides are fixed from positions now; within 1 mm of the centre line counts as left.
  std::vector<std::size_t> side_of[2];  // [0] left, [1] right
  for (std::size_t i = 0; i < troop.size(); ++i) {
    if (troop[i].lost) continue;
    const double lateral = n.dot(troop[i].pose.position() - c.centre);
    side_of[lateral >= -0.001 ? 0 : 1].push_back(i);
  }
  const bool one_lobe = side_of[0].empty() || side_of[1].empty();
  out.maneuver = one_lobe ? Maneuver::one_lobe : Maneuver::split;
  const double theta_f = std::atan2(out.forward.y(), out.forward.x());
  const double clearance = shoal::clearance(r) + s.sbc.d;
  out.time_left = std::numeric_limits<double>::infinity();
  for (int side_index = 0; side_index < 2; ++side_index) {
    const auto& members = side_of[side_index];
    if (members.empty()) continue;
    // The sub-leader: the front-most robot of that side along f (lower id on a tie).
    std::size_t lead = members.front();
    for (std::size_t i : members) {
      const double a = out.forward.dot(troop[i].pose.position());
      const double b = out.forward.dot(troop[lead].pose.position());
      if (a > b || (a == b && troop[i].id < troop[lead].id)) lead = i;
    }
    BypassRequest req;
    req.origin = troop[lead].pose.position();
    req.forward = out.forward;
    req.side = side_index == 0 ? +1 : -1;
    req.sigma = out.sigma;
    req.corridor_point = c.centre;
    req.corridor_half_width = c.half_width;
    req.clearance = clearance;
    req.kappa_max = 0.8 / s.drive.half_axle;
    for (std::size_t i : members)
      if (i != lead) req.subgroup_offsets.push_back(troop[i].pose.position() - req.origin);
    const Bypass b = plan_bypass(req);
    out.feasible = out.feasible && b.feasible && b.points.size() >= 2;
    SubLeaderPlan sp;
    sp.robot = troop[lead].id;
    sp.side = req.side;
    sp.origin = req.origin;
    sp.k = b.k;
    sp.i_start = static_cast<std::uint32_t>(b.i_start);
    sp.i_end = static_cast<std::uint32_t>(b.i_end);
    sp.apogee = b.apogee;
    const double length = b.points.size() >= 2 ? b.length() : 0.0;
    // Never slower than its bypass speed (method/bypass_lane.h): early, it
    // drives on along its lane.
    const double ceiling =
        b.points.size() >= 2 ? lobe_speed_ceiling(b.path(), 0, s.drive) : t.cruise_speed;
    const double floor = bypass_speed(t.cruise_speed, c.speed * c.dir, out.forward, s.drive);
    sp.speed = synchronised_speed(length, ceiling, c, b.apogee, floor);
    out.subleaders.push_back(sp);
    if (b.points.size() >= 2)
      out.time_needed =
          std::max(out.time_needed, lobe_drive_time(b.path(), t.cruise_speed, s.drive));
    const double gap = c.dir.dot(b.apogee) - c.front;
    out.time_left = std::min(
        out.time_left, c.speed > 1e-6 ? gap / c.speed : std::numeric_limits<double>::infinity());
    for (std::size_t i : members) {
      Assignment a;
      a.robot = troop[i].id;
      if (i == lead) {
        a.role = Role::bypass;
      } else {
        a.role = Role::flock;
        a.ref = troop[lead].id;
        const Slot frozen = flock_slot_now(troop[lead].pose, troop[i].pose, theta_f, s.sbc.d);
        a.l_d = frozen.l;
        a.psi_d = frozen.psi;
      }
      a.set = static_cast<std::uint32_t>(side_index);
      out.assignments.push_back(a);
    }
  }
  std::sort(out.assignments.begin(), out.assignments.end(),
            [](const Assignment& a, const Assignment& b) { return a.robot < b.robot; });
  // A priority troop that has arrived is not coming: nothing to
  // time the split against, and waiting would only let N run into it.
  out.start_now =
      p.mode == TroopMode::arrived || out.time_left <= out.time_needed + settings.margin;
  return out;
}

double yield_speed_cap(const Scenario& s, const TroopSpec& t, const std::vector<RobotState>& troop,
                       const GroupInfo& p, double clearance) {
  const Corridor c = corridor_of(p, s.drive.body_radius);
  const Vec2 n(-c.dir.y(), c.dir.x());
  const double heading = live_leader(troop).pose.theta;
  const Vec2 u(std::cos(heading), std::sin(heading));
  const double closing = n.dot(u);  // lateral rate per metre travelled
  // Which side of the centre line the troop is on (its centroid).
  Vec2 centroid = Vec2::Zero();
  std::size_t live = 0;
  for (const auto& st : troop)
    if (!st.lost) centroid += st.pose.position(), ++live;
  if (live == 0) return 0;
  centroid /= static_cast<double>(live);
  const double side = n.dot(centroid - c.centre) >= 0 ? 1.0 : -1.0;
  if (side * closing >= -1e-6) return -1;  // moving along or away from the corridor
  double gap = std::numeric_limits<double>::infinity();
  for (const auto& st : troop) {
    if (st.lost) continue;
    const double lateral = side * n.dot(st.pose.position() - c.centre);
    gap = std::min(gap, lateral - (c.half_width + s.drive.body_radius + clearance));
  }
  if (gap <= 0) return -1;  // already in the corridor's edge: go through, do not stop in it
  const double distance = gap / std::abs(closing);
  return std::min(t.cruise_speed, s.method.final_gain * distance);
}

CorridorApproach approach_to_corridor(const GroupInfo& n, const GroupInfo& p, double body_radius,
                                      double clearance) {
  const Corridor c = corridor_of(p, body_radius);
  const Vec2 normal(-c.dir.y(), c.dir.x());
  const double th = n.leader_pose.theta + (n.leader_twist.v < 0 ? kPi : 0.0);
  const double lateral_rate = normal.dot(Vec2(std::cos(th), std::sin(th)));
  const double side = normal.dot(n.centroid - c.centre) >= 0 ? 1.0 : -1.0;
  CorridorApproach a;
  a.closing = side * lateral_rate < -1e-6;
  a.gap = std::numeric_limits<double>::infinity();
  auto take = [&](const Vec2& q) {
    a.gap =
        std::min(a.gap, side * normal.dot(q - c.centre) - (c.half_width + body_radius + clearance));
  };
  for (const auto& h : n.hull) take(h.pose.position());
  if (n.hull.empty()) take(n.leader_pose.position());
  return a;
}

bool can_stop_short(const GroupInfo& n, const GroupInfo& p, double body_radius, double clearance) {
  const CorridorApproach a = approach_to_corridor(n, p, body_radius, clearance);
  return !a.closing || a.gap > 0;
}

namespace {
/// The rearmost axle of n's hull along unit direction `dir`.
double rear_along(const GroupInfo& n, const Vec2& dir) {
  if (n.hull.empty()) return dir.dot(n.leader_pose.position());
  double rear = std::numeric_limits<double>::infinity();
  for (const auto& h : n.hull) rear = std::min(rear, dir.dot(h.pose.position()));
  return rear;
}
}  // namespace

bool can_clear_ahead(const GroupInfo& n, const GroupInfo& p, double alpha, const DriveLimits& drive,
                     double clearance) {
  const double r = drive.body_radius;
  const CorridorApproach a = approach_to_corridor(n, p, r, clearance);
  if (a.gap > 0) return true;  // clear of the corridor already
  const Corridor c = corridor_of(p, r);
  const double gap = rear_along(n, c.dir) - r - c.front;
  const double n_along = n.leader_twist.v * c.dir.dot(n.leader_pose.heading());
  const double closing = c.speed - n_along;
  if (closing <= 1e-9) return true;  // p never reaches n
  if (gap <= 0) return false;
  // The lobe's mean heading off f, from its apogee (Lorenz x lateral, y forward).
  const auto lobe = lorenz_to_first_apogee(sigma_of_alpha(alpha));
  const Vec2 apex = lobe.back() - lobe.front();
  const double lateral_share = std::abs(apex.x()) / std::max(apex.norm(), 1e-12);
  const double lateral_speed = speed_ceiling(0, drive) * lateral_share;
  // How far it has to go sideways: robots on both sides of P's line split,
  // each half to its own side; all on one side, the whole hull moves across.
  const Vec2 normal(-c.dir.y(), c.dir.x());
  const double need = c.half_width + r + clearance;
  std::vector<double> lateral;
  for (const auto& h : n.hull) lateral.push_back(normal.dot(h.pose.position() - c.centre));
  if (n.hull.empty()) lateral.push_back(normal.dot(n.leader_pose.position() - c.centre));
  const bool left = std::all_of(lateral.begin(), lateral.end(), [](double l) { return l >= 0; });
  const bool right = std::all_of(lateral.begin(), lateral.end(), [](double l) { return l < 0; });
  double escape = 0;
  for (double l : lateral) escape = std::max(escape, need - (left ? l : right ? -l : std::abs(l)));
  // Sideways at the lobe's mean slope, it must be out before P's front arrives.
  return escape / lateral_speed <= gap / closing;
}

namespace {
// n's hull robots carried rigidly along `way` (a rigid formation moves by its
// leader's way), each kept `clearance` from every centre of `ps`.
bool hull_along_clear_of(const GroupInfo& n, const std::vector<Vec2>& way,
                         const std::vector<Vec2>& ps, double clearance) {
  const Vec2 lead = n.leader_pose.position();
  std::vector<Vec2> offsets;
  for (const auto& h : n.hull) offsets.push_back(h.pose.position() - lead);
  if (offsets.empty()) offsets.push_back(Vec2::Zero());
  for (std::size_t i = 0; i + 1 < way.size(); ++i) {
    const Vec2 move = way[i + 1] - way[i];
    const double len2 = move.squaredNorm();
    for (const Vec2& off : offsets)
      for (const Vec2& q : ps) {
        const Vec2 a = way[i] + off;
        const double t = len2 > 0 ? std::clamp((q - a).dot(move) / len2, 0.0, 1.0) : 0.0;
        if ((a + t * move - q).norm() < clearance) return false;
      }
  }
  return true;
}

// n's hull robots, translated straight to n's target.
bool hull_way_clear_of(const GroupInfo& n, const std::vector<Vec2>& ps, double clearance) {
  return hull_along_clear_of(n, {n.leader_pose.position(), n.target}, ps, clearance);
}

// Where p's robots stand, as GroupInfo tells: its hull, else its leader.
std::vector<Vec2> hull_centres(const GroupInfo& p) {
  std::vector<Vec2> ps;
  for (const auto& h : p.hull) ps.push_back(h.pose.position());
  if (ps.empty()) ps.push_back(p.leader_pose.position());
  return ps;
}
}  // namespace

bool path_clear_of(const GroupInfo& n, const GroupInfo& p, double clearance) {
  return hull_way_clear_of(n, hull_centres(p), clearance);
}

bool way_past_parked_clear(const GroupInfo& n, const GroupInfo& p, double body_radius) {
  return path_clear_of(n, p, 2 * body_radius + 0.02);
}

bool way_along_clear_of(const GroupInfo& n, const GroupInfo& p, double keep,
                        const std::vector<Vec2>& way) {
  return hull_along_clear_of(n, way, hull_centres(p), keep);
}

bool way_past_wreck_clear(const GroupInfo& n, const Vec2& q, double keep) {
  return hull_way_clear_of(n, {q}, keep);
}

std::vector<Vec2> parked_outline(const GroupInfo& p, double step) {
  std::vector<Vec2> out;
  const std::size_t n = p.hull.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 a = p.hull[i].pose.position();
    out.push_back(a);
    if (n < 2 || !(step > 0) || (n == 2 && i == 1)) continue;  // two robots: one edge
    const Vec2 b = p.hull[(i + 1) % n].pose.position();
    const int pieces = static_cast<int>(std::ceil((b - a).norm() / step));
    for (int k = 1; k < pieces; ++k) out.push_back(a + (b - a) * (double(k) / pieces));
  }
  return out;
}

bool way_crosses_corridor(const Vec2& a, const Vec2& b, const Corridor& c, double keep) {
  const Vec2 n(-c.dir.y(), c.dir.x());
  const int pieces = std::max(1, static_cast<int>(std::ceil((b - a).norm() / 0.01)));
  for (int k = 0; k <= pieces; ++k) {
    const Vec2 q = a + (b - a) * (double(k) / pieces);
    if (std::abs(n.dot(q - c.centre)) < c.half_width + keep && c.dir.dot(q) > c.rear - keep)
      return true;
  }
  return false;
}

bool heads_for_target(const GroupInfo& n) {
  const Vec2 to = n.target - n.leader_pose.position();
  if (!in_formation(n.mode) || to.norm() < kHeadsForTargetNear) return true;
  return std::abs(wrap_pi(std::atan2(to.y(), to.x()) - n.leader_pose.theta)) < kHeadsForTargetAngle;
}

bool must_park_among(const GroupInfo& n, const GroupInfo& p, double clearance, double body_radius) {
  return parks_among(n, p, clearance) && !way_past_parked_clear(n, p, body_radius);
}

bool parks_among(const GroupInfo& n, const GroupInfo& p, double clearance) {
  if (p.mode != TroopMode::arrived || n.mode == TroopMode::arrived) return false;
  return (n.target - p.centroid).norm() < n.hull_radius + p.hull_radius + clearance;
}

bool parking_pair(const GroupInfo& a, const GroupInfo& b, double clearance) {
  return parks_among(a, b, clearance) || parks_among(b, a, clearance);
}

bool decision_cleared(const GroupInfo& p, const GroupInfo& n, bool follows, const RiskParams& rp,
                      double body_radius, bool parks) {
  // The method, going round one, holds the decision until the way on is clear
  // and the troop heads along it: the risk test sees the circles part while
  // it is still turning, and a troop that plans round it next takes its
  // heading for its way. (The baselines clear as below.)
  if (p.mode == TroopMode::arrived && parks)
    return parks_among(n, p, rp.clearance) ||
           (way_past_parked_clear(n, p, body_radius) && heads_for_target(n));
  if (!follows && priority_has_passed(p, n, rp.clearance)) return true;
  // Released as the ways part (method/way_separation.h): a troop in
  // formation that keeps clear of P all the way on need not wait for P to pass.
  if (in_formation(n.mode) && p.mode != TroopMode::arrived && ways_part(n, p, rp.clearance))
    return true;
  // "No risk now" alone would clear a troop halted for P only because it
  // stands still: moving on, it raises the same risk again.
  // (risk_cleared implies no risk as N moves now: a raised risk needs approaching circles.)
  if (risk_cleared(p, n, rp) && !risk_raised(p, as_resumed(n), rp)) return true;
  return p.mode == TroopMode::arrived && way_past_parked_clear(n, p, body_radius);
}

Resolution resolution_of(const GroupInfo& p, const GroupInfo& n, double alpha, double body_radius,
                         double clearance) {
  // An arrived troop never moves on: waiting for it, or behind it, is for ever.
  if (p.mode == TroopMode::arrived) return Resolution::bypass;
  switch (sector_of(alpha)) {
    case Sector::crossing:
      return Resolution::yield;
    case Sector::frontal:
      return Resolution::bypass;
    case Sector::same_direction:
      break;
  }
  const CorridorApproach a = approach_to_corridor(n, p, body_radius, clearance);
  if (a.closing && a.gap > 0) return Resolution::yield;
  const Corridor c = corridor_of(p, body_radius);
  return c.dir.dot(n.centroid - p.centroid) < 0 ? Resolution::follow : Resolution::bypass;
}

double follow_speed_cap(const Scenario& s, const TroopSpec& t, const GroupInfo& self,
                        const GroupInfo& p, const RiskParams& rp) {
  const auto [cp, cs] = risk_circles(p, self, rp);
  const double needed = cp.radius + cs.radius;
  const double gap = (p.centroid - self.centroid).norm();
  const double v_p = std::abs(p.leader_twist.v);
  return std::clamp(v_p + s.method.final_gain * (gap - needed), 0.0, t.cruise_speed);
}

}  // namespace shoal
