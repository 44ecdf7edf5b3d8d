#pragma once
#include "control/drive.h"

namespace shoal {

struct EnergyParams {
  double p_idle = 0.1;  ///< W
  double k_m = 5.0;     ///< W per m/s of wheel speed
  double e0 = 18000.0;  ///< J, one robot's battery
};

/// P = p_idle + k_m (|v_L| + |v_R|) (W).
double power(const Twist& u, double half_axle, const EnergyParams& p);

}  // namespace shoal
