#pragma once
// When the simulator declares the coordinator lost (docs/faults.md "Kills",
// docs/method.md "What stays from two troops"). Leaders wait, in lockstep, for the coordinator's
// answer to the samples of k - 1; once RunStatus(k) says it is lost they decide with their own
// fallback. Two silences make it lost, each of half the robots' loss timeout, so that it is lost
// before any robot that waits on it:
// - an unanswered stamp: counted from when that stamp became answerable (the
//   tick after it went out), or from its last answer if that came later;
// - nothing at all: a coordinator with every stamp answered still sends its
//   last answer again while it waits (run::kCoordinatorBeaconSeconds). Killed just
//   after its answer, some leader may still lack an Arbitration of it, which
//   its dead writer can no longer repair: that leader waited for good, and the
//   simulator, its stamp answered, declared every waiting robot lost instead.
#include <chrono>
#include <optional>

#include "model/robot_state.h"

namespace shoal {

struct CoordinatorSilence {
  using Time = std::chrono::steady_clock::time_point;
  Tick tick = 0;                      ///< the tick the run is at
  std::optional<Tick> answered;       ///< the newest stamp it answered
  Time answered_at;                   ///< when that answer came (the run's start before any)
  Time heard_at;                      ///< its newest sample of any kind, a repeat included
  std::optional<Time> answerable_at;  ///< when the oldest unanswered stamp became answerable
  double limit_s = 0;                 ///< half the robots' loss timeout
};

/// Whether the coordinator is lost at `now`.
bool coordinator_silent(const CoordinatorSilence& c, CoordinatorSilence::Time now);

}  // namespace shoal
