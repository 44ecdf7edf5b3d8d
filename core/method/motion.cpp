#include "method/motion.h"

#include "geometry/polyline.h"
#include "method/claim_planner.h"
#include "method/troop_claim.h"

#include <algorithm>
#include <cmath>

#include "control/flocking.h"
#include "control/sbc.h"
#include "geometry/angle.h"
#include "geometry/clear_path.h"
#include "method/catch_up.h"
#include "method/follower_room.h"
#include "method/goal_handover.h"
#include "method/reunion.h"
#include "method/risk.h"
#include "method/troop_brain.h"
#include "method/troop_plan.h"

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
constexpr double kParkHome = 0.05;    ///< m of path left: steer at the goal itself
constexpr double kParkStop = 0.015;   ///< m from the goal: stop (arrival is 0.03 m)
constexpr double kHomeRadius = 0.15;  ///< m: a follower of an arrived leader drives home
// A troop-mate heading within acos(kAlongMate) of a follower's way moves on
// along it, and is followed; one heading further off crosses it or comes
// against it, and is gone round (see slot_or_route).
constexpr double kAlongMate = 0.5;
// m between the points of a detour checked for room (detour_clear_of).
constexpr double kDetourCheckStep = 0.01;

bool plan_has_roles(const LocalInfo& p) {
  return p.mode == TroopMode::bifurcation || p.mode == TroopMode::unification;
}

}  // namespace

std::size_t robot_index(const TroopSpec& t, RobotId id) {
  const auto& r = t.robots;
  return static_cast<std::size_t>(std::find(r.begin(), r.end(), id) - r.begin());
}

double formation_radius(const Scenario& s, const TroopSpec& t) {
  const std::vector<Pose2> goals = goal_poses(s, t);
  Vec2 c = Vec2::Zero();
  for (std::size_t i = 0; i < t.robots.size(); ++i) c += goals[i].position();
  c /= static_cast<double>(std::max<std::size_t>(t.robots.size(), 1));
  double r = 0;
  for (std::size_t i = 0; i < t.robots.size(); ++i)
    r = std::max(r, (goals[i].position() - c).norm());
  return r;
}

double wreck_keep(const Scenario& s) {
  return wreck_keep(s.drive);
}

std::vector<Pose2> goals_given_losses(const Scenario& s, const std::vector<Pose2>& own,
                                      const std::vector<RobotState>& troop,
                                      const std::vector<std::pair<RobotId, Vec2>>& wrecks) {
  // Nothing lost, nothing moved (goals_given_wrecks keeps every goal).
  if (troop.size() != own.size() || wrecks.empty()) return own;
  std::vector<Vec2> at;
  at.reserve(wrecks.size());
  for (const auto& w : wrecks) at.push_back(w.second);
  return goals_given_wrecks(own, troop, at, s.drive);
}

double pass_keep(const Scenario& s) {
  return 2 * s.drive.body_radius + kPassMargin;
}

double standing_keep(const Scenario& s) {
  return pass_keep(s);
}

std::vector<Vec2> standing_near(const std::vector<GroupInfo>& groups, const Vec2& at,
                                const ClaimParams& p) {
  // Spaced no wider than a robot's keep, so that none passes between two.
  const double step = 2 * p.body_radius;
  std::vector<Vec2> out;
  for (const GroupInfo& g : groups) {
    if (g.mode != TroopMode::arrived && !is_standing_claim(g.claim, p)) continue;
    for (const Vec2& q : parked_outline(g, step))
      if ((q - at).norm() <= kStandingReach) out.push_back(q);
  }
  std::stable_sort(out.begin(), out.end(), [&](const Vec2& a, const Vec2& b) {
    return (a - at).squaredNorm() < (b - at).squaredNorm();
  });
  if (out.size() > kMaxStanding) out.resize(kMaxStanding);
  return out;
}

std::vector<std::pair<RobotId, Vec2>> wrecks_in(const Observation& obs) {
  std::vector<std::pair<RobotId, Vec2>> out = obs.wrecks;
  for (const RobotState& st : obs.troop)
    if (st.lost &&
        std::none_of(out.begin(), out.end(), [&](const auto& w) { return w.first == st.id; }))
      out.emplace_back(st.id, st.pose.position());
  return out;
}

TroopMotion::TroopMotion(const Scenario& s, const TroopSpec& t, std::size_t index)
    : scenario_(s),
      troop_(&t),
      index_(index),
      axles_(formation_axles(t.formation, s.sbc.d)),
      own_goals_(goal_poses(s, t)) {
  if (has_clusters(s)) formation_radius_ = formation_radius(s, t);
  // The farthest slot from robot i, as the troop's leader. A successor
  // leads a formation it is not at the head of: its followers' slots reach
  // farther from it than from the first leader (in a wedge of three, 0.24 m
  // sideways rather than 0.12 m), and its detours keep that much more.
  const std::vector<Vec2>& axles = axles_;
  const auto slot_reach = [&](std::size_t i) {
    double r = 0;
    for (const Vec2& a : axles) r = std::max(r, (a - axles[i]).norm());
    return r;
  };
  if (index < axles.size()) successor_reach_ = std::max(0.0, slot_reach(index) - slot_reach(0));
}

Pose2 TroopMotion::goal_of(std::size_t i) const {
  if (i < goals_.size()) return goals_[i];
  return i < own_goals_.size() ? own_goals_[i] : goal_pose(scenario_, *troop_, i);
}

Twist TroopMotion::execute(const Observation& obs, std::size_t leader, const LocalInfo& plan) {
  const auto wrecks = wrecks_in(obs);
  goals_ = goals_given_losses(scenario_, own_goals_, obs.troop, wrecks);
  const RobotState& me = obs.troop[index_];
  const LocalInfo& p = plan;
  const RobotId self = troop_->robots[index_];
  const Assignment* mine = nullptr;
  std::size_t anchor = leader;  // the robot on the route: every slot is relative to it
  if (plan_has_roles(p))
    for (const Assignment& a : p.assignments) {
      if (a.robot == self) mine = &a;
      if (a.role == Role::route) {
        const std::size_t i = robot_index(*troop_, a.robot);
        if (i < obs.troop.size() && !obs.troop[i].lost) anchor = i;
      }
    }
  if (p.maneuver == Maneuver::park) return drive_park(me, p.peer, wrecks);
  const Role role = mine ? mine->role : (index_ == anchor ? Role::route : Role::slot);
  const Step step{obs, me, p, mine, role, anchor, wrecks};
  switch (role) {
    case Role::route:
      return slot_or_route(step);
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
      return slot_or_route(step);
    case Role::bypass:
      for (const SubLeaderPlan& sp : p.subleaders)
        if (sp.robot == self) {
          on_route_ = false;
          return drive_bypass(me, sp, p, obs.troop);
        }
      return slot_or_route(step);
    case Role::flock:
      return drive_flock(step);
  }
  return {};
}

Twist TroopMotion::slot_or_route(const Step& s) {
  if (index_ != s.anchor) {
    on_route_ = false;
    return drive_slot(s);
  }
  if (formation_radius_)
    if (const auto wait = wait_for_mate(s.obs, s.me, s.wrecks)) return *wait;
  return drive_route(s.me, s.plan.speed_cap, s.plan.route_shift,
                     route_speed(scenario_, *troop_, s.obs.troop, s.anchor, s.obs.tick, s.plan,
                                 s.obs.groups_prev, released_from_));
}

// The robots that go first: the followers of lower index that do not head
// along this robot's way to `to` (more than 60 degrees off it: they cross it
// or come against it), and the anchor (`lead`, in drive_slot). Re-forming
// after a sharp turn, two robots whose ways cross, head-on or at right angles,
// would meet nose to nose and, unable to reverse or turn on the spot, stand so
// for good; the later one goes round the earlier (a strict order: no two wait
// on each other). A follower going the same way is followed, as before. The
// anchor goes first whatever its heading: a troop that turns back has its
// followers ahead of it, and it waits for them to come round it
// (wait_for_mate) rather than drive into them.
std::vector<Vec2> TroopMotion::mates_going_first(const Step& s, const Vec2& to) const {
  std::vector<Vec2> out;
  const Vec2 way = to - s.me.pose.position();
  for (std::size_t i = 0; i < s.obs.troop.size(); ++i) {
    const Pose2& q = s.obs.troop[i].pose;
    if (i == index_ || i == s.anchor || i > index_ || s.obs.troop[i].lost) continue;
    const double along = std::cos(q.theta) * way.x() + std::sin(q.theta) * way.y();
    if (along < kAlongMate * way.norm()) out.push_back(q.position());
  }
  return out;
}

Twist TroopMotion::drive_slot(const Step& s) {
  const RobotState& me = s.me;
  const LocalInfo& p = s.plan;
  const RobotState& ref = s.obs.troop[s.anchor];
  std::optional<Vec2> lead;
  if (formation_radius_ && !ref.lost) lead = ref.pose.position();
  // With more than two troops a troop that waits stands, every robot where
  // its claim holds it (one disc each): a follower off its slot (a new
  // leader's slots lie elsewhere) would walk into a way it keeps out of.
  if (formation_radius_ && p.maneuver == Maneuver::yield && p.speed_cap == 0 && !ref.arrived)
    return {};
  const Slot slot = slot_relative(axles_, s.anchor, index_, scenario_.sbc.d);
  // An arrived leader may stand turned (it stops short rather than circle its
  // goal): the slots that are the followers' goals hang off its goal pose.
  if (ref.arrived) {
    // Near its goal a follower turned away from its leader's heading would
    // stop with its control point on the slot and its axle up to 2 d off.
    const Pose2 goal = goal_of(index_);
    if (std::hypot(goal.x - me.pose.x, goal.y - me.pose.y) < kHomeRadius)
      return drive_home(me, std::min(troop_->cruise_speed, kParkSpeed));
    if (const auto round = round_obstacles(me, goal.position(), s.wrecks, p,
                                           mates_going_first(s, goal.position()), lead))
      return *round;
    // A goal handed over from a lost troop-mate is no slot of its own: straight at it.
    const Pose2 own = own_goals_.at(index_);
    if (goal.x != own.x || goal.y != own.y)
      return drive_at(me, goal.position(), std::min(troop_->cruise_speed, kParkSpeed));
    return sbc_command(own_goals_.at(s.anchor), Twist{}, me.pose, slot, scenario_.sbc,
                       scenario_.drive);
  }
  const Vec2 to = slot_point(ref.pose, slot);
  if (const auto round = round_obstacles(me, to, s.wrecks, p, mates_going_first(s, to), lead))
    return *round;
  if (p.mode == TroopMode::unification && s.mine && s.role != Role::route)
    if (const auto aim = reunion_aim(me.pose.position(), to, route_direction(*troop_))) {
      const double v = aim->speed(troop_->cruise_speed, scenario_.drive.v_max, ref.applied.v);
      return v >= scenario_.drive.v_min ? drive_at(me, aim->point, v) : Twist{};
    }
  return sbc_command(ref.pose, ref.applied, me.pose, slot, scenario_.sbc, scenario_.drive);
}

Twist TroopMotion::drive_flock(const Step& s) {
  const Assignment& mine = *s.mine;
  const LocalInfo& p = s.plan;
  const std::size_t ref = robot_index(*troop_, mine.ref);
  // A set leader that has arrived is gone home: its flockers go for theirs.
  if (ref >= s.obs.troop.size() || s.obs.troop[ref].lost || s.obs.troop[ref].arrived)
    return slot_or_route(s);
  on_route_ = false;
  const RobotState& lead = s.obs.troop[ref];
  const double theta_f = std::atan2(p.forward.y(), p.forward.x());
  if (!s.wrecks.empty()) {
    const double bearing = theta_f + mine.psi_d;
    const Vec2 to = lead.pose.position() + mine.l_d * Vec2(std::cos(bearing), std::sin(bearing));
    // Behind a lobe's sub-leader: out the way the lobe leaves P's corridor.
    std::optional<Vec2> outward;
    for (const SubLeaderPlan& sp : p.subleaders)
      if (sp.robot == mine.ref)
        outward = static_cast<double>(sp.side) * Vec2(-p.forward.y(), p.forward.x());
    if (const auto round = flock_round_wrecks(s.me, to, s.wrecks, outward)) return *round;
  }
  return flock_command(lead.pose, lead.applied, s.me.pose, mine.l_d, mine.psi_d, theta_f,
                       scenario_.sbc, scenario_.drive);
}

Twist TroopMotion::drive_route(const RobotState& st, double speed_cap, double shift,
                               double cruise) {
  const Pose2 goal = goal_of(index_);
  // On its goal already (a leader elected there): no route to build.
  if (std::hypot(goal.x - st.pose.x, goal.y - st.pose.y) < kStopDistance) return {};
  if (route_for_ != index_) {
    // A new leader (at start, or by succession) drives straight to its own goal.
    route_from_ = st.pose.position();
    route_for_ = index_;
    route_.reset();
  }
  if (make_way_) {
    // Off its way to stand clear of higher troops' ways: straight at the spot.
    on_route_ = false;
    const Vec2 to = *make_way_ - st.pose.position();
    const double left = to.norm();
    // Near the spot with it well off its nose, it would circle it: it stops.
    const double err = wrap_pi(std::atan2(to.y(), to.x()) - st.pose.theta);
    if (left < kMakeWayReached || (left < kMakeWayNear && std::abs(err) > kArriveHalfAngle))
      return {};
    double v = std::min(troop_->cruise_speed, scenario_.method.final_gain * left);
    if (speed_cap >= 0) v = std::min(v, speed_cap);
    return drive_at(st, *make_way_, v);
  }
  if (fresh_route_) {
    route_from_ = st.pose.position();
    route_.reset();
    route_is_detour_ = false;  // a detour, if any, is followed anew
    fresh_route_ = false;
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
  double v = std::min(cruise, scenario_.method.final_gain * dist);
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

Twist TroopMotion::drive_park(const RobotState& st, TroopId parked,
                              const std::vector<std::pair<RobotId, Vec2>>& wrecks) {
  const Pose2 goal = goal_of(index_);
  if (park_for_ != parked) {
    // Planned once, from where the robot is when its troop starts to park:
    // around the parked troop's robots and its own troop's other goals.
    std::vector<Vec2> standing;
    for (const TroopSpec& t : scenario_.troops) {
      if (t.id != parked && t.id != troop_->id) continue;
      const std::vector<Pose2> parked_goals =
          t.id == parked ? goal_poses(scenario_, t) : std::vector<Pose2>{};
      for (std::size_t i = 0; i < t.robots.size(); ++i)
        if (t.id == parked || i != index_)
          standing.push_back(t.id == parked ? parked_goals[i].position() : goal_of(i).position());
    }
    for (const auto& w : wrecks) standing.push_back(w.second);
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

Twist TroopMotion::drive_home(const RobotState& st, double v) const {
  const Pose2 goal = goal_of(index_);
  const double dist = std::hypot(goal.x - st.pose.x, goal.y - st.pose.y);
  // Well inside the arrival radius the robot just stops: a goal met at an
  // angle would otherwise be circled in a place with no room.
  if (dist < kParkStop) return {};
  const double err = wrap_pi(std::atan2(goal.y - st.pose.y, goal.x - st.pose.x) - st.pose.theta);
  if (dist < scenario_.method.arrive_radius && std::abs(err) > kArriveHalfAngle) return {};
  return drive_at(st, goal.position(), std::min(v, scenario_.method.final_gain * dist));
}

Twist TroopMotion::drive_at(const RobotState& st, const Vec2& point, double v) const {
  const double err =
      wrap_pi(std::atan2(point.y() - st.pose.y, point.x() - st.pose.x) - st.pose.theta);
  return {std::max(scenario_.drive.v_min, v * std::cos(err)), 4.0 * err};
}

// More than two troops: the troops that stand still, as obstacles to go
// round: those arrived (unless this one is to park among them) and those
// whose claim is a standing troop's (waiting, for this one or another).
std::vector<const GroupInfo*> TroopMotion::standing_troops(const Observation& obs,
                                                           const GroupInfo& own) const {
  const ClaimParams cp = claim_params(scenario_);
  const double clearance = risk_params(scenario_).clearance;
  std::vector<const GroupInfo*> out;
  for (const GroupInfo& g : obs.groups_prev) {
    const bool arrived = g.mode == TroopMode::arrived;
    if (arrived ? parks_among(own, g, clearance) : !is_standing_claim(g.claim, cp)) continue;
    out.push_back(&g);
  }
  return out;
}

std::vector<RobotId> TroopMotion::wrecks_on_way(const GroupInfo& own) const {
  std::vector<RobotId> out;
  for (const auto& [id, at] : wrecks_)
    if (!way_past_wreck_clear(own, at, wreck_keep(scenario_))) out.push_back(id);
  return out;
}

// What stands on the way is gone round, whatever the troop's rank: the
// leader's path keeps clear of every wreck (a lost robot, any troop's) and,
// with more than two troops, of every standing troop's robots (arrived, or
// waiting), planned anew when what stands on the way changes. Wrecks matter
// at any number of troops: a successor is often right behind its
// predecessor, and local avoidance only stops a robot at a robot that does
// not move (it never turns on the spot or reverses).
void TroopMotion::go_round_parked(const Observation& obs, TroopMode mode, const GroupInfo* own,
                                  const StrategyRules& rules) {
  wrecks_ = wrecks_in(obs);
  const bool troops = has_clusters(scenario_) && rules.arbitrates_clusters();
  if (!own || (!troops && wrecks_.empty())) return;
  if (mode != TroopMode::maintenance && mode != TroopMode::reaching &&
      mode != TroopMode::unification)
    return;
  std::vector<const GroupInfo*> standing;
  if (troops) standing = standing_troops(obs, *own);
  // Along the way the leader drives: on a detour, a troop that has parked
  // since on the detour blocks it, though not the straight way.
  const std::vector<Vec2> way = way_on(obs.troop[index_]);
  std::vector<TroopId> blocking;
  for (const GroupInfo* g : standing)
    if (!way_along_clear_of(*own, *g, pass_keep(scenario_), way)) blocking.push_back(g->troop);
  const std::vector<RobotId> wrecked = wrecks_on_way(*own);
  if (blocking.empty() && wrecked.empty()) return;
  // The same troops block it as when the detour was planned: kept, unless
  // one of them stands elsewhere now, across it (a troop that waited, went
  // on and waits again; eight-random seed 55 at 12 troops drove its old
  // detour into a leader that had stopped on it since).
  if (blocking == detour_for_ && wrecked == wrecks_for_ &&
      (!detour_ || detour_clear_of(*own, standing, way)))
    return;
  // A detour on which the leader drives already is kept while what stands now
  // leaves it the room it was planned with: troops that wait stand, then go
  // on, tick by tick, and a path planned anew each time from where the robot
  // is turns it back and forth until it stands nose to a parked robot, with
  // no way forward (it drives forward only).
  if (detour_ && route_is_detour_ && detour_clear_of(*own, standing, way)) return;
  if (plan_detour(*own, standing)) {
    // A detour round wrecks alone is round the troop's own: never a peer's.
    detour_around_ = blocking.empty() ? troop_->id : blocking.front();
    detour_for_ = blocking;
    wrecks_for_ = wrecked;
    route_is_detour_ = false;  // the route follows the new path
  }
}

// The room the detour was planned with (plan_detour's, less its margins): the
// leader's formation and a body from every robot that stands, or, from one
// nearer than that where the leader is now, no nearer (as plan_clear_path:
// a robot may leave a tight spot, never go deeper).
bool TroopMotion::detour_clear_of(const GroupInfo& own, const std::vector<const GroupInfo*>& parked,
                                  const std::vector<Vec2>& way) const {
  if (way.size() < 2) return false;
  const std::vector<Vec2> standing = standing_points(parked);
  const Polyline path(way);
  const double keep = detour_reach(own) + 2 * scenario_.drive.body_radius;
  return std::all_of(standing.begin(), standing.end(), [&](const Vec2& q) {
    const double room = std::min(keep, (way.front() - q).norm()) - kDetourCheckStep;
    return path_clearance(path, {q}, kDetourCheckStep) >= room;
  });
}

std::vector<Vec2> TroopMotion::standing_points(const std::vector<const GroupInfo*>& parked) const {
  std::vector<Vec2> out;
  for (const GroupInfo* g : parked)
    for (const auto& h : g->hull) out.push_back(h.pose.position());
  for (const auto& w : wrecks_) out.push_back(w.second);
  return out;
}

double TroopMotion::detour_reach(const GroupInfo& own) const {
  return (formation_radius_ ? *formation_radius_ : own.hull_radius) + successor_reach_;
}

// The leader's path round standing troops' robots, keeping its formation's
// radius plus a body and a margin from each of them: the followers in their
// slots then pass clear too.
bool TroopMotion::plan_detour(const GroupInfo& own, const std::vector<const GroupInfo*>& parked) {
  const std::vector<Vec2> standing = standing_points(parked);
  if (standing.empty()) return false;
  const double reach = detour_reach(own);
  ClearPathParams cp;
  cp.hard = reach + 2 * scenario_.drive.body_radius + kDetourMargin;
  cp.soft = cp.hard + kDetourMargin;
  cp.cell = 0.02;
  // The grid spans start and goal and this much round them: room to pass a
  // troop parked on the straight way at its hard distance.
  cp.margin = cp.soft + 2 * reach + 0.3;
  const Vec2 from = own.leader_pose.position();
  const Vec2 goal = goal_of(index_).position();  // the leader's own
  if ((goal - from).norm() < 0.1) return false;
  auto path = plan_clear_path(from, goal, standing, cp);
  // No way with room for the formation: one with room for the leader, the
  // followers going round what stands on their own (go_round). Without it the
  // leader drove on along its old detour, or straight, into a troop parked
  // across it since (fresh 12-troop seed 4058: held there for good).
  if (!path) {
    ClearPathParams narrow = cp;
    narrow.hard = 2 * scenario_.drive.body_radius + kDetourMargin;
    narrow.soft = cp.hard;
    path = plan_clear_path(from, goal, standing, narrow);
  }
  if (!path) return false;
  detour_ = *path;
  detour_around_ = parked.empty() ? troop_->id : parked.front()->troop;
  return true;
}

bool TroopMotion::plan_detour(const GroupInfo& own, const GroupInfo& parked) {
  return plan_detour(own, std::vector<const GroupInfo*>{&parked});
}

// The detour ends once the straight way on is clear of every standing troop
// and wreck (or the troop has split to bypass another).
void TroopMotion::end_detour(const Observation& obs, TroopMode mode, const GroupInfo* own) {
  if (!detour_around_ || !own) return;
  const bool whole = mode == TroopMode::maintenance || mode == TroopMode::reaching ||
                     mode == TroopMode::unification;
  if (whole) {
    if (has_clusters(scenario_))
      for (const GroupInfo* g : standing_troops(obs, *own))
        if (!path_clear_of(*own, *g, pass_keep(scenario_))) return;
    if (!wrecks_on_way(*own).empty()) return;
  }
  detour_.reset();
  detour_around_ = 0;
  detour_for_.clear();
  wrecks_for_.clear();
}

void TroopMotion::make_way(const std::optional<Vec2>& spot) {
  if (make_way_ && !spot) fresh_route_ = true;
  make_way_ = spot;
}

std::vector<Vec2> TroopMotion::way_ahead(const RobotState& me) const {
  if (make_way_) return {me.pose.position(), *make_way_};
  return way_on(me);
}

std::vector<Vec2> TroopMotion::way_on(const RobotState& me) const {
  const Vec2 here = me.pose.position();
  std::vector<Vec2> way{here};
  if (detour_ && route_is_detour_) {
    const std::vector<Vec2>& pts = detour_->points();
    const std::size_t near = nearest_index(pts, here);
    way.insert(way.end(), pts.begin() + static_cast<std::ptrdiff_t>(near) + 1, pts.end());
    return way;
  }
  way.push_back(goal_of(index_).position());
  return way;
}

}  // namespace shoal
