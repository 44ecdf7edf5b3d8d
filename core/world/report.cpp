#include "world/report.h"

#include <cmath>

namespace shoal {

const char* to_string(EndReason r) {
  switch (r) {
    case EndReason::all_settled:
      return "all_settled";
    case EndReason::time_limit:
      return "time_limit";
    case EndReason::agents_gone:
      return "agents_gone";
    case EndReason::interrupted:
      return "interrupted";
  }
  return "unknown";
}

nlohmann::json number_or_null(double v) {
  return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr);
}

nlohmann::json build_report(const Scenario& s, const std::string& scenario_hash,
                            const std::string& mode, const World& w,
                            const FormationTracker& formation, const Recording& rec, EndReason end,
                            const FormationTracker::InFormation& held) {
  using nlohmann::json;
  const auto& states = w.states();
  json robots = json::array();
  bool all_arrived = true;
  double makespan = 0;
  json lost = json::array();
  for (std::size_t i = 0; i < states.size(); ++i) {
    const RobotState& st = states[i];
    const RobotTally& t = w.tallies()[i];
    std::size_t index = 0;
    s.troop_of(st.id, &index);
    json r;
    r["id"] = st.id;
    r["troop"] = st.troop;
    r["role"] = index == 0 ? "leader" : "follower";
    r["arrived"] = st.arrived;
    r["arrival_tick"] = t.arrival_tick ? json(*t.arrival_tick) : json(nullptr);
    r["arrival_time"] =
        t.arrival_tick ? json(static_cast<double>(*t.arrival_tick) * s.dt) : json(nullptr);
    r["path_length"] = t.path_length;
    r["energy"] = st.energy;
    r["avoidance_ticks"] = t.avoidance_ticks;
    r["lost"] = st.lost;
    r["lost_tick"] = t.lost_tick ? json(*t.lost_tick) : json(nullptr);
    r["final_pose"] = {{"x", st.pose.x}, {"y", st.pose.y}, {"theta", st.pose.theta}};
    const Pose2& g = w.setups()[i].goal;
    r["goal"] = {{"x", g.x}, {"y", g.y}, {"theta", g.theta}};
    r["goal_distance"] = std::hypot(st.pose.x - g.x, st.pose.y - g.y);
    robots.push_back(r);
    if (!st.arrived) all_arrived = false;
    if (t.arrival_tick) makespan = std::max(makespan, static_cast<double>(*t.arrival_tick) * s.dt);
    if (st.lost) lost.push_back({{"id", st.id}, {"tick", *t.lost_tick}});
  }
  json troops = json::array();
  for (const auto& t : s.troops) {
    json j;
    j["id"] = t.id;
    j["robots"] = t.robots;
    j["leader"] = t.robots.front();
    j["cruise_speed"] = t.cruise_speed;
    j["formation"] = t.formation.shape;
    const auto rms = formation.rms(t.id, held);
    j["formation_rms"] = rms ? json(*rms) : json(nullptr);
    const auto win = formation.cruise_window(t.id);
    j["cruise_window"] = win ? json{{"from", win->from}, {"to", win->to}} : json(nullptr);
    troops.push_back(j);
  }
  const WorldMetrics& m = w.metrics();
  json summary;
  summary["all_arrived"] = all_arrived;
  summary["arrived"] = w.arrived_count();
  summary["robots"] = states.size();
  summary["collisions"] = m.collisions;
  summary["min_distance_intra_troop"] = number_or_null(m.min_distance_intra);
  summary["min_distance_inter_troop"] =
      s.troops.size() > 1 ? number_or_null(m.min_distance_inter) : json(nullptr);
  summary["makespan"] = all_arrived ? json(makespan) : json(nullptr);
  const auto rms = formation.rms_all(held);
  summary["formation_rms"] = rms ? json(*rms) : json(nullptr);
  summary["ticks"] = w.tick();
  summary["lost"] = lost;
  summary["end"] = to_string(end);

  json report;
  report["schema"] = kReportSchema;
  report["scenario"] = {{"name", s.name},          {"hash", scenario_hash},     {"dt", s.dt},
                        {"robots", states.size()}, {"troops", s.troops.size()}, {"seed", s.seed}};
  report["mode"] = mode;
  report["strategy"] = to_string(s.strategy);
  report["summary"] = summary;
  report["robots"] = robots;
  report["troops"] = troops;
  report["recording"] = {{"file", "recording.csv"}, {"lines", rec.lines()}};
  report["recording_digest"] = rec.digest();
  return report;
}

}  // namespace shoal
