#pragma once
// The troops of the troop-plan tests (core/method/troop_plan): the priority
// troop P and a non-priority troop N as the samples their leaders publish,
// and robots placed one by one.
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "method/messages.h"
#include "scenario/scenario_loader.h"
#include "shipped_scenario.h"

namespace shoal::test {

/// The paper's head-on meeting: troop 1 is the non-priority troop the plans are for.
inline Scenario head_on() {
  return shipped_scenario("paper-head-on");
}

/// A robot of troop `troop` standing at (x, y), heading theta.
inline RobotState robot(RobotId id, double x, double y, double theta, TroopId troop = 1) {
  RobotState st;
  st.id = id;
  st.troop = troop;
  st.pose = {x, y, theta};
  return st;
}

/// The priority troop P: three robots (a wedge opening backwards) around
/// `centre`, heading theta at speed v; centroid and hull radius as the
/// TroopBrain computes them (the triangle's centroid is its vertex mean).
inline GroupInfo priority_troop_at(Vec2 centre, double theta, double v) {
  GroupInfo g;
  g.troop = 2;
  g.leader = 5;
  const Vec2 h(std::cos(theta), std::sin(theta));
  const Vec2 n(-h.y(), h.x());
  const std::vector<Vec2> pts = {centre + 0.04 * h, centre - 0.08 * h + 0.07 * n,
                                 centre - 0.08 * h - 0.07 * n};
  RobotId id = 5;
  Vec2 sum = Vec2::Zero();
  for (const Vec2& p : pts) {
    g.hull.push_back({id++, {p.x(), p.y(), theta}});
    sum += p;
  }
  g.centroid = sum / 3.0;
  for (const Vec2& p : pts) g.hull_radius = std::max(g.hull_radius, (p - g.centroid).norm());
  g.leader_pose = {pts[0].x(), pts[0].y(), theta};
  g.leader_twist = {v, 0};
  g.cruise_speed = 0.1;
  g.size = 3;
  g.remaining_distance = 2.0;
  g.initial_distance = 2.6;
  return g;
}

/// N as three robots (a wedge, as priority_troop_at draws it) at `centre`, heading theta.
inline GroupInfo non_priority_at(Vec2 centre, double theta, double v) {
  GroupInfo g = priority_troop_at(centre, theta, v);
  g.troop = 1;
  for (auto& h : g.hull) h.robot -= 4;
  g.leader = 1;
  return g;
}

/// Four robots in a column behind (x, y), heading theta, `spacing` apart.
inline std::vector<RobotState> column_at(double x, double y, double theta, double spacing = 0.12) {
  const Vec2 back(-std::cos(theta), -std::sin(theta));
  std::vector<RobotState> out;
  for (RobotId i = 0; i < 4; ++i)
    out.push_back(robot(i + 1, x + i * spacing * back.x(), y + i * spacing * back.y(), theta));
  return out;
}

}  // namespace shoal::test
