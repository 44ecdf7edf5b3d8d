#include "keys_plan.h"

#include <algorithm>
#include <set>

#include "keystore.h"
#include "participant.h"
#include "topics.h"

namespace shoal::keys {
namespace tp = topics;
namespace {

// Partition patterns over every run id: a keystore serves any run of its scenario.
const std::string kRun = "shoal/*/run";
const std::string kGlobal = "shoal/*/global";
const std::string kActuation = "shoal/*/actuation";
const std::string kAnyTroop = "shoal/*/troop/*";
std::string troop(TroopId t) {
  return "shoal/*/troop/" + std::to_string(t);
}

Grant pub(const char* topic, const std::string& partition) {
  return {true, topic, partition};
}
Grant sub(const char* topic, const std::string& partition) {
  return {false, topic, partition};
}

// An agent of troop t. Any robot of a troop may come to lead it by succession,
// so every one may write the leader's LocalInfo, GroupInfo and the fallback's
// Arbitration; it reads states and LocalInfo of its own troop only.
std::vector<Grant> agent_grants(TroopId t) {
  return {sub(tp::kScenario, kRun),
          sub(tp::kRunStatus, kRun),
          pub(tp::kReady, kRun),
          pub(tp::kAgentReport, kRun),
          sub(tp::kRobotState, troop(t)),
          sub(tp::kLocalInfo, troop(t)),
          pub(tp::kLocalInfo, troop(t)),
          pub(tp::kWheelCommand, kActuation),
          sub(tp::kGroupInfo, kGlobal),
          pub(tp::kGroupInfo, kGlobal),
          sub(tp::kArbitration, kGlobal),
          pub(tp::kArbitration, kGlobal),
          sub(tp::kCoordinatorTick, kGlobal)};
}

std::vector<Grant> simulator_grants() {
  return {pub(tp::kScenario, kRun),
          pub(tp::kRunStatus, kRun),
          sub(tp::kReady, kRun),
          sub(tp::kAgentReport, kRun),
          pub(tp::kRobotState, kAnyTroop),
          sub(tp::kLocalInfo, kAnyTroop),
          sub(tp::kWheelCommand, kActuation),
          sub(tp::kGroupInfo, kGlobal),
          sub(tp::kArbitration, kGlobal),
          sub(tp::kCoordinatorTick, kGlobal)};
}

std::vector<Grant> coordinator_grants() {
  return {sub(tp::kScenario, kRun),
          sub(tp::kRunStatus, kRun),
          pub(tp::kReady, kRun),
          sub(tp::kGroupInfo, kGlobal),
          sub(tp::kArbitration, kGlobal),
          pub(tp::kArbitration, kGlobal),
          pub(tp::kCoordinatorTick, kGlobal)};
}

// Reads every topic where it is published, writes nothing.
std::vector<Grant> monitor_grants() {
  return {sub(tp::kScenario, kRun),
          sub(tp::kRunStatus, kRun),
          sub(tp::kReady, kRun),
          sub(tp::kAgentReport, kRun),
          sub(tp::kRobotState, kAnyTroop),
          sub(tp::kLocalInfo, kAnyTroop),
          sub(tp::kWheelCommand, kActuation),
          sub(tp::kGroupInfo, kGlobal),
          sub(tp::kArbitration, kGlobal),
          sub(tp::kCoordinatorTick, kGlobal)};
}

// The statistics writers of --statistics, in the default partition.
void add_statistics(std::vector<Grant>& grants) {
  const std::string all = kStatisticsTopics;
  for (std::size_t at = 0; at < all.size();) {
    const std::size_t end = std::min(all.find(';', at), all.size());
    grants.push_back({true, all.substr(at, end - at), ""});
    at = end + 1;
  }
}

std::string robots_text(const std::vector<RobotId>& robots) {
  std::string s;
  for (RobotId id : robots) s += (s.empty() ? "" : ", ") + std::to_string(id);
  return s;
}

}  // namespace

std::vector<std::vector<RobotId>> agent_groups(const Scenario& s, unsigned robots_per_agent,
                                               bool agent_per_troop) {
  std::vector<std::vector<RobotId>> groups;
  for (const auto& t : s.troops) {
    const std::size_t per = agent_per_troop ? t.robots.size() : std::max(1u, robots_per_agent);
    for (std::size_t i = 0; i < t.robots.size(); i += per)
      groups.emplace_back(t.robots.begin() + static_cast<long>(i),
                          t.robots.begin() + static_cast<long>(std::min(i + per, t.robots.size())));
  }
  return groups;
}

std::string agent_identity(const Scenario& s, const std::vector<RobotId>& robots,
                           bool agent_per_troop) {
  const TroopSpec* t = s.troop_of(robots.front());
  if (agent_per_troop && t && t->robots == robots) return keystore::troop_identity(t->id);
  return keystore::robots_identity(robots);
}

std::vector<Identity> plan_identities(const Scenario& s, const Layout& layout) {
  std::vector<Identity> ids = {{keystore::kSimulator, "shoal-sim", simulator_grants()},
                               {keystore::kCoordinator, "shoal-coordinator", coordinator_grants()},
                               {keystore::kMonitor, "shoal monitor (read-only)", monitor_grants()}};
  std::set<std::string> made;
  auto agent = [&](const std::vector<RobotId>& robots, bool per_troop) {
    const std::string name = agent_identity(s, robots, per_troop);
    if (!made.insert(name).second) return;
    const TroopId t = s.troop_of(robots.front())->id;
    ids.push_back({name,
                   (robots.size() == 1 ? "robot " : "robots ") + robots_text(robots) + " (troop " +
                       std::to_string(t) + ")",
                   agent_grants(t)});
  };
  if (layout.only_run) {
    for (const auto& g : agent_groups(s, layout.robots_per_agent, layout.agent_per_troop))
      agent(g, layout.agent_per_troop);
  } else {
    for (const auto& t : s.troops)
      for (RobotId id : t.robots) agent({id}, false);
    if (layout.robots_per_agent > 1)
      for (const auto& g : agent_groups(s, layout.robots_per_agent, false)) agent(g, false);
    for (const auto& t : s.troops) agent(t.robots, true);
  }
  if (layout.statistics)
    for (auto& id : ids)
      if (id.name != keystore::kMonitor) add_statistics(id.grants);
  return ids;
}

}  // namespace shoal::keys
