// The `generate` section (scenario_generator.h, docs/scenario.md).
//
// A block is read with the loader's own helpers, and expanded only when every
// key of its own is valid; its cruise_speed and formation are not read here at
// all but handed on, node for node, to each troop it makes, so that the troop
// reader checks them with the very rules (and defaults) of a written troop.
#include "scenario/scenario_generator.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "geometry/angle.h"
#include "text/number_text.h"

namespace shoal {

using namespace scenario_yaml;

namespace {

constexpr std::uint64_t kMaxId = std::numeric_limits<std::uint32_t>::max();

/// A leader's straight route, as a troop map gives it.
struct Route {
  Vec2 start;
  Vec2 target;
  double heading = 0;
};

/// Keys every kind of block has, besides its own.
struct Common {
  std::uint64_t size = 0;
  Vec2 origin = Vec2::Zero();
  double heading = 0;
  std::uint64_t lanes = 0;
  double spacing = 0;  ///< between lanes (m)
};

YAML::Node point(const Vec2& p) {
  YAML::Node n(YAML::NodeType::Map);
  n["x"] = text::round_trip(p.x());  // the troop reader gets the very value back
  n["y"] = text::round_trip(p.y());
  return n;
}

YAML::Node troop_node(const MapReader& m, std::uint64_t id, std::uint64_t first_robot,
                      std::uint64_t size, const Route& r) {
  YAML::Node t(YAML::NodeType::Map);
  t["id"] = std::to_string(id);
  YAML::Node robots(YAML::NodeType::Sequence);
  for (std::uint64_t k = 0; k < size; ++k) robots.push_back(std::to_string(first_robot + k));
  t["robots"] = robots;
  YAML::Node start = point(r.start);
  start["heading"] = text::round_trip(r.heading);
  t["start"] = start;
  t["target"] = point(r.target);
  // Shared, not copied: the troop reader then points at the block's own keys.
  if (const auto v = m.get("cruise_speed")) t["cruise_speed"] = v->node;
  if (const auto v = m.get("formation")) t["formation"] = v->node;
  return t;
}

/// A required integer in [lo, hi]; `what` names it in the message.
std::optional<std::uint64_t> count_key(Checker& c, const MapReader& m, const std::string& key,
                                       std::uint64_t lo, std::uint64_t hi,
                                       const std::string& what) {
  const std::string expect =
      "an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
  const auto v = m.require(key, expect + ", " + what);
  return v ? integer(c, *v, expect, lo, hi) : std::nullopt;
}

/// A required length (m).
std::optional<double> length_key(Checker& c, const MapReader& m, const std::string& key,
                                 const std::string& what) {
  const auto v = m.require(key, kLength + ", " + what);
  return v ? number(c, *v, kLength, kIsLength) : std::nullopt;
}

/// An optional length (m), `fallback` when absent.
std::optional<double> length_key(Checker& c, const MapReader& m, const std::string& key,
                                 double fallback) {
  const auto v = m.get(key);
  return v ? number(c, *v, kLength, kIsLength) : fallback;
}

std::optional<Vec2> origin_key(Checker& c, const MapReader& m) {
  const auto v = m.get("origin");
  if (!v) return Vec2::Zero();
  const MapReader mo(c, *v, {"x", "y"}, "a point map");
  if (!mo.ok()) return std::nullopt;
  std::optional<double> x, y;
  if (const auto vx = mo.require("x", kCoordinate)) x = number(c, *vx, kCoordinate, kIsCoordinate);
  if (const auto vy = mo.require("y", kCoordinate)) y = number(c, *vy, kCoordinate, kIsCoordinate);
  if (!x || !y) return std::nullopt;
  return Vec2(*x, *y);
}

/// size, origin and heading; nullopt when any is invalid.
std::optional<Common> common_keys(Checker& c, const MapReader& m) {
  const auto size = count_key(c, m, "size", 1, kMaxTroopRobots, "robots per troop");
  const auto origin = origin_key(c, m);
  std::optional<double> heading = 0.0;
  if (const auto v = m.get("heading")) heading = number(c, *v, "a number (rad)", kAny);
  if (!size || !origin || !heading) return std::nullopt;
  Common k;
  k.size = *size;
  k.origin = *origin;
  k.heading = wrap_pi(*heading);
  return k;
}

/// The lanes' direction and the way they stack (to the left of it).
std::pair<Vec2, Vec2> axes(double heading) {
  const Vec2 u(std::cos(heading), std::sin(heading));
  return {u, Vec2(-u.y(), u.x())};
}

std::optional<std::vector<Route>> lanes(Checker& c, const MapReader& m, Common* k) {
  const auto count = count_key(c, m, "count", 1, kMaxGeneratedRobots, "the number of troops");
  const auto spacing = length_key(c, m, "spacing", "the distance between lanes");
  const auto length = length_key(c, m, "length", "the distance each troop drives");
  const auto common = common_keys(c, m);
  if (!count || !spacing || !length || !common) return std::nullopt;
  *k = *common;
  k->lanes = *count;
  k->spacing = *spacing;
  const auto [u, left] = axes(k->heading);
  std::vector<Route> out;
  for (std::uint64_t i = 0; i < *count; ++i) {
    const Vec2 start = k->origin + static_cast<double>(i) * *spacing * left;
    out.push_back({start, start + *length * u, k->heading});
  }
  return out;
}

std::optional<std::vector<Route>> head_on_pairs(Checker& c, const MapReader& m, Common* k) {
  const auto pairs = count_key(c, m, "pairs", 1, kMaxGeneratedRobots / 2, "the number of pairs");
  const auto gap = length_key(c, m, "gap", "the distance between a pair's two starts");
  const auto spacing = length_key(c, m, "spacing", kHeadOnPairSpacing);
  const auto common = common_keys(c, m);
  if (!pairs || !gap || !spacing || !common) return std::nullopt;
  // Each troop drives to the other's start unless told otherwise.
  const auto length = length_key(c, m, "length", *gap);
  if (!length) return std::nullopt;
  *k = *common;
  k->lanes = *pairs;
  k->spacing = *spacing;
  const auto [u, left] = axes(k->heading);
  const double back = wrap_pi(k->heading + kPi);
  std::vector<Route> out;
  for (std::uint64_t i = 0; i < *pairs; ++i) {
    const Vec2 mid = k->origin + static_cast<double>(i) * *spacing * left;
    const Vec2 a = mid - 0.5 * *gap * u, b = mid + 0.5 * *gap * u;
    out.push_back({a, a + *length * u, k->heading});
    out.push_back({b, b - *length * u, back});
  }
  return out;
}

/// The ids the block's troops would take, checked against the id range and
/// the section's robot budget.
bool ids_fit(Checker& c, const Value& at, const GeneratedIds& next, std::uint64_t troops,
             std::uint64_t robots, std::uint64_t budget) {
  if (robots > budget) {
    c.error(at, "expected at most " + std::to_string(kMaxGeneratedRobots) +
                    " generated robots in all, got " + std::to_string(robots) +
                    " robots here with only " + std::to_string(budget) + " left");
    return false;
  }
  if (next.troop - 1 + troops > kMaxId || next.robot - 1 + robots > kMaxId) {
    c.error(at, "expected troop and robot ids <= " + std::to_string(kMaxId) +
                    ": generated ids continue after the largest written out (next troop " +
                    std::to_string(next.troop) + ", next robot " + std::to_string(next.robot) +
                    ")");
    return false;
  }
  return true;
}

std::optional<GeneratedBlock> expand_block(Checker& c, const Value& item, GeneratedIds* next,
                                           std::uint64_t* budget) {
  const MapReader kind(c, item, {"lanes", "head_on_pairs"}, "a generator map with one kind");
  if (!kind.ok()) return std::nullopt;
  const auto vl = kind.get("lanes"), vh = kind.get("head_on_pairs");
  if (vl && vh) {
    c.error(item,
            "expected one kind of generator per list entry, got both lanes and "
            "head_on_pairs (write each block as its own entry)");
    return std::nullopt;
  }
  if (!vl && !vh) {
    // Keys of another name were reported as unknown already, with the kinds.
    if (item.node.size() == 0)
      c.error(item, "expected one of the keys lanes, head_on_pairs, got an empty map");
    return std::nullopt;
  }
  const Value at = vl ? *vl : *vh;
  const MapReader m = vl ? MapReader(c, at,
                                     {"count", "size", "spacing", "length", "origin", "heading",
                                      "cruise_speed", "formation"},
                                     "a lanes map")
                         : MapReader(c, at,
                                     {"pairs", "size", "gap", "length", "spacing", "origin",
                                      "heading", "cruise_speed", "formation"},
                                     "a head_on_pairs map");
  if (!m.ok()) return std::nullopt;
  Common k;
  const auto routes = vl ? lanes(c, m, &k) : head_on_pairs(c, m, &k);
  if (!routes) return std::nullopt;
  const std::uint64_t robots = routes->size() * k.size;
  if (!ids_fit(c, at, *next, routes->size(), robots, *budget)) return std::nullopt;
  GeneratedBlock b{at, {}, m.get("spacing").value_or(at), k.lanes, k.spacing};
  for (const Route& r : *routes) {
    b.troops.push_back(troop_node(m, next->troop++, next->robot, k.size, r));
    next->robot += k.size;
  }
  *budget -= robots;
  return b;
}

}  // namespace

std::vector<GeneratedBlock> expand_generate(Checker& c, const Value& v, GeneratedIds first) {
  if (!v.node.IsSequence() || v.node.size() == 0) {
    c.error(v, "expected a non-empty list of generator blocks (lanes, head_on_pairs), got " +
                   (v.node.IsSequence() ? std::string("an empty list") : describe(v.node)));
    return {};
  }
  std::vector<GeneratedBlock> out;
  std::uint64_t budget = kMaxGeneratedRobots;
  std::size_t k = 0;
  for (const auto& item : v.node) {
    const Value vi{item, item.Mark(), index_path(v.path, k++)};
    if (auto b = expand_block(c, vi, &first, &budget)) out.push_back(std::move(*b));
  }
  return out;
}

void check_lane_room(Checker& c, const Scenario& s, const TroopSpec& t, const GeneratedBlock& b) {
  if (b.lanes < 2) return;
  double half = 0;  // farthest robot from the lane
  for (const Vec2& p : formation_axles(t.formation, s.sbc.d))
    half = std::max(half, std::abs(p.y()));
  const double clearance = 2 * s.drive.body_radius + 2 * s.avoidance.d_avoid;
  const double need = 2 * half + clearance;
  if (b.lane_spacing < need)
    c.error(b.spacing, "expected lanes at least " + num(need) + " m apart (the formation's width " +
                           num(2 * half) + " m + 2*body_radius + 2*d_avoid = " + num(clearance) +
                           " m, as between teammates), got " + num(b.lane_spacing));
}

}  // namespace shoal
