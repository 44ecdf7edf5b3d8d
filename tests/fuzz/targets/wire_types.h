#pragma once
// The fuzz_wire framing, shared with the corpus generator: the first byte
// chooses the wire type (kind % kWireKinds) and whether the receiver knows the
// run's scenario (below 128) or checks without one; the rest is one sample's
// serialized payload as DDS hands it to the type support (encapsulation first).
#include <cstdint>

namespace shoal::fuzz {

enum class WireKind : std::uint8_t {
  robot_state,
  wheel_command,
  local_info,
  group_info,
  arbitration,
  coordinator_tick,
  scenario_text,
  agent_report,
  run_status,
  ready,
};
inline constexpr unsigned kWireKinds = 10;
inline constexpr std::uint8_t kNoScenario = 128;

/// The scenario the receiver checks against: four troops, so that every
/// message (an Arbitration needs three) can be valid.
inline constexpr const char* kWireScenario = "scenarios/four-way.yaml";

}  // namespace shoal::fuzz
