#pragma once
#include <atomic>
#include <memory>
#include <optional>

#include "participant.h"
#include "run_protocol.h"

namespace shoal {

/// Waits for the simulator's Scenario on `in` (an agent's or the coordinator's
/// start): the first valid sample, or nothing once `stop` is set. Invalid
/// samples are logged and ignored; none within `wait_s` seconds throws, naming
/// the domain.
std::optional<run::ReceivedScenario> wait_for_scenario(Reader<msg::ScenarioText>& in, Wakeup& wake,
                                                       double wait_s, int domain,
                                                       const std::atomic<bool>& stop);

}  // namespace shoal
