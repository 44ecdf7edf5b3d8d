// Seeded troop placement by rejection sampling.
//
// Same seed, same troops, whatever the machine or the standard library: the
// raw std::mt19937_64 stream is fully specified by the standard, but
// std::uniform_real_distribution is not, so doubles are made here from the raw
// bits. Every decision (accept or reject a draw) uses only + - * / and sqrt,
// which IEEE 754 rounds the same everywhere; the trigonometry of
// formation_axles (atan2, cos, sin, which may differ in the last bit between
// libms) is kept out of them by working on the wedge's grid directly.
#include "scenario/random_troops.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>

#include "control/clearance.h"
#include "formation/formation.h"

namespace shoal {
namespace {

// Half-width of the box the target is jittered in, as a fraction of the
// arena's smaller side: a route then passes within about 0.1 of that side of
// the centre, so troops meet there, yet not all on one point.
constexpr double kJitter = 0.15;
// Consecutive rejected draws after which the troops placed so far are
// dropped and placement starts over: an early troop in a bad spot can leave
// no room for the last ones, and starting over is cheaper than insisting.
constexpr std::size_t kRestartAfter = 1000;

/// The top 53 bits as a double in [0, 1): every multiple of 2^-53 equally likely.
double unit(std::mt19937_64& rng) {
  return static_cast<double>(rng() >> 11) * 0x1.0p-53;
}

double uniform(std::mt19937_64& rng, double lo, double hi) {
  return lo + (hi - lo) * unit(rng);
}

struct P {
  double x = 0, y = 0;
};

double dist(P a, P b) {
  const double dx = a.x - b.x, dy = a.y - b.y;
  return std::sqrt(dx * dx + dy * dy);
}

/// Wedge axles in the leader's frame, as formation.cpp lays them out.
std::vector<P> wedge_axles(std::size_t robots, double spacing) {
  std::vector<P> out{{0, 0}};
  for (std::size_t i = 1; i < robots; ++i) {
    const std::size_t rank = (i + 1) / 2;  // whole ranks, as in formation.cpp
    const double r = static_cast<double>(rank);
    out.push_back({-r * spacing, (i % 2 == 1 ? 1.0 : -1.0) * r * spacing});
  }
  return out;
}

struct Disc {
  P centre;  ///< in the leader's frame
  double radius = 0;
};

Disc wedge_disc(std::size_t robots, double spacing, double body_radius) {
  const std::vector<P> axles = wedge_axles(robots, spacing);
  P c;
  for (const P& a : axles) {
    c.x += a.x;
    c.y += a.y;
  }
  c.x /= static_cast<double>(axles.size());
  c.y /= static_cast<double>(axles.size());
  double far = 0;
  for (const P& a : axles) far = std::max(far, dist(a, c));
  return {c, far + body_radius};
}

/// The disc's centre in the world, for a leader at `at` heading along unit vector u.
P placed(const Disc& d, P at, P u) {
  return {at.x + d.centre.x * u.x - d.centre.y * u.y, at.y + d.centre.x * u.y + d.centre.y * u.x};
}

struct Draw {
  P start, target;
  P start_disc, target_disc;
  double speed = 0;
};

}  // namespace

double random_troop_radius(const RandomTroops& p, double body_radius) {
  return wedge_disc(p.robots, p.spacing, body_radius).radius;
}

double random_start_target_gap(double body_radius) {
  return clearance(body_radius);
}

std::optional<RandomTroopsDraw> generate_random_troops(const RandomTroops& p, const Scenario& s) {
  if (p.robots == 0) return std::nullopt;
  const Disc disc = wedge_disc(p.robots, p.spacing, s.drive.body_radius);
  const double hw = p.width / 2, hh = p.height / 2;
  const double offset = std::sqrt(disc.centre.x * disc.centre.x + disc.centre.y * disc.centre.y);
  // Leaders are drawn from the box where some heading could keep the disc
  // inside; inside() then checks the heading they got.
  const double lx = hw - disc.radius + offset, ly = hh - disc.radius + offset;
  const double jitter = kJitter * std::min(p.width, p.height);
  const auto inside = [&](P c) {
    return std::abs(c.x) + disc.radius <= hw && std::abs(c.y) + disc.radius <= hh;
  };
  const auto clear = [&](P a, P b) { return dist(a, b) - 2 * disc.radius >= kRandomTroopGap; };
  const double across = random_start_target_gap(s.drive.body_radius);
  const auto clear_across = [&](P a, P b) { return dist(a, b) - 2 * disc.radius >= across; };

  if (hw < disc.radius || hh < disc.radius) return std::nullopt;  // not even one fits

  RandomTroopsDraw out;
  std::mt19937_64 rng(s.seed);
  std::vector<Draw> placed_so_far;
  std::size_t rejected_in_a_row = 0;
  for (; placed_so_far.size() < p.count; ++out.draws) {
    if (out.draws == kRandomMaxDraws) return std::nullopt;
    // Every draw takes the same five numbers from the one stream, accepted or
    // not, so the stream (and all that follows it) depends on the seed alone.
    // One statement per draw: the order of function arguments is unspecified.
    Draw d;
    d.start.x = uniform(rng, -lx, lx);
    d.start.y = uniform(rng, -ly, ly);
    const double jx = uniform(rng, -jitter, jitter);
    const double jy = uniform(rng, -jitter, jitter);
    d.speed = uniform(rng, p.speed_min, p.speed_max);
    // Roughly opposite through the centre, so that the routes cross there.
    d.target = {-d.start.x + jx, -d.start.y + jy};
    const double route = dist(d.start, d.target);
    bool ok = route >= kRandomMinRoute;
    if (ok) {
      const P u{(d.target.x - d.start.x) / route, (d.target.y - d.start.y) / route};
      d.start_disc = placed(disc, d.start, u);
      d.target_disc = placed(disc, d.target, u);
      ok = inside(d.start_disc) && inside(d.target_disc);
      for (std::size_t k = 0; ok && k < placed_so_far.size(); ++k) {
        const Draw& e = placed_so_far[k];
        ok = clear(d.start_disc, e.start_disc) && clear(d.target_disc, e.target_disc) &&
             clear_across(d.start_disc, e.target_disc) && clear_across(d.target_disc, e.start_disc);
      }
    }
    if (ok) {
      placed_so_far.push_back(d);
      rejected_in_a_row = 0;
    } else {
      ++out.rejected;
      if (++rejected_in_a_row == kRestartAfter) {
        placed_so_far.clear();
        rejected_in_a_row = 0;
        ++out.restarts;
      }
    }
  }

  std::vector<TroopSpec>& troops = out.troops;
  troops.reserve(p.count);
  for (std::size_t k = 0; k < placed_so_far.size(); ++k) {
    const Draw& d = placed_so_far[k];
    TroopSpec t;
    t.id = static_cast<TroopId>(k + 1);
    for (std::size_t i = 1; i <= p.robots; ++i)
      t.robots.push_back(static_cast<RobotId>(std::size_t{t.id} * 100 + i));
    t.start = {d.start.x, d.start.y, std::atan2(d.target.y - d.start.y, d.target.x - d.start.x)};
    t.target = Vec2(d.target.x, d.target.y);
    t.cruise_speed = d.speed;
    t.formation = make_formation("wedge", p.robots - 1, p.spacing, s.sbc.d);
    troops.push_back(std::move(t));
  }
  return out;
}

}  // namespace shoal
