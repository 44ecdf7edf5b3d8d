#pragma once
#include <string>

#include "run_command.h"

/// `shoal run --secure [DIR]`: every process of the run with its own identity
/// of a keystore (docs/security.md).
namespace shoal {

/// The keystore the run uses: DIR, or (--secure alone) one made now in
/// `run_dir`/keys for exactly this run's processes. Adds `--secure KEYSTORE`
/// to every process of `plan` and `--identity NAME` to its agents. Returns
/// empty, or what is wrong (a keystore lacking one of the run's identities, a
/// Discovery Server, which Shoal does not secure, or openssl failing).
/// How long apart `shoal run --secure` starts the agents. Fast DDS 2.9.1
/// (Debian's) loses endpoint matches when secure participants start
/// together: with the 7 agents of paper-head-on started at once, or 1 s
/// apart, on a loaded 2-core machine, some agents' endpoints made after the
/// Scenario came never matched the simulator's (no error logged) and the run
/// could not start; 4 s apart, every run started. Unsecured runs start at once.
inline constexpr double kSecureStartGapSeconds = 3.0;

std::string secure_plan(RunPlan& plan, const Scenario& s, const RunOptions& o,
                        const std::string& run_dir);

}  // namespace shoal
