// The `random_troops` section (random_troops_reader.h).
#include "scenario/random_troops_reader.h"

#include <cstdint>
#include <optional>
#include <string>

#include "scenario/formation_checks.h"
#include "scenario/random_troops.h"
#include "scenario/scenario_generator.h"

namespace shoal::scenario_yaml {
namespace {

// Bounded so that a typo (800 for 8) fails at once rather than drawing for
// long; a larger swarm can still be written out.
constexpr std::uint64_t kMaxRandomCount = 100;
// The wire bound of a troop's assignments (shoal.idl), which also keeps the
// ids troop*100+k of two troops apart.
constexpr std::uint64_t kMaxRandomRobots = kMaxTroopRobots;

/// A number > 0 and <= v_max, like a troop's cruise_speed.
std::optional<double> speed(Checker& c, const TroopContext& ctx, const Value& v) {
  const std::string expect = kPositive + " and <= v_max (m/s)";
  const auto x = number(c, v, expect, kIsPositive);
  if (x && ctx.ok.v_max && *x > ctx.s->drive.v_max) {
    c.error(v, "expected " + kPositive + " and <= v_max = " + num(ctx.s->drive.v_max) +
                   " m/s, got " + describe(v.node));
    return std::nullopt;
  }
  return x;
}

}  // namespace

void read_random_troops(Checker& c, TroopContext& ctx, const Value& v, bool troops_given,
                        Scenario* s) {
  if (troops_given)
    c.error(v,
            "not allowed together with troops: give the troops either written out (troops) or "
            "drawn from the seed (random_troops), not both");
  const MapReader m(c, v, {"count", "robots", "arena", "cruise_speed", "spacing"},
                    "a random_troops map");
  if (!m.ok()) return;
  RandomTroops p;
  bool ok = true;

  const std::string count_expect = "an integer in [1, " + std::to_string(kMaxRandomCount) + "]";
  const auto vc = m.require("count", count_expect + ", the number of troops");
  const auto count = vc ? integer(c, *vc, count_expect, 1, kMaxRandomCount) : std::nullopt;
  if (count) p.count = *count;
  const std::string robots_expect = "an integer in [1, " + std::to_string(kMaxRandomRobots) + "]";
  const auto vr = m.require("robots", robots_expect + ", robots per troop");
  const auto robots = vr ? integer(c, *vr, robots_expect, 1, kMaxRandomRobots) : std::nullopt;
  if (robots) p.robots = *robots;
  ok &= count && robots;

  bool arena_ok = false;
  const auto va = m.require("arena", "a map with width and height (m)");
  if (va) {
    const MapReader ma(c, *va, {"width", "height"}, "an arena map");
    if (ma.ok()) {
      std::optional<double> w, h;
      if (const auto vw = ma.require("width", kLength)) w = number(c, *vw, kLength, kIsLength);
      if (const auto vh = ma.require("height", kLength)) h = number(c, *vh, kLength, kIsLength);
      if (w && h) {
        p.width = *w;
        p.height = *h;
        arena_ok = true;
      }
    }
  }
  ok &= arena_ok;

  const auto vs = m.require("cruise_speed", "a map with min and max (m/s)");
  if (vs) {
    const MapReader ms(c, *vs, {"min", "max"}, "a cruise speed range map");
    std::optional<double> lo, hi;
    const auto vlo = ms.ok() ? ms.require("min", kPositive + " and <= v_max (m/s)") : std::nullopt;
    const auto vhi = ms.ok() ? ms.require("max", kPositive + " and <= v_max (m/s)") : std::nullopt;
    if (vlo) lo = speed(c, ctx, *vlo);
    if (vhi) hi = speed(c, ctx, *vhi);
    if (lo && hi && *lo > *hi) {
      c.error(*vhi, "expected max >= min = " + num(*lo) + " m/s, got " + describe(vhi->node));
      hi.reset();
    }
    if (lo && hi) {
      p.speed_min = *lo;
      p.speed_max = *hi;
    }
    ok &= lo && hi;
  } else {
    ok = false;
  }

  const auto vsp = m.require("spacing", kLength + ", the wedge's spacing");
  const auto spacing = vsp ? number(c, *vsp, kLength, kIsLength) : std::nullopt;
  if (spacing) p.spacing = *spacing;
  ok &= spacing.has_value();

  // The same formation checks as a troop written out with this wedge.
  if (robots && spacing && ctx.ok.geometry && p.robots > 1) {
    TroopSpec t;
    for (std::size_t i = 1; i <= p.robots; ++i) t.robots.push_back(static_cast<RobotId>(100 + i));
    t.formation = make_formation("wedge", p.robots - 1, p.spacing, s->sbc.d);
    const std::size_t before = c.count();
    check_geometry(c, *s, t, *vsp, {}, *vsp);
    ok &= c.count() == before;
  }
  if (!ok || !ctx.ok.geometry) return;

  const double radius = random_troop_radius(p, s->drive.body_radius);
  const std::string formation = "a wedge of " + std::to_string(p.robots) + " robots with spacing " +
                                num(p.spacing) + " m, radius " + num(radius) + " m";
  if (p.width < 2 * radius || p.height < 2 * radius) {
    c.error(*va, "expected an arena at least " + num(2 * radius) +
                     " m wide and high, to hold one formation (" + formation + "), got " +
                     num(p.width) + " x " + num(p.height) + " m");
    return;
  }
  if (troops_given) return;
  auto drawn = generate_random_troops(p, *s);
  if (!drawn) {
    c.error(v, "cannot place " + std::to_string(p.count) + " troops in a " + num(p.width) + " x " +
                   num(p.height) + " m arena from seed " + std::to_string(s->seed) + " in " +
                   std::to_string(kRandomMaxDraws) + " draws: each formation (" + formation +
                   ") must lie inside the arena, " + num(kRandomTroopGap) +
                   " m clear of the others at the start and at the target, " +
                   num(random_start_target_gap(s->drive.body_radius)) +
                   " m clear of the others' targets at its start and of their starts at its "
                   "target, on a route of at least " +
                   num(kRandomMinRoute) + " m; use a larger arena, fewer troops or another seed");
    return;
  }
  s->troops = std::move(drawn->troops);
  s->random_rejected = drawn->rejected;
}

}  // namespace shoal::scenario_yaml
