#pragma once
// The states the tests of TroopBrain's parts start from: a troop of the
// head-on scenario on its start poses.
#include <string>
#include <vector>

#include "formation/formation.h"
#include "model/robot_state.h"
#include "scenario/scenario_loader.h"
#include "shipped_scenario.h"

namespace shoal::test {

/// The paper's head-on scenario, whose troop 1 the brain-part tests drive.
inline Scenario head_on() {
  return shipped_scenario("paper-head-on");
}

/// Troop t's robots on their start poses.
inline std::vector<RobotState> at_start(const Scenario& s, const TroopSpec& t) {
  std::vector<RobotState> troop;
  for (std::size_t i = 0; i < t.robots.size(); ++i) {
    RobotState st;
    st.id = t.robots[i];
    st.troop = t.id;
    st.pose = start_pose(s, t, i);
    troop.push_back(st);
  }
  return troop;
}

}  // namespace shoal::test
