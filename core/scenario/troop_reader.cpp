// Troops written out and generated (troop_reader.h).
#include "scenario/troop_reader.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include "geometry/angle.h"
#include "scenario/formation_checks.h"
#include "scenario/scenario_generator.h"

namespace shoal::scenario_yaml {
namespace {

constexpr double kMinRouteLength = 1e-3;  // m: target must be this far from start

/// A point {x, y[, heading]}; nullopt when x or y is missing or invalid.
std::optional<Vec2> read_point(Checker& c, const Value& v, bool with_heading,
                               std::optional<double>* heading) {
  const MapReader m = with_heading ? MapReader(c, v, {"x", "y", "heading"}, "a point map")
                                   : MapReader(c, v, {"x", "y"}, "a point map");
  if (!m.ok()) return std::nullopt;
  std::optional<double> x, y;
  if (const auto vx = m.require("x", kCoordinate)) x = number(c, *vx, kCoordinate, kIsCoordinate);
  if (const auto vy = m.require("y", kCoordinate)) y = number(c, *vy, kCoordinate, kIsCoordinate);
  if (with_heading)
    if (const auto vh = m.get("heading")) *heading = number(c, *vh, "a number (rad)", kAny);
  if (!x || !y) return std::nullopt;
  return Vec2(*x, *y);
}

/// The formation of a troop with n robots (n unknown: robots_known false).
void read_formation(Checker& c, TroopContext& ctx, const Value& v, TroopSpec* t, bool robots_known,
                    bool ids_ok) {
  const MapReader m(c, v, {"shape", "spacing", "slots"}, "a formation map");
  if (!m.ok()) return;
  const std::size_t followers = t->robots.empty() ? 0 : t->robots.size() - 1;
  bool ok = true;

  std::string shape;
  static const std::vector<std::string> kShapes = {"wedge", "line", "column", "custom"};
  const std::string shape_expect = "one of wedge, line, column, custom";
  if (const auto vs = m.require("shape", shape_expect)) {
    if (vs->node.IsScalar() &&
        std::find(kShapes.begin(), kShapes.end(), vs->node.Scalar()) != kShapes.end()) {
      shape = vs->node.Scalar();
    } else {
      c.error(*vs, "expected " + shape_expect + ", got " + describe(vs->node));
    }
  }
  if (shape.empty()) ok = false;
  const bool custom = shape == "custom";

  // spacing: required for a named shape, rejected for custom.
  double spacing = 0;
  const auto vsp = m.get("spacing");
  const std::string spacing_expect = kLength;
  if (custom && vsp) {
    c.error(*vsp, "not allowed with shape custom (the slots give the geometry)");
  } else if (!custom && !shape.empty() && !vsp) {
    m.require("spacing", spacing_expect + ", the distance between neighbours");
    ok = false;
  } else if (vsp) {
    if (const auto d = number(c, *vsp, spacing_expect, kIsLength))
      spacing = *d;
    else
      ok = false;
  }

  // slots: required for custom, rejected otherwise.
  std::vector<Slot> slots;
  std::vector<Value> slot_values;
  const auto vsl = m.get("slots");
  if (!custom && !shape.empty() && vsl) {
    c.error(*vsl, "only allowed with shape custom (shape " + shape + " derives its slots from " +
                      "spacing)");
  } else if (custom && !vsl) {
    m.require("slots", "a list of {l, psi}, one per follower");
    ok = false;
  } else if (vsl) {
    if (!vsl->node.IsSequence()) {
      c.error(*vsl, "expected a list of {l, psi}, got " + describe(vsl->node));
      ok = false;
    } else {
      std::size_t k = 0;
      for (const auto& item : vsl->node) {
        const Value vi{item, item.Mark(), index_path(vsl->path, k++)};
        slot_values.push_back(vi);
        const MapReader ms(c, vi, {"l", "psi"}, "a slot map");
        if (!ms.ok()) {
          ok = false;
          continue;
        }
        std::optional<double> l, psi;
        if (const auto vl = ms.require("l", kLength)) l = number(c, *vl, kLength, kIsLength);
        if (const auto vp = ms.require("psi", "a number (rad)"))
          psi = number(c, *vp, "a number (rad)", kAny);
        if (l && psi)
          slots.push_back({*l, *psi});
        else
          ok = false;
      }
      if (custom && robots_known && slot_values.size() != followers) {
        c.error(*vsl, "expected exactly " + std::to_string(followers) +
                          " slots (one per follower: robots - 1), got " +
                          std::to_string(slot_values.size()));
        ok = false;
      }
    }
  }

  if (!ok || !robots_known) return;
  if (custom) {
    t->formation.shape = "custom";
    t->formation.slots = std::move(slots);
  } else {
    t->formation = make_formation(shape, followers, spacing, ctx.s->sbc.d);
  }
  if (ids_ok && ctx.ok.geometry && followers > 0)
    check_geometry(c, *ctx.s, *t, vsp.value_or(v), custom ? slot_values : std::vector<Value>{},
                   vsl.value_or(v));
}

/// One more than the largest id taken, 1 when none is.
std::uint64_t next_id(const std::map<std::uint64_t, FirstSeen>& taken) {
  return taken.empty() ? 1 : taken.rbegin()->first + 1;
}

}  // namespace

void read_troop(Checker& c, TroopContext& ctx, const Value& v, TroopSpec* t) {
  const MapReader m(c, v, {"id", "robots", "start", "target", "cruise_speed", "formation"},
                    "a troop map");
  if (!m.ok()) return;
  // Ids from 1: 0 stands for "none" in the messages (GroupInfo's plan_against)
  // and for the coordinator in --kill and --stall.
  constexpr std::uint64_t kIdMax = std::numeric_limits<std::uint32_t>::max();
  const std::string id_expect = "an integer in [1, " + std::to_string(kIdMax) + "]";

  if (const auto vid = m.require("id", id_expect + ", unique among troops")) {
    if (const auto id = integer(c, *vid, id_expect, 1, kIdMax)) {
      t->id = static_cast<TroopId>(*id);
      const auto [it, fresh] =
          ctx.troop_ids.try_emplace(*id, FirstSeen{vid->path, vid->mark.line + 1});
      if (!fresh)
        c.error(*vid, "duplicate troop id " + std::to_string(*id) + " (first used by " +
                          it->second.path + " at line " + std::to_string(it->second.line) + ")");
    }
  }

  bool robots_known = false, ids_ok = false;
  if (const auto vr = m.require("robots", "a non-empty list of robot ids (integers >= 1)")) {
    if (!vr->node.IsSequence() || vr->node.size() == 0) {
      c.error(*vr, "expected a non-empty list of robot ids (integers >= 1), got " +
                       (vr->node.IsSequence() ? std::string("an empty list") : describe(vr->node)));
    } else if (vr->node.size() > kMaxTroopRobots) {
      c.error(*vr, "expected at most " + std::to_string(kMaxTroopRobots) +
                       " robots in a troop (the wire's bound), got " +
                       std::to_string(vr->node.size()));
    } else {
      robots_known = true;
      ids_ok = true;
      std::size_t k = 0;
      for (const auto& item : vr->node) {
        const Value vi{item, item.Mark(), index_path(vr->path, k++)};
        const auto id = integer(c, vi, id_expect, 1, kIdMax);
        t->robots.push_back(id ? static_cast<RobotId>(*id) : 0);
        if (!id) {
          ids_ok = false;
          continue;
        }
        const auto [it, fresh] =
            ctx.robot_ids.try_emplace(*id, FirstSeen{vi.path, vi.mark.line + 1});
        if (!fresh) {
          c.error(vi, "duplicate robot id " + std::to_string(*id) + " (first used by " +
                          it->second.path + " at line " + std::to_string(it->second.line) +
                          "); robot ids must be unique across the scenario");
          ids_ok = false;
        }
      }
    }
  }

  std::optional<Vec2> start, target;
  std::optional<double> heading;
  if (const auto vs = m.require("start", "a map with x, y (m) and optional heading (rad)"))
    start = read_point(c, *vs, true, &heading);
  const auto vt = m.require("target", "a map with x, y (m)");
  if (vt) target = read_point(c, *vt, false, nullptr);
  if (start) {
    t->start.x = start->x();
    t->start.y = start->y();
  }
  if (target) t->target = *target;
  if (start && target) {
    const Vec2 route = *target - *start;
    if (route.norm() < kMinRouteLength)
      c.error(*vt, "expected a target at least 1 mm from start (" + num(start->x()) + ", " +
                       num(start->y()) + "), got (" + num(target->x()) + ", " + num(target->y()) +
                       ")");
    t->start.theta = heading ? wrap_pi(*heading) : std::atan2(route.y(), route.x());
  } else if (heading) {
    t->start.theta = wrap_pi(*heading);
  }

  const std::string speed_expect = kPositive + " and <= v_max (m/s)";
  if (const auto vc = m.require("cruise_speed", speed_expect)) {
    if (const auto v_c = number(c, *vc, speed_expect, kIsPositive)) {
      t->cruise_speed = *v_c;
      if (ctx.ok.v_max && *v_c > ctx.s->drive.v_max)
        c.error(*vc, "expected " + kPositive + " and <= v_max = " + num(ctx.s->drive.v_max) +
                         " m/s, got " + describe(vc->node));
    }
  }

  const auto vf = m.get("formation");
  if (vf) {
    read_formation(c, ctx, *vf, t, robots_known, ids_ok);
  } else if (robots_known && t->robots.size() > 1) {
    m.require("formation", "a formation map (shape, spacing or slots) for a troop of " +
                               std::to_string(t->robots.size()) + " robots");
  } else {
    t->formation.shape = "custom";  // a lone robot: no slots
  }
}

void read_troops(Checker& c, TroopContext& ctx, const Value& v, std::vector<TroopSpec>* troops) {
  if (!v.node.IsSequence() || v.node.size() == 0) {
    c.error(v, "expected a non-empty list of troops, got " +
                   (v.node.IsSequence() ? std::string("an empty list") : describe(v.node)));
    return;
  }
  std::size_t k = 0;
  for (const auto& item : v.node) {
    const Value vi{item, item.Mark(), index_path(v.path, k++)};
    TroopSpec t;
    read_troop(c, ctx, vi, &t);
    troops->push_back(std::move(t));
  }
}

void read_generate(Checker& c, TroopContext& ctx, const Value& v, bool random_given,
                   std::vector<TroopSpec>* troops) {
  if (random_given)
    c.error(v,
            "not allowed together with random_troops: generate troops next to written-out "
            "ones (troops), not next to drawn ones");
  const GeneratedIds first{next_id(ctx.troop_ids), next_id(ctx.robot_ids)};
  for (const GeneratedBlock& b : expand_generate(c, v, first)) {
    for (std::size_t k = 0; k < b.troops.size(); ++k) {
      const std::size_t before = c.count();
      TroopSpec t;
      read_troop(c, ctx, {b.troops[k], b.at.mark, b.at.path}, &t);
      c.place_unplaced(before, b.at.mark);
      const bool clean = c.count() == before;
      if (clean && k == 0 && ctx.ok.geometry) check_lane_room(c, *ctx.s, t, b);
      troops->push_back(std::move(t));
      if (!clean) break;
    }
  }
}

}  // namespace shoal::scenario_yaml
