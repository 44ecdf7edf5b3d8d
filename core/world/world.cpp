#include "world/world.h"

#include <algorithm>
#include <array>
#include <bit>
#include <cstdint>
#include <map>
#include <numbers>
#include <stdexcept>

#include "control/energy.h"
#include "control/unicycle.h"
#include "method/goal_handover.h"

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

// Slack, relative to the squared reach, by which a cheap ray direction must
// miss a body for the exact one to miss it too: the two differ by a few ulps.
constexpr double kMissTolerance = 1e-9;

// Share of the rays' reach within which sense()'s neighbour lists surely hold
// every pair, whatever the rounding of floor(x / cell).
constexpr double kCoveredShare = 0.99;

// (cos a, sin a) to within 1e-13 (a quadrant's reduction and Taylor
// polynomials): not the libm bits, only close enough to rule rays out.
Vec2 rough_direction(double a) {
  if (!(std::abs(a) <= 4)) return {std::cos(a), std::sin(a)};
  const double q = std::nearbyint(a * (2 / std::numbers::pi));
  const double x = a - q * (std::numbers::pi / 2);
  const double x2 = x * x;
  // Taylor series to x^13 and x^14 (|x| <= pi/4), Horner's scheme in x^2 by
  // constant inverses: a division would cost as much as libm's sincos.
  static constexpr double kSin[] = {1. / 156, 1. / 110, 1. / 72, 1. / 42, 1. / 20, 1. / 6};
  static constexpr double kCos[] = {1. / 182, 1. / 132, 1. / 90, 1. / 56, 1. / 30, 1. / 12, 1. / 2};
  double s = 1, c = 1;
  for (double k : kSin) s = 1 - x2 * k * s;
  for (double k : kCos) c = 1 - x2 * k * c;
  s *= x;
  // Turned by q quarter turns (exact: the turn's components are 0 and +-1).
  static constexpr double kTurnCos[4] = {1, 0, -1, 0}, kTurnSin[4] = {0, 1, 0, -1};
  const auto t = static_cast<std::size_t>(static_cast<std::int64_t>(q) & 3);
  return {c * kTurnCos[t] - s * kTurnSin[t], s * kTurnCos[t] + c * kTurnSin[t]};
}

// The ray bearings' cos and sin, to turn a robot's frame by.
struct BearingTurns {
  std::array<double, kRayBearings.size()> c, s;
};
BearingTurns bearing_turns() {
  BearingTurns out;
  for (std::size_t k = 0; k < kRayBearings.size(); ++k) {
    out.c[k] = std::cos(kRayBearings[k]);
    out.s[k] = std::sin(kRayBearings[k]);
  }
  return out;
}
const BearingTurns kBearingTurns = bearing_turns();

// Bit k is clear only when ray k, from `from` along heading + bearing k,
// misses the body at `other` by a margin of tol: `heading` may be a few ulps
// off, and the exact ray then misses it too (ray_hit gives the range).
// Branch-free: which rays hit is the kind of thing a predictor cannot guess.
unsigned rays_that_may_hit(const Vec2& heading, const Vec2& from, const Vec2& other, double r,
                           double tol) {
  const Vec2 rel = other - from;
  const double s = rel.squaredNorm();
  // rel in the robot's frame (x ahead, y to its left)
  const double lx = heading.x() * rel.x() + heading.y() * rel.y();
  const double ly = heading.x() * rel.y() - heading.y() * rel.x();
  unsigned mask = 0;
  for (std::size_t k = 0; k < kRayBearings.size(); ++k) {
    const double along = lx * kBearingTurns.c[k] + ly * kBearingTurns.s[k];
    const bool hit = (along > -tol) & (s - along * along < r * r + tol);
    mask |= static_cast<unsigned>(hit) << k;
  }
  return mask;
}

// Pairs of `now` absent from `before`, both sorted.
std::uint64_t count_new(const std::vector<std::pair<std::size_t, std::size_t>>& now,
                        const std::vector<std::pair<std::size_t, std::size_t>>& before) {
  std::uint64_t fresh = 0;
  auto b = before.begin();
  for (const auto& p : now) {
    while (b != before.end() && *b < p) ++b;
    if (b == before.end() || *b != p) ++fresh;
  }
  return fresh;
}

}  // namespace

World::World(WorldConfig config, std::vector<RobotSetup> robots)
    : cfg_(config), setups_(std::move(robots)) {
  states_.resize(setups_.size());
  commands_.resize(setups_.size());
  tallies_.resize(setups_.size());
  for (std::size_t i = 0; i < setups_.size(); ++i) {
    index_.emplace(setups_[i].id, i);
    own_goals_.push_back(setups_[i].goal);
    states_[i].id = setups_[i].id;
    states_[i].troop = setups_[i].troop;
    states_[i].pose = setups_[i].start;
    commands_[i].id = setups_[i].id;
    states_[i].rays.fill(cfg_.sensing.ray_range);
    pts_.push_back(setups_[i].start.position());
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
  if (const auto it = index_.find(id); it != index_.end()) return it->second;
  throw std::out_of_range("unknown robot id " + std::to_string(id));
}

void World::set_command(std::size_t i, const WheelCommand& c) {
  commands_[i] = c;
}

void World::mark_lost(std::size_t i) {
  if (states_[i].lost) return;
  states_[i].lost = true;
  tallies_[i].lost_tick = tick_;
  // A wreck can block any troop's goals (one troop's start is often another's
  // target): every troop's goals, in its robot order, given all the wrecks.
  std::vector<Vec2> wrecks;
  for (const RobotState& st : states_)
    if (st.lost) wrecks.push_back(st.pose.position());
  std::map<TroopId, std::vector<std::size_t>> troops;
  for (std::size_t j = 0; j < setups_.size(); ++j) troops[setups_[j].troop].push_back(j);
  for (const auto& [troop, members] : troops) {
    std::vector<Pose2> own;
    std::vector<RobotState> states;
    for (std::size_t j : members) {
      own.push_back(own_goals_[j]);
      states.push_back(states_[j]);
    }
    const auto goals = goals_given_wrecks(own, states, wrecks, cfg_.drive);
    for (std::size_t m = 0; m < members.size(); ++m) setups_[members[m]].goal = goals[m];
  }
}

void World::step() {
  ++tick_;
  // One pass over the robots for everything that is each robot's own business.
  for (std::size_t i = 0; i < states_.size(); ++i) {
    move(i);
    check_arrival(i);
    states_[i].rays.fill(cfg_.sensing.ray_range);
    pts_[i] = states_[i].pose.position();
  }
  sense();
  account_pairs();
}

void World::move(std::size_t i) {
  const double vw = cfg_.drive.wheel_speed_max;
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
  // sqrt, not hypot: a step is millimetres, far from overflow, and hypot's
  // care for it cost a tenth of the whole step.
  const double dx = next.x - st.pose.x, dy = next.y - st.pose.y;
  tallies_[i].path_length += std::sqrt(dx * dx + dy * dy);
  if (!st.arrived && !st.lost) st.energy += power(u, cfg_.drive.half_axle, cfg_.energy) * cfg_.dt;
  st.pose = next;
  st.applied = u;
}

void World::check_arrival(std::size_t i) {
  RobotState& st = states_[i];
  st.tick = tick_;
  if (st.arrived || st.lost) return;
  // The speed test first: it is the cheap one, and a driving robot fails it.
  if (!(std::abs(st.applied.v) < cfg_.method.arrive_speed)) return;
  const double dist = std::hypot(st.pose.x - setups_[i].goal.x, st.pose.y - setups_[i].goal.y);
  if (dist < cfg_.method.arrive_radius) {
    st.arrived = true;
    tallies_[i].arrival_tick = tick_;
  }
}

double World::reach() const {
  return cfg_.sensing.ray_range + 2 * cfg_.drive.body_radius;
}

template <class F>
void World::for_each_near_pair(double radius, double limit, F&& f) {
  const std::size_t n = pts_.size();
  // The slack covers the rounding of a distance from its square.
  const double limit2 = limit * limit * (1 + 1e-10);
  if (n <= kExactPairsUpTo) {
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j = i + 1; j < n; ++j) {
        const double s = (pts_[j] - pts_[i]).squaredNorm();
        if (s < limit2) f(i, j, s);
      }
    return;
  }
  const double bound2 = std::min(radius * radius, limit2);
  const auto within = [&](std::size_t i, std::size_t j) {
    const double s = (pts_[j] - pts_[i]).squaredNorm();
    if (j > i && s < bound2) f(i, j, s);
  };
  // Pairs closer than `limit`, well inside the rays' reach, are all in sense()'s
  // neighbour lists (the 3x3 cells of reach hold them with room to spare for
  // the rounding of the cell keys): no second grid needed.
  if (limit < kCoveredShare * reach()) {
    for (std::size_t i = 0; i < n; ++i)
      for (std::uint32_t k = near_start_[i]; k < near_start_[i + 1]; ++k) within(i, near_[k]);
    return;
  }
  pair_grid_.rebuild(pts_, radius);
  for (std::size_t i = 0; i < n; ++i)
    pair_grid_.near_runs_of(i, [&](const std::uint32_t* j, const std::uint32_t* last) {
      for (; j != last; ++j) within(i, *j);
    });
}

// Uses the positions in pts_, the rays reading their range. One grid look-up
// per robot files its neighbour list (every body in reach), and its rays are
// cast at once, while that list is still in cache.
// Branch-free filing (each candidate is written, and kept when in reach): a
// third of the candidates are, in no order a predictor could learn.
void World::sense() {
  const double r = cfg_.drive.body_radius;
  const double range = cfg_.sensing.ray_range;
  const double reach2 = reach() * reach();
  ray_grid_.rebuild(pts_, reach());
  near_start_.resize(pts_.size() + 1);
  std::size_t filed = 0;
  for (std::size_t i = 0; i < pts_.size(); ++i) {
    near_start_[i] = static_cast<std::uint32_t>(filed);
    ray_grid_.near_runs_of(i, [&](const std::uint32_t* first, const std::uint32_t* last) {
      if (near_.size() < filed + static_cast<std::size_t>(last - first))
        near_.resize(2 * (filed + static_cast<std::size_t>(last - first)));
      for (; first != last; ++first) {
        near_[filed] = *first;
        filed += (*first != i) & ((pts_[*first] - pts_[i]).squaredNorm() < reach2);
      }
    });
    if (near_start_[i] < filed) cast_rays(i, near_start_[i], filed, r, range);
  }
  near_start_.back() = static_cast<std::uint32_t>(filed);
}

void World::cast_rays(std::size_t i, std::size_t first, std::size_t last, double r, double range) {
  RobotState& st = states_[i];
  // The exact direction of a ray costs a cos and a sin, and most rays miss
  // every body in reach: a cheap direction (the heading turned by the bearing)
  // tells which ray may hit which body, and only those are cast exactly.
  const Vec2 heading = rough_direction(st.pose.theta);
  const double tol = kMissTolerance * (1 + reach()) * (1 + reach());
  std::array<Vec2, kRayBearings.size()> dirs;
  unsigned known = 0;  // bit k: dirs[k] is computed
  for (std::size_t n = first; n < last; ++n) {
    const Vec2& other = pts_[near_[n]];
    for (unsigned may = rays_that_may_hit(heading, pts_[i], other, r, tol); may != 0;
         may &= may - 1) {
      const auto k = static_cast<std::size_t>(std::countr_zero(may));
      if (!(known >> k & 1u)) {
        const double a = st.pose.theta + kRayBearings[k];
        dirs[k] = Vec2(std::cos(a), std::sin(a));
        known |= 1u << k;
      }
      st.rays[k] = std::min(st.rays[k], ray_hit(pts_[i], dirs[k], other, r, range));
    }
  }
}

// Uses the positions and neighbour lists sense() left.
void World::account_pairs() {
  const double touch = 2 * cfg_.drive.body_radius;
  // A pair at least this far apart lowers neither minimum and does not touch:
  // neither its distance (a sqrt) nor its troops are needed.
  const double bound = std::max({touch, metrics_.min_distance_intra, metrics_.min_distance_inter});
  touching_.clear();
  for_each_near_pair(kMetricRange, bound, [&](std::size_t i, std::size_t j, double s) {
    const double d = std::sqrt(s);
    double& m = states_[i].troop == states_[j].troop ? metrics_.min_distance_intra
                                                     : metrics_.min_distance_inter;
    m = std::min(m, d);
    if (d < touch) touching_.emplace_back(i, j);
  });
  std::sort(touching_.begin(), touching_.end());
  metrics_.collisions += count_new(touching_, contacts_);
  contacts_.swap(touching_);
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
