// One sweep cell built, run and judged (sweep_cell.h).
#include "sweep_cell.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "geometry/angle.h"
#include "in_process.h"
#include "method/lorenz.h"
#include "method/risk.h"
#include "priority_check.h"
#include "scenario/scenario_loader.h"
#include "scenario/sweep_scenarios.h"
#include "sweep_many.h"
#include "text/number_text.h"
#include "troop_cost.h"
#include "world/recording.h"

using nlohmann::json;

namespace shoal::sweep {

const char* status_name(Status s) {
  switch (s) {
    case Status::run:
      return "run";
    case Status::no_meeting:
      return "no meeting";
    case Status::degenerate:
      return "degenerate start";
    case Status::conflicting_targets:
      return "conflicting targets";
  }
  return "?";
}

void build_cell(Cell& c) {
  const MeetingSweepCell m{c.angle_deg, c.ratio, c.n_a, c.n_b, c.strategy};
  c.name = meeting_scenario_name(m);
  c.yaml = meeting_scenario_yaml(m);
}

namespace {

// Before running: do the straight-line motions bring the virtual circles
// together at all, and do the troops start clear of each other?
Status classify(const Scenario& s) {
  const double r = s.drive.body_radius;
  std::vector<Vec2> pts[2];
  VirtualCircle circle[2];
  double stop[2];
  for (int t = 0; t < 2; ++t) {
    const TroopSpec& ts = s.troops[static_cast<std::size_t>(t)];
    for (std::size_t i = 0; i < ts.robots.size(); ++i)
      pts[t].push_back(start_pose(s, ts, i).position());
    Vec2 c = Vec2::Zero();
    for (const auto& p : pts[t]) c += p;
    c /= static_cast<double>(pts[t].size());
    double rad = 0;
    for (const auto& p : pts[t]) rad = std::max(rad, (p - c).norm());
    const double th = ts.start.theta;
    circle[t] = {c, rad + RiskParams{}.r_g, ts.cruise_speed * Vec2(std::cos(th), std::sin(th))};
    stop[t] = (ts.target - ts.start.position()).norm() / ts.cruise_speed;
  }
  for (const auto& a : pts[0])
    for (const auto& b : pts[1])
      if ((a - b).norm() < 2 * r) return Status::degenerate;  // touching at tick 0
  for (std::size_t i = 0; i < s.troops[0].robots.size(); ++i)
    for (std::size_t j = 0; j < s.troops[1].robots.size(); ++j)
      if ((goal_pose(s, s.troops[0], i).position() - goal_pose(s, s.troops[1], j).position())
              .norm() < 2 * r)
        return Status::conflicting_targets;
  const Approach ap = closest_approach_with_stops(circle[0], stop[0], circle[1], stop[1], 1e4);
  return ap.distance < circle[0].radius + circle[1].radius ? Status::run : Status::no_meeting;
}

// Deadlock: not every robot arrived and, over the last 20 s, none of those that
// did not got more than 1 cm closer to its goal.
bool deadlocked(const InProcessRun& run) {
  const auto& w = run.world();
  if (w.arrived_count() == w.states().size()) return false;
  const auto window = static_cast<std::size_t>(20.0 / run.world().config().dt);
  const auto& trails = run.recorder().trails();
  for (std::size_t i = 0; i < trails.size(); ++i) {
    if (w.states()[i].arrived || w.states()[i].lost || trails[i].size() <= window) continue;
    const Vec2 goal = w.setups()[i].goal.position();
    const double then = (trails[i][trails[i].size() - 1 - window] - goal).norm();
    const double now = (trails[i].back() - goal).norm();
    if (then - now > 0.01) return false;
  }
  return true;
}

// The longest of a scenario's troops' times alone: each troop run by itself
// (priority_check's run_alone), its makespan; nullopt when one does not arrive.
// Each troop's robots alone go to `kept`, for the troop costs (a thousand
// solo scenarios' whole reports and recordings would not fit in memory).
std::optional<double> longest_solo(const Scenario& s, SoloRuns& kept) {
  std::optional<double> longest = 0.0;
  for (const TroopSpec& t : s.troops) {
    const json report = run_alone(s, t.id).report;
    kept[t.id].report = {{"robots", report.at("robots")}};
    const json& makespan = report.at("summary").at("makespan");
    if (makespan.is_null())
      longest.reset();
    else if (longest)
      longest = std::max(*longest, makespan.get<double>());
  }
  return longest;
}

// A many-troop cell's success: every robot arrived, 0 collisions, robots of
// different troops never closer than 2 body radii + kManyInterTroopMargin, no deadlock.
bool many_success(const json& summary, const Scenario& s, bool deadlock) {
  const json& inter = summary.at("min_distance_inter_troop");
  return summary.at("all_arrived").get<bool>() && summary.at("collisions").get<long>() == 0 &&
         (inter.is_null() ||
          inter.get<double>() >= 2 * s.drive.body_radius + kManyInterTroopMargin) &&
         !deadlock;
}

}  // namespace

void run_cell(Cell& c, const SoloRuns* solos) {
  try {
    const Scenario s = parse_scenario(c.yaml, c.name);
    c.rejected = s.random_rejected.value_or(0);
    // (The generator keeps random troops' starts and targets clear of each other.)
    c.status = c.troops == 2 ? classify(s) : Status::run;
    if (c.status != Status::run) return;
    InProcessRun run(s, fnv1a64_hex(c.yaml), wants_coordinator(s));
    run.run();
    c.report = run.report();
    c.recording_digest = fnv1a64_hex(run.recorder().recording().text());
    if (c.troops == 2)
      add_solo_figures(c.report, s, run.recorder().recording().text());
    else if (solos)
      add_troop_costs(c.report, s, run.recorder().recording().text(), *solos);
    const auto& sm = c.report["summary"];
    c.deadlock = deadlocked(run);
    c.success = c.troops == 2 ? sm["all_arrived"].get<bool>() && sm["collisions"].get<long>() == 0
                              : many_success(sm, s, c.deadlock);
  } catch (const std::exception& e) {
    c.error = e.what();
  }
}

SoloKey solo_key(const Cell& c) {
  return {c.troops, c.seed, c.strategy};
}

void run_solo(Solo& solo) {
  try {
    solo.longest = longest_solo(parse_scenario(solo.yaml, solo.name), solo.runs);
  } catch (const std::exception& e) {
    solo.error = e.what();
  }
}

Sector cell_sector(const Cell& c) {
  return sector_of(wrap_2pi(c.angle_deg * kPi / 180.0));
}

std::optional<double> makespan_over_solo(const Cell& c) {
  if (!c.error.empty() || !c.longest_solo || *c.longest_solo <= 0) return std::nullopt;
  const json& sm = c.report.at("summary");
  if (!sm.contains("makespan") || sm["makespan"].is_null()) return std::nullopt;
  return sm["makespan"].get<double>() / *c.longest_solo;
}

}  // namespace shoal::sweep
