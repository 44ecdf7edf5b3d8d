#include "priority_check.h"

#include <algorithm>
#include <cstdlib>
#include <map>
#include <optional>
#include <sstream>
#include <vector>

#include "in_process.h"
#include "troop_cost.h"

namespace shoal {
namespace {

using Trails = std::map<RobotId, std::vector<Vec2>>;

// Positions per robot, tick by tick, from recording.csv text.
Trails read_trails(const std::string& csv, TroopId troop) {
  Trails out;
  std::istringstream in(csv);
  std::string line;
  while (std::getline(in, line)) {
    // The schema line (version 2 on) and the column names.
    if (line.empty() || line[0] == '#' || line.rfind("tick,", 0) == 0) continue;
    const char* p = line.c_str();
    char* end = nullptr;
    std::strtoull(p, &end, 10);  // tick: lines come in tick order
    const auto robot = static_cast<RobotId>(std::strtoul(end + 1, &end, 10));
    const auto t = static_cast<TroopId>(std::strtoul(end + 1, &end, 10));
    const double x = std::strtod(end + 1, &end);
    const double y = std::strtod(end + 1, &end);
    if (t == troop) out[robot].emplace_back(x, y);
  }
  return out;
}

std::optional<TroopId> first_priority_troop(const nlohmann::json& report) {
  std::optional<std::pair<long long, TroopId>> best;
  for (const auto& t : report.at("troops"))
    for (const auto& d : t.value("decisions", nlohmann::json::array()))
      if (d.at("priority").get<bool>()) {
        const auto tick = d.at("tick").get<long long>();
        if (!best || tick < best->first) best = {tick, t.at("id").get<TroopId>()};
      }
  if (!best) return std::nullopt;
  return best->second;
}

std::optional<long long> troop_arrival(const nlohmann::json& robots, TroopId troop) {
  long long last = 0;
  for (const auto& r : robots) {
    if (r.at("troop").get<TroopId>() != troop) continue;
    if (r.at("arrival_tick").is_null()) return std::nullopt;
    last = std::max(last, r.at("arrival_tick").get<long long>());
  }
  return last;
}

}  // namespace

SoloRun run_alone(const Scenario& s, TroopId troop) {
  Scenario solo = s;
  solo.troops.erase(std::remove_if(solo.troops.begin(), solo.troops.end(),
                                   [&](const TroopSpec& t) { return t.id != troop; }),
                    solo.troops.end());
  InProcessRun alone(solo, "solo");
  alone.run();
  return {alone.report(), alone.recorder().recording().text()};
}

SoloRuns run_each_alone(const Scenario& s) {
  SoloRuns out;
  for (const TroopSpec& t : s.troops) out.emplace(t.id, run_alone(s, t.id));
  return out;
}

void add_priority_figures(nlohmann::json& report, const std::string& recording_csv,
                          const SoloRuns& solos) {
  auto& summary = report["summary"];
  summary["priority_troop"] = nullptr;
  summary["priority_deviation"] = nullptr;
  summary["priority_delay"] = nullptr;
  const auto troop = first_priority_troop(report);
  if (!troop) return;
  summary["priority_troop"] = *troop;
  const auto solo = solos.find(*troop);
  if (solo == solos.end()) return;
  const SoloRun& alone = solo->second;
  const nlohmann::json& solo_report = alone.report;

  const Trails with = read_trails(recording_csv, *troop);
  const Trails without = read_trails(alone.recording, *troop);
  double deviation = 0;
  for (const auto& [robot, path] : with) {
    const auto it = without.find(robot);
    if (it == without.end() || path.empty() || it->second.empty()) continue;
    const std::size_t n = std::max(path.size(), it->second.size());
    // Past its end a run holds its last pose (the robot has stopped there).
    for (std::size_t k = 0; k < n; ++k)
      deviation = std::max(deviation, (path[std::min(k, path.size() - 1)] -
                                       it->second[std::min(k, it->second.size() - 1)])
                                          .norm());
  }
  summary["priority_deviation"] = deviation;
  const auto a = troop_arrival(report.at("robots"), *troop);
  const auto b = troop_arrival(solo_report.at("robots"), *troop);
  if (a && b) summary["priority_delay"] = *a - *b;
}

void add_solo_figures(nlohmann::json& report, const Scenario& s, const std::string& recording_csv) {
  const SoloRuns solos = run_each_alone(s);
  add_priority_figures(report, recording_csv, solos);
  add_troop_costs(report, s, recording_csv, solos);
}

}  // namespace shoal
