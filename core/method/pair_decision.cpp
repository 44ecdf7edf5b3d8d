#include "method/pair_decision.h"

#include <algorithm>

#include "control/clearance.h"
#include "method/bypass_lane.h"
#include "method/lobe_succession.h"
#include "method/lobe_yield.h"
#include "method/lorenz.h"
#include "method/motion.h"
#include "method/risk.h"
#include "method/troop_brain.h"
#include "method/troop_plan.h"
#include "method/way_separation.h"

namespace shoal {
namespace {

// The live robots of the lobe sub-leader `lead` heads: itself and those that
// flock behind it, directly or behind one that does.
std::vector<Pose2> lobe_poses(const Observation& obs, const LocalInfo& p, RobotId lead) {
  std::vector<RobotId> lobe{lead};
  for (bool grew = true; grew;) {
    grew = false;
    for (const Assignment& a : p.assignments)
      if (a.role == Role::flock && std::count(lobe.begin(), lobe.end(), a.ref) &&
          !std::count(lobe.begin(), lobe.end(), a.robot)) {
        lobe.push_back(a.robot);
        grew = true;
      }
  }
  std::vector<Pose2> out;
  for (const RobotState& st : obs.troop)
    if (!st.lost && std::count(lobe.begin(), lobe.end(), st.id)) out.push_back(st.pose);
  return out;
}

}  // namespace

PairDecision::PairDecision(const Scenario& s, const TroopSpec& t) : scenario_(s), troop_(&t) {}

void PairDecision::cluster_cleared(std::uint64_t epoch, TroopId priority) {
  cleared_epoch_ = std::max(cleared_epoch_, epoch);
  if (priority != troop_->id) cleared_priority_[priority] = priority;
}

const GroupInfo* PairDecision::decide(LocalInfo& p, const Observation& obs, const GroupInfo& own,
                                      const Arbiter* arbiter, const StrategyRules& rules) {
  const RiskParams rp = risk_params(scenario_);
  const double v_ceiling = speed_ceiling(0, scenario_.drive);
  const PriorityWeights w;
  const GroupInfo* peer = nullptr;
  // Only the pair stamped k - 1 decides (docs/method.md "Priority"): the peer decides from the
  // very same pair. An older sample (realtime delivers the newest it has) decides
  // nothing: the leader holds.
  const auto fresh = [&](const GroupInfo& g) {
    return g.tick + 1 == obs.tick && own.tick + 1 == obs.tick;
  };
  if (!p.risk) {
    for (const GroupInfo& g : obs.groups_prev) {
      if (!fresh(g)) continue;
      // A troop bound by a cluster's arbitration is that cluster's business.
      if (arbiter && arbiter->of(g.troop)) continue;
      // Beside a parked troop it must park among, a troop has nothing to go
      // around (and the parked one nothing to decide): its robots find their
      // own way in when its formation cannot slide in whole.
      // (The baselines keep to formation and local avoidance here too.)
      if (rules.parks_among_parked() && parking_pair(own, g, rp.clearance)) {
        if (in_formation(p.mode) &&
            must_park_among(own, g, rp.clearance, scenario_.drive.body_radius)) {
          p.maneuver = Maneuver::park;
          p.peer = g.troop;
          p.speed_cap = -1;
          return nullptr;
        }
        continue;
      }
      // With more than two troops, the method meets every other troop through
      // the clusters' ranked plans (ClusterRole), two-troop meetings included.
      if (has_clusters(scenario_) && rules.arbitrates_clusters()) continue;
      // A decision the peer already obeys about us is inherited, not retaken.
      const bool echoed = g.decision_epoch > 0 && g.decision_peer == troop_->id &&
                          g.decision_epoch > cleared_epoch_;
      if (!echoed && (!risk_raised(own, g, rp) || still_passed(own, g))) continue;
      peer = &g;
      p.risk = true;
      p.peer = g.troop;
      p.f_self = priority_score(own, v_ceiling, scenario_.energy.e0, w);
      p.f_peer = priority_score(g, v_ceiling, scenario_.energy.e0, w);
      if (echoed) {
        p.epoch = g.decision_epoch;
        p.priority = g.decision_priority == troop_->id;
      } else {
        p.epoch = obs.tick + 1;
        TroopId pr = priority_troop(own, g, v_ceiling, scenario_.energy.e0, w);
        // At a crossing, a troop that can no longer stop short of the other's
        // corridor cannot yield: the other one, if it can, does.
        // (The angle is taken lower id first, so both leaders see the same sector.)
        const bool own_first = own.troop < g.troop;
        const Sector pair_sector =
            sector_of(meeting_angle(own_first ? own : g, own_first ? g : own));
        if (pair_sector == Sector::crossing) {
          const double r = scenario_.drive.body_radius;
          const bool own_can = can_stop_short(own, g, r, rp.clearance);
          const bool peer_can = can_stop_short(g, own, r, rp.clearance);
          if (own_can != peer_can) pr = own_can ? g.troop : own.troop;
        }
        // Same direction, the other troop ahead in P's corridor and unable to
        // get out of it before P catches up: the troop ahead goes on, the one
        // behind follows.
        if (pair_sector == Sector::same_direction) {
          const GroupInfo& P0 = pr == own.troop ? own : g;
          const GroupInfo& N0 = pr == own.troop ? g : own;
          const double a0 = meeting_angle(P0, N0);
          if (resolution_of(P0, N0, a0, scenario_.drive.body_radius, rp.clearance) ==
                  Resolution::bypass &&
              !can_clear_ahead(N0, P0, a0, scenario_.drive, rp.clearance))
            pr = N0.troop;
        }
        // A troop that has arrived cannot move aside: it keeps priority.
        if (g.mode == TroopMode::arrived) pr = g.troop;
        if (own.mode == TroopMode::arrived) pr = own.troop;
        p.priority = pr == troop_->id;
      }
      const GroupInfo& P = p.priority ? own : g;
      const GroupInfo& N = p.priority ? g : own;
      p.alpha = meeting_angle(P, N);
      p.speed_cap = -1;
      // Both leaders latch how N answers, from this very pair.
      const Resolution res =
          resolution_of(P, N, p.alpha, scenario_.drive.body_radius, rp.clearance);
      follows_ = res == Resolution::follow;
      p.maneuver = p.priority ? Maneuver::none : rules.latched_answer(res);
      break;
    }
  } else {
    for (const GroupInfo& g : obs.groups_prev)
      if (g.troop == p.peer && fresh(g)) peer = &g;
    if (!peer) return nullptr;  // no sample of the peer for k - 1: hold, decide nothing
    const GroupInfo& P = p.priority ? own : *peer;
    const GroupInfo& N = p.priority ? *peer : own;
    if (decision_cleared(P, N, follows_, rp, scenario_.drive.body_radius,
                         rules.clears_on_parking())) {
      cleared_epoch_ = p.epoch;
      cleared_priority_[p.peer] = P.troop;
      released_from_ = !p.priority && p.maneuver == Maneuver::yield ? P.troop : 0;
      clear_risk(p);
      return nullptr;
    }
  }
  return p.risk ? peer : nullptr;
}

// A risk is over: the troop goes back to its own way (a bypass to its reunion).
void PairDecision::clear_risk(LocalInfo& p) {
  p.risk = false;
  p.priority = false;
  p.epoch = 0;
  p.speed_cap = -1;
  p.route_shift = 0;
  p.maneuver = Maneuver::none;
  if (p.mode == TroopMode::bifurcation) p.mode = TroopMode::unification;
}

// Once P has passed N, the circles of two troops that go on side by side or
// one behind the other may still overlap for a while; while the last priority
// troop of the pair stays ahead of the other, that is the old risk, already
// answered, not a new one (both leaders remember the same cleared decision).
bool PairDecision::still_passed(const GroupInfo& own, const GroupInfo& peer) const {
  const auto it = cleared_priority_.find(peer.troop);
  if (it == cleared_priority_.end()) return false;
  const bool own_was_priority = it->second == own.troop;
  const GroupInfo& p = own_was_priority ? own : peer;
  const GroupInfo& n = own_was_priority ? peer : own;
  const double clearance = risk_params(scenario_).clearance;
  // Released as the ways part, it stays so while they do (method/way_separation.h).
  return priority_has_passed(p, n, clearance) ||
         (in_formation(n.mode) && p.mode != TroopMode::arrived && ways_part(n, p, clearance));
}

void PairDecision::answer(LocalInfo& p, const Observation& obs, const GroupInfo& own,
                          const GroupInfo& peer, TroopMotion& motion, const StrategyRules& rules) {
  const double r = scenario_.drive.body_radius;
  const double clearance = shoal::clearance(r);
  if (rules.answers_alone(p, own, peer, r)) return;
  if (p.priority) return;  // the priority troop never changes its behaviour
  if (peer.mode == TroopMode::arrived && has_clusters(scenario_) && in_formation(p.mode) &&
      (motion.detour_around() == peer.troop || way_past_parked_clear(own, peer, r) ||
       motion.plan_detour(own, peer))) {
    // Round a parked troop on a planned path, in formation (or straight on,
    // the way being clear already): a Lorenz lobe is timed and sized on P's
    // motion, and a parked P never passes it.
    p.maneuver = Maneuver::none;
    p.speed_cap = -1;
    return;
  }
  if (peer.mode == TroopMode::arrived && has_clusters(scenario_) &&
      p.mode == TroopMode::bifurcation) {
    // The troop being gone round has parked: the lobes wait at their apogee
    // for it to pass, which it never will. The troop reunites and goes round
    // it in formation, as one that meets it parked.
    p.mode = TroopMode::unification;
    p.maneuver = Maneuver::none;
    bypass_around_ = 0;
  }
  const Corridor c = corridor_against(scenario_, peer);
  if (p.mode == TroopMode::bifurcation) {
    hand_over_lost_subleaders(p, obs.troop, scenario_);
    // The spot moves on no faster than the lobe drives on to it.
    const double v_push = troop_->cruise_speed;
    for (SubLeaderPlan& sp : p.subleaders) {
      const std::size_t i = robot_index(*troop_, sp.robot);
      if (i >= obs.troop.size() || obs.troop[i].lost) continue;
      const Bypass b =
          rebuild_bypass(sp.origin, p.forward, sp.side, p.sigma, sp.k, sp.i_start, sp.i_end);
      const std::vector<Pose2> lobe = lobe_poses(obs, p, sp.robot);
      const Polyline way = lobe_way(b, sp.apogee);
      const bool on_lane = way.length() - way.project(obs.troop[i].pose.position()) <= kLaneReached;
      const bool in_way = lobe_holds_up(peer, lobe, scenario_.drive) ||
                          (on_lane && lobe_in_corridor(peer, c, lobe, scenario_.drive));
      if (in_way) sp.apogee = pushed_on(b, sp.apogee, v_push * scenario_.dt, kMaxLobePush);
      const Polyline path = lobe_way(b, sp.apogee);
      const double remaining = path.length() - path.project(obs.troop[i].pose.position());
      // Never slower than its bypass speed: a lobe early at its apogee drives
      // on along its lane (method/bypass_lane.h) rather than standing there.
      const double ceiling = lobe_speed_ceiling(path, path.length() - remaining, scenario_.drive);
      const double floor =
          bypass_speed(troop_->cruise_speed, c.speed * c.dir, p.forward, scenario_.drive);
      sp.speed = remaining > kLaneReached
                     ? synchronised_speed(remaining, ceiling, c, sp.apogee, floor)
                     : lane_speed(floor, c.speed * c.dir, p.forward);
      if (in_way) sp.speed = std::max(sp.speed, v_push);
    }
    return;
  }
  if (p.mode == TroopMode::unification) {
    // Still reuniting from an earlier bypass when a new troop has priority
    // (more than two troops): the troop cannot bypass it yet; it keeps short
    // of its corridor, or behind it, while its sets close up.
    if (p.maneuver == Maneuver::follow)
      p.speed_cap = follow_speed_cap(scenario_, *troop_, own, peer, risk_params(scenario_));
    else
      p.speed_cap = yield_speed_cap(scenario_, *troop_, obs.troop, peer, clearance);
    return;
  }
  // Yield and follow were latched at the decision; only a bypass is planned
  // anew every tick until it starts.
  if (p.maneuver == Maneuver::none || p.maneuver == Maneuver::pending) {
    const BypassSettings settings;
    const BypassCandidate cand =
        plan_troop_bypass(scenario_, *troop_, obs.troop, peer, p.alpha, settings);
    p.sigma = cand.sigma;
    p.forward = cand.forward;
    p.maneuver = Maneuver::pending;
    if (cand.start_now) {
      p.mode = TroopMode::bifurcation;
      p.maneuver = cand.maneuver;
      p.subleaders = cand.subleaders;
      p.assignments = cand.assignments;
      p.split_tick = obs.tick;
      bypass_around_ = peer.troop;
    }
  }
  if (p.maneuver == Maneuver::yield) {
    p.speed_cap = yield_speed_cap(scenario_, *troop_, obs.troop, peer, clearance);
  }
  if (p.maneuver == Maneuver::follow)
    p.speed_cap = follow_speed_cap(scenario_, *troop_, own, peer, risk_params(scenario_));
}

}  // namespace shoal
