#pragma once
#include <fastdds/rtps/common/GuidPrefix_t.hpp>

#include <map>

#include "scenario/scenario.h"

namespace shoal {

/// Who may command a robot: the participant that announced it in Ready.
/// Permissions cannot say it: every agent writes WheelCommand in the one
/// actuation partition, so robot 3's own valid identity can write a command
/// keyed robot 5, and without security anyone can. The simulator binds each
/// robot to the GUID prefix of the participant whose Ready named it (with
/// DDS-Security on, an authenticated one), and takes commands for that robot
/// from no other.
class CommandBinding {
 public:
  using Participant = eprosima::fastrtps::rtps::GuidPrefix_t;

  /// Binds `robot` to `from`. The first Ready wins: a second participant
  /// claiming a bound robot is refused (false), as a run has one agent per robot.
  bool bind(RobotId robot, const Participant& from);
  /// Whether `from` may command `robot`: it is the participant bound to it.
  /// A robot nobody announced is nobody's to command.
  bool allows(RobotId robot, const Participant& from) const;

 private:
  std::map<RobotId, Participant> owner_;
};

}  // namespace shoal
