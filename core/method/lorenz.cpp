// The Lorenz bypass (docs/method.md "Lorenz bypass"): the first lobe of the Lorenz
// system up to its apogee, the meeting-angle sectors, sigma(alpha), and the
// scaled, trimmed sub-leader path that takes a whole subgroup clear of the
// priority troop's corridor.
//
// Curvature. The raw curve's curvature is analytic: with v = (x', y') from the
// vector field and a = (x'', y'') from its derivative,
//   x'' = sigma (y' - x'),  y'' = x' (r - z) - x z' - y',  z' = x y - b z,
//   kappa = (x' y'' - y' x'') / |v|^3   (Lorenz units, 1/unit).
// The path p = o + k [(y - y0) f + side (x - x0) n] is the raw (x, y) curve
// scaled by k, with its axes swapped and possibly mirrored, so its curvature is
// |kappa| / k in 1/m (the "scaled curvature"). At t = 0, kappa = -sigma / 5.4.
//
// Measured (head-on "3+4" case of tests/unit/test_lorenz.cpp: sigma = 30,
// corridor through the origin along x with w_P = 0.15, clearance 0.124,
// kappa_max = 0.8 / 0.0265 = 30.19 1/m; the 3-robot subgroup leads from
// (0, 0.05) with offsets (-0.12, +-0.12), side +1; the 4-robot subgroup from
// (0, -0.05) with offsets (-0.12, +-0.12), (-0.24, 0), side -1), the same on
// both sides since their innermost robots stand equally far across the line:
//   k = 0.01557 m/unit, samples 36..316 of 325 (t0 = 0.036 s: the raw
//   curvature / k there is 29.7 1/m, 357 1/m at t = 0); a lobe 0.344 m wide
//   (across f) and 0.426 m long (along f), 0.555 m of arc; heading 29 deg off
//   f at the start, 60 deg at 95 % of the arc, 84 deg at the apogee (t1);
//   discrete curvature of the points <= 27.4 1/m (raw / k <= 29.7 1/m).
// The prototype's 0.27 m x 0.34 m lobe held 64-79 deg off f: this one is
// wider because the innermost follower starts 0.07 m across P's line.
#include "method/lorenz.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <utility>

#include "geometry/angle.h"

namespace shoal {
namespace {

constexpr double kRayleigh = 28.0;   // r
constexpr double kBeta = 8.0 / 3.0;  // b_L
constexpr double kDt = 1e-3;         // RK4 step
constexpr std::size_t kMaxSteps = 2'000'000;
constexpr std::size_t kCacheLimit = 64;  // distinct sigmas kept

struct State {
  double x = 0, y = 0, z = 0;
};

State field(const State& s, double sigma) {
  return {sigma * (s.y - s.x), s.x * (kRayleigh - s.z) - s.y, s.x * s.y - kBeta * s.z};
}

State axpy(const State& s, double h, const State& d) {
  return {s.x + h * d.x, s.y + h * d.y, s.z + h * d.z};
}

State rk4_step(const State& s, double sigma) {
  const State k1 = field(s, sigma);
  const State k2 = field(axpy(s, 0.5 * kDt, k1), sigma);
  const State k3 = field(axpy(s, 0.5 * kDt, k2), sigma);
  const State k4 = field(axpy(s, kDt, k3), sigma);
  return {s.x + kDt / 6.0 * (k1.x + 2.0 * k2.x + 2.0 * k3.x + k4.x),
          s.y + kDt / 6.0 * (k1.y + 2.0 * k2.y + 2.0 * k3.y + k4.y),
          s.z + kDt / 6.0 * (k1.z + 2.0 * k2.z + 2.0 * k3.z + k4.z)};
}

/// The full states from t = 0 to the first apogee inclusive.
std::vector<State> integrate(double sigma) {
  if (!std::isfinite(sigma) || !(sigma > 0))
    throw std::invalid_argument("lorenz: sigma must be finite and > 0");
  std::vector<State> out;
  State s{0.2, 0.2, 0.0};
  out.push_back(s);
  double rho_prev = std::hypot(s.x, s.y);
  for (std::size_t i = 0; i < kMaxSteps; ++i) {
    const State next = rk4_step(s, sigma);
    const double rho = std::hypot(next.x, next.y);
    // The previous sample is a local maximum of rho once rho has exceeded 1
    // (a rise below 1 followed by a fall would have been caught earlier only
    // if it exceeded 1, so the first such fall is the first apogee).
    if (rho_prev > 1.0 && rho < rho_prev) return out;
    out.push_back(next);
    s = next;
    rho_prev = rho;
  }
  throw std::runtime_error("lorenz: no apogee within the step limit");
}

/// The states for sigma, computed once per sigma and shared (thread-safe). The
/// values do not depend on the cache: it only saves the integration.
std::shared_ptr<const std::vector<State>> trajectory(double sigma) {
  static std::mutex mutex;
  static std::map<double, std::shared_ptr<const std::vector<State>>> cache;
  {
    const std::lock_guard<std::mutex> lock(mutex);
    const auto it = cache.find(sigma);
    if (it != cache.end()) return it->second;
  }
  auto traj = std::make_shared<const std::vector<State>>(integrate(sigma));
  const std::lock_guard<std::mutex> lock(mutex);
  if (cache.size() >= kCacheLimit) cache.clear();
  return cache.emplace(sigma, std::move(traj)).first->second;
}

/// |curvature| of the raw (x, y) curve at state s (1/Lorenz unit), analytic.
double raw_curvature(const State& s, double sigma) {
  const State d = field(s, sigma);
  const double xdd = sigma * (d.y - d.x);
  const double ydd = d.x * (kRayleigh - s.z) - s.x * d.z - d.y;
  const double speed = std::hypot(d.x, d.y);
  if (!(speed > 0)) return std::numeric_limits<double>::infinity();
  return std::abs(d.x * ydd - d.y * xdd) / (speed * speed * speed);
}

/// The lateral axis n: f turned +90 degrees.
Vec2 left_of(const Vec2& f) {
  return {-f.y(), f.x()};
}

/// p(i) = o + k [(y_i - y_0) f + side (x_i - x_0) n]; the single formula used
/// by plan_bypass and rebuild_bypass, so both give the same bits.
Vec2 world_point(const Vec2& o, const Vec2& f, const Vec2& n, int side, double k, const State& s0,
                 const State& si) {
  const double fwd = si.y - s0.y;
  const double lat = static_cast<double>(side) * (si.x - s0.x);
  return o + k * (fwd * f + lat * n);
}

/// The world points t0..t1, one per sample, consecutive duplicates removed.
/// (Not thinned: at most a few thousand points, and the discrete curvature of
/// the exact samples is what a follower of the Polyline sees.) Kept out of
/// line so that plan_bypass and rebuild_bypass run the very same instructions.
[[gnu::noinline]] std::vector<Vec2> build_points(const std::vector<State>& traj, const Vec2& o,
                                                 const Vec2& f, int side, double k, std::size_t i0,
                                                 std::size_t i1) {
  std::vector<Vec2> pts;
  if (traj.empty() || i0 >= traj.size()) return pts;
  i1 = std::min(i1, traj.size() - 1);
  const Vec2 n = left_of(f);
  const State& s0 = traj[i0];
  pts.reserve(i1 - std::min(i0, i1) + 1);
  pts.push_back(world_point(o, f, n, side, k, s0, s0));
  for (std::size_t i = i0 + 1; i <= i1; ++i) {
    const Vec2 p = world_point(o, f, n, side, k, s0, traj[i]);
    if (p != pts.back()) pts.push_back(p);
  }
  return pts;
}

/// The samples [t0, t1] followable at scale k, if any: the longest run of
/// samples of scaled curvature <= kappa_max that holds the lobe's curvature
/// minimum i_min. Its first sample t0 is the first one below kappa_max (the
/// tight start skipped) and t1 the last one before the scaled curvature exceeds
/// kappa_max near the apogee. (For sigma <~ 1 the raw curvature first rises a
/// little before it falls; taking the run around i_min, rather than the very
/// first sample below kappa_max, keeps a short bump at the start out of the
/// path, and makes the window grow monotonically with k.)
std::optional<std::pair<std::size_t, std::size_t>> window(const std::vector<double>& kraw,
                                                          std::size_t i_min, double k,
                                                          double kappa_max) {
  auto followable = [&](std::size_t i) { return kraw[i] / k <= kappa_max; };
  if (kraw.empty() || !(kraw[i_min] / k < kappa_max)) return std::nullopt;
  std::size_t i0 = i_min;
  while (i0 > 0 && followable(i0 - 1)) --i0;
  // t0 is strictly below kappa_max (the first sample "below" it).
  while (i0 < i_min && !(kraw[i0] / k < kappa_max)) ++i0;
  std::size_t i1 = i_min;
  while (i1 + 1 < kraw.size() && followable(i1 + 1)) ++i1;
  if (i1 == i0) return std::nullopt;
  return std::make_pair(i0, i1);
}

struct Trial {
  bool has_window = false;
  std::size_t i0 = 0, i1 = 0;
  double lateral_clearance = -std::numeric_limits<double>::infinity();
  bool ok = false;
};

}  // namespace

std::vector<Vec2> lorenz_to_first_apogee(double sigma) {
  const auto traj = trajectory(sigma);
  std::vector<Vec2> out;
  out.reserve(traj->size());
  for (const State& s : *traj) out.emplace_back(s.x, s.y);
  return out;
}

double sigma_of_alpha(double alpha, double sigma_min, double sigma_max) {
  return sigma_min + (sigma_max - sigma_min) * (1.0 - std::cos(alpha)) / 2.0;
}

Sector sector_of(double alpha, double delta) {
  const double a = wrap_2pi(alpha);
  const double q1 = kPi / 2, q3 = 3 * kPi / 2;
  if (a >= q1 + delta && a <= q3 - delta) return Sector::frontal;
  if ((a >= q1 - delta && a < q1 + delta) || (a > q3 - delta && a <= q3 + delta))
    return Sector::crossing;
  return Sector::same_direction;
}

const char* to_string(Sector s) {
  switch (s) {
    case Sector::frontal:
      return "frontal";
    case Sector::crossing:
      return "crossing";
    case Sector::same_direction:
      return "same_direction";
  }
  return "unknown";
}

double Bypass::length() const {
  double len = 0;
  for (std::size_t i = 1; i < points.size(); ++i) len += (points[i] - points[i - 1]).norm();
  return len;
}

// The discrete curvature of `points`, as Polyline reports it at its vertices:
// the turn between neighbouring segments over their mean length.
double Bypass::max_curvature() const {
  double kmax = 0;
  for (std::size_t i = 1; i + 1 < points.size(); ++i) {
    const Vec2 a = points[i] - points[i - 1], b = points[i + 1] - points[i];
    const double turn = wrap_pi(std::atan2(b.y(), b.x()) - std::atan2(a.y(), a.x()));
    const double mean_len = 0.5 * (a.norm() + b.norm());
    if (mean_len > 0) kmax = std::max(kmax, std::abs(turn) / mean_len);
  }
  return kmax;
}

Bypass plan_bypass(const BypassRequest& r) {
  if (!(r.k_min > 0) || !std::isfinite(r.k_max) || !(r.kappa_max > 0))
    throw std::invalid_argument("plan_bypass: needs 0 < k_min, finite k_max, kappa_max > 0");
  if (!(r.forward.norm() > 0) || !r.forward.allFinite())
    throw std::invalid_argument("plan_bypass: forward must be a non-zero vector");
  const auto traj_ptr = trajectory(r.sigma);
  const std::vector<State>& traj = *traj_ptr;
  std::vector<double> kraw(traj.size());
  for (std::size_t i = 0; i < traj.size(); ++i) kraw[i] = raw_curvature(traj[i], r.sigma);
  const auto i_min =
      static_cast<std::size_t>(std::min_element(kraw.begin(), kraw.end()) - kraw.begin());

  const int side = r.side >= 0 ? +1 : -1;
  const Vec2 f = r.forward.normalized();
  const Vec2 n = left_of(f);
  const Vec2 toward = static_cast<double>(side) * n;  // the side's outward normal
  auto trial = [&](double k) {
    Trial t;
    const auto w = window(kraw, i_min, k, r.kappa_max);
    if (!w) return t;
    t.has_window = true;
    t.i0 = w->first;
    t.i1 = w->second;
    const Vec2 apogee = world_point(r.origin, f, n, side, k, traj[t.i0], traj[t.i1]);
    double lat = toward.dot(apogee - r.corridor_point);
    for (const Vec2& off : r.subgroup_offsets)
      lat = std::min(lat, toward.dot(apogee + off - r.corridor_point));
    t.lateral_clearance = lat - r.corridor_half_width;
    t.ok = t.lateral_clearance >= r.clearance;
    return t;
  };

  // The clearance grows with k (the window widens and the lobe scales), so
  // search monotonically: geometric steps from k_min, then bisection.
  const double k_min = r.k_min, k_max = std::max(r.k_max, r.k_min);
  double k = k_min;
  Trial best = trial(k_min);
  if (!best.ok) {
    double lo = k_min, hi = k_min;
    Trial at_hi = best;
    while (!at_hi.ok && hi < k_max) {
      lo = hi;
      hi = std::min(hi * 1.25, k_max);
      at_hi = trial(hi);
    }
    if (at_hi.ok) {
      for (int it = 0; it < 100 && hi - lo > 1e-12 * hi; ++it) {
        const double mid = 0.5 * (lo + hi);
        const Trial t = trial(mid);
        if (t.ok) {
          hi = mid;
          at_hi = t;
        } else {
          lo = mid;
        }
      }
    }
    k = hi;
    best = at_hi;
  }

  Bypass b;
  b.k = k;
  b.feasible = best.ok;
  b.lateral_clearance = best.lateral_clearance;
  if (!best.has_window) {
    // Not followable even at k_max: no path (points holds only the origin).
    b.points = {r.origin};
    b.apogee = r.origin;
    return b;
  }
  b.i_start = best.i0;
  b.i_end = best.i1;
  b.points = build_points(traj, r.origin, f, side, k, best.i0, best.i1);
  b.apogee = b.points.back();
  return b;
}

Bypass rebuild_bypass(const Vec2& origin, const Vec2& forward, int side, double sigma, double k,
                      std::size_t i_start, std::size_t i_end) {
  const auto traj = trajectory(sigma);
  Bypass b;
  b.k = k;
  b.i_start = i_start;
  b.i_end = i_end;
  // The sender planned it: feasibility and clearance are not re-derived here
  // (lateral_clearance stays 0); the points are bit-identical to the plan's.
  b.feasible = true;
  const int s = side >= 0 ? +1 : -1;
  b.points = build_points(*traj, origin, forward.normalized(), s, k, i_start, i_end);
  if (!b.points.empty()) b.apogee = b.points.back();
  return b;
}

}  // namespace shoal
