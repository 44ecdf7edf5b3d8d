#pragma once
#include <cstdint>
#include <string>
#include <vector>

/// The participant names Shoal's processes announce in discovery, so that a
/// monitoring tool (Fast DDS Monitor, a plain DDS program) shows which
/// process of a run each participant is: "shoal-sim", "shoal-coordinator",
/// "shoal-agent robot 4", "shoal-agent robots 4-6", "shoal-agent troop 2";
/// the bench programs' as "shoal-bench-bare sim", "shoal-bench-bare agent robot 4".
namespace shoal {

/// "robot 4"; several: "robots 4-6" when their ids are consecutive, else
/// "robots 1,3,5".
std::string robots_label(std::vector<std::uint32_t> robots);

/// "shoal-agent " + robots_label(robots).
std::string agent_participant_name(const std::vector<std::uint32_t>& robots);

/// "shoal-agent troop 2": one process hosting every robot of troop 2.
std::string troop_participant_name(std::uint32_t troop);

}  // namespace shoal
