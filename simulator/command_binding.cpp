#include "command_binding.h"

namespace shoal {

bool CommandBinding::bind(RobotId robot, const Participant& from) {
  const auto [it, added] = owner_.emplace(robot, from);
  return added || it->second == from;
}

bool CommandBinding::allows(RobotId robot, const Participant& from) const {
  const auto it = owner_.find(robot);
  return it != owner_.end() && it->second == from;
}

}  // namespace shoal
