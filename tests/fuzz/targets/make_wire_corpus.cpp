// Writes fuzz_wire's seed corpus: one sample of every wire type (two where a
// message has a quiet and a busy form), built from scenarios/four-way.yaml's
// troops and robots, converted by to_msg as the processes convert them and
// serialized by the type support, framed as wire_types.h says.
// Usage: make_wire_corpus OUT_DIR (tests/fuzz/corpus/fuzz_wire).
#include <cstdio>
#include <fstream>
#include <iostream>
#include <string>

#include "agent_report.h"
#include "convert.h"
#include "participant.h"
#include "run_protocol.h"
#include "scenario/scenario_loader.h"
#include "wire_types.h"

namespace {

using namespace shoal;
using fuzz::WireKind;

std::string out_dir;

template <class M>
void write(const std::string& name, WireKind kind, const M& m) {
  typename TopicType<M>::Support support;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(
      support.getSerializedSizeProvider(const_cast<M*>(&m))());
  if (!support.serialize(const_cast<M*>(&m), &payload)) throw std::runtime_error(name);
  std::ofstream f(out_dir + "/" + name, std::ios::binary);
  const char k = static_cast<char>(kind);
  f.write(&k, 1);
  f.write(reinterpret_cast<const char*>(payload.data), payload.length);
}

Region square(double x, double y, double r) {
  return {{x - r, y - r}, {x + r, y - r}, {x + r, y + r}, {x - r, y + r}};
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: make_wire_corpus OUT_DIR\n";
    return 2;
  }
  out_dir = argv[1];
  const std::string text =
      read_text_file(std::string(SHOAL_SOURCE_DIR) + "/" + fuzz::kWireScenario);
  const Scenario s = parse_scenario(text, fuzz::kWireScenario);
  const TroopSpec& t1 = s.troops.at(0);
  const TroopSpec& t2 = s.troops.at(1);
  const RobotId leader = t1.robots.at(0);

  RobotState st;
  st.id = leader;
  st.troop = t1.id;
  st.tick = 120;
  st.pose = {-1.2, 0.01, 0.02};
  st.applied = {0.1, 0.01};
  st.energy = 3.5;
  for (double& r : st.rays) r = 0.4;
  write("robot_state", WireKind::robot_state, to_msg(st));
  st.lost = true;
  st.arrived = true;
  write("robot_state_lost", WireKind::robot_state, to_msg(st));

  WheelCommand wc{leader, 120, {0.09, 0.11}, true};
  write("wheel_command", WireKind::wheel_command, to_msg(wc));

  LocalInfo li;
  li.troop = t1.id;
  li.tick = 120;
  li.leader = leader;
  li.leader_pose = st.pose;
  write("local_info_cruise", WireKind::local_info, to_msg(li));
  li.mode = TroopMode::bifurcation;
  li.risk = true;
  li.maneuver = Maneuver::split;
  li.peer = t2.id;
  li.epoch = 101;
  li.f_self = 0.4;
  li.f_peer = 0.6;
  li.alpha = 3.1;
  li.sigma = 10;
  li.split_tick = 110;
  li.speed_cap = 0.08;
  li.subleaders.push_back({t1.robots.at(1), 1, {-1.0, 0.0}, 0.05, 0, 40, 0.08, {-0.5, 0.3}});
  li.subleaders.push_back({t1.robots.at(2), -1, {-1.0, 0.0}, 0.05, 0, 40, 0.08, {-0.5, -0.3}});
  li.assignments.push_back({t1.robots.at(1), Role::bypass, 0, 0, 0, 0, std::nullopt, false});
  li.assignments.push_back(
      {t1.robots.at(2), Role::flock, leader, 0.12, 2.6, 1, Vec2(-0.9, 0.1), true});
  li.standing.push_back({0.3, 0.3});
  li.commit_speed = 0.07;
  write("local_info_split", WireKind::local_info, to_msg(li));

  GroupInfo g;
  g.troop = t1.id;
  g.tick = 120;
  g.leader = leader;
  g.target = {1.5, 0};
  g.initial_distance = 3;
  g.remaining_distance = 2.7;
  g.energy = 9;
  g.cruise_speed = 0.1;
  g.size = static_cast<std::uint32_t>(t1.robots.size());
  g.leader_pose = st.pose;
  for (RobotId id : t1.robots) g.hull.push_back({id, {-1.3, 0.05 * id, 0}});
  g.centroid = {-1.3, 0};
  g.hull_radius = 0.15;
  write("group_info_alone", WireKind::group_info, to_msg(g));
  g.decision_epoch = 101;
  g.decision_peer = t2.id;
  g.decision_priority = t2.id;
  g.mode = TroopMode::bifurcation;
  g.claim.entries.push_back({120, 140, square(-1.2, 0, 0.3)});
  g.commit.entries.push_back({120, 121, square(-1.2, 0, 0.2)});
  g.intent.entries.push_back({121, 123, square(-1.1, 0, 0.2)});
  g.intent_speed = 0.08;
  g.plan_rank = 2;
  g.plan_option = PlanOption::slow_down;
  g.plan_against = t2.id;
  g.plan_speed_cap = 0.06;
  RankedCluster c{1, 100, 119, {}};
  for (const TroopSpec& t : s.troops) c.order.push_back(t.id);
  g.orders.push_back(c);
  write("group_info_cluster", WireKind::group_info, to_msg(g));

  Arbitration a;
  a.cluster = 1;
  a.tick = 100;
  a.epoch = 101;
  a.priority = s.troops.at(1).id;
  a.active = s.troops.at(0).id;
  a.standby = {s.troops.at(2).id, s.troops.at(3).id};
  write("arbitration", WireKind::arbitration, to_msg(a, 120));
  write("arbitration_fallback", WireKind::arbitration, to_msg(a, 120, t1.id));

  msg::CoordinatorTick ct;
  ct.stamp(120);
  ct.arbitrations(1);
  write("coordinator_tick", WireKind::coordinator_tick, ct);

  write("scenario_text", WireKind::scenario_text,
        run::make_scenario_text(s.name, text, run::Mode::lockstep, 20, "r1a2b3c4"));

  write(
      "agent_report", WireKind::agent_report,
      to_agent_report("01.0f.aa.bb.cc.dd.ee.ff.00.11.22.33", "r1a2b3c4",
                      {{"robot_state: non-finite pose", 2}, {"group_info: unknown troop id", 1}}));

  msg::RunStatus rs;
  rs.tick(120);
  rs.phase(1);
  msg::LostRobot lost;
  lost.robot_id(t2.robots.at(2));
  lost.tick(90);
  lost.at().x(0.0);
  lost.at().y(-1.0);
  lost.silent(true);
  rs.lost().push_back(lost);
  rs.coordinator(1);
  write("run_status", WireKind::run_status, rs);

  msg::Ready ready;
  ready.participant("01.0f.aa.bb.cc.dd.ee.ff.00.11.22.33");
  ready.pid(4242);
  ready.run_id("r1a2b3c4");
  ready.role("agent");
  ready.robots(std::vector<std::uint32_t>(t1.robots.begin(), t1.robots.end()));
  write("ready", WireKind::ready, ready);
  return 0;
}
