#include "control/flocking.h"

#include <cmath>

#include "geometry/angle.h"

namespace shoal {

Twist flock_law(const Pose2& subleader, const Twist& subleader_u, const Pose2& follower, double l_d,
                double psi_d, double theta_f, const SbcGains& g) {
  const Vec2 rel = control_point(follower, g.d) - subleader.position();
  const double l = rel.norm();
  const double phi = std::atan2(rel.y(), rel.x());
  const double psi = wrap_pi(phi - theta_f);
  const double gamma = phi - follower.theta;
  const double A = g.a1 * (l_d - l) + subleader_u.v * std::cos(phi - subleader.theta);
  const double B =
      g.a2 * l * wrap_pi(psi_d - psi) - subleader_u.v * std::sin(phi - subleader.theta);
  return {A * std::cos(gamma) - B * std::sin(gamma),
          (A * std::sin(gamma) + B * std::cos(gamma)) / g.d};
}

Twist flock_command(const Pose2& subleader, const Twist& subleader_u, const Pose2& follower,
                    double l_d, double psi_d, double theta_f, const SbcGains& g,
                    const DriveLimits& lim) {
  const Vec2 demanded =
      subleader.position() + l_d * Vec2(std::cos(theta_f + psi_d), std::sin(theta_f + psi_d));
  return no_reverse(flock_law(subleader, subleader_u, follower, l_d, psi_d, theta_f, g), follower,
                    demanded, g, lim);
}

Slot flock_slot_now(const Pose2& subleader, const Pose2& follower, double theta_f, double d) {
  const Vec2 rel = control_point(follower, d) - subleader.position();
  return {rel.norm(), wrap_pi(std::atan2(rel.y(), rel.x()) - theta_f)};
}

}  // namespace shoal
