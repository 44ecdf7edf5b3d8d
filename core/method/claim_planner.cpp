#include "method/claim_planner.h"

#include <algorithm>

#include "geometry/polyline.h"
#include "method/lorenz.h"
#include "method/risk.h"
#include "method/troop_plan.h"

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

Claim going_claim(const PlanInput& in, double speed, const ClaimParams& p) {
  MovingPart m;
  m.centres = in.centres;
  m.way = in.way;
  m.speed = speed;
  return moving_claim({m}, in.k, p);
}

}  // namespace

Claim round_claim(const PlanInput& in, const GroupInfo& q, const ClaimParams& p) {
  if (in.way.size() < 2 || in.centres.empty()) return going_claim(in, in.cruise, p);
  Vec2 dir = in.way.back() - in.way.front();
  if (dir.norm() == 0) return going_claim(in, in.cruise, p);
  dir.normalize();
  const Vec2 n(-dir.y(), dir.x());
  Vec2 mean = Vec2::Zero();
  for (const Vec2& c : in.centres) mean += c;
  mean /= static_cast<double>(in.centres.size());
  double own = 0;
  for (const Vec2& c : in.centres) own = std::max(own, (c - mean).norm());
  const double w = 2 * q.hull_radius + own + p.clearance;
  MovingPart m;
  for (const Vec2& c : in.centres) {
    m.centres.push_back(c + n * w);
    m.centres.push_back(c - n * w);
  }
  m.way = in.way;
  m.speed = in.cruise;
  // The spread centres keep their offsets to the lead, the way's first point.
  m.centres.insert(m.centres.begin(), in.way.front());
  return moving_claim({m}, in.k, p);
}

namespace {

bool moving(const GroupInfo& g) { return g.mode != TroopMode::arrived && !g.hull.empty(); }

}  // namespace

const char* to_string(PlanOption o) {
  switch (o) {
    case PlanOption::go_on: return "go_on";
    case PlanOption::bypass: return "bypass";
    case PlanOption::slow_down: return "slow_down";
    case PlanOption::wait: return "wait";
    case PlanOption::cannot_wait: return "cannot_wait";
  }
  return "?";
}

bool claims_conflict_at_rest(const Claim& a, const Claim& b) {
  if (claims_conflict(a, b)) return true;
  for (const Region* x : rests_of(a))
    for (const Region* y : rests_of(b))
      if (regions_intersect(*x, *y)) return true;
  return false;
}

Region remaining_corridor(const GroupInfo& q, const ClaimParams& p) {
  std::vector<Vec2> pts;
  const Vec2 lead = q.leader_pose.position();
  for (const Posture& h : q.hull) {
    pts.push_back(h.pose.position());
    pts.push_back(h.pose.position() - lead + q.target);
  }
  if (pts.empty()) pts.push_back(lead);
  return octagon_around(pts, p.inflate());
}

TroopId first_blocking(const PlanInput& in, double speed, const std::vector<const GroupInfo*>& others,
                       const ClaimParams& p) {
  const Claim mine = going_claim(in, speed, p);
  for (const GroupInfo* o : others)
    if (claims_conflict_at_rest(mine, o->claim)) return o->troop;
  return 0;
}

TroopId blocks_waiting(const PlanInput& in, const std::vector<const GroupInfo*>& above,
                       const ClaimParams& p) {
  if (in.centres.empty()) return 0;
  const Region here = octagon_around(in.centres, p.inflate());
  const Claim standing{{{in.k, in.k + p.horizon + 1, here}}};
  for (const GroupInfo* o : above) {
    if (claims_conflict(standing, o->claim)) return o->troop;
  }
  return 0;
}

bool rests_in_way(const Claim& c, const PlanInput& in, const GroupInfo& own,
                  const std::vector<const GroupInfo*>& above, const ClaimParams& p) {
  // At its own target the troop is where it ends: the others go round it.
  if (!in.way.empty() && !in.centres.empty()) {
    const Vec2 end = in.way.back();
    for (const Region* r : rests_of(c))
      if (region_contains(*r, end) ||
          distance_outside(*r, end) < p.inflate() + p.clearance)  // within reach of its target
        return false;
  }
  for (const GroupInfo* q : above) {
    if (!moving(*q) || sector_of(meeting_angle(*q, own)) == Sector::same_direction) continue;
    const Region way = remaining_corridor(*q, p);
    for (const Region* r : rests_of(c))
      if (regions_intersect(*r, way)) return true;
  }
  return false;
}

PlanChoice plan_below(const PlanInput& in, const GroupInfo& own,
                      const std::vector<const GroupInfo*>& above,
                      const std::vector<const GroupInfo*>& committed, double previous_speed,
                      const ClaimParams& p) {
  const auto clear_claim = [&](const Claim& c, double speed) {
    for (const GroupInfo* o : above)
      if (claims_conflict_at_rest(c, o->claim)) return false;
    if (rests_in_way(c, in, own, above, p)) return false;
    // New space must not be held by a lower troop on its way already (one
    // that stands is gone round, not waited for: both would wait forever).
    if (previous_speed >= 0 && speed > previous_speed)
      for (const GroupInfo* o : committed)
        if (!is_standing_claim(o->claim, p) && claims_conflict_at_rest(c, o->claim)) return false;
    return true;
  };
  const auto clear = [&](double speed) { return clear_claim(going_claim(in, speed, p), speed); };
  if (clear(in.cruise)) return {PlanOption::go_on, -1, 0};
  TroopId first = first_blocking(in, in.cruise, above, p);
  if (first == 0)  // it would rest in a higher troop's way: the first whose way that is
    for (const GroupInfo* q : above)
      if (!first && rests_in_way(going_claim(in, in.cruise, p), in, own, {q}, p)) first = q->troop;
  const GroupInfo* B = nullptr;
  for (const GroupInfo* o : above)
    if (o->troop == first) B = o;
  // The troop it meets comes at it, or overtakes it: the two-troop answer,
  // when no other higher troop's claim, nor a lower one's, meets the room its
  // lobes may take.
  if (kPlannerBypasses && B && moving(*B) &&
      resolution_of(*B, own, meeting_angle(*B, own), p.body_radius, p.clearance) !=
          Resolution::yield) {
    const Claim round = round_claim(in, *B, p);
    bool clear_round = true;
    for (const GroupInfo* o : above)
      if (o != B && claims_conflict_at_rest(round, o->claim)) clear_round = false;
    for (const GroupInfo* o : committed)
      if (!is_standing_claim(o->claim, p) && claims_conflict_at_rest(round, o->claim))
        clear_round = false;
    if (clear_round) return {PlanOption::bypass, -1, first};
  }
  for (double f : kSlowDownFractions)
    if (clear(f * in.cruise)) return {PlanOption::slow_down, f * in.cruise, 0};
  // Wait where it stands, when that is clear of the higher troops' claims and
  // out of their way.
  const Region here = octagon_around(in.centres, p.inflate());
  const Claim standing{{{in.k, in.k + p.horizon + 1, here}}};
  const TroopId holds = blocks_waiting(in, above, p);
  if (holds == 0 && !rests_in_way(standing, in, own, above, p))
    return {PlanOption::wait, 0, first};
  // It stands in a higher troop's way already, or in its claim: it moves on
  // as fast as the higher troops' claims let it, wherever it comes to rest;
  // else it stands (the safety fallback): a troop that finds another
  // standing on its way goes round it.
  const auto claims_clear = [&](double speed) {
    const Claim c = going_claim(in, speed, p);
    for (const GroupInfo* o : above)
      if (claims_conflict_at_rest(c, o->claim)) return false;
    return true;
  };
  if (claims_clear(in.cruise)) return {PlanOption::cannot_wait, -1, first};
  for (double f : kSlowDownFractions)
    if (claims_clear(f * in.cruise)) return {PlanOption::cannot_wait, f * in.cruise, first};
  return {PlanOption::wait, 0, holds ? holds : first};
}

}  // namespace shoal
