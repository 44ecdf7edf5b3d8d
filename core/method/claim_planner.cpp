#include "method/claim_planner.h"

#include <algorithm>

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
                  const std::vector<const GroupInfo*>& above, const ClaimParams& p) {
  const auto rests = rests_of(c);
  // Within reach of its own target, the troop is where it ends.
  if (!in.way.empty())
    for (const Region* r : rests)
      if (distance_outside(*r, in.way.back()) < p.inflate() + p.clearance) return false;
  for (const GroupInfo* q : above) {
    if (!moving(*q) || sector_of(meeting_angle(*q, own)) == Sector::same_direction) continue;
    for (const Region& way : remaining_way(*q, p))
      for (const Region* r : rests)
        if (regions_intersect(*r, way)) return true;
  }
  return false;
}

PlanChoice plan_below(const PlanInput& in, const GroupInfo& own,
                      const std::vector<const GroupInfo*>& above,
                      const std::vector<const GroupInfo*>& below, double previous_speed,
                      const ClaimParams& p) {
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
  return {PlanOption::wait, 0, first};
}

}  // namespace shoal
