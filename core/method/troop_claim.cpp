#include "method/troop_claim.h"

#include <algorithm>
#include <cmath>

#include "geometry/polyline.h"
#include "method/bypass_lane.h"
#include "method/lorenz.h"
#include "method/motion.h"
#include "method/troop_plan.h"

namespace shoal {
namespace {

constexpr std::size_t kLobeCorners = 48;

// Where the lead stands after `s` metres along `way` (its end once past it).
Vec2 point_along(const std::vector<Vec2>& way, double s) {
  for (std::size_t i = 0; i + 1 < way.size(); ++i) {
    const double len = (way[i + 1] - way[i]).norm();
    if (s <= len && len > 0) return way[i] + (way[i + 1] - way[i]) * (s / len);
    s -= len;
  }
  return way.back();
}

// The lead's positions from arc length a to b along the way: both ends and
// every corner between (a convex hull of the part's sweep needs no more).
std::vector<Vec2> way_between(const std::vector<Vec2>& way, double a, double b) {
  std::vector<Vec2> out{point_along(way, a)};
  double s = 0;
  for (std::size_t i = 0; i + 1 < way.size(); ++i) {
    s += (way[i + 1] - way[i]).norm();
    if (s > a && s < b) out.push_back(way[i + 1]);
  }
  out.push_back(point_along(way, b));
  return out;
}

std::vector<Vec2> swept(const std::vector<Vec2>& centres, const Vec2& lead,
                        const std::vector<Vec2>& leads) {
  std::vector<Vec2> pts;
  pts.reserve(centres.size() * leads.size());
  for (const Vec2& l : leads)
    for (const Vec2& c : centres) pts.push_back(c - lead + l);
  return pts;
}

}  // namespace

ClaimParams claim_params(const Scenario& s) {
  ClaimParams p;
  const RiskParams rp = risk_params(s);
  p.dt = s.dt;
  p.horizon = static_cast<Tick>(std::llround(rp.horizon / s.dt));
  p.body_radius = s.drive.body_radius;
  p.clearance = rp.clearance;
  return p;
}

Claim stopped_claim(const std::vector<Vec2>& centres, Tick k, const ClaimParams& p) {
  Claim c;
  if (centres.empty()) return c;
  const double r = p.body_radius + p.inflate();
  if (centres.size() > kMaxClaimEntries) {
    c.entries.push_back({k, k + p.horizon + 1, octagon_around(centres, r)});
    return c;
  }
  for (const Vec2& x : centres) c.entries.push_back({k, k + p.horizon + 1, octagon_around({x}, r)});
  return c;
}

bool is_standing_claim(const Claim& c, const ClaimParams& p) {
  if (c.entries.empty()) return false;
  const Tick k = c.entries.front().from;
  return std::all_of(c.entries.begin(), c.entries.end(),
                     [&](const ClaimEntry& e) { return e.from == k && e.to == k + p.horizon + 1; });
}

Claim moving_claim(const std::vector<MovingPart>& parts, Tick k, const ClaimParams& p) {
  Claim c;
  std::size_t live = 0;
  for (const MovingPart& m : parts) live += m.centres.empty() ? 0 : 1;
  if (live == 0) return c;
  // Every part gets the same slicing, and all of them fit the wire's bound.
  const std::size_t slices =
      std::max<std::size_t>(1, std::min(p.slices, kMaxClaimEntries / live - 1));
  const Tick step = std::max<Tick>(1, p.horizon / slices);
  for (const MovingPart& m : parts) {
    if (m.centres.empty()) continue;
    const Vec2 lead = m.way.empty() ? m.centres.front() : m.way.front();
    const double total = m.way.size() < 2 ? 0.0 : way_length(m.way);
    const auto travelled = [&](Tick t) { return std::min(total, m.speed * p.dt * t); };
    Tick from = k;
    for (std::size_t i = 0; i < slices; ++i) {
      const Tick to = i + 1 == slices ? k + p.horizon : from + step;
      const std::vector<Vec2> leads =
          total > 0 ? way_between(m.way, travelled(from - k > p.lag ? from - k - p.lag : 0),
                                  travelled(to - k))
                    : std::vector<Vec2>{lead};
      c.entries.push_back({from, to, octagon_around(swept(m.centres, lead, leads), p.inflate())});
      from = to;
    }
    const Vec2 end = total > 0 ? point_along(m.way, travelled(p.horizon)) : lead;
    c.entries.push_back({k + p.horizon, k + p.horizon + 1,
                         octagon_around(swept(m.centres, lead, {end}), p.inflate())});
  }
  return c;
}

Claim nominal_claim(const GroupInfo& g, const ClaimParams& p) {
  std::vector<Vec2> centres;
  for (const Posture& q : g.hull) centres.push_back(q.pose.position());
  if (centres.empty()) return {};
  if (g.mode == TroopMode::arrived)
    return {
        {{g.tick, g.tick + p.horizon + 1, octagon_around(centres, p.body_radius + p.inflate())}}};
  MovingPart m;
  m.centres = std::move(centres);
  m.way = {g.leader_pose.position(), g.target};
  m.speed = g.cruise_speed;
  return moving_claim({m}, g.tick, p);
}

// Every centre of a nominal claim is a hull centre carried along the straight
// way (c - lead + l, l on the segment from the leader to its target), and an
// octagon's vertices lie within its inflation of its points' box on either
// axis; the millimetre covers rounding.
ClaimBox nominal_claim_reach(const GroupInfo& g, const ClaimParams& p) {
  ClaimBox b;
  for (const Posture& q : g.hull) b.add(q.pose.position());
  if (b.x0 > b.x1) return b;  // no hull: an empty claim
  constexpr double kSpare = 1e-3;
  double grow = kSpare;
  if (g.mode == TroopMode::arrived) {
    grow += p.body_radius + p.inflate();
  } else {
    if (!(g.cruise_speed >= 0)) return ClaimBox::everywhere();
    const Vec2 along = g.target - g.leader_pose.position();
    b.x0 += std::min(0.0, along.x()), b.x1 += std::max(0.0, along.x());
    b.y0 += std::min(0.0, along.y()), b.y1 += std::max(0.0, along.y());
    grow += p.inflate();
  }
  if (!(grow < INFINITY)) return ClaimBox::everywhere();
  b.x0 -= grow, b.y0 -= grow, b.x1 += grow, b.y1 += grow;
  return b;
}

Claim troop_claim(const Scenario& s, const TroopSpec& t, const std::vector<RobotState>& troop,
                  const std::vector<Pose2>& goals, const LocalInfo& plan,
                  const std::vector<Vec2>& route_ahead, Tick k, double route_speed) {
  const ClaimParams p = claim_params(s);
  std::vector<Vec2> live;
  bool all_arrived = true;
  for (const RobotState& r : troop)
    if (!r.lost) {
      live.push_back(r.pose.position());
      all_arrived = all_arrived && r.arrived;
    }
  if (live.empty()) return {};
  if (all_arrived || plan.mode == TroopMode::arrived || plan.speed_cap == 0)
    return stopped_claim(live, k, p);
  const auto position_of = [&](RobotId id) -> const RobotState* {
    for (const RobotState& r : troop)
      if (r.id == id && !r.lost) return &r;
    return nullptr;
  };
  std::vector<MovingPart> parts;
  if (plan.mode == TroopMode::bifurcation && !plan.subleaders.empty()) {
    // A part per lobe: the sub-leader's Lorenz path ahead of it, its flock
    // about it; any robot in neither stands where it is.
    std::vector<bool> taken(troop.size(), false);
    for (const SubLeaderPlan& sp : plan.subleaders) {
      const RobotState* lead = position_of(sp.robot);
      if (!lead) continue;
      const Bypass b =
          rebuild_bypass(sp.origin, plan.forward, sp.side, plan.sigma, sp.k, sp.i_start, sp.i_end);
      if (b.points.empty()) continue;
      // The way on (its lane included) from the path point nearest the
      // sub-leader, thinned to at most kLobeCorners corners (the lobe is
      // sampled every millimetre or so).
      const std::vector<Vec2> whole =
          bypass_way(b, sp.apogee, plan.forward, lane_length(sp.apogee, plan.forward, t.target))
              .points();
      const Vec2 here = lead->pose.position();
      const std::size_t near = nearest_index(whole, here);
      MovingPart m;
      m.way.push_back(here);
      const std::size_t stride = std::max<std::size_t>(1, (whole.size() - near) / kLobeCorners);
      for (std::size_t i = near + stride; i < whole.size(); i += stride) m.way.push_back(whole[i]);
      if ((m.way.back() - whole.back()).norm() > 0) m.way.push_back(whole.back());
      m.speed = sp.speed;
      for (std::size_t i = 0; i < troop.size(); ++i) {
        if (troop[i].lost || taken[i]) continue;
        const bool own =
            troop[i].id == sp.robot ||
            std::any_of(plan.assignments.begin(), plan.assignments.end(), [&](const Assignment& a) {
              return a.robot == troop[i].id && a.ref == sp.robot && a.role == Role::flock;
            });
        if (!own) continue;
        taken[i] = true;
        m.centres.push_back(troop[i].pose.position());
      }
      parts.push_back(std::move(m));
    }
    MovingPart rest;
    for (std::size_t i = 0; i < troop.size(); ++i)
      if (!troop[i].lost && !taken[i]) rest.centres.push_back(troop[i].pose.position());
    if (!rest.centres.empty()) parts.push_back(std::move(rest));
  } else {
    MovingPart m;
    m.centres = live;
    m.way = route_ahead;
    m.speed = plan.speed_cap > 0 ? std::min(route_speed, plan.speed_cap) : route_speed;
    const bool arrives = way_length(m.way) <= m.speed * p.dt * static_cast<double>(p.horizon);
    parts.push_back(std::move(m));
    Claim c = moving_claim(parts, k, p);
    // Arriving within the horizon, the robots leave the formation for their
    // goals: the entries from the last slice on hold those too.
    if (arrives && c.entries.size() >= 2) {
      std::vector<Vec2> live_goals;
      for (std::size_t i = 0; i < troop.size() && i < goals.size(); ++i)
        if (!troop[i].lost) live_goals.push_back(goals[i].position());
      const Region at_goals = octagon_around(live_goals, p.inflate());
      for (std::size_t e = c.entries.size() - 2; e < c.entries.size(); ++e) {
        std::vector<Vec2> both(c.entries[e].region.begin(), c.entries[e].region.end());
        both.insert(both.end(), at_goals.begin(), at_goals.end());
        c.entries[e].region = octagon_around(both, 0);
      }
    }
    return c;
  }
  return moving_claim(parts, k, p);
}

}  // namespace shoal
