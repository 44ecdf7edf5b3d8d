// Unit tests of World::step's results, bit for bit. Recordings are digested
// (recording_digest) and compared across versions, so an optimisation of step
// must not move a single bit of any pose, ray, tally or metric that a recording
// or the robots see. Each case steps a deterministic world and folds the raw
// bytes of everything step computes, at every tick, into one FNV-1a digest; the
// expected constants were produced by the pre-optimisation World::step (commit
// 7d56a4d, the version with the unordered_map grid and the std::set contacts;
// without the path lengths, they were taken from f318c43, whose step the
// earlier constants proved equal to 7d56a4d's).
// Path lengths are the one exception: they sum sqrt(dx^2 + dy^2) of each step
// instead of hypot, a rounding apart, so they are checked against a sum of
// their own, to 1e-12 relative, and left out of the digest.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <random>
#include <string>
#include <vector>

#include "scenario/scenario.h"
#include "scenario/scenario_loader.h"
#include "shipped_scenario.h"
#include "world/world.h"

namespace shoal {
namespace {

class Digest {
 public:
  void add(const void* p, std::size_t n) {
    const auto* b = static_cast<const unsigned char*>(p);
    for (std::size_t k = 0; k < n; ++k) h_ = (h_ ^ b[k]) * 0x100000001b3ull;
  }
  void add(double x) { add(&x, sizeof x); }
  void add(std::uint64_t x) { add(&x, sizeof x); }
  void add(const std::optional<Tick>& t) {
    add(static_cast<std::uint64_t>(t.has_value()));
    add(t.value_or(0));
  }
  std::uint64_t value() const { return h_; }

 private:
  std::uint64_t h_ = 0xcbf29ce484222325ull;
};

// Field by field: struct padding is not part of the result.
void add_world(Digest& d, const World& w) {
  d.add(w.tick());
  for (const RobotState& s : w.states()) {
    d.add(s.tick);
    for (double x : {s.pose.x, s.pose.y, s.pose.theta, s.applied.v, s.applied.w, s.energy})
      d.add(x);
    for (double r : s.rays) d.add(r);
    d.add(static_cast<std::uint64_t>(s.arrived) | static_cast<std::uint64_t>(s.lost) << 1);
  }
  for (const RobotTally& t : w.tallies()) {
    d.add(t.arrival_tick);
    d.add(t.lost_tick);
    d.add(t.avoidance_ticks);
  }
  for (const RobotSetup& s : w.setups())
    for (double x : {s.goal.x, s.goal.y, s.goal.theta}) d.add(x);
  d.add(w.metrics().collisions);
  d.add(w.metrics().min_distance_intra);
  d.add(w.metrics().min_distance_inter);
}

/// Each robot's path length summed independently of World: hypot of the
/// displacement between the poses of consecutive observations.
class PathReference {
 public:
  void observe(const World& w) {
    const auto& st = w.states();
    if (last_.empty()) {
      last_.resize(st.size());
      sum_.assign(st.size(), 0.0);
      for (std::size_t i = 0; i < st.size(); ++i) sum_[i] = w.tallies()[i].path_length;
    } else {
      for (std::size_t i = 0; i < st.size(); ++i)
        sum_[i] += std::hypot(st[i].pose.x - last_[i].x, st[i].pose.y - last_[i].y);
    }
    for (std::size_t i = 0; i < st.size(); ++i) last_[i] = st[i].pose;
  }
  void expect_matches(const World& w) const {
    double longest = 0;
    for (std::size_t i = 0; i < sum_.size(); ++i) {
      EXPECT_NEAR(w.tallies()[i].path_length, sum_[i], 1e-12 * (1 + sum_[i])) << "robot " << i;
      longest = std::max(longest, sum_[i]);
    }
    EXPECT_GT(longest, 0.1);  // the robots did drive
  }

 private:
  std::vector<Pose2> last_;
  std::vector<double> sum_;
};

/// The digest and the path check, fed the world after every step.
struct Observer {
  Digest digest;
  PathReference paths;
  void add(const World& w) {
    add_world(digest, w);
    paths.observe(w);
  }
  std::uint64_t finish(const World& w) const {
    paths.expect_matches(w);
    return digest.value();
  }
};

/// bench/world_step.cpp's swarm: a jittered 0.25 m grid of robots driving arcs.
World make_swarm(std::size_t n) {
  std::mt19937_64 rng(20240611);
  std::uniform_real_distribution<double> jitter(-0.06, 0.06);
  std::uniform_real_distribution<double> heading(-M_PI, M_PI);
  std::uniform_real_distribution<double> speed(0.05, 0.10);
  std::uniform_real_distribution<double> log_radius(std::log(0.1), std::log(0.5));
  std::bernoulli_distribution left_turn(0.5);
  WorldConfig cfg;
  const auto side = static_cast<std::size_t>(std::ceil(std::sqrt(static_cast<double>(n))));
  std::vector<RobotSetup> robots;
  for (std::size_t i = 0; i < n; ++i) {
    RobotSetup r;
    r.id = static_cast<RobotId>(i + 1);
    r.troop = static_cast<TroopId>(i / 7 + 1);
    r.start.x = static_cast<double>(i % side) * 0.25 + jitter(rng);
    r.start.y = static_cast<double>(i / side) * 0.25 + jitter(rng);
    r.start.theta = heading(rng);
    r.goal = {1e3, 1e3, 0};
    robots.push_back(r);
  }
  World world(cfg, std::move(robots));
  const double b = cfg.drive.half_axle;
  for (std::size_t i = 0; i < n; ++i) {
    const double v = speed(rng);
    const double w = (left_turn(rng) ? 1 : -1) * v / std::exp(log_radius(rng));
    WheelCommand c;
    c.id = static_cast<RobotId>(i + 1);
    c.wheels = {v - b * w, v + b * w};
    world.set_command(i, c);
  }
  return world;
}

std::uint64_t digest_swarm(std::size_t n, int steps) {
  World w = make_swarm(n);
  Observer o;
  o.add(w);
  for (int k = 0; k < steps; ++k) {
    w.step();
    o.add(w);
  }
  return o.finish(w);
}

/// Random commands redrawn every 40 ticks, some beyond the wheels' limit and some
/// flagged avoiding, and a robot lost every 100 ticks.
std::uint64_t digest_unruly(World w, int steps, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> wheel(-0.2, 0.2);
  std::bernoulli_distribution avoiding(0.3);
  std::uniform_int_distribution<std::size_t> pick(0, w.states().size() - 1);
  Observer o;
  o.paths.observe(w);
  for (int k = 0; k < steps; ++k) {
    if (k % 40 == 0)
      for (std::size_t i = 0; i < w.states().size(); ++i) {
        WheelCommand c = w.command(i);
        c.wheels = {wheel(rng), wheel(rng)};
        c.avoiding = avoiding(rng);
        w.set_command(i, c);
      }
    if (k % 100 == 50) w.mark_lost(pick(rng));
    w.step();
    o.add(w);
  }
  return o.finish(w);
}

/// Each robot heads for its goal (plus a seeded wobble) and stops within 2.5 cm
/// of it, so the robots meet, touch and arrive.
WheelCommand homing(const World& w, std::size_t i, double wobble) {
  const RobotState& s = w.states()[i];
  const Pose2& g = w.setups()[i].goal;
  WheelCommand c = w.command(i);
  const double dx = g.x - s.pose.x, dy = g.y - s.pose.y;
  if (std::hypot(dx, dy) < 0.025) {
    c.wheels = {0, 0};
    return c;
  }
  const double err = std::remainder(std::atan2(dy, dx) - s.pose.theta, 2 * M_PI);
  const double v = 0.08 * std::max(0.0, std::cos(err));
  const double turn = 2.0 * err + wobble;
  const double b = w.config().drive.half_axle;
  c.wheels = {v - b * turn, v + b * turn};
  return c;
}

std::uint64_t digest_head_on(int steps) {
  const Scenario s = test::shipped_scenario("paper-head-on");
  World w = World::from_scenario(s);
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> wobble(-0.5, 0.5);
  Observer o;
  o.add(w);
  for (int k = 0; k < steps; ++k) {
    for (std::size_t i = 0; i < w.states().size(); ++i) w.set_command(i, homing(w, i, wobble(rng)));
    if (k == 900) w.mark_lost(1);
    w.step();
    o.add(w);
  }
  EXPECT_GT(w.arrived_count(), 0u);
  EXPECT_GT(w.metrics().collisions, 0u);
  return o.finish(w);
}

TEST(WorldStep, BenchSwarmOf300IsBitIdenticalToThePreOptimisationStep) {
  EXPECT_EQ(digest_swarm(300, 400), 0x19700eaf5c105665ull);
}

TEST(WorldStep, BenchSwarmOf3000IsBitIdenticalToThePreOptimisationStep) {
  EXPECT_EQ(digest_swarm(3000, 400), 0x634e8370e0d5cbb6ull);
}

// 200 robots: the distance metrics take the every-pair path.
TEST(WorldStep, UnrulySmallSwarmIsBitIdenticalToThePreOptimisationStep) {
  EXPECT_EQ(digest_unruly(make_swarm(200), 400, 11), 0xbcb199515bc153f6ull);
}

TEST(WorldStep, UnrulyLargeSwarmIsBitIdenticalToThePreOptimisationStep) {
  EXPECT_EQ(digest_unruly(make_swarm(1500), 300, 12), 0x4bf39828409f1d4full);
}

TEST(WorldStep, PaperHeadOnIsBitIdenticalToThePreOptimisationStep) {
  EXPECT_EQ(digest_head_on(3000), 0xcbafbb36837f0823ull);
}

// The benchmark steps copies of one warmed world: a copy must step alike.
TEST(WorldStep, ACopiedWorldStepsLikeItsOriginal) {
  World a = make_swarm(600);
  for (int k = 0; k < 20; ++k) a.step();
  World b = a;
  Digest da, db;
  for (int k = 0; k < 50; ++k) {
    a.step();
    b.step();
    add_world(da, a);
    add_world(db, b);
  }
  EXPECT_EQ(da.value(), db.value());
}

}  // namespace
}  // namespace shoal
