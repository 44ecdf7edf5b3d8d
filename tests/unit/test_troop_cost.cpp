// Unit tests of launcher/troop_cost: each troop's delay, extra path and
// turn-back against its solo run, on hand-made reports and recordings.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <string>

#include "geometry/angle.h"
#include "scenario/scenario_loader.h"
#include "troop_cost.h"

using nlohmann::json;

namespace shoal {
namespace {

// Troop 1 drives east, troop 2 north; dt 0.05 s.
Scenario crossing() {
  return parse_scenario(R"(name: cost
dt: 0.05
time_limit: 60
troops:
  - id: 1
    robots: [1, 2]
    start: {x: 0, y: 0}
    target: {x: 2, y: 0}
    cruise_speed: 0.08
    formation: {shape: wedge, spacing: 0.12}
  - id: 2
    robots: [101]
    start: {x: 1, y: -1}
    target: {x: 1, y: 1}
    cruise_speed: 0.08
)",
                        "cost.yaml");
}

json robot(RobotId id, TroopId troop, json arrival_tick, double path, bool lost = false) {
  return {{"id", id},
          {"troop", troop},
          {"arrival_tick", arrival_tick},
          {"arrival_time",
           arrival_tick.is_null() ? json(nullptr) : json(arrival_tick.get<double>() * 0.05)},
          {"path_length", path},
          {"lost", lost}};
}

json phases(std::initializer_list<std::pair<const char*, int>> list) {
  json out = json::array();
  for (const auto& [phase, tick] : list) out.push_back({{"phase", phase}, {"tick", tick}});
  return out;
}

// A run's report: troop 1 splits at tick 2 and is one troop again at tick 6;
// troop 2 keeps its line.
json run_report() {
  return {{"summary", json::object()},
          {"robots", {robot(1, 1, 100, 3.0), robot(2, 1, 110, 2.9), robot(101, 2, 50, 2.0)}},
          {"troops",
           {{{"id", 1},
             {"phases", phases({{"maintenance", 0},
                                {"bifurcation", 2},
                                {"unification", 4},
                                {"reaching", 6},
                                {"arrived", 110}})}},
            {{"id", 2}, {"phases", phases({{"maintenance", 0}, {"arrived", 50}})}}}}};
}

SoloRuns solo_runs() {
  SoloRuns solos;
  solos[1].report = {{"robots", {robot(1, 1, 90, 2.5), robot(2, 1, 95, 2.6)}}};
  solos[2].report = {{"robots", {robot(101, 2, 50, 2.0)}}};
  return solos;
}

constexpr double kDeg = kPi / 180.0;

// One recording line (theta in degrees); lost as the last column.
std::string line(int tick, RobotId robot, TroopId troop, double theta_deg, bool lost = false) {
  return std::to_string(tick) + "," + std::to_string(robot) + "," + std::to_string(troop) +
         ",0.5,0.1," + std::to_string(theta_deg * kDeg) + ",0.08,0,1,0.08,0.08,0,0," +
         (lost ? "1" : "0") + "\n";
}

const std::string kHead =
    "# shoal.recording/2\n"
    "tick,robot,troop,x,y,theta,v,w,energy,v_left,v_right,avoiding,arrived,lost\n";

const json& troop(const json& report, TroopId id) {
  for (const auto& t : report["troops"])
    if (t["id"] == id) return t;
  throw std::runtime_error("no troop");
}

TEST(TroopCost, TurnBackIsTheLargestHeadingOffTheRouteBetweenSplitAndReunion) {
  std::string csv = kHead;
  // Before the split and after the reunion, any heading: not counted.
  csv += line(0, 1, 1, 170) + line(1, 2, 1, -170);
  // During the bypass: robot 1 turns back 120 deg, robot 2 swings -60 deg.
  csv += line(2, 1, 1, 30) + line(3, 1, 1, 120) + line(3, 2, 1, -60);
  // Unification is still the bypass.
  csv += line(5, 2, 1, -100);
  csv += line(6, 1, 1, 175) + line(7, 2, 1, -179);
  // Troop 2 never splits: whatever its heading, it turned back 0 deg.
  csv += line(3, 101, 2, -90);
  json report = run_report();
  add_troop_costs(report, crossing(), csv, solo_runs());
  EXPECT_NEAR(troop(report, 1)["max_turn_back"].get<double>(), 120.0, 1e-4);
  EXPECT_EQ(troop(report, 2)["max_turn_back"].get<double>(), 0.0);
  EXPECT_NEAR(report["summary"]["max_turn_back"].get<double>(), 120.0, 1e-4);
}

TEST(TroopCost, TurnBackIsAgainstTheTroopsOwnRouteWrappedAndSkipsLostRobots) {
  json report = run_report();
  // Troop 2 (route north) bypasses too, from tick 10 to the end of the recording.
  for (auto& t : report["troops"])
    if (t["id"] == 2) t["phases"] = phases({{"maintenance", 0}, {"bifurcation", 10}});
  std::string csv = kHead;
  // Heading west is 90 deg off north; 350 deg is 10 deg off east.
  csv += line(11, 101, 2, 180) + line(40, 101, 2, 60);
  csv += line(3, 1, 1, 350);
  // A lost robot's heading is not the troop's.
  csv += line(4, 2, 1, 150, true);
  add_troop_costs(report, crossing(), csv, solo_runs());
  EXPECT_NEAR(troop(report, 2)["max_turn_back"].get<double>(), 90.0, 1e-4);
  EXPECT_NEAR(troop(report, 1)["max_turn_back"].get<double>(), 10.0, 1e-4);
}

TEST(TroopCost, EveryBypassOfATroopCounts) {
  json report = run_report();
  for (auto& t : report["troops"])
    if (t["id"] == 1)
      t["phases"] = phases({{"maintenance", 0},
                            {"bifurcation", 2},
                            {"maintenance", 4},
                            {"bifurcation", 8},
                            {"reaching", 9}});
  std::string csv = kHead + line(3, 1, 1, 20) + line(5, 1, 1, 90) + line(8, 2, 1, -45);
  add_troop_costs(report, crossing(), csv, solo_runs());
  EXPECT_NEAR(troop(report, 1)["max_turn_back"].get<double>(), 45.0, 1e-4);
}

TEST(TroopCost, DelayIsTheLastArrivalMinusTheLastArrivalAloneAndExtraPathItsRobotsMedian) {
  json report = run_report();
  add_troop_costs(report, crossing(), kHead, solo_runs());
  // Troop 1: last robot at tick 110, alone at tick 95: 15 ticks of 0.05 s.
  EXPECT_NEAR(troop(report, 1)["delay"].get<double>(), 0.75, 1e-12);
  EXPECT_EQ(troop(report, 2)["delay"].get<double>(), 0.0);
  EXPECT_NEAR(report["summary"]["max_delay"].get<double>(), 0.75, 1e-12);
  // 3.0 - 2.5 and 2.9 - 2.6: median 0.4.
  EXPECT_NEAR(report["robots"][0]["extra_path"].get<double>(), 0.5, 1e-12);
  EXPECT_NEAR(report["robots"][1]["extra_path"].get<double>(), 0.3, 1e-12);
  EXPECT_NEAR(troop(report, 1)["extra_path"].get<double>(), 0.4, 1e-12);
  EXPECT_EQ(troop(report, 2)["extra_path"].get<double>(), 0.0);
}

TEST(TroopCost, ATroopThatDoesNotArriveHasNoDelayAndItsRobotNoExtraPath) {
  json report = run_report();
  report["robots"][1]["arrival_tick"] = nullptr;  // robot 2 never arrives
  add_troop_costs(report, crossing(), kHead, solo_runs());
  EXPECT_TRUE(troop(report, 1)["delay"].is_null());
  EXPECT_TRUE(report["robots"][1]["extra_path"].is_null());
  EXPECT_NEAR(troop(report, 1)["extra_path"].get<double>(), 0.5, 1e-12);
  // The largest delay is troop 2's.
  EXPECT_EQ(report["summary"]["max_delay"].get<double>(), 0.0);

  // Not arriving alone is no delay either; and with no delay at all, none is largest.
  json other = run_report();
  SoloRuns solos = solo_runs();
  solos[1].report["robots"][0]["arrival_tick"] = nullptr;
  solos.erase(2);
  add_troop_costs(other, crossing(), kHead, solos);
  EXPECT_TRUE(troop(other, 1)["delay"].is_null());
  EXPECT_TRUE(other["robots"][0]["extra_path"].is_null());
  EXPECT_TRUE(troop(other, 2)["delay"].is_null());
  EXPECT_TRUE(troop(other, 2)["extra_path"].is_null());
  EXPECT_TRUE(other["summary"]["max_delay"].is_null());
}

TEST(TroopCost, LostRobotsDoNotCountTowardTheTroopsArrival) {
  json report = run_report();
  // Robot 2 is lost at tick 60 and never arrives: the troop arrived with
  // robot 1, at tick 100, and alone, without robot 2's arrival either, at 90.
  report["robots"][1]["arrival_tick"] = nullptr;
  report["robots"][1]["lost"] = true;
  add_troop_costs(report, crossing(), kHead, solo_runs());
  EXPECT_NEAR(troop(report, 1)["delay"].get<double>(), (100 - 90) * 0.05, 1e-12);
  EXPECT_TRUE(report["robots"][1]["extra_path"].is_null());

  // Every robot lost: the troop did not arrive.
  report["robots"][0]["lost"] = true;
  add_troop_costs(report, crossing(), kHead, solo_runs());
  EXPECT_TRUE(troop(report, 1)["delay"].is_null());
}

TEST(TroopCost, MedianOfAnEvenCountIsTheMeanOfTheMiddleTwo) {
  EXPECT_EQ(median_value({4, 1, 3, 2}), 2.5);
  EXPECT_EQ(median_value({5, 1, 3}), 3);
  EXPECT_TRUE(std::isnan(median_value({})));
}

}  // namespace
}  // namespace shoal
