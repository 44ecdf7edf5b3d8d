#include "control/frenet.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "geometry/angle.h"

namespace shoal {

PathFollower::PathFollower(Polyline path, FrenetGains g) : path_(std::move(path)), g_(g) {}

FrenetErrors PathFollower::errors(const Pose2& pose) const {
  const double theta_c = path_.heading(s_);
  const Vec2 e = pose.position() - path_.point(s_);
  const double c = std::cos(theta_c), sn = std::sin(theta_c);
  FrenetErrors out;
  out.s1 = c * e.x() + sn * e.y();   // R(theta_c)^T e, first row
  out.y1 = -sn * e.x() + c * e.y();  // second row: positive left of the path
  out.theta_tilde = wrap_pi(pose.theta - theta_c);
  return out;
}

Twist PathFollower::step(const Pose2& pose, double v, double dt) {
  // The Frenet law (docs/method.md "Path following"), evaluated at the current s_; the target
  // then advances by s_dot dt, clamped to the path.
  const FrenetErrors e = errors(pose);
  const double kappa = path_.curvature(s_);
  const double tt = e.theta_tilde;
  const double s_dot = std::max(0.0, v * std::cos(tt) + g_.k1 * e.s1);
  const double th = std::tanh(g_.k_delta * e.y1);
  const double delta = -g_.theta_a * th;
  const double y1_dot = -kappa * s_dot * e.s1 + v * std::sin(tt);
  const double delta_dot = -g_.theta_a * g_.k_delta * (1.0 - th * th) * y1_dot;
  const double diff = tt - delta;
  const double frac =
      std::abs(diff) < 1e-6 ? std::cos(tt) : (std::sin(tt) - std::sin(delta)) / diff;
  const double w = delta_dot - g_.gamma * e.y1 * v * frac - g_.k2 * diff + kappa * s_dot;
  s_ = std::clamp(s_ + s_dot * dt, 0.0, path_.length());
  return {v, w};
}

}  // namespace shoal
