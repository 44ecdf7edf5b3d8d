#pragma once
// The RobotState the simulator publishes, every field set as Shoal fills it
// (comm/convert.cpp to_msg), so that a benchmark's payload is the real one:
// shared by the bare loop and the ping-pong baseline.
#include <cstdint>

#include "shoal.h"

namespace bare {

shoal::msg::Pose2 pose(double x, double y, double theta);
shoal::msg::Twist twist(double v, double w);
shoal::msg::RobotState make_state(std::uint32_t robot, std::uint32_t troop, std::uint64_t tick);

}  // namespace bare
