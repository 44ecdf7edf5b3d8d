#include "method/claim_planner.h"

#include <algorithm>
#include <cmath>

#include "method/lorenz.h"
#include "method/risk.h"

namespace shoal {
namespace {

// The entries a claim ends with: those that hold to its last tick.
std::vector<const Region*> rests_of(const Claim& c) {
  Tick last = 0;
  for (const ClaimEntry& e : c.entries) last = std::max(last, e.to);
  std::vector<const Region*> out;
  for (const ClaimEntry& e : c.entries)
    if (e.to == last) out.push_back(&e.region);
  return out;
}

bool moving(const GroupInfo& g) {
  return g.mode != TroopMode::arrived && !g.hull.empty();
}

}  // namespace

bool claims_conflict_at_rest(const Claim& a, const Claim& b) {
  if (claims_conflict(a, b)) return true;
  for (const Region* x : rests_of(a))
    for (const Region* y : rests_of(b))
      if (regions_intersect(*x, *y)) return true;
  return false;
}

std::vector<Region> remaining_way(const GroupInfo& q, const ClaimParams& p) {
  const Vec2 lead = q.leader_pose.position();
  std::vector<Vec2> swept{lead, q.target};
  double reach = 0;
  for (const Posture& h : q.hull) {
    swept.push_back(h.pose.position());
    swept.push_back(h.pose.position() - lead + q.target);
    reach = std::max(reach, (h.pose.position() - lead).norm());
  }
  // At its target the troop stands in formation, turned however its goals
  // are: the hull's reach about the target, in every direction.
  return {octagon_around(swept, p.inflate()), octagon_around({q.target}, reach + p.inflate())};
}

Claim going_claim(const PlanInput& in, double speed, const ClaimParams& p) {
  MovingPart m;
  m.centres = in.centres;
  m.way = in.way;
  m.speed = speed;
  return moving_claim({m}, in.k, p);
}

bool rests_in_way(const Claim& c, const PlanInput& in, const GroupInfo& own,
                  const std::vector<const GroupInfo*>& above, const ClaimParams& p, WayPart part) {
  const auto rests = rests_of(c);
  // Within reach of its own target, the troop is where it ends.
  if (!in.way.empty())
    for (const Region* r : rests)
      if (distance_outside(*r, in.way.back()) < p.inflate() + p.clearance) return false;
  for (const GroupInfo* q : above) {
    if (!moving(*q)) continue;
    // One going the same way comes up behind the troop on its way, but it
    // parks where it parks whatever its way: its target area counts still.
    const bool same_way = sector_of(meeting_angle(*q, own)) == Sector::same_direction;
    const std::vector<Region> ways = remaining_way(*q, p);
    for (std::size_t i = part == WayPart::target || same_way ? 1 : 0; i < ways.size(); ++i)
      for (const Region* r : rests)
        if (regions_intersect(*r, ways[i])) return true;
  }
  return false;
}

namespace {

// Where the troop's lead stands: its way's first point (the leader), else its
// first centre. The troop must have centres.
Vec2 lead_of(const PlanInput& in) {
  return in.way.empty() ? in.centres.front() : in.way.front();
}

// The troop's centres and way, all shifted by d and going to where they end.
PlanInput shifted(const PlanInput& in, const Vec2& d) {
  PlanInput m = in;
  m.way = {lead_of(in), lead_of(in) + d};
  return m;
}

// Whether the troop standing with its centres shifted by d rests in a way of
// `above`, tested on its standing claim (cheap: before the whole way there).
bool stands_in_way(const PlanInput& in, const Vec2& d, const GroupInfo& own,
                   const std::vector<const GroupInfo*>& above, const ClaimParams& p, WayPart part) {
  std::vector<Vec2> at = in.centres;
  for (Vec2& c : at) c += d;
  return rests_in_way(stopped_claim(at, in.k, p), in, own, above, p, part);
}

// Whether the troop can go, shifted by d at cruise, and stand there.
bool shift_clear(const PlanInput& in, const Vec2& d, const GroupInfo& own,
                 const std::vector<const GroupInfo*>& above,
                 const std::vector<const GroupInfo*>& others, const ClaimParams& p, WayPart part) {
  if (!shift_clear_of_wrecks(in.centres, d, in.wrecks, in.wreck_keep)) return false;
  // The spot clears the ways by a margin more than standing where it is
  // does: the troop waits off their edges, not on them, and once there it
  // does not flit between waiting and making way as they move.
  ClaimParams wide = p;
  wide.drift += kMakeWayMargin / 2;  // about both the spot and each way
  if (stands_in_way(in, d, own, above, wide, part)) return false;
  const Claim c = going_claim(shifted(in, d), in.cruise, p);
  if (rests_in_way(c, in, own, above, p, part)) return false;
  for (const auto* list : {&above, &others})
    for (const GroupInfo* o : *list)
      if (claims_conflict_at_rest(c, o->claim)) return false;
  return true;
}

}  // namespace

bool shift_clear_of_wrecks(const std::vector<Vec2>& centres, const Vec2& d,
                           const std::vector<Vec2>& wrecks, double keep) {
  const double len2 = d.squaredNorm();
  for (const Vec2& w : wrecks)
    for (const Vec2& c : centres) {
      const double t = len2 > 0 ? std::clamp((w - c).dot(d) / len2, 0.0, 1.0) : 0.0;
      const double passes = (c + t * d - w).norm();
      // Already closer: it may only move away (1 mm for rounding).
      if (passes < std::min(keep, (c - w).norm() - 1e-3)) return false;
    }
  return true;
}

std::optional<Vec2> make_way_spot(const PlanInput& in, const GroupInfo& own,
                                  const std::vector<const GroupInfo*>& above,
                                  const std::vector<const GroupInfo*>& others, const ClaimParams& p,
                                  WayPart part) {
  if (in.centres.empty() || in.cruise <= 0) return std::nullopt;
  const Vec2 lead = lead_of(in);
  // Directions from the troop's own way outward, left before right, so that
  // of two spots as near the one that keeps it nearer its target wins.
  const Vec2 to_goal = in.way.size() > 1 ? Vec2(in.way.back() - lead) : Vec2(1, 0);
  const double heading = to_goal.norm() > 1e-9 ? std::atan2(to_goal.y(), to_goal.x()) : 0.0;
  const double step = 2 * M_PI / kMakeWayDirections;
  for (double dist : kMakeWayDistances)
    for (int j = 0; j < kMakeWayDirections; ++j) {
      const int turn = (j + 1) / 2 * (j % 2 == 1 ? 1 : -1);  // 0, +1, -1, +2, -2, ...
      const double a = heading + turn * step;
      const Vec2 d = dist * Vec2(std::cos(a), std::sin(a));
      // Never back through its own formation, nor far off its own way: a
      // leader turned round drives into its followers (and turning back to
      // its goal, on again).
      // Out of where a higher troop parks, any side of its own way will do.
      const int widest = part == WayPart::target ? kMakeWayDirections / 2 : kMakeWayTurns;
      if (std::cos(a - own.leader_pose.theta) < 0 || std::abs(turn) > widest) continue;
      if (shift_clear(in, d, own, above, others, p, part)) return lead + d;
    }
  return std::nullopt;
}

PlanChoice plan_below(const PlanInput& in, const GroupInfo& own,
                      const std::vector<const GroupInfo*>& above,
                      const std::vector<const GroupInfo*>& below, double previous_speed,
                      const ClaimParams& p, const std::vector<const GroupInfo*>& bystanders,
                      const std::optional<Vec2>& kept_spot) {
  // The first higher troop that holds the troop going at `speed` (0: none).
  const auto held_by = [&](double speed) -> TroopId {
    const Claim c = going_claim(in, speed, p);
    for (const GroupInfo* o : above)
      if (claims_conflict_at_rest(c, o->claim)) return o->troop;
    for (const GroupInfo* q : above)
      if (rests_in_way(c, in, own, {q}, p)) return q->troop;
    // New space must not be held by a lower troop on its way there already
    // (one that stands is gone round, not waited for: both would wait forever).
    if (previous_speed >= 0 && speed > previous_speed)
      for (const GroupInfo* o : below)
        if (!is_standing_claim(o->claim, p) && claims_conflict_at_rest(c, o->claim))
          return o->troop;
    return 0;
  };
  const TroopId first = held_by(in.cruise);
  if (first == 0) return {PlanOption::go_on, -1, 0};
  for (double f : kSlowDownFractions)
    if (held_by(f * in.cruise) == 0) return {PlanOption::slow_down, f * in.cruise, 0};
  // It waits, out of the higher troops' ways.
  if (in.centres.empty()) return {PlanOption::wait, 0, first};
  const Claim here = stopped_claim(in.centres, in.k, p);
  TroopId in_way_of = 0;
  for (const GroupInfo* q : above)
    if (rests_in_way(here, in, own, {q}, p)) {
      in_way_of = q->troop;
      break;
    }
  if (in_way_of == 0) return {PlanOption::wait, 0, first};
  std::vector<const GroupInfo*> others = below;
  others.insert(others.end(), bystanders.begin(), bystanders.end());
  const Vec2 lead = lead_of(in);
  const auto spot_clear_of = [&](WayPart part) -> std::optional<Vec2> {
    if (kept_spot && (*kept_spot - lead).norm() > kMakeWayNear &&
        shift_clear(in, *kept_spot - lead, own, above, others, p, part))
      return kept_spot;
    return make_way_spot(in, own, above, others, p, part);
  };
  // Out of the whole ways if it can be; else, standing where a higher troop
  // parks, out of where they park.
  auto spot = spot_clear_of(WayPart::whole);
  if (!spot && rests_in_way(here, in, own, above, p, WayPart::target))
    spot = spot_clear_of(WayPart::target);
  if (spot) return {PlanOption::make_way, in.cruise, in_way_of, *spot};
  return {PlanOption::wait, 0, first};
}

}  // namespace shoal
