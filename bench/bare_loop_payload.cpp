// Layout arithmetic and payloads for shoal-bench-bare. The payloads have the
// element counts Shoal sends while a troop moves, so that the bytes on the wire,
// not only the message count, match the real loop.
#include <algorithm>

#include "bare_loop.h"
#include "wire_limits.h"

namespace bare {

namespace msg = shoal::msg;

std::vector<std::uint32_t> Layout::robots_of_process(std::uint32_t p) const {
  std::vector<std::uint32_t> v;
  for (std::uint32_t r = p * k + 1; r <= std::min(n, (p + 1) * k); ++r) v.push_back(r);
  return v;
}

std::set<std::uint32_t> Layout::processes_of_troop(std::uint32_t troop) const {
  std::set<std::uint32_t> ps;
  for (std::uint32_t r = leader_of(troop); r < leader_of(troop) + troop_size(troop); ++r)
    ps.insert(process_of(r));
  return ps;
}

std::uint32_t Layout::standing_processes() const {
  std::set<std::uint32_t> ps;
  for (std::uint32_t r = 1; r <= n; ++r)
    if (is_standing(r)) ps.insert(process_of(r));
  return static_cast<std::uint32_t>(ps.size());
}

namespace {

// An octagon (an 8-DOP, as octagon_around makes them) about (x, y).
msg::ClaimEntry octagon(std::uint64_t from, std::uint64_t to, double x, double y) {
  msg::ClaimEntry e;
  e.from_tick(from);
  e.to_tick(to);
  const double a = 0.3, b = 0.12;
  const double pts[8][2] = {{a, -b}, {a, b}, {b, a}, {-b, a}, {-a, b}, {-a, -b}, {-b, -a}, {b, -a}};
  for (const auto& p : pts) {
    msg::Point2 q;
    q.x(x + p[0]);
    q.y(y + p[1]);
    e.region().push_back(q);
  }
  return e;
}

}  // namespace

msg::WheelCommand make_command(std::uint32_t robot, std::uint64_t tick) {
  msg::WheelCommand c;
  c.robot_id(robot);
  c.tick(tick);
  c.v_left(0.07);
  c.v_right(0.09);
  c.avoiding(false);
  return c;
}

// A troop in formation: one Assignment per robot, no subleaders, nothing standing.
msg::LocalInfo make_local(const Layout& l, std::uint32_t troop, std::uint64_t tick) {
  msg::LocalInfo m;
  m.troop_id(troop);
  m.tick(tick);
  m.leader_id(l.leader_of(troop));
  m.leader_pose(pose(1.0, 2.0, 0.3));
  m.leader_twist(twist(0.08, 0.0));
  m.mode(1);
  m.epoch(tick);
  m.f_self(0.5);
  m.f_peer(0.5);
  m.alpha(0.2);
  m.sigma(1.0);
  m.forward_x(1.0);
  m.split_tick(0);
  m.speed_cap(-1);
  const std::uint32_t first = l.leader_of(troop);
  for (std::uint32_t r = first; r < first + l.troop_size(troop); ++r) {
    msg::Assignment a;
    a.robot_id(r);
    a.role(r == first ? 0 : 1);
    a.ref_id(first);
    a.l_d(0.4);
    a.psi_d(2.6);
    a.set_index(r - first);
    m.assignments().push_back(a);
  }
  m.commit_speed(-1);
  return m;
}

// A moving troop's GroupInfo: every robot on the hull (small troops), the
// claim as moving_claim slices it (20 slices + the end entry, 8 vertices
// each), commit and intent one entry per robot as reach_claim makes them.
msg::GroupInfo make_group(const Layout& l, std::uint32_t troop, std::uint64_t tick) {
  constexpr std::size_t kClaimSlices = 20;
  constexpr std::uint64_t kHorizon = 40;
  constexpr std::uint64_t kForever = ~std::uint64_t{0};
  msg::GroupInfo m;
  m.troop_id(troop);
  m.tick(tick);
  const std::uint32_t first = l.leader_of(troop);
  const std::uint32_t size = l.troop_size(troop);
  m.leader_id(first);
  m.target_x(10);
  m.target_y(5);
  m.initial_distance(11.2);
  m.remaining_distance(8.0);
  m.energy(3.0);
  m.cruise_speed(0.08);
  m.size(size);
  m.leader_pose(pose(1.0, 2.0, 0.3));
  m.leader_twist(twist(0.08, 0.0));
  for (std::uint32_t r = first; r < first + size; ++r) {
    msg::Posture p;
    p.robot_id(r);
    p.pose(pose(1.0 - 0.1 * (r - first), 2.0 + 0.05 * (r - first), 0.3));
    m.hull().push_back(p);
  }
  m.centroid_x(0.8);
  m.centroid_y(2.1);
  m.hull_radius(0.5);
  m.decision_epoch(tick);
  m.mode(1);
  m.plan_speed_cap(-1);
  const std::uint64_t step = kHorizon / kClaimSlices;
  for (std::size_t i = 0; i < kClaimSlices; ++i)
    m.claim().push_back(octagon(tick + i * step, tick + (i + 1) * step, 1.0 + 0.01 * i, 2.0));
  m.claim().push_back(octagon(tick + kHorizon, tick + kHorizon + 1, 1.3, 2.0));
  // One committed region per robot, as many as the wire holds.
  for (std::uint32_t i = 0; i < std::min<std::uint32_t>(size, shoal::wire::kMaxClaimEntries); ++i) {
    m.commit().push_back(octagon(tick + 1, kForever, 1.0 - 0.1 * i, 2.0));
    m.intent().push_back(octagon(tick + 2, kForever, 1.0 - 0.1 * i, 2.0));
  }
  m.intent_speed(0.08);
  return m;
}

msg::RunStatus make_status(std::uint64_t tick, std::uint8_t phase) {
  msg::RunStatus st;
  st.tick(tick);
  st.phase(phase);
  st.coordinator(0);
  return st;
}

}  // namespace bare
