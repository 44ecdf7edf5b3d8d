// An agent's end-of-run AgentReport over real Fast DDS: what it rejected, by
// cause, reaches the simulator's reader in the run's control partition and
// adds up there; a report out of the IDL's bounds adds nothing and is counted.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdint>
#include <map>
#include <string>

#include "agent_report.h"
#include "dds_probe.h"
#include "participant.h"
#include "test_domain.h"
#include "topics.h"
#include "wire_limits.h"

namespace shoal {
namespace {

using namespace std::chrono_literals;
using test::options;
using test::Probe;
using test::wait_for;

const topics::RunPartitions kParts("test-run");

TEST(AgentReport, RejectsOfTwoAgentsReachTheSimulatorAndAddUp) {
  Probe<msg::AgentReport> sim;
  Participant sim_part(options("report-sim"));
  Participant agent_part(options("report-agents"));
  sim.open(sim_part, topics::kAgentReport, kParts.control(), "run_reader");
  auto out =
      agent_part.writer<msg::AgentReport>(topics::kAgentReport, kParts.control(), "run_writer");
  ASSERT_TRUE(wait_for([&] { return out->matched() >= 1; }, 5000ms));

  RejectCounter first, second;
  first.reject("robot_state", "non-finite pose");
  first.reject("robot_state", "non-finite pose");
  first.reject("robot_state", "unknown robot id in robot_id");
  second.reject("robot_state", "non-finite pose");
  // Two agents of one run: two instances (the key is the participant).
  ASSERT_TRUE(out->write(to_agent_report("agent-a", "test-run", first.by_cause())));
  ASSERT_TRUE(out->write(to_agent_report("agent-b", "test-run", second.by_cause())));
  ASSERT_TRUE(wait_for([&] { return sim.drain() >= 2; }, 5000ms)) << sim.got.size();

  std::map<std::string, std::uint64_t> total;
  RejectCounter sim_rejects;
  for (const auto& m : sim.got) EXPECT_TRUE(add_agent_report(m, total, sim_rejects));
  const std::map<std::string, std::uint64_t> expected = {
      {"robot_state: non-finite pose", 3}, {"robot_state: unknown robot id in robot_id", 1}};
  EXPECT_EQ(total, expected);
  EXPECT_EQ(sim_rejects.total(), 0u);
}

TEST(AgentReport, CausesBeyondTheBoundAreSummedUnderOne) {
  std::map<std::string, std::uint64_t> many;
  for (std::size_t i = 0; i < wire::kMaxRejectCauses + 10; ++i)
    many["robot_state: cause " + std::to_string(1000 + i)] = 2;
  const msg::AgentReport m = to_agent_report("agent-a", "test-run", many);
  ASSERT_EQ(m.rejected().size(), wire::kMaxRejectCauses);
  std::map<std::string, std::uint64_t> total;
  RejectCounter rejects;
  ASSERT_TRUE(add_agent_report(m, total, rejects));
  std::uint64_t sum = 0;
  for (const auto& [cause, n] : total) sum += n;
  EXPECT_EQ(sum, 2 * many.size()) << "no reject may be lost to the bound";
  EXPECT_EQ(total.at("agent_report: causes beyond the report's bound"), 2u * 11);
}

TEST(AgentReport, AReportWithTooManyCausesAddsNothingAndIsCounted) {
  msg::AgentReport m;
  m.participant("agent-a");
  m.run_id("test-run");
  for (std::size_t i = 0; i <= wire::kMaxRejectCauses; ++i) {
    msg::RejectCount c;
    c.cause("robot_state: cause " + std::to_string(i));
    c.count(1);
    m.rejected().push_back(c);
  }
  std::map<std::string, std::uint64_t> total;
  RejectCounter rejects;
  EXPECT_FALSE(add_agent_report(m, total, rejects));
  EXPECT_TRUE(total.empty());
  EXPECT_EQ(rejects.by_cause().at("agent_report: out of bounds"), 1u);
}

}  // namespace
}  // namespace shoal
