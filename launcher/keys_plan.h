#pragma once
#include <string>
#include <vector>

#include "scenario/scenario.h"

/// What a keystore holds for a scenario: the identities of every process a run
/// of it starts, and what each may publish and subscribe where. Pure: no files,
/// no OpenSSL (keys_openssl.h makes them, keys_xml.h writes them down).
namespace shoal::keys {

/// One grant: publish or subscribe `topic` in `partition`, a DDS partition
/// pattern over every run id (shoal/*/troop/1). An empty partition is the
/// default one, where Fast DDS's statistics writers are.
struct Grant {
  bool publish = false;
  std::string topic;
  std::string partition;
};

struct Identity {
  std::string name;  ///< keystore.h: simulator, coordinator, monitor, robot-4, troop-2 ...
  std::string what;  ///< for people: "robot 4's agent (troop 1)"
  std::vector<Grant> grants;
};

/// Which agent identities to make, as `shoal run` would start the agents.
struct Layout {
  unsigned robots_per_agent = 1;  ///< > 1: also robots-A-B-... per group, as --robots-per-agent
  bool agent_per_troop = false;   ///< only troop-T (else: robot-ID and troop-T both)
  bool only_run = false;          ///< only the identities one run of this layout uses
  bool statistics = false;        ///< grant Fast DDS's statistics topics (--statistics)
};

/// The robots of each agent process, never across troops (as shoal run groups them).
std::vector<std::vector<RobotId>> agent_groups(const Scenario& s, unsigned robots_per_agent,
                                               bool agent_per_troop);

/// The identity name of the agent hosting `robots` of `s`: troop-T when they are
/// the whole troop and agent_per_troop; else keystore::robots_identity.
std::string agent_identity(const Scenario& s, const std::vector<RobotId>& robots,
                           bool agent_per_troop);

/// Every identity of the keystore, the simulator, coordinator and monitor first.
std::vector<Identity> plan_identities(const Scenario& s, const Layout& layout);

}  // namespace shoal::keys
