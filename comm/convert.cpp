#include "convert.h"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>

#include "wire_limits.h"

namespace shoal {

void RejectCounter::reject(const std::string& topic, const std::string& cause) {
  const std::string key = topic + ": " + cause;
  std::uint64_t n;
  {
    std::lock_guard lk(m_);
    n = ++counts_[key];
  }
  if (n == 1) spdlog::warn("rejected a sample on {} (logged once per cause)", key);
}

std::uint64_t RejectCounter::total() const {
  std::lock_guard lk(m_);
  std::uint64_t t = 0;
  for (const auto& [k, n] : counts_) t += n;
  return t;
}

std::map<std::string, std::uint64_t> RejectCounter::by_cause() const {
  std::lock_guard lk(m_);
  return counts_;
}

WireContext wire_context(const Scenario& s, RejectCounter* rejects) {
  auto index = std::make_shared<std::unordered_map<RobotId, std::size_t>>();
  for (std::size_t t = 0; t < s.troops.size(); ++t)
    for (RobotId id : s.troops[t].robots) index->emplace(id, t);  // the first troop, as troop_of
  return WireContext{&s, rejects, std::move(index)};
}

namespace {

// Collects the first reason a sample is unacceptable.
class Check {
 public:
  Check(const WireContext& ctx, const char* topic) : ctx_(ctx), topic_(topic) {}
  void finite(double v, const char* field) {
    if (!cause_.empty() || std::isfinite(v)) return;
    cause_ = std::string("non-finite ") + field;
  }
  void finite(const msg::Pose2& p, const char* field) {
    finite(p.x(), field);
    finite(p.y(), field);
    finite(p.theta(), field);
  }
  void finite(const msg::Twist& t, const char* field) {
    finite(t.v(), field);
    finite(t.w(), field);
  }
  void fail_if(bool bad, const std::string& why) {
    if (cause_.empty() && bad) cause_ = why;
  }
  const TroopSpec* robot(std::uint32_t id, const char* field) {
    if (!ctx_.scenario) return nullptr;
    const TroopSpec* t = nullptr;
    if (!ctx_.troop_index) {
      t = ctx_.scenario->troop_of(id);
    } else if (const auto it = ctx_.troop_index->find(id); it != ctx_.troop_index->end()) {
      t = &ctx_.scenario->troops[it->second];
    }
    if (!t) fail_if(true, std::string("unknown robot id in ") + field);
    return t;
  }
  void troop(std::uint32_t id) {
    if (ctx_.scenario) fail_if(!ctx_.scenario->troop(id), "unknown troop id");
  }
  template <class T>
  std::optional<T> result(T value) {
    if (cause_.empty()) return value;
    if (ctx_.rejects) ctx_.rejects->reject(topic_, cause_);
    return std::nullopt;
  }

 private:
  const WireContext& ctx_;
  const char* topic_;
  std::string cause_;
};

// The fields that travel as they are, one core field and its wire twin a
// line, written once for both directions: `copy` is to_wire or from_wire.
// On a const message a getter returns a value, on a message being filled a
// reference; the same holds for Vec2's x() and y().
constexpr auto to_wire = [](const auto& core, auto&& wire) { wire = core; };
constexpr auto from_wire = [](auto& core, const auto& wire) { core = wire; };

template <class S, class M, class Copy>
void robot_state_fields(S& s, M& m, Copy copy) {
  copy(s.id, m.robot_id());
  copy(s.troop, m.troop_id());
  copy(s.tick, m.tick());
  copy(s.energy, m.energy());
  copy(s.arrived, m.arrived());
  copy(s.lost, m.lost());
}

template <class W, class M, class Copy>
void wheel_command_fields(W& w, M& m, Copy copy) {
  copy(w.id, m.robot_id());
  copy(w.tick, m.tick());
  copy(w.wheels.left, m.v_left());
  copy(w.wheels.right, m.v_right());
  copy(w.avoiding, m.avoiding());
}

template <class P, class M, class Copy>
void subleader_fields(P& p, M& m, Copy copy) {
  copy(p.robot, m.robot_id());
  copy(p.side, m.side());
  copy(p.origin.x(), m.origin_x());
  copy(p.origin.y(), m.origin_y());
  copy(p.k, m.k());
  copy(p.i_start, m.i_start());
  copy(p.i_end, m.i_end());
  copy(p.speed, m.speed());
  copy(p.apogee.x(), m.apogee_x());
  copy(p.apogee.y(), m.apogee_y());
}

// Not the role (an octet) nor the via point (optional, on the wire a flag).
template <class A, class M, class Copy>
void assignment_fields(A& a, M& m, Copy copy) {
  copy(a.robot, m.robot_id());
  copy(a.ref, m.ref_id());
  copy(a.l_d, m.l_d());
  copy(a.psi_d, m.psi_d());
  copy(a.set, m.set_index());
  copy(a.hold, m.hold());
}

// Not the mode and the maneuver (octets), the poses and the sequences.
template <class L, class M, class Copy>
void local_info_fields(L& l, M& m, Copy copy) {
  copy(l.troop, m.troop_id());
  copy(l.tick, m.tick());
  copy(l.leader, m.leader_id());
  copy(l.priority, m.priority());
  copy(l.risk, m.risk());
  copy(l.peer, m.peer());
  copy(l.epoch, m.epoch());
  copy(l.f_self, m.f_self());
  copy(l.f_peer, m.f_peer());
  copy(l.alpha, m.alpha());
  copy(l.sigma, m.sigma());
  copy(l.forward.x(), m.forward_x());
  copy(l.forward.y(), m.forward_y());
  copy(l.split_tick, m.split_tick());
  copy(l.speed_cap, m.speed_cap());
  copy(l.route_shift, m.route_shift());
  copy(l.stand_still, m.stand_still());
  copy(l.commit_speed, m.commit_speed());
}

// Not the mode and the plan option (octets), the poses, the hull, the orders
// and the claims.
template <class G, class M, class Copy>
void group_info_fields(G& g, M& m, Copy copy) {
  copy(g.troop, m.troop_id());
  copy(g.tick, m.tick());
  copy(g.leader, m.leader_id());
  copy(g.target.x(), m.target_x());
  copy(g.target.y(), m.target_y());
  copy(g.initial_distance, m.initial_distance());
  copy(g.remaining_distance, m.remaining_distance());
  copy(g.energy, m.energy());
  copy(g.cruise_speed, m.cruise_speed());
  copy(g.size, m.size());
  copy(g.centroid.x(), m.centroid_x());
  copy(g.centroid.y(), m.centroid_y());
  copy(g.hull_radius, m.hull_radius());
  copy(g.decision_epoch, m.decision_epoch());
  copy(g.decision_peer, m.decision_peer());
  copy(g.decision_priority, m.decision_priority());
  copy(g.plan_rank, m.plan_rank());
  copy(g.plan_against, m.plan_against());
  copy(g.plan_speed_cap, m.plan_speed_cap());
  copy(g.plan_spot.x(), m.plan_spot().x());
  copy(g.plan_spot.y(), m.plan_spot().y());
  copy(g.intent_speed, m.intent_speed());
}

// Not the standby (a sequence).
template <class A, class M, class Copy>
void arbitration_fields(A& a, M& m, Copy copy) {
  copy(a.cluster, m.cluster_id());
  copy(a.epoch, m.epoch());
  copy(a.tick, m.tick());
  copy(a.priority, m.priority());
  copy(a.active, m.active());
  copy(a.follows, m.follows());
}

msg::Pose2 pose_msg(const Pose2& p) {
  msg::Pose2 m;
  m.x(p.x);
  m.y(p.y);
  m.theta(p.theta);
  return m;
}
Pose2 pose_core(const msg::Pose2& m) {
  return {m.x(), m.y(), m.theta()};
}
msg::Twist twist_msg(const Twist& t) {
  msg::Twist m;
  m.v(t.v);
  m.w(t.w);
  return m;
}
Twist twist_core(const msg::Twist& m) {
  return {m.v(), m.w()};
}
msg::Point2 point_msg(const Vec2& v) {
  msg::Point2 m;
  m.x(v.x());
  m.y(v.y());
  return m;
}
Vec2 point_core(const msg::Point2& m) {
  return {m.x(), m.y()};
}

void claim_to_msg(const Claim& claim, std::vector<msg::ClaimEntry>& out) {
  for (const ClaimEntry& e : claim.entries) {
    msg::ClaimEntry me;
    me.from_tick(e.from);
    me.to_tick(e.to);
    for (const Vec2& v : e.region) me.region().push_back(point_msg(v));
    out.push_back(me);
  }
}

// `field` names the claim in a rejection: "claim", "commit" or "intent".
Claim claim_from_msg(const std::vector<msg::ClaimEntry>& in, Check& c, const std::string& field) {
  Claim claim;
  c.fail_if(in.size() > wire::kMaxClaimEntries, field + " longer than its bound");
  if (in.size() > wire::kMaxClaimEntries) return claim;
  for (const auto& me : in) {
    c.fail_if(me.from_tick() >= me.to_tick(), field + " entry ends before it begins");
    c.fail_if(me.region().size() > wire::kMaxClaimVertices,
              field + " region longer than its bound");
    ClaimEntry e{me.from_tick(), me.to_tick(), {}};
    if (me.region().size() <= wire::kMaxClaimVertices)
      for (const auto& v : me.region()) e.region.push_back(point_core(v));
    c.fail_if(!is_convex_region(e.region),
              field + " region not convex, counter-clockwise and finite");
    claim.entries.push_back(std::move(e));
  }
  return claim;
}

msg::SubLeaderPlan subleader_msg(const SubLeaderPlan& p) {
  msg::SubLeaderPlan m;
  subleader_fields(p, m, to_wire);
  return m;
}

msg::Assignment assignment_msg(const Assignment& a) {
  msg::Assignment m;
  assignment_fields(a, m, to_wire);
  m.role(static_cast<std::uint8_t>(a.role));
  m.has_via(a.via.has_value());
  m.via_x(a.via ? a.via->x() : 0.0);
  m.via_y(a.via ? a.via->y() : 0.0);
  return m;
}

msg::ClusterHead cluster_head_msg(const RankedCluster& c) {
  msg::ClusterHead h;
  h.cluster_id(c.cluster);
  h.formed(c.formed);
  h.last_conflict(c.last_conflict);
  h.size(static_cast<std::uint32_t>(c.order.size()));
  return h;
}

}  // namespace

msg::RobotState to_msg(const RobotState& s) {
  msg::RobotState m;
  robot_state_fields(s, m, to_wire);
  m.pose(pose_msg(s.pose));
  m.applied(twist_msg(s.applied));
  for (std::size_t i = 0; i < s.rays.size(); ++i) m.rays()[i] = s.rays[i];
  return m;
}

std::optional<RobotState> from_msg(const msg::RobotState& m, const WireContext& ctx) {
  Check c(ctx, "robot_state");
  const TroopSpec* t = c.robot(m.robot_id(), "robot_id");
  c.fail_if(t && t->id != m.troop_id(), "robot in the wrong troop");
  c.finite(m.pose(), "pose");
  c.finite(m.applied(), "applied");
  c.finite(m.energy(), "energy");
  for (double r : m.rays()) {
    c.finite(r, "rays");
    c.fail_if(r < 0, "negative ray distance");
  }
  RobotState s;
  robot_state_fields(s, m, from_wire);
  s.pose = pose_core(m.pose());
  s.applied = twist_core(m.applied());
  for (std::size_t i = 0; i < s.rays.size(); ++i) s.rays[i] = m.rays()[i];
  return c.result(s);
}

msg::WheelCommand to_msg(const WheelCommand& c) {
  msg::WheelCommand m;
  wheel_command_fields(c, m, to_wire);
  return m;
}

std::optional<WheelCommand> from_msg(const msg::WheelCommand& m, const WireContext& ctx) {
  Check c(ctx, "wheel_command");
  c.robot(m.robot_id(), "robot_id");
  c.finite(m.v_left(), "v_left");
  c.finite(m.v_right(), "v_right");
  WheelCommand w;
  wheel_command_fields(w, m, from_wire);
  return c.result(w);
}

msg::LocalInfo to_msg(const LocalInfo& l) {
  msg::LocalInfo m;
  local_info_fields(l, m, to_wire);
  m.leader_pose(pose_msg(l.leader_pose));
  m.leader_twist(twist_msg(l.leader_twist));
  m.mode(static_cast<std::uint8_t>(l.mode));
  m.maneuver(static_cast<std::uint8_t>(l.maneuver));
  for (const SubLeaderPlan& p : l.subleaders) m.subleaders().push_back(subleader_msg(p));
  for (const Assignment& a : l.assignments) m.assignments().push_back(assignment_msg(a));
  for (const Vec2& v : l.standing) m.standing().push_back(point_msg(v));
  return m;
}

std::optional<LocalInfo> from_msg(const msg::LocalInfo& m, const WireContext& ctx) {
  Check c(ctx, "local_info");
  c.troop(m.troop_id());
  const TroopSpec* t = c.robot(m.leader_id(), "leader_id");
  c.fail_if(t && t->id != m.troop_id(), "leader of another troop");
  c.finite(m.leader_pose(), "leader_pose");
  c.finite(m.leader_twist(), "leader_twist");
  c.fail_if(m.mode() >= kTroopModeCount, "mode out of range");
  c.fail_if(m.maneuver() >= kManeuverCount, "maneuver out of range");
  c.fail_if(m.subleaders().size() > wire::kMaxSubLeaders, "subleaders longer than its bound");
  c.fail_if(m.assignments().size() > wire::kMaxAssignments, "assignments longer than its bound");
  c.fail_if(m.standing().size() > wire::kMaxStanding, "standing longer than its bound");
  for (double v : {m.f_self(), m.f_peer(), m.alpha(), m.sigma(), m.forward_x(), m.forward_y(),
                   m.speed_cap(), m.route_shift()})
    c.finite(v, "plan field");
  LocalInfo l;
  if (m.subleaders().size() <= wire::kMaxSubLeaders)
    for (const auto& p : m.subleaders()) {
      for (double v : {p.origin_x(), p.origin_y(), p.k(), p.speed(), p.apogee_x(), p.apogee_y()})
        c.finite(v, "subleader field");
      const TroopSpec* pt = c.robot(p.robot_id(), "subleader robot_id");
      c.fail_if(pt && pt->id != m.troop_id(), "subleader of another troop");
      c.fail_if(p.side() != 1 && p.side() != -1, "subleader side not +1 or -1");
      c.fail_if(p.i_end() < p.i_start(), "subleader path indices reversed");
      subleader_fields(l.subleaders.emplace_back(), p, from_wire);
    }
  if (m.assignments().size() <= wire::kMaxAssignments)
    for (const auto& a : m.assignments()) {
      c.finite(a.l_d(), "assignment l_d");
      c.finite(a.psi_d(), "assignment psi_d");
      c.fail_if(a.role() >= kRoleCount, "assignment role out of range");
      const TroopSpec* at = c.robot(a.robot_id(), "assignment robot_id");
      c.fail_if(at && at->id != m.troop_id(), "assignment of another troop");
      if (a.role() == static_cast<std::uint8_t>(Role::flock)) {
        const TroopSpec* rt = c.robot(a.ref_id(), "assignment ref_id");
        c.fail_if(rt && rt->id != m.troop_id(), "assignment ref of another troop");
      }
      Assignment& as = l.assignments.emplace_back();
      assignment_fields(as, a, from_wire);
      as.role = static_cast<Role>(a.role() % kRoleCount);
      if (a.has_via()) {
        c.finite(a.via_x(), "assignment via_x");
        c.finite(a.via_y(), "assignment via_y");
        as.via = Vec2(a.via_x(), a.via_y());
      }
    }
  if (m.standing().size() <= wire::kMaxStanding)
    for (const auto& v : m.standing()) {
      c.finite(v.x(), "standing x");
      c.finite(v.y(), "standing y");
      l.standing.push_back(point_core(v));
    }
  c.finite(m.commit_speed(), "commit_speed");
  local_info_fields(l, m, from_wire);
  l.maneuver = static_cast<Maneuver>(m.maneuver() % kManeuverCount);
  l.leader_pose = pose_core(m.leader_pose());
  l.leader_twist = twist_core(m.leader_twist());
  l.mode = static_cast<TroopMode>(m.mode());
  return c.result(l);
}

msg::GroupInfo to_msg(const GroupInfo& g) {
  msg::GroupInfo m;
  group_info_fields(g, m, to_wire);
  m.leader_pose(pose_msg(g.leader_pose));
  m.leader_twist(twist_msg(g.leader_twist));
  for (const Posture& p : g.hull) {
    msg::Posture mp;
    mp.robot_id(p.robot);
    mp.pose(pose_msg(p.pose));
    m.hull().push_back(mp);
  }
  m.mode(static_cast<std::uint8_t>(g.mode));
  m.plan_option(static_cast<std::uint8_t>(g.plan_option));
  // Past the bounds an echo is cut short: a successor then rebuilds the rest.
  for (const RankedCluster& c : g.orders) {
    if (m.orders().size() == kMaxOrders ||
        m.order_troops().size() + c.order.size() > kMaxClusterSize)
      break;
    m.orders().push_back(cluster_head_msg(c));
    m.order_troops().insert(m.order_troops().end(), c.order.begin(), c.order.end());
  }
  claim_to_msg(g.claim, m.claim());
  claim_to_msg(g.commit, m.commit());
  claim_to_msg(g.intent, m.intent());
  return m;
}

std::optional<GroupInfo> from_msg(const msg::GroupInfo& m, const WireContext& ctx) {
  Check c(ctx, "group_info");
  c.troop(m.troop_id());
  const TroopSpec* t = c.robot(m.leader_id(), "leader_id");
  c.fail_if(t && t->id != m.troop_id(), "leader of another troop");
  c.fail_if(m.hull().size() > wire::kMaxHull, "hull longer than its bound");
  for (double v : {m.target_x(), m.target_y(), m.initial_distance(), m.remaining_distance(),
                   m.energy(), m.cruise_speed(), m.centroid_x(), m.centroid_y(), m.hull_radius()})
    c.finite(v, "scalar field");
  c.finite(m.leader_pose(), "leader_pose");
  c.finite(m.leader_twist(), "leader_twist");
  GroupInfo g;
  if (m.hull().size() <= wire::kMaxHull)
    for (const auto& p : m.hull()) {
      c.finite(p.pose(), "hull pose");
      const TroopSpec* pt = c.robot(p.robot_id(), "hull robot_id");
      c.fail_if(pt && pt->id != m.troop_id(), "hull robot of another troop");
      g.hull.push_back({p.robot_id(), pose_core(p.pose())});
    }
  group_info_fields(g, m, from_wire);
  g.leader_pose = pose_core(m.leader_pose());
  g.leader_twist = twist_core(m.leader_twist());
  c.fail_if(m.mode() >= kTroopModeCount, "mode out of range");
  g.mode = static_cast<TroopMode>(m.mode() % kTroopModeCount);
  c.fail_if(m.plan_option() >= kPlanOptionCount, "plan option out of range");
  g.plan_option = static_cast<PlanOption>(m.plan_option() % kPlanOptionCount);
  c.fail_if(m.plan_rank() > wire::kMaxStandby + 2, "plan rank past any cluster's size");
  if (m.plan_against() != 0) c.troop(m.plan_against());
  c.finite(m.plan_speed_cap(), "plan_speed_cap");
  c.finite(m.plan_spot().x(), "plan_spot");
  c.finite(m.plan_spot().y(), "plan_spot");
  c.fail_if(m.orders().size() > wire::kMaxOrders, "orders longer than their bound");
  c.fail_if(m.order_troops().size() > wire::kMaxClusterSize, "order_troops longer than its bound");
  std::size_t next = 0;
  if (m.orders().size() <= wire::kMaxOrders && m.order_troops().size() <= wire::kMaxClusterSize)
    for (const auto& h : m.orders()) {
      c.troop(h.cluster_id());
      c.fail_if(h.size() == 0 || h.size() > m.order_troops().size() - next,
                "a cluster order empty or past order_troops");
      c.fail_if(h.formed() > h.last_conflict() || h.last_conflict() > m.tick(),
                "a cluster order's ticks out of order");
      RankedCluster rc{h.cluster_id(), h.formed(), h.last_conflict(), {}};
      for (; next < m.order_troops().size() && rc.order.size() < h.size(); ++next)
        rc.order.push_back(m.order_troops()[next]);
      g.orders.push_back(std::move(rc));
    }
  c.fail_if(next != m.order_troops().size(), "order_troops not all in a cluster order");
  std::vector<TroopId> seen(m.order_troops().begin(), m.order_troops().end());
  for (TroopId id : seen) c.troop(id);
  std::sort(seen.begin(), seen.end());
  c.fail_if(std::adjacent_find(seen.begin(), seen.end()) != seen.end(),
            "a troop in two cluster orders, or twice in one");
  g.claim = claim_from_msg(m.claim(), c, "claim");
  g.commit = claim_from_msg(m.commit(), c, "commit");
  g.intent = claim_from_msg(m.intent(), c, "intent");
  c.finite(m.intent_speed(), "intent_speed");
  c.fail_if(m.intent_speed() < 0, "intent_speed below 0");
  return c.result(g);
}

msg::Arbitration to_msg(const Arbitration& a, Tick stamp, TroopId decided_by) {
  msg::Arbitration m;
  arbitration_fields(a, m, to_wire);
  m.decided_by(decided_by);
  m.stamp(stamp);
  for (TroopId t : a.standby) m.standby().push_back(t);
  return m;
}

std::optional<StampedArbitration> from_msg(const msg::Arbitration& m, const WireContext& ctx) {
  Check c(ctx, "arbitration");
  c.troop(m.cluster_id());
  c.troop(m.priority());
  if (m.active() != 0) c.troop(m.active());
  c.fail_if(m.standby().size() > wire::kMaxStandby, "standby longer than its bound");
  c.fail_if(m.active() == m.priority(), "priority troop also active");
  c.fail_if(m.epoch() != m.tick() + 1, "epoch is not tick + 1");
  c.fail_if(m.stamp() < m.tick(), "stamp before the tick it was taken");
  if (m.decided_by() != 0) c.troop(m.decided_by());
  StampedArbitration out;
  out.stamp = m.stamp();
  out.decided_by = m.decided_by();
  Arbitration& a = out.arbitration;
  arbitration_fields(a, m, from_wire);
  if (m.standby().size() <= wire::kMaxStandby)
    for (std::uint32_t t : m.standby()) {
      c.troop(t);
      a.standby.push_back(t);
    }
  const auto members = a.members();
  c.fail_if(std::adjacent_find(members.begin(), members.end()) != members.end(),
            "a troop twice in one arbitration");
  return c.result(out);
}

std::optional<CoordinatorMark> from_msg(const msg::CoordinatorTick& m, const WireContext& ctx) {
  Check c(ctx, "coordinator_tick");
  const std::size_t most =
      ctx.scenario ? std::min(wire::kMaxOrders, ctx.scenario->troops.size()) : wire::kMaxOrders;
  c.fail_if(m.arbitrations() > most, "more answers than clusters can be");
  return c.result(CoordinatorMark{m.stamp(), m.arbitrations()});
}

}  // namespace shoal
