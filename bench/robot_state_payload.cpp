// make_state (robot_state_payload.h).
#include "robot_state_payload.h"

#include <array>

namespace bare {

namespace msg = shoal::msg;

msg::Pose2 pose(double x, double y, double theta) {
  msg::Pose2 p;
  p.x(x);
  p.y(y);
  p.theta(theta);
  return p;
}

msg::Twist twist(double v, double w) {
  msg::Twist t;
  t.v(v);
  t.w(w);
  return t;
}

msg::RobotState make_state(std::uint32_t robot, std::uint32_t troop, std::uint64_t tick) {
  msg::RobotState s;
  s.robot_id(robot);
  s.troop_id(troop);
  s.tick(tick);
  s.pose(pose(0.001 * static_cast<double>(tick % 1000), 0.25 * robot, 0.1));
  s.applied(twist(0.08, 0.01));
  s.energy(1.5);
  std::array<double, 8> rays{};
  rays.fill(0.1);
  s.rays(rays);
  s.arrived(false);
  s.lost(false);
  return s;
}

}  // namespace bare
