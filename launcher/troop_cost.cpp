#include "troop_cost.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <map>
#include <optional>
#include <set>
#include <sstream>
#include <utility>

#include "geometry/angle.h"

using nlohmann::json;

namespace shoal {
namespace {

constexpr long long kOpen = std::numeric_limits<long long>::max();

// A troop's robots lost in either report: they count in neither arrival.
std::set<RobotId> lost_robots(const json& a, const json& b, TroopId troop) {
  std::set<RobotId> out;
  for (const json* robots : {&a, &b})
    for (const auto& r : *robots)
      if (r.at("troop").get<TroopId>() == troop && r.value("lost", false))
        out.insert(r.at("id").get<RobotId>());
  return out;
}

// The tick of its last robot's arrival, `left_out` left out; nullopt when
// another one never arrived, or none is left.
std::optional<long long> troop_arrival_tick(const json& robots, TroopId troop,
                                            const std::set<RobotId>& left_out) {
  std::optional<long long> last;
  for (const auto& r : robots) {
    if (r.at("troop").get<TroopId>() != troop || left_out.count(r.at("id").get<RobotId>()))
      continue;
    if (r.at("arrival_tick").is_null()) return std::nullopt;
    last = std::max(last.value_or(0), r.at("arrival_tick").get<long long>());
  }
  return last;
}

const json* robot_in(const json& robots, RobotId id) {
  for (const auto& r : robots)
    if (r.at("id").get<RobotId>() == id) return &r;
  return nullptr;
}

bool arrived(const json& r) {
  return !r.value("lost", false) && !r.at("arrival_tick").is_null();
}

// The troop's bypasses as tick intervals [from, to): from each bifurcation to
// the next phase that is neither bifurcation nor unification (reunion done).
std::vector<std::pair<long long, long long>> bypass_windows(const json& phases) {
  std::vector<std::pair<long long, long long>> out;
  bool open = false;
  for (const auto& p : phases) {
    const std::string phase = p.at("phase").get<std::string>();
    const long long tick = p.at("tick").get<long long>();
    if (!open && phase == "bifurcation") {
      out.emplace_back(tick, kOpen);
      open = true;
    } else if (open && phase != "bifurcation" && phase != "unification") {
      out.back().second = tick;
      open = false;
    }
  }
  return out;
}

// The start of a CSV line's n-th field (0: the first); null when it has fewer.
const char* field(const std::string& line, int n) {
  std::size_t at = 0;
  for (int i = 0; i < n; ++i) {
    at = line.find(',', at);
    if (at == std::string::npos) return nullptr;
    ++at;
  }
  return line.c_str() + at;
}

// Per troop, the largest |theta - route heading| (rad) in its bypass windows,
// from recording.csv text (tick,robot,troop,x,y,theta,v,w,energy,v_left,v_right,
// avoiding,arrived,lost).
std::map<TroopId, double> turn_back(
    const std::string& csv,
    const std::map<TroopId, std::vector<std::pair<long long, long long>>>& windows,
    const std::map<TroopId, double>& heading) {
  std::map<TroopId, double> out;
  std::istringstream in(csv);
  std::string line;
  while (std::getline(in, line)) {
    // The schema line and the column names.
    if (line.empty() || line[0] == '#' || line.rfind("tick,", 0) == 0) continue;
    const char* troop_field = field(line, 2);
    if (!troop_field) continue;
    const long long tick = std::strtoll(line.c_str(), nullptr, 10);
    const auto troop = static_cast<TroopId>(std::strtoul(troop_field, nullptr, 10));
    const auto w = windows.find(troop);
    if (w == windows.end()) continue;
    if (std::none_of(w->second.begin(), w->second.end(),
                     [&](const auto& iv) { return iv.first <= tick && tick < iv.second; }))
      continue;
    const char* theta = field(line, 5);
    const char* lost = field(line, 13);
    if (!theta || (lost && *lost == '1')) continue;
    const double th = std::strtod(theta, nullptr);
    double& m = out[troop];
    m = std::max(m, std::abs(wrap_pi(th - heading.at(troop))));
  }
  return out;
}

}  // namespace

double median_value(std::vector<double> v) {
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

void add_troop_costs(json& report, const Scenario& s, const std::string& recording_csv,
                     const SoloRuns& solos) {
  json& robots = report.at("robots");
  std::map<TroopId, std::vector<std::pair<long long, long long>>> windows;
  std::map<TroopId, double> heading;
  for (const auto& t : report.at("troops")) {
    const auto id = t.at("id").get<TroopId>();
    const TroopSpec* spec = s.troop(id);
    auto w = bypass_windows(t.value("phases", json::array()));
    if (!spec || w.empty()) continue;
    windows[id] = std::move(w);
    // A troop's route is one straight leg, start to target (scenario.h).
    heading[id] = route_heading(*spec);
  }
  const std::map<TroopId, double> turned = turn_back(recording_csv, windows, heading);

  std::optional<double> max_delay;
  double max_turn = 0;
  for (auto& t : report.at("troops")) {
    const auto id = t.at("id").get<TroopId>();
    const auto solo = solos.find(id);
    const json* alone = solo == solos.end() ? nullptr : &solo->second.report.at("robots");
    t["delay"] = nullptr;
    if (alone) {
      const std::set<RobotId> lost = lost_robots(robots, *alone, id);
      const auto a = troop_arrival_tick(robots, id, lost);
      const auto b = troop_arrival_tick(*alone, id, lost);
      if (a && b) {
        const double d = static_cast<double>(*a - *b) * s.dt;
        t["delay"] = d;
        max_delay = std::max(max_delay.value_or(d), d);
      }
    }
    std::vector<double> extra;
    for (auto& r : robots) {
      if (r.at("troop").get<TroopId>() != id) continue;
      r["extra_path"] = nullptr;
      const json* ra = alone ? robot_in(*alone, r.at("id").get<RobotId>()) : nullptr;
      if (!ra || !arrived(r) || !arrived(*ra)) continue;
      const double e = r.at("path_length").get<double>() - ra->at("path_length").get<double>();
      r["extra_path"] = e;
      extra.push_back(e);
    }
    t["extra_path"] = extra.empty() ? json(nullptr) : json(median_value(extra));
    const auto it = turned.find(id);
    const double turn = it == turned.end() ? 0.0 : it->second * 180.0 / kPi;
    t["max_turn_back"] = turn;
    max_turn = std::max(max_turn, turn);
  }
  auto& summary = report["summary"];
  summary["max_delay"] = max_delay ? json(*max_delay) : json(nullptr);
  summary["max_turn_back"] = max_turn;
}

}  // namespace shoal
