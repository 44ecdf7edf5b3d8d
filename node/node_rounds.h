#pragma once
// The loop an agent and the coordinator run once they have said Ready: take
// what came in, step what they can, wait for more data, and give up on the
// simulator when the run stops moving. What a round does is theirs; when to
// stop is the same for both.
#include <atomic>
#include <functional>
#include <optional>
#include <string_view>

#include "convert.h"
#include "run_protocol.h"
#include "wakeup.h"

namespace shoal {

/// What one round of a node did.
struct Round {
  bool progressed = false;  ///< it stepped: the run is moving
  std::optional<int> exit;  ///< the run is over for this node: its exit code
};

/// How long a node waits for the run to move before it calls the simulator
/// gone: its --idle-timeout, plus its --scenario-wait before its first step
/// (the simulator may still be waiting for slower processes to start).
/// `silence` is how its log names what did not come ("no progress").
struct IdleLimit {
  double idle_timeout_s = 30;
  double scenario_wait_s = 60;
  std::string_view silence = "no progress";
};

/// Rounds, each followed by a wait of at most 100 ms for data, until `stop`
/// (0), a round's exit, or no progress within the limit (1).
int run_rounds(Wakeup& wake, const std::atomic<bool>& stop, const IdleLimit& limit,
               const std::function<Round()>& round);

/// True once `phase` says the run is over (finished or failed), which it logs
/// with the number of samples this node rejected.
bool run_over(run::Phase phase, const RejectCounter& rejects);

/// The stop a node's StopOnSignal calls: the flag its loops test, and a ring
/// to wake the one waiting.
inline void request_stop(std::atomic<bool>& stop, Wakeup& wake) {
  stop = true;
  wake.ring();
}

}  // namespace shoal
