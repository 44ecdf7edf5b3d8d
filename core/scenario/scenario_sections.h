#pragma once
// The scenario's parameter sections (robot, control, sensing, energy, method):
// each read into its struct, with what later checks may rely on recorded in
// Validity (internal to core/scenario).
#include "scenario/scenario.h"
#include "scenario/yaml_checks.h"

namespace shoal::scenario_yaml {

/// Which of the values that combined checks use were valid, so that a check
/// runs only on valid inputs and one mistake is reported once.
struct Validity {
  bool geometry = true;  ///< body_radius, d_avoid, sbc.d, r_proximity all valid
  bool v_max = true;
};

void read_robot(Checker& c, const Value& v, DriveLimits* d, Validity* ok);
void read_control(Checker& c, const Value& v, SbcGains* sbc, FrenetGains* fr, Validity* ok);
void read_sensing(Checker& c, const Value& v, AvoidanceParams* a, Validity* ok);
void read_energy(Checker& c, const Value& v, EnergyParams* e);
/// `d`: the robot model, whose v_max bounds arrive_speed.
void read_method(Checker& c, const Value& v, const DriveLimits& d, MethodParams* p, Validity* ok);

}  // namespace shoal::scenario_yaml
