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
/// The agents of a secure run start at once, like an unsecured run's: an
/// agent whose DDS-Security handshake with a peer dies joins again with a new
/// participant (comm/handshake_watch.h, docs/security.md).
std::string secure_plan(RunPlan& plan, const Scenario& s, const RunOptions& o,
                        const std::string& run_dir);

}  // namespace shoal
