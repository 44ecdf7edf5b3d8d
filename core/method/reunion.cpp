#include "method/reunion.h"

#include <algorithm>
#include <cmath>

#include "control/sbc.h"
#include "method/motion.h"
#include "method/risk.h"
#include "method/troop_brain.h"
#include "method/troop_plan.h"
#include "method/unification.h"

namespace shoal {
namespace {

constexpr double kOutlineStep = 0.03;  ///< m between the points kept clear along a parked hull
constexpr double kReplanMove = 0.001;  ///< m a reuniting robot or its slot moves before a new plan

}  // namespace

Reunion::Reunion(const Scenario& s, const TroopSpec& t)
    : scenario_(s), troop_(&t), axles_(formation_axles(t.formation, s.sbc.d)) {}

void Reunion::unify(LocalInfo& p, const Observation& obs, std::size_t l0,
                    const StrategyRules& rules) {
  const auto& troop = obs.troop;
  const std::vector<int> sets = proximity_sets(troop, scenario_.method.r_proximity);
  if (set_count(sets) <= 1) {
    // One troop again: back to the original leader and slots, on the route.
    p.mode = TroopMode::reaching;
    p.assignments.clear();
    p.subleaders.clear();
    p.speed_cap = -1;
    return;
  }
  const double theta = troop[l0].pose.theta;
  p.forward = {std::cos(theta), std::sin(theta)};
  // The original leader drives on at its cruise speed (under a standby's cap,
  // if it has one): the other sets catch up at up to V_m. (Slowed to half its
  // cruise speed, as it once was, the troop lost 3-7 s in every reunion.)
  const double cruise = troop_->cruise_speed;
  p.speed_cap = p.speed_cap >= 0 ? std::min(p.speed_cap, cruise) : cruise;
  p.assignments.clear();
  for (int si = 0; si < set_count(sets); ++si) {
    std::vector<std::size_t> members;
    for (std::size_t i = 0; i < troop.size(); ++i)
      if (sets[i] == si) members.push_back(i);
    const bool has_l0 = std::find(members.begin(), members.end(), l0) != members.end();
    std::optional<std::size_t> lead;
    if (!has_l0 && members.size() > 1) {
      // A set that holds exactly one sub-leader keeps it; a merged one elects.
      std::vector<std::size_t> subs;
      for (const SubLeaderPlan& sp : p.subleaders)
        for (std::size_t i : members)
          if (troop[i].id == sp.robot) subs.push_back(i);
      lead = subs.size() == 1 ? subs.front() : elect_set_leader(troop, members, troop_->target);
    }
    for (std::size_t i : members) {
      Assignment a;
      a.robot = troop[i].id;
      a.set = static_cast<std::uint32_t>(si);
      if (i == l0) {
        a.role = Role::route;
      } else if (!lead) {
        a.role = Role::slot;  // the leader's own set, and singletons: straight to the slot
      } else if (i == *lead) {
        a.role = Role::set_lead;
      } else {
        // Flock behind the set leader where the formation puts it relative to
        // that leader, measured against the original leader's heading.
        a.role = Role::flock;
        a.ref = troop[*lead].id;
        const Slot rel = slot_relative(axles_, *lead, i, scenario_.sbc.d);
        a.l_d = rel.l;
        a.psi_d = rel.psi;
      }
      p.assignments.push_back(a);
    }
  }
  if (!has_clusters(scenario_) || !rules.arbitrates_clusters()) return;
  route_round_parked(p, obs, sets, l0);
  hold_short_of(p, obs, l0);
}

// The index of the robot an Assignment makes steer for its own slot in
// unification (its own set's robots, singletons, set leaders; not the
// leader on the route), or troop.size() for any other.
std::size_t Reunion::steers_alone(const Assignment& a, const std::vector<RobotState>& troop,
                                  std::size_t l0) const {
  if (a.role != Role::slot && a.role != Role::set_lead) return troop.size();
  const std::size_t i = robot_index(*troop_, a.robot);
  return i == l0 ? troop.size() : std::min(i, troop.size());
}

// Where robot i's control point belongs, its slot behind the leader l0.
Vec2 Reunion::slot_of(const std::vector<RobotState>& troop, std::size_t l0, std::size_t i) const {
  return slot_point(troop[l0].pose, slot_relative(axles_, l0, i, scenario_.sbc.d));
}

// More than two troops: a troop still reuniting when it has to avoid a new
// moving troop (as a cluster's active troop, on standby, or in a two-troop
// decision) caps only its leader's speed; a set whose way to its slot crosses that troop's
// corridor would drive across it (eight-random seed 1 under another choice of
// active troop). It waits where it is until the troop has passed. (Not one
// already inside the corridor: waiting there is worse than getting out.)
void Reunion::hold_short_of(LocalInfo& p, const Observation& obs, std::size_t l0) const {
  if (!p.risk || p.priority) return;
  const GroupInfo* P = nullptr;
  for (const GroupInfo& g : obs.groups_prev)
    if (g.troop == p.peer && g.mode != TroopMode::arrived) P = &g;
  if (!P) return;
  const double r = scenario_.drive.body_radius;
  const Corridor c = corridor_of(*P, r);
  const double keep = r + risk_params(scenario_).clearance;
  const auto& troop = obs.troop;
  const Vec2 n(-c.dir.y(), c.dir.x());
  for (Assignment& a : p.assignments) {
    const std::size_t i = steers_alone(a, troop, l0);
    if (i >= troop.size()) continue;
    const Vec2 from = troop[i].pose.position();
    if (std::abs(n.dot(from - c.centre)) < c.half_width + keep) continue;
    a.hold = way_crosses_corridor(from, slot_of(troop, l0, i), c, keep);
  }
}

// More than two troops: a troop may reunite beside a troop that has parked
// between its sets (the priority troop it bypassed, stopped on its goal).
// A set heading straight for its slot would cut through it: the leader, who
// hears the parked troop, gives the set's leading robot the next corner of a
// clear way there (its followers flock behind it), anew every tick.
void Reunion::route_round_parked(LocalInfo& p, const Observation& obs, const std::vector<int>& sets,
                                 std::size_t l0) {
  std::vector<Vec2> parked;
  for (const GroupInfo& g : obs.groups_prev)
    if (g.mode == TroopMode::arrived)
      for (const Vec2& c : parked_outline(g, kOutlineStep)) parked.push_back(c);
  if (parked.empty()) return;
  const auto& troop = obs.troop;
  for (Assignment& a : p.assignments) {
    const std::size_t i = steers_alone(a, troop, l0);
    if (i >= troop.size()) continue;
    // A set leader's flockers keep their offsets from it: its way must be as
    // wide as its set. (A robot of the leader's own set steers alone.)
    double spread = 0;
    if (a.role == Role::set_lead)
      for (std::size_t j = 0; j < troop.size(); ++j)
        if (j != i && sets[j] == sets[i])
          spread = std::max(spread, (troop[j].pose.position() - troop[i].pose.position()).norm());
    const double hard = 2 * scenario_.drive.body_radius + kDetourMargin + spread;
    const Vec2 from = troop[i].pose.position(), to = slot_of(troop, l0, i);
    // Robots that hardly moved keep their last plan: a set waiting beside a
    // parked troop would otherwise replan the same way every tick, and a
    // failed plan searches the whole grid (many-n8-s8: 73 s in-process
    // without this, 17 s with it).
    Memo& m = memo_[a.robot];
    if (!m.valid || (m.from - from).norm() > kReplanMove || (m.to - to).norm() > kReplanMove ||
        m.parked != parked.size() || m.hard != hard)
      m = {true, from, to, parked.size(), hard, reunion_via(from, to, parked, hard)};
    a.via = m.via;
  }
}

std::optional<ReunionAim> reunion_aim(const Vec2& at, const Vec2& slot, const Vec2& route) {
  const Vec2 to = slot - at;
  const double ahead = route.dot(to);
  const Vec2 across = to - ahead * route;
  const double least_ahead = across.norm() / std::tan(kMaxReunionTurn);
  if (ahead >= least_ahead) return std::nullopt;
  return ReunionAim{at + across + least_ahead * route, ahead < 0};
}

}  // namespace shoal
