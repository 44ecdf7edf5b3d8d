#pragma once
#include <atomic>
#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "wakeup.h"

namespace shoal {

/// The processes of a run, as `shoal run` launched them, so that each can
/// tell when it is wired to all of them: every agent process hosts robots of
/// one troop. Zero agents: unknown (a process started by hand), and only the
/// simulator's endpoints are waited for.
struct Peers {
  std::size_t agents = 0;       ///< agent processes in the run
  std::size_t troop_hosts = 0;  ///< agent processes hosting this agent's troop
  bool coordinator = false;     ///< a shoal-coordinator takes part
};

/// One endpoint's expectation: its name, for the message, and whether it holds.
struct MatchCheck {
  std::string what;
  std::function<bool()> holds;
};

/// The check that `endpoint` (a Reader or Writer of participant.h) is matched
/// with at least n remote endpoints, named "what (n)".
template <class Endpoint>
MatchCheck at_least(std::string what, const Endpoint* endpoint, std::size_t n) {
  return MatchCheck{std::move(what) + " (" + std::to_string(n) + ")",
                    [endpoint, n] { return endpoint->matched() >= static_cast<int>(n); }};
}

/// Waits, waking on `wake` and every 100 ms, until every check holds, the
/// deadline passes or `stop` is set. Returns the checks that still fail.
///
/// Why: a reliable reader drops samples from a writer it has not matched, and
/// volatile samples written before a match are never resent; with a hundred
/// processes discovering each other that takes tens of seconds after the
/// Scenario came. A process says Ready only once wired, so that the lockstep
/// loss timeout measures a robot's silence, not discovery.
std::vector<std::string> wait_matched(const std::vector<MatchCheck>& checks, Wakeup& wake,
                                      double timeout_s, const std::atomic<bool>& stop);

}  // namespace shoal
