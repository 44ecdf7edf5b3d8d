#include "method/bypass_lane.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "geometry/angle.h"
#include "method/lobe_yield.h"

namespace shoal {
namespace {

constexpr double kTurnStep = 0.1;         // rad between the points of the turn
constexpr double kCurvatureStep = 0.001;  // m between the curvatures looked at
constexpr double kTimeStep = 0.01;        // m: the pieces a drive time is summed over

}  // namespace

double lobe_speed_ceiling(const Polyline& path, double s, const DriveLimits& d) {
  double kappa = 0;
  const double to = std::min(path.length(), s + kLobeCurveLookahead);
  for (double at = std::max(0.0, s); at <= to; at += kCurvatureStep)
    kappa = std::max(kappa, std::abs(path.curvature(at)));
  return speed_ceiling(kappa, d);
}

double lobe_drive_time(const Polyline& path, double cruise, const DriveLimits& d) {
  double t = 0;
  for (double at = 0; at < path.length(); at += kTimeStep) {
    const double ds = std::min(kTimeStep, path.length() - at);
    // At the speed its followers always keep up with: it may be no faster.
    const double sure = std::min(kLobeSpeedShare * d.v_max, lobe_speed_ceiling(path, at, d));
    t += ds / std::max(1e-6, std::min(cruise, sure));
  }
  return t;
}

double lane_length(const Vec2& spot, const Vec2& forward, const Vec2& target) {
  const double to_target = forward.dot(target - spot) - kLaneShortOfTarget;
  return std::clamp(to_target, 0.0, kMaxLane);
}

double bypass_speed(double cruise, const Vec2& p_velocity, const Vec2& forward,
                    const DriveLimits& d) {
  if (p_velocity.dot(forward) > 0) return cruise;
  return d.v_max;
}

double lane_speed(double cruise, const Vec2& p_velocity, const Vec2& forward) {
  const double along = p_velocity.dot(forward);
  if (along <= 0) return cruise;
  return std::min(cruise, kLanePassShare * along);
}

Polyline bypass_way(const Bypass& b, const Vec2& spot, const Vec2& forward, double lane) {
  Polyline lobe = lobe_way(b, spot);
  std::vector<Vec2> q = lobe.points();
  if (q.size() < 2 || !(lane > 0)) return lobe;
  const Vec2 end = q.back();
  const Vec2 last = end - q[q.size() - 2];
  double heading = std::atan2(last.y(), last.x());
  const double target = std::atan2(forward.y(), forward.x());
  const double turn = wrap_pi(target - heading);
  // The turn, a circular arc from the lobe's last direction onto f.
  const int steps = std::max(1, static_cast<int>(std::ceil(std::abs(turn) / kTurnStep)));
  const double dphi = turn / steps;
  Vec2 p = end;
  for (int i = 0; i < steps; ++i) {
    const double chord = 2 * kLaneTurnRadius * std::sin(std::abs(dphi) / 2);
    const double mid = heading + dphi / 2;
    p += chord * Vec2(std::cos(mid), std::sin(mid));
    heading += dphi;
    q.push_back(p);
  }
  // Straight on along f to `lane` m past the spot.
  const double left = lane - forward.dot(p - spot);
  if (left > 1e-3) q.push_back(p + left * forward);
  return Polyline(std::move(q));
}

}  // namespace shoal
