#include "scenario/scenario.h"

#include <cmath>

namespace shoal {

std::size_t Scenario::robot_count() const {
  std::size_t n = 0;
  for (const auto& t : troops) n += t.robots.size();
  return n;
}

const TroopSpec* Scenario::troop_of(RobotId id, std::size_t* index) const {
  for (const auto& t : troops) {
    for (std::size_t i = 0; i < t.robots.size(); ++i) {
      if (t.robots[i] == id) {
        if (index) *index = i;
        return &t;
      }
    }
  }
  return nullptr;
}

const TroopSpec* Scenario::troop(TroopId id) const {
  for (const auto& t : troops)
    if (t.id == id) return &t;
  return nullptr;
}

std::vector<RobotId> Scenario::all_robots() const {
  std::vector<RobotId> out;
  out.reserve(robot_count());
  for (const auto& t : troops) out.insert(out.end(), t.robots.begin(), t.robots.end());
  return out;
}

namespace {

/// Robot `index` of a troop whose formation has `axles` placed in formation
/// around a leader standing at `leader` (followers head like the leader).
Pose2 in_formation(const std::vector<Vec2>& axles, std::size_t index, const Pose2& leader) {
  if (index == 0) return leader;
  const Vec2 axle = leader.position() + rotate(axles.at(index), leader.theta);
  return {axle.x(), axle.y(), leader.theta};
}

Pose2 in_formation(const Scenario& s, const TroopSpec& t, std::size_t index, const Pose2& leader) {
  if (index == 0) return leader;
  return in_formation(formation_axles(t.formation, s.sbc.d), index, leader);
}

}  // namespace

Pose2 start_pose(const Scenario& s, const TroopSpec& t, std::size_t index) {
  return in_formation(s, t, index, t.start);
}

Pose2 goal_pose(const Scenario& s, const TroopSpec& t, std::size_t index) {
  return in_formation(s, t, index, {t.target.x(), t.target.y(), route_heading(t)});
}

std::vector<Pose2> goal_poses(const Scenario& s, const TroopSpec& t) {
  const std::vector<Vec2> axles = formation_axles(t.formation, s.sbc.d);
  const Pose2 leader{t.target.x(), t.target.y(), route_heading(t)};
  std::vector<Pose2> out;
  out.reserve(t.robots.size());
  for (std::size_t i = 0; i < t.robots.size(); ++i) out.push_back(in_formation(axles, i, leader));
  return out;
}

double route_heading(const TroopSpec& t) {
  const Vec2 r = t.target - t.start.position();
  return std::atan2(r.y(), r.x());
}

Vec2 route_direction(const TroopSpec& t) {
  const double h = route_heading(t);
  return {std::cos(h), std::sin(h)};
}

const char* to_string(Strategy s) {
  switch (s) {
    case Strategy::lorenz:
      return "lorenz";
    case Strategy::none:
      return "none";
    case Strategy::keep_right:
      return "keep-right";
  }
  return "unknown";
}

std::optional<Strategy> parse_strategy(const std::string& name) {
  if (name == "lorenz") return Strategy::lorenz;
  if (name == "none") return Strategy::none;
  if (name == "keep-right") return Strategy::keep_right;
  return std::nullopt;
}

const char* to_string(CoordinatorMode m) {
  switch (m) {
    case CoordinatorMode::automatic:
      return "auto";
    case CoordinatorMode::on:
      return "on";
    case CoordinatorMode::off:
      return "off";
  }
  return "unknown";
}

std::optional<CoordinatorMode> parse_coordinator_mode(const std::string& name) {
  if (name == "auto") return CoordinatorMode::automatic;
  if (name == "on") return CoordinatorMode::on;
  if (name == "off") return CoordinatorMode::off;
  return std::nullopt;
}

bool has_clusters(const Scenario& s) {
  return s.troops.size() > 2;
}

bool wants_coordinator(const Scenario& s) {
  switch (s.coordinator) {
    case CoordinatorMode::on:
      return true;
    case CoordinatorMode::off:
      return false;
    case CoordinatorMode::automatic:
      break;
  }
  return has_clusters(s);
}

}  // namespace shoal
