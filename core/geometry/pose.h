#pragma once
#include <Eigen/Core>
#include <cmath>

namespace shoal {

using Vec2 = Eigen::Vector2d;

/// The z component of a x b: > 0 when b lies to the left of a.
inline double cross(const Vec2& a, const Vec2& b) {
  return a.x() * b.y() - a.y() * b.x();
}

/// Planar pose: position (m) and heading theta (rad, from the world x axis).
struct Pose2 {
  double x = 0, y = 0, theta = 0;
  Vec2 position() const { return {x, y}; }
  Vec2 heading() const { return {std::cos(theta), std::sin(theta)}; }
  bool operator==(const Pose2&) const = default;
};

/// Unicycle velocity: forward speed v (m/s) and turn rate w (rad/s).
struct Twist {
  double v = 0, w = 0;
  bool operator==(const Twist&) const = default;
};

/// Rotation of a vector by angle a (rad).
inline Vec2 rotate(const Vec2& p, double a) {
  const double c = std::cos(a), s = std::sin(a);
  return {c * p.x() - s * p.y(), s * p.x() + c * p.y()};
}

}  // namespace shoal
