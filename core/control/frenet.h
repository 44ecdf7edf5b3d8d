#pragma once
#include "control/drive.h"
#include "geometry/polyline.h"

namespace shoal {

struct FrenetGains {
  double k1 = 1.0, k2 = 2.0, gamma = 1.0;
  double theta_a = 0.7853981633974483;  ///< approach angle (rad), (0, pi/2]
  double k_delta = 20.0;                ///< 1/m
};

/// Errors of a pose against the virtual target at arc length s.
struct FrenetErrors {
  double s1 = 0, y1 = 0;   ///< along and across the path (m), path frame
  double theta_tilde = 0;  ///< heading error (rad)
};

/// Path following in the Frenet frame (docs/method.md "Path following"): a virtual target
/// moves along the path; step() returns the unicycle command for speed v and
/// advances the target by s_dot * dt. Saturation is the caller's.
class PathFollower {
 public:
  explicit PathFollower(Polyline path, FrenetGains g = {});
  Twist step(const Pose2& pose, double v, double dt);
  FrenetErrors errors(const Pose2& pose) const;
  double s() const { return s_; }
  void reset(double s) { s_ = s; }
  double remaining() const { return path_.length() - s_; }
  const Polyline& path() const { return path_; }

 private:
  Polyline path_;
  FrenetGains g_;
  double s_ = 0;
};

}  // namespace shoal
