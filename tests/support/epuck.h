#pragma once
// The e-puck's measures, the robot every scenario drives unless its robot:
// block says otherwise (core/control/drive.h DriveLimits holds the same
// defaults): tests that work out a clearance by hand start from these.
namespace shoal::test {

inline constexpr double kBodyRadius = 0.037;  ///< m
inline constexpr double kHalfAxle = 0.0265;   ///< b (m): the wheel base is 2b

}  // namespace shoal::test
