#pragma once
#include <atomic>
#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "scenario/scenario.h"
#include "wakeup.h"

namespace shoal {

/// The processes of a run, as `shoal run` launched them, so that each can
/// tell when it is wired to all of them: every agent process hosts robots of
/// one troop. Zero agents: unknown (a process started by hand), and only the
/// simulator's endpoints are waited for.
struct Peers {
  std::size_t agents = 0;          ///< agent processes in the run
  std::size_t troop_hosts = 0;     ///< agent processes hosting this agent's troop
  std::size_t global_writers = 0;  ///< agent processes with GroupInfo writers from the start
  bool coordinator = false;        ///< a shoal-coordinator takes part
};

/// Robots at the head of each troop whose processes make their GroupInfo and
/// Arbitration writers before Ready: the leader (the first robot not lost) and
/// the robot that succeeds it. Only leaders write there, and every writer is
/// matched by every agent process: with a writer in each of a hundred
/// processes, start-up went into that all-to-all matching. A later successor
/// makes its writers when it first leads; they are TRANSIENT_LOCAL, so its
/// first samples reach the readers once they match.
inline constexpr std::size_t kStandingLeaders = 2;

/// Whether a process hosting `robots` makes its global writers before Ready.
bool writes_global_from_start(const Scenario& s, const std::vector<RobotId>& robots);
/// How many of the processes hosting `groups` (one robot list each) do.
std::size_t global_writers_from_start(const Scenario& s,
                                      const std::vector<std::vector<RobotId>>& groups);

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
/// deadline passes, `stop` is set or `give_up` (when given) holds. Returns the
/// checks that still fail.
///
/// Why: a reliable reader drops samples from a writer it has not matched, and
/// volatile samples written before a match are never resent; with a hundred
/// processes discovering each other that takes tens of seconds after the
/// Scenario came. A process says Ready only once wired, so that the lockstep
/// loss timeout measures a robot's silence, not discovery.
std::vector<std::string> wait_matched(const std::vector<MatchCheck>& checks, Wakeup& wake,
                                      double timeout_s, const std::atomic<bool>& stop,
                                      const std::function<bool()>& give_up = {});

}  // namespace shoal
