#include "priority_beliefs.h"

#include <fstream>
#include <map>
#include <numeric>
#include <set>
#include <sstream>

#include "geometry/hull.h"
#include "method/risk.h"
#include "run_support.h"
#include "scenario/scenario_loader.h"

namespace shoal::test {
namespace {

struct Row {
  unsigned robot = 0;
  double x = 0, y = 0, theta = 0, v = 0, w = 0;
  bool lost = false;
};

// recording.csv: tick,robot,troop,x,y,theta,v,w,energy,v_left,v_right,avoiding,arrived,lost
std::map<Tick, std::map<RobotId, Row>> read_recording(const std::string& file) {
  std::map<Tick, std::map<RobotId, Row>> out;
  std::istringstream in(read_file(file));
  std::string line;
  while (std::getline(in, line)) {
    // The schema line (version 2 on) and the column names.
    if (line.empty() || line[0] == '#' || line.rfind("tick,", 0) == 0) continue;
    std::vector<std::string> f;
    std::stringstream ss(line);
    for (std::string c; std::getline(ss, c, ',');) f.push_back(c);
    if (f.size() < 14) continue;
    Row r;
    r.robot = static_cast<unsigned>(std::stoul(f[1]));
    r.x = std::stod(f[3]);
    r.y = std::stod(f[4]);
    r.theta = std::stod(f[5]);
    r.v = std::stod(f[6]);
    r.w = std::stod(f[7]);
    r.lost = f[13] == "1";
    out[std::stoull(f[0])][r.robot] = r;
  }
  return out;
}

// A troop's GroupInfo as its leader would publish it from these poses.
GroupInfo group_of(const TroopSpec& t, const std::map<RobotId, Row>& rows, Tick k) {
  GroupInfo g;
  g.troop = t.id;
  g.tick = k;
  g.target = t.target;
  g.cruise_speed = t.cruise_speed;
  g.initial_distance = (t.target - t.start.position()).norm();
  std::vector<Vec2> pts;
  std::vector<RobotId> ids;
  bool leader_set = false;
  for (RobotId id : t.robots) {
    const auto it = rows.find(id);
    if (it == rows.end() || it->second.lost) continue;
    const Row& r = it->second;
    if (!leader_set) {
      g.leader = id;
      g.leader_pose = {r.x, r.y, r.theta};
      g.leader_twist = {r.v, r.w};
      g.remaining_distance = (t.target - Vec2(r.x, r.y)).norm();
      leader_set = true;
    }
    pts.emplace_back(r.x, r.y);
    ids.push_back(id);
  }
  g.size = static_cast<std::uint32_t>(pts.size());
  const HullSummary h = summarize_hull(pts);
  for (std::size_t i : h.indices) {
    const Row& r = rows.at(ids[i]);
    g.hull.push_back({ids[i], Pose2{r.x, r.y, r.theta}});
  }
  g.centroid = h.centroid;
  g.hull_radius = h.radius;
  return g;
}

}  // namespace

std::vector<TwoPriorities> two_priorities_in_a_cluster(const std::string& dir,
                                                       unsigned long* ticks_checked) {
  const Scenario s = parse_scenario(read_file(dir + "/scenario.yaml"), dir + "/scenario.yaml");
  std::ifstream rf(dir + "/report.json");
  const nlohmann::json report = nlohmann::json::parse(rf);
  std::map<TroopId, std::vector<std::pair<Tick, Tick>>> beliefs;
  for (const auto& [t, spans] : report.at("priority_beliefs").items())
    for (const auto& sp : spans)
      beliefs[static_cast<TroopId>(std::stoul(t))].emplace_back(sp[0].get<Tick>(),
                                                                sp[1].get<Tick>());
  const auto believes = [&](TroopId t, Tick k) {
    for (const auto& [from, to] : beliefs[t])
      if (from <= k && k <= to) return true;
    return false;
  };
  RiskParams rp;
  rp.clearance = 2 * s.drive.body_radius + 0.05;  // as the leaders use it
  const auto rec = read_recording(dir + "/recording.csv");
  std::vector<TwoPriorities> out;
  unsigned long checked = 0;
  for (auto it = rec.begin(); it != rec.end(); ++it) {
    const auto next = std::next(it);
    if (next == rec.end()) break;
    const Tick k = next->first;  // decided at k from the samples of k - 1
    std::vector<GroupInfo> groups;
    for (const TroopSpec& t : s.troops) groups.push_back(group_of(t, it->second, it->first));
    // Clusters: risk edges, less pairs whose troops have passed one another.
    std::vector<std::size_t> root(groups.size());
    std::iota(root.begin(), root.end(), 0);
    const auto find = [&](std::size_t i) {
      while (root[i] != i) i = root[i] = root[root[i]];
      return i;
    };
    for (std::size_t i = 0; i < groups.size(); ++i)
      for (std::size_t j = i + 1; j < groups.size(); ++j) {
        const GroupInfo &a = groups[i], &b = groups[j];
        if (a.size == 0 || b.size == 0) continue;
        if (priority_has_passed(a, b, rp.clearance) || priority_has_passed(b, a, rp.clearance))
          continue;
        if (risk_raised(a, b, rp)) root[find(i)] = find(j);
      }
    std::map<std::size_t, std::vector<TroopId>> moving_priority;
    for (std::size_t i = 0; i < groups.size(); ++i) {
      const TroopSpec& t = s.troops[i];
      const auto& row = next->second;
      bool moves = false;
      for (RobotId id : t.robots)
        if (auto r = row.find(id); r != row.end() && !r->second.lost && r->second.v > 1e-3)
          moves = true;
      if (moves && believes(t.id, k)) moving_priority[find(i)].push_back(t.id);
    }
    for (const auto& [c, troops] : moving_priority)
      if (troops.size() > 1) out.push_back({k, troops[0], troops[1]});
    ++checked;
  }
  if (ticks_checked) *ticks_checked = checked;
  return out;
}

}  // namespace shoal::test
