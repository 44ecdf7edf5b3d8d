#pragma once
// One run spread across hosts on a lossy LAN: the simulator (and the
// coordinator) on host "sim", each troop's agents on a host of their own, every
// host dropping the share of the UDP datagrams it receives that it is told to.
// Shared by the netns system tests and the fault matrix (bench/faults.sh,
// through shoal-test-lossy-run), so that both measure the same thing.
#include <map>
#include <nlohmann/json.hpp>
#include <string>

namespace shoal::test {

struct LossyRunOptions {
  std::string scenario_file;  ///< copied into out_dir, as `shoal run` does
  std::string out_dir;        ///< the run folder (made when missing)
  int domain = 0;             ///< also names the namespaces and the LAN's subnet
  std::string mode = "lockstep";
  double rate = 20;
  int udp_loss_percent = 0;  ///< inbound on every host: each datagram between hosts
  double loss_timeout_s = 30;
  std::string profile;  ///< empty: deploy/profiles/udp-lossy.xml
  /// When > 0, the run folder's scenario ends there (its `time_limit:`
  /// replaced): lockstep under loss runs a few ticks a second.
  double time_limit_s = 0;
};

struct LossyRunResult {
  std::string dir;
  std::map<std::string, int> exit_codes;  ///< per process label
  std::string error;                      ///< empty, or why the run did not happen or end
  long udp_dropped = 0;                   ///< datagrams the loss rules dropped, on all hosts
  nlohmann::json report;  ///< with the launcher's priority figures added, as `shoal run` does
};

/// Makes the LAN, runs, removes the LAN (and every process in it) again.
LossyRunResult run_on_lossy_lan(const LossyRunOptions& options);

/// `file` as a scenario whose time_limit is `seconds`, written to `out`.
void write_time_limited(const std::string& file, double seconds, const std::string& out);

}  // namespace shoal::test
