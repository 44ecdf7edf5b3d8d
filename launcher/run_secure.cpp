#include "run_secure.h"

#include <filesystem>

#include "keys_command.h"
#include "keys_openssl.h"
#include "keys_plan.h"
#include "keystore.h"
#include "participant.h"

namespace fs = std::filesystem;

namespace shoal {

std::string secure_plan(RunPlan& plan, const Scenario& s, const RunOptions& o,
                        const std::string& run_dir) {
  // fast-discovery-server takes no identity here: its clients would be
  // refused by it, or it would be the one unauthenticated party.
  if (plan.discovery_server)
    return "--secure runs with simple discovery only; expected --discovery simple (auto picks a "
           "Discovery Server from " +
           std::to_string(kServerFromProcesses) + " agent processes on)";
  std::string keystore = o.secure;
  if (keystore.empty()) {
    keystore = run_dir + "/keys";
    keys::Layout layout;
    layout.robots_per_agent = o.robots_per_agent;
    layout.agent_per_troop = o.agent_per_troop;
    layout.only_run = true;
    layout.statistics = o.statistics;
    try {
      make_keystore(s, layout, keystore, nullptr);
    } catch (const keys::KeysError& e) {
      return std::string("--secure: cannot make the run's keystore: ") + e.what();
    }
  } else if (!fs::is_regular_file(fs::path(keystore) / keystore::kIdentityCa)) {
    return "--secure " + keystore +
           ": not a keystore (no identity_ca.pem); expected a folder made by `shoal keys` (to "
           "make one in the run folder, give --secure last or as --secure=)";
  }
  std::vector<std::string> names = {keystore::kSimulator};
  plan.sim.argv.insert(plan.sim.argv.end(), {"--secure", keystore});
  if (plan.coordinator) {
    names.push_back(keystore::kCoordinator);
    plan.coordinator->argv.insert(plan.coordinator->argv.end(), {"--secure", keystore});
  }
  for (PlannedProcess& a : plan.agents) {
    const std::string id = keys::agent_identity(s, a.robots, o.agent_per_troop);
    names.push_back(id);
    a.argv.insert(a.argv.end(), {"--secure", keystore, "--identity", id});
  }
  return keystore_lacks(keystore, names);
}

}  // namespace shoal
