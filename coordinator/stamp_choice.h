#pragma once
// Which tick's GroupInfo the coordinator arbitrates next (no DDS: unit-tested).
//
// Its contract (README "One tick", docs/method.md): it answers a stamp only
// with every live troop's GroupInfo of that stamp, all stamped alike, never a
// mix of ticks. Lockstep leaders wait for each answer, so every stamp comes
// complete in turn. Realtime leaders do not wait and skip ticks when loaded:
// a stamp that lacks one troop's sample may never be completed, and waiting
// on it the coordinator answered nothing more and was declared lost.
#include <functional>
#include <map>
#include <optional>
#include <set>
#include <vector>

#include "model/robot_state.h"

namespace shoal {

struct StampChoiceInput {
  /// The troops whose GroupInfo it holds, by stamp (those >= next only).
  std::map<Tick, std::set<TroopId>> heard;
  Tick next = 0;         ///< the stamp it would answer next, in order
  Tick status_tick = 0;  ///< the newest RunStatus: who is lost is known up to it
  bool realtime = false;
  /// The troops whose sample a stamp needs (lost ones left out).
  std::function<std::vector<TroopId>(Tick)> live;
};

/// `next` when its samples are complete. In realtime, else the newest later
/// stamp whose samples are complete (the ones between can no longer matter:
/// the leaders have gone on); also when nothing of `next` came at all.
/// Lockstep never skips. nullopt: wait.
std::optional<Tick> stamp_to_arbitrate(const StampChoiceInput& in);

}  // namespace shoal
