#pragma once
#include <vector>

#include "geometry/polyline.h"
#include "geometry/pose.h"

namespace shoal {

/// The Lorenz system (docs/method.md "Lorenz bypass"): x' = sigma (y - x),
/// y' = x (r - z) - y, z' = x y - b z, r = 28, b = 8/3, from (0.2, 0.2, 0),
/// integrated with RK4 at dt = 1e-3 until the first apogee: the first local
/// maximum of sqrt(x^2 + y^2) once it exceeds 1. Only (x, y) are returned,
/// one sample per RK4 step, from t = 0 to the apogee inclusive.
std::vector<Vec2> lorenz_to_first_apogee(double sigma);

/// sigma(alpha) = sigma_min + (sigma_max - sigma_min) (1 - cos alpha) / 2.
double sigma_of_alpha(double alpha, double sigma_min = 1.0, double sigma_max = 30.0);

/// Meeting-angle sectors (docs/method.md "Lorenz bypass"), half-open, alpha in [0, 2 pi):
/// frontal [pi/2 + d, 3pi/2 - d]; crossing [pi/2 - d, pi/2 + d) and
/// (3pi/2 - d, 3pi/2 + d]; same direction otherwise.
enum class Sector { frontal, crossing, same_direction };
Sector sector_of(double alpha, double delta = 0.39269908169872414);
const char* to_string(Sector s);

/// What one sub-leader's bypass must achieve.
struct BypassRequest {
  Vec2 origin = Vec2::Zero();    ///< the sub-leader's position o (m)
  Vec2 forward = Vec2::UnitX();  ///< f: unit, along P's velocity line, the way N heads
  int side = +1;  ///< +1: left of the corridor's centre line (n = f turned +90 deg); -1 right
  double sigma = 30;
  Vec2 corridor_point = Vec2::Zero();  ///< any point on P's velocity line (the centre line)
  double corridor_half_width = 0;      ///< w_P (m)
  double clearance = 0.124;            ///< m, beyond w_P
  /// Where the subgroup's other robots stand relative to the sub-leader at the
  /// apogee (world frame, m); the whole subgroup must clear the corridor.
  std::vector<Vec2> subgroup_offsets;
  double kappa_max = 0.8 / 0.0265;  ///< 1/m: the followable curvature (0.8 / b)
  double k_min = 0.004;             ///< m per Lorenz unit
  double k_max = 0.05;              ///< m per Lorenz unit: give up beyond
};

/// One sub-leader's bypass: p(t) = o + k [(y(t) - y(t0)) f + side (x(t) - x(t0)) n]
/// for t0 <= t <= t1, where t0 is the first sample whose scaled curvature is
/// below kappa_max and t1 the last sample before the scaled curvature exceeds
/// it again near the apogee; the point at t1 is treated as the apogee.
struct Bypass {
  double k = 0;                        ///< chosen scale (m per Lorenz unit)
  std::size_t i_start = 0, i_end = 0;  ///< sample indices t0, t1 in lorenz_to_first_apogee(sigma)
  Vec2 apogee = Vec2::Zero();          ///< world point at t1
  double lateral_clearance = 0;  ///< smallest distance of the subgroup at the apogee beyond w_P (m)
  bool feasible = false;         ///< the clearance is met with k <= k_max
  std::vector<Vec2> points;      ///< world points t0..t1, distinct consecutive points
  Polyline path() const { return Polyline(points); }
  double length() const;         ///< arc length of points (m)
  double max_curvature() const;  ///< largest |kappa| along points (1/m)
};

/// Chooses the smallest k >= k_min that puts the whole subgroup at the apogee at
/// least w_P + clearance from the corridor's centre line (solving k, t0 and t1
/// together), and builds the path. Deterministic: the same request gives the
/// same bits, so every robot can rebuild a sub-leader's path from its parameters.
Bypass plan_bypass(const BypassRequest& r);

/// Rebuilds the path for known (sigma, k, t0, t1) without solving, for a robot
/// that received those parameters in LocalInfo.
Bypass rebuild_bypass(const Vec2& origin, const Vec2& forward, int side, double sigma, double k,
                      std::size_t i_start, std::size_t i_end);

}  // namespace shoal
