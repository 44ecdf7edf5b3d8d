// shoal-bench-world: time of World::step (kinematics, proximity rays over the
// uniform grid, collision and distance accounting) for N robots at e-puck density.
//
// N robots start on a jittered square grid of 0.25 m pitch with random headings and
// drive arcs at moderate speed (v in [0.05, 0.10] m/s, turning radius in [0.1, 0.5] m,
// either way round). Arcs keep the swarm where it started, so the density, the ray
// hits and the contacts stay the same however many steps Google Benchmark runs; the
// swarm is stepped 100 times (5 s) before timing, so every size starts mixed.
// Counters: us_per_robot_step (CPU time of one step divided by N: flat in N when
// step is linear), ray_hit_fraction (rays that see a body, at the end of the run)
// and contacts_per_1k_steps (new body overlaps), to show rays and collisions are
// exercised. On a shared machine, run with --benchmark_repetitions=3 and read medians.
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdint>
#include <map>
#include <random>
#include <vector>

#include "world/world.h"

namespace {

constexpr double kPitch = 0.25;   // m between grid neighbours (e-puck swarm density)
constexpr double kJitter = 0.06;  // m, uniform on each axis
constexpr std::uint64_t kSeed = 20240611;

constexpr int kWarmupSteps = 100;  // 5 s: the arcs have mixed the grid before timing starts

shoal::World make_swarm(std::size_t n) {
  std::mt19937_64 rng(kSeed);
  std::uniform_real_distribution<double> jitter(-kJitter, kJitter);
  std::uniform_real_distribution<double> heading(-M_PI, M_PI);
  std::uniform_real_distribution<double> speed(0.05, 0.10);
  std::uniform_real_distribution<double> log_radius(std::log(0.1), std::log(0.5));
  std::bernoulli_distribution left_turn(0.5);

  shoal::WorldConfig cfg;  // e-puck defaults: dt 0.05 s, body radius 0.037 m, rays 0.10 m
  const auto side = static_cast<std::size_t>(std::ceil(std::sqrt(static_cast<double>(n))));
  std::vector<shoal::RobotSetup> robots;
  robots.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    shoal::RobotSetup r;
    r.id = static_cast<shoal::RobotId>(i + 1);
    r.troop = static_cast<shoal::TroopId>(i / 7 + 1);
    r.start.x = static_cast<double>(i % side) * kPitch + jitter(rng);
    r.start.y = static_cast<double>(i / side) * kPitch + jitter(rng);
    r.start.theta = heading(rng);
    r.goal = {1e3, 1e3, 0};  // never reached: every robot keeps driving
    robots.push_back(r);
  }
  shoal::World world(cfg, std::move(robots));
  const double b = cfg.drive.half_axle;
  for (std::size_t i = 0; i < n; ++i) {
    const double v = speed(rng);
    const double w = (left_turn(rng) ? 1 : -1) * v / std::exp(log_radius(rng));
    shoal::WheelCommand c;
    c.id = static_cast<shoal::RobotId>(i + 1);
    c.wheels.left = v - b * w;
    c.wheels.right = v + b * w;
    world.set_command(i, c);
  }
  for (int k = 0; k < kWarmupSteps; ++k) world.step();
  return world;
}

// Built and warmed once per size; every benchmark run steps a fresh copy.
const shoal::World& warmed_swarm(std::size_t n) {
  static std::map<std::size_t, shoal::World> cache;
  auto it = cache.find(n);
  if (it == cache.end()) it = cache.emplace(n, make_swarm(n)).first;
  return it->second;
}

void BM_WorldStep(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  shoal::World world = warmed_swarm(n);
  const std::uint64_t contacts0 = world.metrics().collisions;
  std::uint64_t steps = 0;
  for (auto _ : state) {
    world.step();
    benchmark::DoNotOptimize(world.states().data());
    benchmark::ClobberMemory();
    ++steps;
  }
  const double range = world.config().sensing.ray_range;
  std::size_t hits = 0, rays = 0;
  for (const auto& st : world.states())
    for (double r : st.rays) {
      ++rays;
      if (r < range) ++hits;
    }
  state.SetItemsProcessed(static_cast<std::int64_t>(steps * n));  // robot-steps
  state.counters["robots"] = static_cast<double>(n);
  // Inverted rate: CPU seconds per (iteration x 1e-6 N), i.e. microseconds per robot-step.
  state.counters["us_per_robot_step"] = benchmark::Counter(
      1e-6 * static_cast<double>(n),
      benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
  state.counters["ray_hit_fraction"] = static_cast<double>(hits) / static_cast<double>(rays);
  state.counters["contacts_per_1k_steps"] =
      1000.0 * static_cast<double>(world.metrics().collisions - contacts0) /
      static_cast<double>(std::max<std::uint64_t>(steps, 1));
}

BENCHMARK(BM_WorldStep)->Arg(100)->Arg(1000)->Arg(3000)->Arg(10000)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
