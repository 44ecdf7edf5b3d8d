#include "method/troop_brain.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "control/avoidance.h"
#include "control/flocking.h"
#include "control/sbc.h"
#include "geometry/angle.h"
#include "geometry/clear_path.h"
#include "geometry/hull.h"
#include "method/arbitration.h"
#include "method/lorenz.h"
#include "method/risk.h"
#include "method/troop_claim.h"
#include "method/troop_plan.h"
#include "method/unification.h"

namespace shoal {
namespace {

// Closer than this to its goal a robot's final-approach speed is below the
// arrival speed anyway: it stops.
constexpr double kStopDistance = 0.002;
/// rad: inside the arrival radius a leader goes on only for a goal this near its nose.
constexpr double kArriveHalfAngle = 0.8;

// Parking among a parked troop: the centre-to-centre distance kept from its
// robots beyond two body radii, and the speed (slow: the gaps are narrow).
constexpr double kParkMargin = 0.006;
constexpr double kParkSpeed = 0.05;
constexpr double kParkHome = 0.05;      ///< m of path left: steer at the goal itself
constexpr double kParkStop = 0.015;     ///< m from the goal: stop (arrival is 0.03 m)
constexpr double kDetourMargin = 0.03;  ///< m beyond formation and body, round a parked troop
constexpr double kHomeRadius = 0.15;    ///< m: a follower of an arrived leader drives home
constexpr double kOutlineStep = 0.03;   ///< m between the points kept clear along a parked hull
constexpr double kReplanMove = 0.001;   ///< m a reuniting robot or its slot moves before a new plan
constexpr double kViaReached = 0.02;    ///< m from its corner: a reuniting robot has reached it

bool plan_has_roles(const LocalInfo& p) {
  return p.mode == TroopMode::bifurcation || p.mode == TroopMode::unification;
}

// The radius of a troop's formation about its centroid (its goals are the
// formation, placed at the target).
double formation_radius(const Scenario& s, const TroopSpec& t) {
  Vec2 c = Vec2::Zero();
  for (std::size_t i = 0; i < t.robots.size(); ++i) c += goal_pose(s, t, i).position();
  c /= static_cast<double>(std::max<std::size_t>(t.robots.size(), 1));
  double r = 0;
  for (std::size_t i = 0; i < t.robots.size(); ++i)
    r = std::max(r, (goal_pose(s, t, i).position() - c).norm());
  return r;
}

}  // namespace

TroopBrain::TroopBrain(const Scenario& s, RobotId self) : scenario_(s), self_(self) {
  troop_ = s.troop_of(self, &index_);
  if (!troop_) throw std::invalid_argument("robot " + std::to_string(self) + " is in no troop");
  plan_.troop = troop_->id;
  plan_.leader = troop_->robots.front();
  if (s.troops.size() > 2)
    for (const TroopSpec& t : s.troops) formation_radius_[t.id] = formation_radius(s, t);
}

std::size_t TroopBrain::leader_index(const std::vector<RobotState>& troop) const {
  for (std::size_t i = 0; i < troop.size(); ++i)
    if (!troop[i].lost) return i;
  return 0;
}

std::size_t TroopBrain::index_of(RobotId id) const {
  const auto& r = troop_->robots;
  return static_cast<std::size_t>(std::find(r.begin(), r.end(), id) - r.begin());
}

Needs TroopBrain::needs(Tick k, const std::vector<RobotState>& troop) const {
  Needs n;
  const std::size_t leader = leader_index(troop);
  n.leads = leader == index_;
  n.groups_prev = n.leads && k > 0 && scenario_.troops.size() > 1;
  // A follower needs the LocalInfo(k-1) of a leader that led at k-1 too: after
  // a succession the new leader published nothing at k-1.
  n.local_prev = !n.leads && k > 0 && prev_leader_ == leader;
  return n;
}

Decision TroopBrain::step(const Observation& obs) {
  if (obs.troop.size() != troop_->robots.size())
    throw std::invalid_argument("observation holds the wrong number of troop states");
  const std::size_t leader = leader_index(obs.troop);
  const bool leads = leader == index_;
  if (!leads && obs.local_prev) plan_ = *obs.local_prev;
  Decision d;
  d.command = finish(execute(obs, leader), obs.troop[index_], obs.tick);
  if (leads) {
    const Twist applied = from_wheels(d.command.wheels, scenario_.drive.half_axle);
    plan_ = coordinate(obs, applied);
    d.local = plan_;
    d.group = group_info(obs, applied, plan_);
    own_group_ = d.group;
  }
  prev_leader_ = leader;
  return d;
}

WheelCommand TroopBrain::finish(const Twist& desired, const RobotState& me, Tick k) const {
  WheelCommand c;
  c.id = self_;
  c.tick = k;
  if (me.arrived || me.lost) return c;  // latched: an arrived robot stays put
  const Avoided a = avoid_collisions(desired, me.rays, scenario_.avoidance);
  c.wheels = to_wheels(saturate(a.u, scenario_.drive), scenario_.drive.half_axle);
  c.avoiding = a.active;
  return c;
}

// ---------------------------------------------------------------- motion

Twist TroopBrain::execute(const Observation& obs, std::size_t leader) {
  const RobotState& me = obs.troop[index_];
  const LocalInfo& p = plan_;
  const Assignment* mine = nullptr;
  std::size_t anchor = leader;  // the robot on the route: every slot is relative to it
  if (plan_has_roles(p))
    for (const Assignment& a : p.assignments) {
      if (a.robot == self_) mine = &a;
      if (a.role == Role::route) {
        const std::size_t i = index_of(a.robot);
        if (i < obs.troop.size() && !obs.troop[i].lost) anchor = i;
      }
    }
  if (p.maneuver == Maneuver::park) return drive_park(me, p.peer);
  const Role role = mine ? mine->role : (index_ == anchor ? Role::route : Role::slot);
  const auto slot_or_route = [&]() -> Twist {
    if (index_ == anchor) return drive_route(me, p.speed_cap, p.route_shift);
    on_route_ = false;
    const RobotState& ref = obs.troop[anchor];
    const Slot slot = slot_relative(troop_->formation, anchor, index_, scenario_.sbc.d);
    // An arrived leader may stand turned (it stops short rather than circle its
    // goal): the slots that are the followers' goals hang off its goal pose.
    if (ref.arrived) {
      // Near its goal a follower turned away from its leader's heading would
      // stop with its control point on the slot and its axle up to 2 d off.
      const Pose2 goal = goal_pose(scenario_, *troop_, index_);
      if (std::hypot(goal.x - me.pose.x, goal.y - me.pose.y) < kHomeRadius)
        return drive_home(me, std::min(troop_->cruise_speed, kParkSpeed));
      return sbc_command(goal_pose(scenario_, *troop_, anchor), Twist{}, me.pose, slot,
                         scenario_.sbc, scenario_.drive);
    }
    return sbc_command(ref.pose, ref.applied, me.pose, slot, scenario_.sbc, scenario_.drive);
  };
  switch (role) {
    case Role::route:
      return slot_or_route();
    case Role::slot:
    case Role::set_lead:
      if (mine && mine->hold && index_ != anchor) {
        on_route_ = false;
        return {};
      }
      // (A corner reached already, on a plan not yet renewed: on to the slot.)
      if (mine && mine->via && index_ != anchor &&
          (*mine->via - me.pose.position()).norm() > kViaReached) {
        on_route_ = false;
        return drive_at(me, *mine->via, troop_->cruise_speed);
      }
      return slot_or_route();
    case Role::bypass:
      for (const SubLeaderPlan& sp : p.subleaders)
        if (sp.robot == self_) {
          on_route_ = false;
          return drive_bypass(me, sp, p.split_tick);
        }
      return slot_or_route();
    case Role::flock: {
      const std::size_t ref = index_of(mine->ref);
      if (ref >= obs.troop.size() || obs.troop[ref].lost) return slot_or_route();
      on_route_ = false;
      const double theta_f = std::atan2(p.forward.y(), p.forward.x());
      return flock_command(obs.troop[ref].pose, obs.troop[ref].applied, me.pose, mine->l_d,
                           mine->psi_d, theta_f, scenario_.sbc, scenario_.drive);
    }
  }
  return {};
}

Twist TroopBrain::drive_route(const RobotState& st, double speed_cap, double shift) {
  const Pose2 goal = goal_pose(scenario_, *troop_, index_);
  // On its goal already (a leader elected there): no route to build.
  if (std::hypot(goal.x - st.pose.x, goal.y - st.pose.y) < kStopDistance) return {};
  if (route_for_ != index_) {
    // A new leader (at start, or by succession) drives straight to its own goal.
    route_from_ = st.pose.position();
    route_for_ = index_;
    route_.reset();
  }
  if (detour_ != std::nullopt && !route_is_detour_) {
    route_ = PathFollower(detour_->resampled(0.05), scenario_.frenet);
    route_is_detour_ = true;
    on_route_ = false;
  } else if (!detour_ && route_is_detour_) {
    // Past the parked troop: a fresh straight line from here.
    route_from_ = st.pose.position();
    route_.reset();
    route_is_detour_ = false;
  }
  if (!route_ || (shift != route_shift_ && !route_is_detour_)) {
    // keep-right drives the same line shifted sideways (+ left).
    const Vec2 along = (goal.position() - route_from_).normalized();
    const Vec2 n(-along.y(), along.x());
    route_ = PathFollower(
        Polyline::straight(route_from_ + shift * n, goal.position() + shift * n).resampled(0.05),
        scenario_.frenet);
    route_shift_ = shift;
    on_route_ = false;
  }
  if (!on_route_) {
    // Back on the route (after a bypass, a shift or a succession): the virtual
    // target restarts at the robot's projection, not where it was left.
    route_->reset(route_->path().project(st.pose.position()));
    on_route_ = true;
  }
  const double dist = std::hypot(goal.x - st.pose.x, goal.y - st.pose.y);
  double v = std::min(troop_->cruise_speed, scenario_.method.final_gain * dist);
  if (speed_cap >= 0) v = std::min(v, speed_cap);
  // Pushed past its goal (local avoidance around a troop waiting there), a
  // leader would follow the route's end on and on: it turns back to the goal.
  const Vec2 along = (goal.position() - route_from_).normalized();
  const double beyond = along.dot(st.pose.position() - goal.position());
  const double err = wrap_pi(std::atan2(goal.y - st.pose.y, goal.x - st.pose.x) - st.pose.theta);
  if (dist > scenario_.method.arrive_radius && beyond > scenario_.method.arrive_radius)
    return drive_home(st, v);
  // Inside the arrival radius with the goal well off its nose, a leader would
  // circle it on arcs it cannot tighten (and drag its followers round): it stops.
  if (dist < scenario_.method.arrive_radius && std::abs(err) > kArriveHalfAngle) return {};
  Twist u{};
  if (dist > kStopDistance) u = route_->step(st.pose, v, scenario_.dt);
  if (u.v < 0) u = {};  // a leader that would need v < 0 stops
  return u;
}

Twist TroopBrain::drive_bypass(const RobotState& st, const SubLeaderPlan& sp, Tick split_tick) {
  if (bypass_for_ != split_tick || !bypass_) {
    const Bypass b =
        rebuild_bypass(sp.origin, plan_.forward, sp.side, plan_.sigma, sp.k, sp.i_start, sp.i_end);
    bypass_ = PathFollower(b.path(), scenario_.frenet);
    bypass_->reset(bypass_->path().project(st.pose.position(), 0, 0.1));
    bypass_for_ = split_tick;
  }
  const double remaining = bypass_->remaining();
  // Hold at the apogee (the path's end) until the troop's leader calls unification.
  if (remaining < kStopDistance) return {};
  const double v =
      std::min(sp.speed, scenario_.method.final_gain * remaining + scenario_.drive.v_min);
  Twist u = bypass_->step(st.pose, std::min(v, sp.speed), scenario_.dt);
  if (u.v < 0) u = {};
  return u;
}

Twist TroopBrain::drive_park(const RobotState& st, TroopId parked) {
  const Pose2 goal = goal_pose(scenario_, *troop_, index_);
  if (park_for_ != parked) {
    // Planned once, from where the robot is when its troop starts to park:
    // around the parked troop's robots and its own troop's other goals.
    std::vector<Vec2> standing;
    for (const TroopSpec& t : scenario_.troops) {
      if (t.id != parked && t.id != troop_->id) continue;
      for (std::size_t i = 0; i < t.robots.size(); ++i)
        if (t.id == parked || i != index_)
          standing.push_back(goal_pose(scenario_, t, i).position());
    }
    ClearPathParams cp;
    cp.hard = 2 * scenario_.drive.body_radius + kParkMargin;
    const auto path = plan_clear_path(st.pose.position(), goal.position(), standing, cp);
    park_ = PathFollower(path ? *path : Polyline::straight(st.pose.position(), goal.position()),
                         scenario_.frenet);
    park_for_ = parked;
  }
  const double v = std::min(troop_->cruise_speed, kParkSpeed);
  // The last few centimetres: straight at the goal.
  if (park_->remaining() < kParkHome) return drive_home(st, v);
  const double dist = std::hypot(goal.x - st.pose.x, goal.y - st.pose.y);
  Twist u = park_->step(st.pose, std::min(v, scenario_.method.final_gain * dist), scenario_.dt);
  if (u.v < 0) u = {};
  return u;
}

Twist TroopBrain::drive_home(const RobotState& st, double v) const {
  const Pose2 goal = goal_pose(scenario_, *troop_, index_);
  const double dist = std::hypot(goal.x - st.pose.x, goal.y - st.pose.y);
  // Well inside the arrival radius the robot just stops: a goal met at an
  // angle would otherwise be circled in a place with no room.
  if (dist < kParkStop) return {};
  const double err = wrap_pi(std::atan2(goal.y - st.pose.y, goal.x - st.pose.x) - st.pose.theta);
  if (dist < scenario_.method.arrive_radius && std::abs(err) > kArriveHalfAngle) return {};
  return drive_at(st, goal.position(), std::min(v, scenario_.method.final_gain * dist));
}

Twist TroopBrain::drive_at(const RobotState& st, const Vec2& point, double v) const {
  const double err =
      wrap_pi(std::atan2(point.y() - st.pose.y, point.x() - st.pose.x) - st.pose.theta);
  return {std::max(scenario_.drive.v_min, v * std::cos(err)), 4.0 * err};
}

// ---------------------------------------------------------- coordination

LocalInfo TroopBrain::coordinate(const Observation& obs, const Twist& applied) {
  LocalInfo p = plan_;
  const RobotState& me = obs.troop[index_];
  p.troop = troop_->id;
  p.tick = obs.tick;
  p.leader = self_;
  p.leader_pose = me.pose;
  p.leader_twist = applied;
  decide(p, obs);
  if (p.mode == TroopMode::unification) unify(p, obs);
  if (me.arrived && in_formation(p.mode)) p.mode = TroopMode::arrived;
  go_round_parked(obs, p.mode);
  end_detour(obs, p.mode);
  return p;
}

// More than two troops: in a cluster a troop answers one decision (the active
// troop the priority troop only), so a troop parked on its way may be named
// in none; it is gone round all the same, unless the troop is to park among it.
void TroopBrain::go_round_parked(const Observation& obs, TroopMode mode) {
  if (scenario_.troops.size() < 3 || scenario_.strategy != Strategy::lorenz || detour_around_ ||
      !own_group_)
    return;
  if (mode != TroopMode::maintenance && mode != TroopMode::reaching &&
      mode != TroopMode::unification)
    return;
  const double r = scenario_.drive.body_radius;
  for (const GroupInfo& g : obs.groups_prev)
    if (g.mode == TroopMode::arrived && !way_past_parked_clear(*own_group_, g, r) &&
        !parks_among(*own_group_, g, risk_params(scenario_).clearance) &&
        plan_detour(*own_group_, g))
      return;
}

// The leader's path round the parked troop's robots, keeping its formation's
// radius plus a body and a margin from each of them: the followers in their
// slots then pass clear too.
bool TroopBrain::plan_detour(const GroupInfo& own, const GroupInfo& parked) {
  std::vector<Vec2> standing;
  for (const auto& h : parked.hull) standing.push_back(h.pose.position());
  if (standing.empty()) return false;
  const auto f = formation_radius_.find(troop_->id);
  const double reach = f != formation_radius_.end() ? f->second : own.hull_radius;
  ClearPathParams cp;
  cp.hard = reach + 2 * scenario_.drive.body_radius + kDetourMargin;
  cp.soft = cp.hard + kDetourMargin;
  cp.cell = 0.02;
  // The grid spans start and goal and this much round them: room to pass a
  // troop parked on the straight way at its hard distance.
  cp.margin = cp.soft + 2 * reach + 0.3;
  const Vec2 from = own.leader_pose.position();
  const Vec2 goal = goal_pose(scenario_, *troop_, index_).position();  // the leader's own
  if ((goal - from).norm() < 0.1) return false;
  const auto path = plan_clear_path(from, goal, standing, cp);
  if (!path) return false;
  detour_ = *path;
  detour_around_ = parked.troop;
  return true;
}

// The detour ends once the straight way on is clear of the parked troop (or
// the troop has gone, or split to bypass another).
void TroopBrain::end_detour(const Observation& obs, TroopMode mode) {
  if (!detour_around_ || !own_group_) return;
  const GroupInfo* parked = nullptr;
  for (const GroupInfo& g : obs.groups_prev)
    if (g.troop == detour_around_) parked = &g;
  const bool whole = mode == TroopMode::maintenance || mode == TroopMode::reaching ||
                     mode == TroopMode::unification;
  if (parked && whole && !way_past_parked_clear(*own_group_, *parked, scenario_.drive.body_radius))
    return;
  detour_.reset();
  detour_around_ = 0;
}

void TroopBrain::decide(LocalInfo& p, const Observation& obs) {
  if (!own_group_) return;
  const GroupInfo& own = *own_group_;
  const RiskParams rp = risk_params(scenario_);
  const double v_ceiling = speed_ceiling(0, scenario_.drive);
  const PriorityWeights w;
  const GroupInfo* peer = nullptr;
  // Only the pair stamped k - 1 decides (section 5): the peer decides from the
  // very same pair. An older sample (realtime delivers the newest it has) decides
  // nothing: the leader holds.
  const auto fresh = [&](const GroupInfo& g) {
    return g.tick + 1 == obs.tick && own.tick + 1 == obs.tick;
  };
  // Parking robots are on their own paths: nothing to decide for the troop.
  if (p.maneuver == Maneuver::park) return;
  if (arbitrated(p, obs)) return;
  if (!p.risk) {
    for (const GroupInfo& g : obs.groups_prev) {
      if (!fresh(g)) continue;
      // A troop bound by a cluster's arbitration is that cluster's business.
      if (arbiter_ && arbiter_->of(g.troop)) continue;
      // Beside a parked troop it must park among, a troop has nothing to go
      // around (and the parked one nothing to decide): its robots find their
      // own way in when its formation cannot slide in whole.
      // (The baselines keep to formation and local avoidance here too.)
      if (scenario_.strategy == Strategy::lorenz && parking_pair(own, g, rp.clearance)) {
        if (in_formation(p.mode) && parks_among(own, g, rp.clearance) &&
            !way_past_parked_clear(own, g, scenario_.drive.body_radius)) {
          p.maneuver = Maneuver::park;
          p.peer = g.troop;
          p.speed_cap = -1;
          return;
        }
        continue;
      }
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
      p.maneuver = Maneuver::none;
      if (!p.priority && scenario_.strategy == Strategy::lorenz) {
        if (res == Resolution::yield) p.maneuver = Maneuver::yield;
        if (res == Resolution::follow) p.maneuver = Maneuver::follow;
      }
      break;
    }
  } else {
    for (const GroupInfo& g : obs.groups_prev)
      if (g.troop == p.peer && fresh(g)) peer = &g;
    if (!peer) return;  // no sample of the peer for k - 1: hold, decide nothing
    const GroupInfo& P = p.priority ? own : *peer;
    const GroupInfo& N = p.priority ? *peer : own;
    if (decision_cleared(P, N, follows_, rp, scenario_.drive.body_radius,
                         scenario_.strategy == Strategy::lorenz)) {
      cleared_epoch_ = p.epoch;
      cleared_priority_[p.peer] = P.troop;
      clear_risk(p);
      return;
    }
  }
  if (p.risk && peer) maneuver(p, obs, *peer);
}

// A risk is over: the troop goes back to its own way (a bypass to its reunion).
void TroopBrain::clear_risk(LocalInfo& p) {
  p.risk = false;
  p.priority = false;
  p.epoch = 0;
  p.speed_cap = -1;
  p.route_shift = 0;
  p.maneuver = Maneuver::none;
  if (p.mode == TroopMode::bifurcation) p.mode = TroopMode::unification;
}

// More than two troops in one risk cluster (ALGORITHM.md section 5): every
// leader runs the same Arbiter on the same samples stamped k - 1 (the
// coordinator's rule, as its fallback), so they agree on the priority troop,
// the active one and those on standby. Returns whether the cluster decided.
bool TroopBrain::arbitrated(LocalInfo& p, const Observation& obs) {
  if (scenario_.troops.size() < 3 || scenario_.strategy != Strategy::lorenz) return false;
  const GroupInfo& own = *own_group_;
  if (!arbiter_) arbiter_.emplace(arbiter_params(scenario_));
  std::vector<GroupInfo> groups = obs.groups_prev;
  groups.push_back(own);
  std::vector<TroopId> live;
  for (const GroupInfo& g : groups) live.push_back(g.troop);
  // A sample of k - 1 missing (realtime): the arbitrations in force hold.
  const Tick stamp = obs.tick - 1;
  if (own.tick == stamp) arbiter_->update(stamp, groups, live);
  // A live coordinator's word stands over the fallback's (and is carried on by
  // it, should the coordinator be lost).
  if (obs.arbitrations_prev)
    for (const Arbitration& c : *obs.arbitrations_prev) {
      const auto m = c.members();
      if (std::binary_search(m.begin(), m.end(), troop_->id)) arbiter_->adopt(c);
    }
  const Arbitration* a = arbiter_->of(troop_->id);
  const auto sample_of = [&](TroopId t) -> const GroupInfo* {
    for (const GroupInfo& g : obs.groups_prev)
      if (g.troop == t) return &g;
    return nullptr;
  };
  if (!a) {
    yield_room_ = 0;
    if (obeyed_epoch_ == 0) return false;
    // Through: back to the troop's own way, as when a two-troop risk clears.
    cleared_epoch_ = std::max(cleared_epoch_, p.epoch);
    if (obeyed_priority_ != troop_->id) cleared_priority_[obeyed_priority_] = obeyed_priority_;
    obeyed_epoch_ = 0;
    // Half-way round a troop it has not yet cleared, the troop goes on with
    // that bypass as a two-troop decision (echoed, so that troop inherits it).
    if (const GroupInfo* B = unfinished_bypass(p, obs)) {
      p.risk = true;
      p.priority = false;
      p.peer = B->troop;
      follows_ = false;
      return false;
    }
    clear_risk(p);
    return false;
  }
  // (A decision whose active troop was handed over keeps its epoch.)
  const bool fresh_decision = obeyed_epoch_ != a->epoch || obeyed_active_ != a->active;
  obeyed_epoch_ = a->epoch;
  obeyed_active_ = a->active;
  obeyed_priority_ = a->priority;
  p.risk = true;
  p.epoch = a->epoch;
  const double r = scenario_.drive.body_radius;
  const RiskParams rp = risk_params(scenario_);
  // Room for the lobes of a bypass around the priority troop: a troop that
  // waits for it keeps the widest other member's formation (plus clearance)
  // farther back than its corridor's edge, so that nobody's lobe comes down on
  // it. (The formation from the scenario, not the current hull: a hull spread
  // by a bypass would move the line past a troop already waiting.)
  yield_room_ = 0;
  for (TroopId t : a->members())
    if (t != a->priority && t != troop_->id)
      if (auto f = formation_radius_.find(t); f != formation_radius_.end())
        yield_room_ = std::max(yield_room_, 2 * f->second + rp.clearance);
  if (a->priority == troop_->id) {
    p.priority = true;
    p.peer = a->active;
    if (fresh_decision) {
      p.maneuver = Maneuver::none;
      p.speed_cap = -1;
      if (p.mode == TroopMode::bifurcation) p.mode = TroopMode::unification;
    }
    return true;
  }
  p.priority = false;
  if (p.mode == TroopMode::arrived) {
    // An arrived troop stands where it ends, whatever its role: the others go round it.
    p.peer = a->priority;
    p.maneuver = Maneuver::none;
    p.speed_cap = -1;
    return true;
  }
  // Half-way round a troop (the priority one, or one an earlier arbitration
  // had it avoid), a troop finishes that bypass before it takes another role:
  // its lobes cannot come back across that troop's corridor.
  if (const GroupInfo* B = unfinished_bypass(p, obs)) {
    p.peer = B->troop;
    maneuver(p, obs, *B);
    return true;
  }
  p.peer = a->priority;
  const GroupInfo* P = sample_of(a->priority);
  if (!P) return true;  // hold: nothing to steer by this tick
  // A troop on standby already inside the priority troop's corridor, or too
  // close to stop short of it, cannot wait safely: it is made active too.
  // Once the priority troop is through against it, a troop reunites and
  // waits with the others until the cluster is arbitrated again.
  const bool through = decision_cleared(*P, own, a->active == troop_->id && a->follows, rp, r);
  // (Not one that stands past the end of the priority troop's travel.)
  const bool made_active =
      !through && a->active != troop_->id && !beyond_travel(own, *P, r, rp.clearance) &&
      (made_active_epoch_ == a->epoch || cannot_wait(own, *P, r, rp.clearance));
  if (!through && (a->active == troop_->id || made_active)) {
    // The two-troop method against the priority troop, priority forced.
    if (fresh_decision || (made_active && made_active_epoch_ != a->epoch)) {
      made_active_epoch_ = made_active ? a->epoch : 0;
      p.alpha = meeting_angle(*P, own);
      p.f_self = priority_score(own, speed_ceiling(0, scenario_.drive), scenario_.energy.e0, {});
      p.f_peer = priority_score(*P, speed_ceiling(0, scenario_.drive), scenario_.energy.e0, {});
      follows_ = a->follows;
      const Resolution res = resolution_of(*P, own, p.alpha, r, rp.clearance);
      p.maneuver = res == Resolution::yield    ? Maneuver::yield
                   : res == Resolution::follow ? Maneuver::follow
                                               : Maneuver::none;
      p.speed_cap = -1;
    }
    maneuver(p, obs, *P);
    return true;
  }
  // On standby: halt in formation short of the priority troop's corridor and
  // of the active troop's, or keep behind them in the same direction.
  if (p.mode == TroopMode::bifurcation) p.mode = TroopMode::unification;
  p.maneuver = Maneuver::yield;
  double cap = -1;
  const auto hold_for = [&](const GroupInfo& q) {
    const double alpha = meeting_angle(q, own);
    double c = -1;
    if (resolution_of(q, own, alpha, r, rp.clearance) == Resolution::follow) {
      c = follow_speed_cap(scenario_, *troop_, own, q, rp);
    } else {
      // Outside the room left for the lobes already: it halts where it is,
      // rather than close in on the crossing, where the next troop to go
      // would need the room.
      c = yield_cap(obs, q, true);
    }
    if (c >= 0) cap = cap < 0 ? c : std::min(cap, c);
  };
  hold_for(*P);
  if (const GroupInfo* A = a->active ? sample_of(a->active) : nullptr) hold_for(*A);
  p.speed_cap = cap;
  return true;
}

// The troop this one is half-way round, while that bypass has not cleared.
const GroupInfo* TroopBrain::unfinished_bypass(const LocalInfo& p, const Observation& obs) const {
  if (p.mode != TroopMode::bifurcation || bypass_around_ == 0) return nullptr;
  for (const GroupInfo& g : obs.groups_prev)
    if (g.troop == bypass_around_)
      return decision_cleared(g, *own_group_, false, risk_params(scenario_),
                              scenario_.drive.body_radius)
                 ? nullptr
                 : &g;
  return nullptr;
}

// The speed cap that stops short of q's corridor, keeping the room left for
// the lobes of a bypass (in a cluster); `halt_outside`: once outside that
// line, stop where it stands. Already inside the room: stop short of the
// corridor itself.
double TroopBrain::yield_cap(const Observation& obs, const GroupInfo& q, bool halt_outside) const {
  const double clearance = risk_params(scenario_).clearance;
  const double wide = yield_speed_cap(scenario_, *troop_, obs.troop, q, clearance + yield_room_);
  if (wide >= 0) return halt_outside ? 0 : wide;
  return yield_room_ > 0 ? yield_speed_cap(scenario_, *troop_, obs.troop, q, clearance) : wide;
}

// Once P has passed N, the circles of two troops that go on side by side or
// one behind the other may still overlap for a while; while the last priority
// troop of the pair stays ahead of the other, that is the old risk, already
// answered, not a new one (both leaders remember the same cleared decision).
bool TroopBrain::still_passed(const GroupInfo& own, const GroupInfo& peer) const {
  const auto it = cleared_priority_.find(peer.troop);
  if (it == cleared_priority_.end()) return false;
  const bool own_was_priority = it->second == own.troop;
  return priority_has_passed(own_was_priority ? own : peer, own_was_priority ? peer : own,
                             risk_params(scenario_).clearance);
}

void TroopBrain::maneuver(LocalInfo& p, const Observation& obs, const GroupInfo& peer) {
  const GroupInfo& own = *own_group_;
  const double r = scenario_.drive.body_radius;
  const double clearance = 2 * r + 0.05;
  switch (scenario_.strategy) {
    case Strategy::none:
      return;
    case Strategy::keep_right:
      p.maneuver = Maneuver::keep_right;
      p.route_shift = -(own.hull_radius + peer.hull_radius + 2 * r + clearance) / 2;
      return;
    case Strategy::lorenz:
      break;
  }
  if (p.priority) return;  // the priority troop never changes its behaviour
  if (peer.mode == TroopMode::arrived && scenario_.troops.size() > 2 && in_formation(p.mode) &&
      (detour_around_ == peer.troop || way_past_parked_clear(own, peer, r) ||
       plan_detour(own, peer))) {
    // Round a parked troop on a planned path, in formation (or straight on,
    // the way being clear already): a Lorenz lobe is timed and sized on P's
    // motion, and a parked P never passes it.
    p.maneuver = Maneuver::none;
    p.speed_cap = -1;
    return;
  }
  if (peer.mode == TroopMode::arrived && scenario_.troops.size() > 2 &&
      p.mode == TroopMode::bifurcation) {
    // The troop being gone round has parked: the lobes wait at their apogee
    // for it to pass, which it never will. The troop reunites and goes round
    // it in formation, as one that meets it parked.
    p.mode = TroopMode::unification;
    p.maneuver = Maneuver::none;
    bypass_around_ = 0;
  }
  const Corridor c = corridor_of(peer, r);
  if (p.mode == TroopMode::bifurcation) {
    for (SubLeaderPlan& sp : p.subleaders) {
      const std::size_t i = index_of(sp.robot);
      if (i >= obs.troop.size() || obs.troop[i].lost) continue;
      const Bypass b =
          rebuild_bypass(sp.origin, p.forward, sp.side, p.sigma, sp.k, sp.i_start, sp.i_end);
      const Polyline path = b.path();
      const double remaining = path.length() - path.project(obs.troop[i].pose.position());
      const bool overtaken = sector_of(p.alpha) == Sector::same_direction;
      sp.speed = synchronised_speed(scenario_, remaining, b.max_curvature(), c, sp.apogee,
                                    overtaken ? troop_->cruise_speed : scenario_.drive.v_min);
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
    BypassSettings settings;
    settings.overtaken = sector_of(p.alpha) == Sector::same_direction;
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
    p.speed_cap = yield_cap(obs, peer, false);
  }
  if (p.maneuver == Maneuver::follow)
    p.speed_cap = follow_speed_cap(scenario_, *troop_, own, peer, risk_params(scenario_));
}

void TroopBrain::unify(LocalInfo& p, const Observation& obs) {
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
  const std::size_t l0 = leader_index(troop);
  const double theta = troop[l0].pose.theta;
  p.forward = {std::cos(theta), std::sin(theta)};
  // The original leader slows so that the other sets can catch up (and stays
  // under a standby's cap).
  const double slow = 0.5 * troop_->cruise_speed;
  p.speed_cap = p.speed_cap >= 0 ? std::min(p.speed_cap, slow) : slow;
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
        const Slot rel = slot_relative(troop_->formation, *lead, i, scenario_.sbc.d);
        a.l_d = rel.l;
        a.psi_d = rel.psi;
      }
      p.assignments.push_back(a);
    }
  }
  route_reunion_round_parked(p, obs, sets);
  hold_reunion_short_of(p, obs);
}

// The index of the robot an Assignment makes steer for its own slot in
// unification (its own set's robots, singletons, set leaders; not the
// leader on the route), or troop.size() for any other.
std::size_t TroopBrain::steers_alone(const Assignment& a, const std::vector<RobotState>& troop,
                                     std::size_t l0) const {
  if (a.role != Role::slot && a.role != Role::set_lead) return troop.size();
  const std::size_t i = index_of(a.robot);
  return i == l0 ? troop.size() : std::min(i, troop.size());
}

// Where robot i's control point belongs, its slot behind the leader l0.
Vec2 TroopBrain::slot_of(const std::vector<RobotState>& troop, std::size_t l0,
                         std::size_t i) const {
  return slot_point(troop[l0].pose, slot_relative(troop_->formation, l0, i, scenario_.sbc.d));
}

// More than two troops: a troop still reuniting when it has to avoid a new
// moving troop (as a cluster's active troop, on standby, or in a two-troop
// decision) caps only its leader's speed; a set whose way to its slot crosses that troop's
// corridor would drive across it (eight-random seed 1 under another choice of
// active troop). It waits where it is until the troop has passed. (Not one
// already inside the corridor: waiting there is worse than getting out.)
void TroopBrain::hold_reunion_short_of(LocalInfo& p, const Observation& obs) const {
  if (scenario_.troops.size() < 3 || scenario_.strategy != Strategy::lorenz) return;
  if (!p.risk || p.priority) return;
  const GroupInfo* P = nullptr;
  for (const GroupInfo& g : obs.groups_prev)
    if (g.troop == p.peer && g.mode != TroopMode::arrived) P = &g;
  if (!P) return;
  const double r = scenario_.drive.body_radius;
  const Corridor c = corridor_of(*P, r);
  const double keep = r + risk_params(scenario_).clearance;
  const auto& troop = obs.troop;
  const std::size_t l0 = leader_index(troop);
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
void TroopBrain::route_reunion_round_parked(LocalInfo& p, const Observation& obs,
                                            const std::vector<int>& sets) {
  if (scenario_.troops.size() < 3 || scenario_.strategy != Strategy::lorenz) return;
  std::vector<Vec2> parked;
  for (const GroupInfo& g : obs.groups_prev)
    if (g.mode == TroopMode::arrived)
      for (const Vec2& c : parked_outline(g, kOutlineStep)) parked.push_back(c);
  if (parked.empty()) return;
  const auto& troop = obs.troop;
  const std::size_t l0 = leader_index(troop);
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
    ReunionMemo& m = reunion_memo_[a.robot];
    if (!m.valid || (m.from - from).norm() > kReplanMove || (m.to - to).norm() > kReplanMove ||
        m.parked != parked.size() || m.hard != hard)
      m = {true, from, to, parked.size(), hard, reunion_via(from, to, parked, hard)};
    a.via = m.via;
  }
}

GroupInfo TroopBrain::group_info(const Observation& obs, const Twist& u, const LocalInfo& p) const {
  GroupInfo g;
  const RobotState& me = obs.troop[index_];
  g.troop = troop_->id;
  g.tick = obs.tick;
  g.leader = self_;
  g.target = troop_->target;
  g.initial_distance = (troop_->target - troop_->start.position()).norm();
  g.remaining_distance = (troop_->target - me.pose.position()).norm();
  g.cruise_speed = troop_->cruise_speed;
  g.leader_pose = me.pose;
  g.leader_twist = u;
  std::vector<Vec2> pts;
  std::vector<std::size_t> which;
  for (std::size_t i = 0; i < obs.troop.size(); ++i) {
    g.energy += obs.troop[i].energy;
    if (obs.troop[i].lost) continue;
    pts.push_back(obs.troop[i].pose.position());
    which.push_back(i);
  }
  g.size = static_cast<std::uint32_t>(pts.size());
  const HullSummary h = summarize_hull(pts);
  for (std::size_t k : h.indices) {
    if (g.hull.size() == kMaxHullPostures) break;
    g.hull.push_back({obs.troop[which[k]].id, obs.troop[which[k]].pose});
  }
  g.centroid = h.centroid;
  g.hull_radius = h.radius;
  // A cluster's arbitration is not a two-troop decision: nothing to inherit.
  const bool pairwise = p.risk && obeyed_epoch_ == 0;
  g.decision_epoch = pairwise ? p.epoch : 0;
  g.decision_peer = pairwise ? p.peer : 0;
  g.decision_priority = pairwise ? (p.priority ? troop_->id : p.peer) : 0;
  g.mode = p.mode;
  g.claim = troop_claim(scenario_, *troop_, obs.troop, p, way_ahead(me), obs.tick);
  return g;
}

std::vector<Vec2> TroopBrain::way_ahead(const RobotState& me) const {
  const Vec2 here = me.pose.position();
  std::vector<Vec2> way{here};
  if (detour_ && route_is_detour_) {
    const std::vector<Vec2>& pts = detour_->points();
    std::size_t near = 0;
    for (std::size_t i = 1; i < pts.size(); ++i)
      if ((pts[i] - here).squaredNorm() < (pts[near] - here).squaredNorm()) near = i;
    way.insert(way.end(), pts.begin() + static_cast<std::ptrdiff_t>(near) + 1, pts.end());
    return way;
  }
  way.push_back(goal_pose(scenario_, *troop_, index_).position());
  return way;
}

}  // namespace shoal
