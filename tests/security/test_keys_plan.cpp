// What each identity of a keystore may publish and subscribe, and how the
// permissions say it.
#include <gtest/gtest.h>

#include <algorithm>

#include "keys_plan.h"
#include "keys_xml.h"
#include "scenario/scenario_loader.h"
#include "topics.h"

namespace shoal::keys {
namespace {

Scenario paper_head_on() {
  return load_scenario_file(std::string(SHOAL_SOURCE_DIR) + "/scenarios/paper-head-on.yaml");
}

const Identity& find(const std::vector<Identity>& ids, const std::string& name) {
  const auto it =
      std::find_if(ids.begin(), ids.end(), [&](const auto& i) { return i.name == name; });
  if (it == ids.end()) throw std::runtime_error("no identity " + name);
  return *it;
}

bool granted(const Identity& id, bool publish, const std::string& topic,
             const std::string& partition) {
  return std::any_of(id.grants.begin(), id.grants.end(), [&](const Grant& g) {
    return g.publish == publish && g.topic == topic && g.partition == partition;
  });
}

bool any_in(const Identity& id, const std::string& partition) {
  return std::any_of(id.grants.begin(), id.grants.end(),
                     [&](const Grant& g) { return g.partition == partition; });
}

TEST(KeysPlan, EveryProcessOfEveryLayoutHasAnIdentity) {
  const Scenario s = paper_head_on();
  const auto ids = plan_identities(s, {2, false, false, false});
  for (const char* n : {"simulator", "coordinator", "monitor", "troop-1", "troop-2"})
    EXPECT_NO_THROW(find(ids, n)) << n;
  for (RobotId r : s.all_robots()) EXPECT_NO_THROW(find(ids, "robot-" + std::to_string(r)));
  for (const auto& g : agent_groups(s, 2, false))
    EXPECT_NO_THROW(find(ids, agent_identity(s, g, false)));
}

TEST(KeysPlan, OneRunsKeystoreHoldsOnlyItsProcesses) {
  const Scenario s = paper_head_on();
  const auto ids = plan_identities(s, {1, true, true, false});
  EXPECT_EQ(ids.size(), 3 + s.troops.size());
  EXPECT_NO_THROW(find(ids, "troop-1"));
}

TEST(KeysPlan, ARobotReadsOnlyItsOwnTroopAndMayLeadIt) {
  const Scenario s = paper_head_on();
  const auto ids = plan_identities(s, {});
  const TroopSpec& t1 = s.troops.at(0);
  const TroopSpec& t2 = s.troops.at(1);
  const Identity& r = find(ids, "robot-" + std::to_string(t1.robots.back()));
  const std::string own = "shoal/*/troop/" + std::to_string(t1.id);
  const std::string other = "shoal/*/troop/" + std::to_string(t2.id);
  EXPECT_TRUE(granted(r, false, topics::kRobotState, own));
  EXPECT_FALSE(any_in(r, other));
  EXPECT_FALSE(any_in(r, "shoal/*/troop/*"));
  EXPECT_FALSE(granted(r, true, topics::kRobotState, own));
  // Succession: any robot of the troop may come to lead it.
  EXPECT_TRUE(granted(r, true, topics::kLocalInfo, own));
  EXPECT_TRUE(granted(r, true, topics::kGroupInfo, "shoal/*/global"));
  EXPECT_TRUE(granted(r, true, topics::kArbitration, "shoal/*/global"));
  EXPECT_TRUE(granted(r, true, topics::kWheelCommand, "shoal/*/actuation"));
  EXPECT_TRUE(granted(r, true, topics::kReady, "shoal/*/run"));
  EXPECT_FALSE(granted(r, true, topics::kRunStatus, "shoal/*/run"));
}

TEST(KeysPlan, TheSimulatorWritesStatesEverywhereTheMonitorWritesNothing) {
  const auto ids = plan_identities(paper_head_on(), {});
  EXPECT_TRUE(granted(find(ids, "simulator"), true, topics::kRobotState, "shoal/*/troop/*"));
  EXPECT_TRUE(granted(find(ids, "coordinator"), true, topics::kArbitration, "shoal/*/global"));
  const Identity& m = find(ids, "monitor");
  EXPECT_FALSE(m.grants.empty());
  EXPECT_TRUE(
      std::none_of(m.grants.begin(), m.grants.end(), [](const Grant& g) { return g.publish; }));
}

TEST(KeysPlan, StatisticsTopicsAreGrantedOnlyWhenAsked) {
  const Scenario s = paper_head_on();
  const auto plain = plan_identities(s, {});
  const auto stats = plan_identities(s, {1, false, false, true});
  const std::string topic = "_fastdds_statistics_network_latency";
  EXPECT_FALSE(granted(find(plain, "robot-1"), true, topic, ""));
  EXPECT_TRUE(granted(find(stats, "robot-1"), true, topic, ""));
  EXPECT_TRUE(granted(find(stats, "simulator"), true, topic, ""));
}

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

TEST(KeysXml, EveryGrantIsARuleOfItsOwnAndTheSubjectIsAsGiven) {
  const auto ids = plan_identities(paper_head_on(), {});
  const Identity& r = find(ids, "robot-1");
  const std::string x =
      permissions_xml(r, "CN=robot-1,O=Shoal", "2026-01-01T00:00:00", "2036-01-01T00:00:00");
  EXPECT_EQ(count(x, "<allow_rule>"), r.grants.size());
  EXPECT_EQ(count(x, "<partition>"), r.grants.size());
  EXPECT_NE(x.find("<subject_name>CN=robot-1,O=Shoal</subject_name>"), std::string::npos);
  EXPECT_NE(x.find("<default>DENY</default>"), std::string::npos);
  // The schema's order: validity after subject_name, default after the rules.
  EXPECT_LT(x.find("<subject_name>"), x.find("<validity>"));
  EXPECT_LT(x.rfind("</allow_rule>"), x.find("<default>"));
}

TEST(KeysXml, GovernanceProtectsEverything) {
  const std::string g = governance_xml();
  EXPECT_NE(g.find("<allow_unauthenticated_participants>false<"), std::string::npos);
  EXPECT_NE(g.find("<discovery_protection_kind>ENCRYPT<"), std::string::npos);
  EXPECT_NE(g.find("<liveliness_protection_kind>ENCRYPT<"), std::string::npos);
  EXPECT_NE(g.find("<data_protection_kind>ENCRYPT<"), std::string::npos);
  EXPECT_EQ(governance_xml(), g);  // byte-identical everywhere
}

}  // namespace
}  // namespace shoal::keys
