#include "control/energy.h"

#include <cmath>

namespace shoal {

double power(const Twist& u, double half_axle, const EnergyParams& p) {
  const WheelSpeeds s = to_wheels(u, half_axle);
  return p.p_idle + p.k_m * (std::abs(s.left) + std::abs(s.right));
}

}  // namespace shoal
