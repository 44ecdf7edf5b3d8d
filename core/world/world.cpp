#include "world/world.h"

#include <algorithm>
#include <stdexcept>

#include "control/energy.h"
#include "control/unicycle.h"
#include "world/goal_handover.h"
#include "world/spatial_grid.h"

namespace shoal {
namespace {

// Below this many robots, the distance metrics look at every pair, so they are
// exact at any range; above it only pairs within kMetricRange are seen.
constexpr std::size_t kExactPairsUpTo = 256;
constexpr double kMetricRange = 0.5;

// Free distance from the surface of a body of radius r at `from` along unit
// direction u to the body of radius r at `other`; `range` when it is missed.
double ray_hit(const Vec2& from, const Vec2& u, const Vec2& other, double r, double range) {
  const Vec2 rel = other - from;
  const double along = rel.dot(u);
  const double across2 = rel.squaredNorm() - along * along;
  if (along <= 0 || across2 >= r * r) return range;
  const double t = along - std::sqrt(r * r - across2);  // centre to the other's surface
  return std::clamp(t - r, 0.0, range);
}

}  // namespace

World::World(WorldConfig config, std::vector<RobotSetup> robots)
    : cfg_(config), setups_(std::move(robots)) {
  states_.resize(setups_.size());
  commands_.resize(setups_.size());
  tallies_.resize(setups_.size());
  for (std::size_t i = 0; i < setups_.size(); ++i) {
    own_goals_.push_back(setups_[i].goal);
    states_[i].id = setups_[i].id;
    states_[i].troop = setups_[i].troop;
    states_[i].pose = setups_[i].start;
    commands_[i].id = setups_[i].id;
  }
  sense();
  account_pairs();
}

World World::from_scenario(const Scenario& s) {
  WorldConfig c{s.dt, s.drive, s.avoidance, s.energy, s.method};
  std::vector<RobotSetup> robots;
  for (const auto& t : s.troops)
    for (std::size_t i = 0; i < t.robots.size(); ++i)
      robots.push_back({t.robots[i], t.id, start_pose(s, t, i), goal_pose(s, t, i)});
  return World(c, std::move(robots));
}

std::size_t World::index_of(RobotId id) const {
  for (std::size_t i = 0; i < setups_.size(); ++i)
    if (setups_[i].id == id) return i;
  throw std::out_of_range("unknown robot id " + std::to_string(id));
}

void World::set_command(std::size_t i, const WheelCommand& c) {
  commands_[i] = c;
}

void World::mark_lost(std::size_t i) {
  if (states_[i].lost) return;
  states_[i].lost = true;
  tallies_[i].lost_tick = tick_;
  // The troop's robots in setup order (its robot order).
  std::vector<std::size_t> members;
  std::vector<Vec2> goals;
  std::vector<RobotState> troop;
  for (std::size_t j = 0; j < setups_.size(); ++j)
    if (setups_[j].troop == setups_[i].troop) {
      members.push_back(j);
      goals.push_back(own_goals_[j].position());
      troop.push_back(states_[j]);
    }
  const auto handed = handed_goals(goals, troop, wreck_keep(cfg_.drive));
  for (std::size_t m = 0; m < members.size(); ++m)
    setups_[members[m]].goal = own_goals_[members[handed[m]]];
}

void World::step() {
  const double vw = cfg_.drive.wheel_speed_max;
  for (std::size_t i = 0; i < states_.size(); ++i) {
    RobotState& st = states_[i];
    Twist u{};
    if (!st.lost) {
      // The body cannot exceed its wheels' physical limit, whatever it is told.
      WheelSpeeds w = commands_[i].wheels;
      w.left = std::clamp(w.left, -vw, vw);
      w.right = std::clamp(w.right, -vw, vw);
      u = from_wheels(w, cfg_.drive.half_axle);
      if (commands_[i].avoiding) ++tallies_[i].avoidance_ticks;
    }
    const Pose2 next = integrate_unicycle(st.pose, u, cfg_.dt);
    tallies_[i].path_length += std::hypot(next.x - st.pose.x, next.y - st.pose.y);
    if (!st.arrived && !st.lost) st.energy += power(u, cfg_.drive.half_axle, cfg_.energy) * cfg_.dt;
    st.pose = next;
    st.applied = u;
  }
  ++tick_;
  for (std::size_t i = 0; i < states_.size(); ++i) {
    RobotState& st = states_[i];
    st.tick = tick_;
    if (st.arrived || st.lost) continue;
    const double dist = std::hypot(st.pose.x - setups_[i].goal.x, st.pose.y - setups_[i].goal.y);
    if (dist < cfg_.method.arrive_radius && std::abs(st.applied.v) < cfg_.method.arrive_speed) {
      st.arrived = true;
      tallies_[i].arrival_tick = tick_;
    }
  }
  sense();
  account_pairs();
}

template <class F>
void World::for_each_near_pair(double radius, F&& f) const {
  const std::size_t n = states_.size();
  if (n <= kExactPairsUpTo) {
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j = i + 1; j < n; ++j) f(i, j);
    return;
  }
  std::vector<Vec2> pts(n);
  for (std::size_t i = 0; i < n; ++i) pts[i] = states_[i].pose.position();
  SpatialGrid grid(pts, radius);
  for (std::size_t i = 0; i < n; ++i)
    grid.near(pts[i], [&](std::size_t j) {
      if (j > i && (pts[j] - pts[i]).squaredNorm() < radius * radius) f(i, j);
    });
}

void World::sense() {
  const double r = cfg_.drive.body_radius;
  const double range = cfg_.sensing.ray_range;
  std::vector<Vec2> pts(states_.size());
  for (std::size_t i = 0; i < pts.size(); ++i) {
    pts[i] = states_[i].pose.position();
    states_[i].rays.fill(range);
  }
  const double reach = range + 2 * r;
  const SpatialGrid grid(pts, reach);
  std::vector<std::size_t> near;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    // One grid look-up per robot, then every ray against the few bodies in reach.
    near.clear();
    grid.near(pts[i], [&](std::size_t j) {
      if (j != i && (pts[j] - pts[i]).squaredNorm() < reach * reach) near.push_back(j);
    });
    if (near.empty()) continue;
    RobotState& st = states_[i];
    for (std::size_t k = 0; k < kRayBearings.size(); ++k) {
      const double a = st.pose.theta + kRayBearings[k];
      const Vec2 u(std::cos(a), std::sin(a));
      for (std::size_t j : near)
        st.rays[k] = std::min(st.rays[k], ray_hit(pts[i], u, pts[j], r, range));
    }
  }
}

void World::account_pairs() {
  const double touch = 2 * cfg_.drive.body_radius;
  std::set<std::pair<std::size_t, std::size_t>> touching;
  for_each_near_pair(kMetricRange, [&](std::size_t i, std::size_t j) {
    const double d = (states_[i].pose.position() - states_[j].pose.position()).norm();
    double& m = states_[i].troop == states_[j].troop ? metrics_.min_distance_intra
                                                     : metrics_.min_distance_inter;
    m = std::min(m, d);
    if (d < touch) touching.insert({i, j});
  });
  for (const auto& p : touching)
    if (!contacts_.count(p)) ++metrics_.collisions;
  contacts_ = std::move(touching);
}

bool World::all_settled() const {
  return std::all_of(states_.begin(), states_.end(),
                     [](const RobotState& s) { return s.arrived || s.lost; });
}

std::size_t World::arrived_count() const {
  return static_cast<std::size_t>(
      std::count_if(states_.begin(), states_.end(), [](const RobotState& s) { return s.arrived; }));
}

}  // namespace shoal
