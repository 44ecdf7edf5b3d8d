// Scenario YAML loading and validation (docs/scenario.md is the user's view).
//
// The whole file is checked: every problem becomes one ScenarioError, an
// invalid value keeps its default so that later checks can go on, and checks
// that combine several values (v_min < v_max, formation geometry, ...) run only
// when all the values they use are valid, so that one mistake is reported once.
#include "scenario/scenario_loader.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <limits>
#include <map>
#include <numeric>
#include <optional>
#include <sstream>
#include <string_view>
#include <utility>

#include "geometry/angle.h"
#include "scenario/random_troops.h"
#include "scenario/scenario_generator.h"
#include "scenario/yaml_checks.h"
#include "scenario/yaml_documents.h"

namespace shoal {

std::string ScenarioError::format() const {
  std::string out = file;
  if (line > 0) out += ":" + std::to_string(line) + ":" + std::to_string(column);
  out += ": ";
  if (!key.empty()) out += key + ": ";
  out += message;
  return out;
}

namespace {

std::string join_errors(const std::vector<ScenarioError>& errors) {
  if (errors.empty()) return "invalid scenario";
  std::string out;
  for (const auto& e : errors) {
    if (!out.empty()) out += '\n';
    out += e.format();
  }
  return out;
}

}  // namespace

ScenarioInvalid::ScenarioInvalid(std::vector<ScenarioError> errors)
    : std::runtime_error(join_errors(errors)), errors_(std::move(errors)) {}

namespace {

constexpr double kMinRouteLength = 1e-3;  // m: target must be this far from start

using namespace scenario_yaml;

// ---------------------------------------------------------------- sections ---

struct Validity {
  bool geometry = true;  ///< body_radius, d_avoid, sbc.d, r_proximity all valid
  bool v_max = true;
};

void read_robot(Checker& c, const Value& v, DriveLimits* d, Validity* ok) {
  const MapReader m(c, v, {"body_radius", "half_axle", "wheel_speed_max", "v_max", "v_min"},
                    "a map of drive limits");
  if (!m.ok()) {
    ok->geometry = ok->v_max = false;
    return;
  }
  ok->geometry &= opt_number(c, m, "body_radius", kPositive + " (m)", kIsPositive, &d->body_radius);
  opt_number(c, m, "half_axle", kPositive + " (m)", kIsPositive, &d->half_axle);
  bool vmax_given = false, vmin_given = false;
  const bool wheel_ok =
      opt_number(c, m, "wheel_speed_max", kPositive + " (m/s)", kIsPositive, &d->wheel_speed_max);
  d->v_max = d->wheel_speed_max;  // default: the wheels' limit
  ok->v_max = opt_number(c, m, "v_max", kPositive + " (m/s)", kIsPositive, &d->v_max, &vmax_given);
  if (!vmax_given) ok->v_max = wheel_ok;
  const bool vmin_ok =
      opt_number(c, m, "v_min", "a number >= 0 (m/s)", kNonNegative, &d->v_min, &vmin_given);
  if (ok->v_max && vmin_ok && !(d->v_min < d->v_max)) {
    const char* at = vmin_given ? "v_min" : vmax_given ? "v_max" : "wheel_speed_max";
    const Value where = m.get(at).value_or(v);
    c.error(where, "expected v_min < v_max, got v_min = " + num(d->v_min) +
                       " m/s and v_max = " + num(d->v_max) + " m/s" +
                       (vmax_given ? "" : " (v_max defaults to wheel_speed_max)"));
  }
}

void read_control(Checker& c, const Value& v, SbcGains* sbc, FrenetGains* fr, Validity* ok) {
  const MapReader m(c, v, {"sbc", "frenet"}, "a map of controller gains");
  if (!m.ok()) {
    ok->geometry = false;
    return;
  }
  if (const auto s = m.get("sbc")) {
    const MapReader ms(c, *s, {"a1", "a2", "d"}, "a map of SBC gains");
    if (ms.ok()) {
      opt_number(c, ms, "a1", kPositive + " (1/s)", kIsPositive, &sbc->a1);
      opt_number(c, ms, "a2", kPositive + " (1/s)", kIsPositive, &sbc->a2);
      ok->geometry &= opt_number(c, ms, "d", kPositive + " (m)", kIsPositive, &sbc->d);
    } else {
      ok->geometry = false;
    }
  }
  if (const auto f = m.get("frenet")) {
    const MapReader mf(c, *f, {"k1", "k2", "gamma", "theta_a", "k_delta"},
                       "a map of path-following gains");
    if (mf.ok()) {
      opt_number(c, mf, "k1", kPositive, kIsPositive, &fr->k1);
      opt_number(c, mf, "k2", kPositive, kIsPositive, &fr->k2);
      opt_number(c, mf, "gamma", kPositive, kIsPositive, &fr->gamma);
      opt_number(
          c, mf, "theta_a", "a number in (0, pi/2] (rad)",
          [](double x) { return x > 0 && x <= kPi / 2; }, &fr->theta_a);
      opt_number(c, mf, "k_delta", kPositive + " (1/m)", kIsPositive, &fr->k_delta);
    }
  }
}

void read_sensing(Checker& c, const Value& v, AvoidanceParams* a, Validity* ok) {
  const MapReader m(c, v, {"ray_range", "d_avoid"}, "a map of sensing parameters");
  if (!m.ok()) {
    ok->geometry = false;
    return;
  }
  bool range_given = false, avoid_given = false;
  const bool range_ok =
      opt_number(c, m, "ray_range", kPositive + " (m)", kIsPositive, &a->ray_range, &range_given);
  const bool avoid_ok =
      opt_number(c, m, "d_avoid", kPositive + " (m)", kIsPositive, &a->d_avoid, &avoid_given);
  ok->geometry &= avoid_ok;
  if (range_ok && avoid_ok && !(a->d_avoid < a->ray_range)) {
    const Value where = m.get(avoid_given ? "d_avoid" : "ray_range").value_or(v);
    c.error(where, "expected d_avoid < ray_range, got d_avoid = " + num(a->d_avoid) +
                       " m and ray_range = " + num(a->ray_range) + " m");
  }
}

void read_energy(Checker& c, const Value& v, EnergyParams* e) {
  const MapReader m(c, v, {"p_idle", "k_m", "e0"}, "a map of energy parameters");
  if (!m.ok()) return;
  opt_number(c, m, "p_idle", "a number >= 0 (W)", kNonNegative, &e->p_idle);
  opt_number(c, m, "k_m", "a number >= 0 (W per m/s)", kNonNegative, &e->k_m);
  opt_number(c, m, "e0", kPositive + " (J)", kIsPositive, &e->e0);
}

void read_method(Checker& c, const Value& v, MethodParams* p, Validity* ok) {
  const MapReader m(c, v, {"arrive_radius", "arrive_speed", "final_gain", "r_proximity"},
                    "a map of method parameters");
  if (!m.ok()) {
    ok->geometry = false;
    return;
  }
  opt_number(c, m, "arrive_radius", kPositive + " (m)", kIsPositive, &p->arrive_radius);
  opt_number(c, m, "arrive_speed", kPositive + " (m/s)", kIsPositive, &p->arrive_speed);
  opt_number(c, m, "final_gain", kPositive + " (1/s)", kIsPositive, &p->final_gain);
  ok->geometry &= opt_number(c, m, "r_proximity", kPositive + " (m)", kIsPositive, &p->r_proximity);
}

// ------------------------------------------------------------------ troops ---

/// Where an id was first seen, to name it in a duplicate's error.
struct FirstSeen {
  std::string path;
  int line = 0;
};

struct TroopContext {
  const Scenario* s = nullptr;
  Validity ok;
  std::map<std::uint64_t, FirstSeen> troop_ids, robot_ids;
};

/// A point {x, y[, heading]}; nullopt when x or y is missing or invalid.
std::optional<Vec2> read_point(Checker& c, const Value& v, bool with_heading,
                               std::optional<double>* heading) {
  const MapReader m = with_heading ? MapReader(c, v, {"x", "y", "heading"}, "a point map")
                                   : MapReader(c, v, {"x", "y"}, "a point map");
  if (!m.ok()) return std::nullopt;
  std::optional<double> x, y;
  if (const auto vx = m.require("x", "a number (m)")) x = number(c, *vx, "a number (m)", kAny);
  if (const auto vy = m.require("y", "a number (m)")) y = number(c, *vy, "a number (m)", kAny);
  if (with_heading)
    if (const auto vh = m.get("heading")) *heading = number(c, *vh, "a number (rad)", kAny);
  if (!x || !y) return std::nullopt;
  return Vec2(*x, *y);
}

/// Pairs of robots (indices) whose axles are closer than min_gap.
std::vector<std::pair<std::size_t, std::size_t>> overlapping(const std::vector<Vec2>& axles,
                                                             double min_gap) {
  std::vector<std::pair<std::size_t, std::size_t>> out;
  for (std::size_t i = 0; i < axles.size(); ++i)
    for (std::size_t j = i + 1; j < axles.size(); ++j)
      if ((axles[i] - axles[j]).norm() < min_gap) out.emplace_back(i, j);
  return out;
}

/// Robots (indices) not linked to the leader (index 0), two robots being linked
/// when their axles are closer than link.
std::vector<std::size_t> cut_off(const std::vector<Vec2>& axles, double link) {
  std::vector<std::size_t> parent(axles.size());
  std::iota(parent.begin(), parent.end(), std::size_t{0});
  const auto find = [&](std::size_t i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  };
  for (std::size_t i = 0; i < axles.size(); ++i)
    for (std::size_t j = i + 1; j < axles.size(); ++j)
      if ((axles[i] - axles[j]).norm() < link) parent[find(i)] = find(j);
  std::vector<std::size_t> out;
  for (std::size_t i = 1; i < axles.size(); ++i)
    if (find(i) != find(0)) out.push_back(i);
  return out;
}

/// Formation geometry: no two robots' axles closer than 2 r + 2 d_avoid, and
/// everyone connected to the leader under proximity circles of radius r_p.
/// slots_at[k] locates slot k (custom) or is empty (named shapes: `shape_at`).
void check_geometry(Checker& c, const Scenario& s, const TroopSpec& t, const Value& shape_at,
                    const std::vector<Value>& slots_at, const Value& slots_list) {
  const std::vector<Vec2> axles = formation_axles(t.formation, s.sbc.d);
  const auto robot = [&](std::size_t i) { return std::to_string(t.robots.at(i)); };
  const double min_gap = 2 * s.drive.body_radius + 2 * s.avoidance.d_avoid;
  const std::string rule =
      "axles must be at least 2*body_radius + 2*d_avoid = " + num(min_gap) + " m apart";
  const auto pairs = overlapping(axles, min_gap);
  if (!slots_at.empty()) {
    for (const auto& [i, j] : pairs)
      c.error(slots_at.at(j - 1), "robots " + robot(i) + " and " + robot(j) + " overlap: axles " +
                                      num((axles[i] - axles[j]).norm()) + " m apart, " + rule);
  } else if (!pairs.empty()) {
    std::vector<std::string> names;
    for (const auto& [i, j] : pairs)
      names.push_back("robots " + robot(i) + " and " + robot(j) + " (" +
                      num((axles[i] - axles[j]).norm()) + " m)");
    c.error(shape_at, "slots overlap: " + join(names, ", ") + "; " + rule);
  }
  const double link = 2 * s.method.r_proximity;
  const auto lost = cut_off(axles, link);
  if (!lost.empty()) {
    std::vector<std::string> names;
    for (std::size_t i : lost) names.push_back(robot(i));
    c.error(slots_at.empty() ? shape_at : slots_list,
            "formation is not connected: robot" + std::string(lost.size() > 1 ? "s " : " ") +
                join(names, ", ") + (lost.size() > 1 ? " are" : " is") + " cut off from leader " +
                robot(0) + " (robots are linked when their axles are closer than 2*r_proximity = " +
                num(link) + " m)");
  }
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
  const std::string spacing_expect = kPositive + " (m)";
  if (custom && vsp) {
    c.error(*vsp, "not allowed with shape custom (the slots give the geometry)");
  } else if (!custom && !shape.empty() && !vsp) {
    m.require("spacing", spacing_expect + ", the distance between neighbours");
    ok = false;
  } else if (vsp) {
    if (const auto d = number(c, *vsp, spacing_expect, kIsPositive))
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
        if (const auto vl = ms.require("l", kPositive + " (m)"))
          l = number(c, *vl, kPositive + " (m)", kIsPositive);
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

void read_troop(Checker& c, TroopContext& ctx, const Value& v, TroopSpec* t) {
  const MapReader m(c, v, {"id", "robots", "start", "target", "cruise_speed", "formation"},
                    "a troop map");
  if (!m.ok()) return;
  constexpr std::uint64_t kIdMax = std::numeric_limits<std::uint32_t>::max();
  const std::string id_expect = "an integer >= 0";

  if (const auto vid = m.require("id", id_expect + ", unique among troops")) {
    if (const auto id = integer(c, *vid, id_expect, 0, kIdMax)) {
      t->id = static_cast<TroopId>(*id);
      const auto [it, fresh] =
          ctx.troop_ids.try_emplace(*id, FirstSeen{vid->path, vid->mark.line + 1});
      if (!fresh)
        c.error(*vid, "duplicate troop id " + std::to_string(*id) + " (first used by " +
                          it->second.path + " at line " + std::to_string(it->second.line) + ")");
    }
  }

  bool robots_known = false, ids_ok = false;
  if (const auto vr = m.require("robots", "a non-empty list of robot ids (integers >= 0)")) {
    if (!vr->node.IsSequence() || vr->node.size() == 0) {
      c.error(*vr, "expected a non-empty list of robot ids (integers >= 0), got " +
                       (vr->node.IsSequence() ? std::string("an empty list") : describe(vr->node)));
    } else {
      robots_known = true;
      ids_ok = true;
      std::size_t k = 0;
      for (const auto& item : vr->node) {
        const Value vi{item, item.Mark(), index_path(vr->path, k++)};
        const auto id = integer(c, vi, id_expect, 0, kIdMax);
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

// ----------------------------------------------------------- random troops ---

// Bounded so that a typo (800 for 8) fails at once rather than drawing for
// long; a larger swarm can still be written out.
constexpr std::uint64_t kMaxRandomCount = 100;
// The wire bound of a troop's assignments (shoal.idl), which also keeps the
// ids troop*100+k of two troops apart.
constexpr std::uint64_t kMaxRandomRobots = kMaxTroopRobots;

/// A number > 0 and <= v_max, like a troop's cruise_speed.
std::optional<double> speed(Checker& c, const TroopContext& ctx, const Value& v) {
  const std::string expect = kPositive + " and <= v_max (m/s)";
  const auto x = number(c, v, expect, kIsPositive);
  if (x && ctx.ok.v_max && *x > ctx.s->drive.v_max) {
    c.error(v, "expected " + kPositive + " and <= v_max = " + num(ctx.s->drive.v_max) +
                   " m/s, got " + describe(v.node));
    return std::nullopt;
  }
  return x;
}

/// The troops drawn from the seed (random_troops.h), once every parameter is
/// valid and `troops` is not given as well.
void read_random_troops(Checker& c, TroopContext& ctx, const Value& v, bool troops_given,
                        Scenario* s) {
  if (troops_given)
    c.error(v,
            "not allowed together with troops: give the troops either written out (troops) or "
            "drawn from the seed (random_troops), not both");
  const MapReader m(c, v, {"count", "robots", "arena", "cruise_speed", "spacing"},
                    "a random_troops map");
  if (!m.ok()) return;
  RandomTroops p;
  bool ok = true;

  const std::string count_expect = "an integer in [1, " + std::to_string(kMaxRandomCount) + "]";
  const auto vc = m.require("count", count_expect + ", the number of troops");
  const auto count = vc ? integer(c, *vc, count_expect, 1, kMaxRandomCount) : std::nullopt;
  if (count) p.count = *count;
  const std::string robots_expect = "an integer in [1, " + std::to_string(kMaxRandomRobots) + "]";
  const auto vr = m.require("robots", robots_expect + ", robots per troop");
  const auto robots = vr ? integer(c, *vr, robots_expect, 1, kMaxRandomRobots) : std::nullopt;
  if (robots) p.robots = *robots;
  ok &= count && robots;

  bool arena_ok = false;
  const auto va = m.require("arena", "a map with width and height (m)");
  if (va) {
    const MapReader ma(c, *va, {"width", "height"}, "an arena map");
    if (ma.ok()) {
      std::optional<double> w, h;
      if (const auto vw = ma.require("width", kPositive + " (m)"))
        w = number(c, *vw, kPositive + " (m)", kIsPositive);
      if (const auto vh = ma.require("height", kPositive + " (m)"))
        h = number(c, *vh, kPositive + " (m)", kIsPositive);
      if (w && h) {
        p.width = *w;
        p.height = *h;
        arena_ok = true;
      }
    }
  }
  ok &= arena_ok;

  const auto vs = m.require("cruise_speed", "a map with min and max (m/s)");
  if (vs) {
    const MapReader ms(c, *vs, {"min", "max"}, "a cruise speed range map");
    std::optional<double> lo, hi;
    const auto vlo = ms.ok() ? ms.require("min", kPositive + " and <= v_max (m/s)") : std::nullopt;
    const auto vhi = ms.ok() ? ms.require("max", kPositive + " and <= v_max (m/s)") : std::nullopt;
    if (vlo) lo = speed(c, ctx, *vlo);
    if (vhi) hi = speed(c, ctx, *vhi);
    if (lo && hi && *lo > *hi) {
      c.error(*vhi, "expected max >= min = " + num(*lo) + " m/s, got " + describe(vhi->node));
      hi.reset();
    }
    if (lo && hi) {
      p.speed_min = *lo;
      p.speed_max = *hi;
    }
    ok &= lo && hi;
  } else {
    ok = false;
  }

  const auto vsp = m.require("spacing", kPositive + " (m), the wedge's spacing");
  const auto spacing = vsp ? number(c, *vsp, kPositive + " (m)", kIsPositive) : std::nullopt;
  if (spacing) p.spacing = *spacing;
  ok &= spacing.has_value();

  // The same formation checks as a troop written out with this wedge.
  if (robots && spacing && ctx.ok.geometry && p.robots > 1) {
    TroopSpec t;
    for (std::size_t i = 1; i <= p.robots; ++i) t.robots.push_back(static_cast<RobotId>(100 + i));
    t.formation = make_formation("wedge", p.robots - 1, p.spacing, s->sbc.d);
    const std::size_t before = c.count();
    check_geometry(c, *s, t, *vsp, {}, *vsp);
    ok &= c.count() == before;
  }
  if (!ok || !ctx.ok.geometry) return;

  const double radius = random_troop_radius(p, s->drive.body_radius);
  const std::string formation = "a wedge of " + std::to_string(p.robots) + " robots with spacing " +
                                num(p.spacing) + " m, radius " + num(radius) + " m";
  if (p.width < 2 * radius || p.height < 2 * radius) {
    c.error(*va, "expected an arena at least " + num(2 * radius) +
                     " m wide and high, to hold one formation (" + formation + "), got " +
                     num(p.width) + " x " + num(p.height) + " m");
    return;
  }
  if (troops_given) return;
  auto drawn = generate_random_troops(p, *s);
  if (!drawn) {
    c.error(v, "cannot place " + std::to_string(p.count) + " troops in a " + num(p.width) + " x " +
                   num(p.height) + " m arena from seed " + std::to_string(s->seed) + " in " +
                   std::to_string(kRandomMaxDraws) + " draws: each formation (" + formation +
                   ") must lie inside the arena, " + num(kRandomTroopGap) +
                   " m clear of the others at the start and at the target, " +
                   num(random_start_target_gap(s->drive.body_radius)) +
                   " m clear of the others' targets at its start and of their starts at its "
                   "target, on a route of at least " +
                   num(kRandomMinRoute) + " m; use a larger arena, fewer troops or another seed");
    return;
  }
  s->troops = std::move(drawn->troops);
  s->random_rejected = drawn->rejected;
}

// --------------------------------------------------------------- generate ---

/// One more than the largest id taken, 1 when none is.
std::uint64_t next_id(const std::map<std::uint64_t, FirstSeen>& taken) {
  return taken.empty() ? 1 : taken.rbegin()->first + 1;
}

/// The generated troops (scenario_generator.h), read like written ones. Once
/// a troop of a block has errors the block's other troops are not read: they
/// share its keys and would repeat them.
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

void read_scenario(Checker& c, const YAML::Node& root, Scenario* s) {
  const Value top{root, root.Mark(), ""};
  const MapReader m(
      c, top,
      {"name", "dt", "time_limit", "domain", "seed", "strategy", "coordinator", "robot", "control",
       "sensing", "energy", "method", "troops", "random_troops", "generate"},
      "a scenario map");
  if (!m.ok()) return;

  if (const auto vn = m.require("name", "a non-empty string")) {
    if (!vn->node.IsScalar() || vn->node.Scalar().empty())
      c.error(*vn, "expected a non-empty string, got " +
                       (vn->node.IsScalar() ? std::string("an empty string") : describe(vn->node)));
    else
      s->name = vn->node.Scalar();
  }
  opt_number(c, m, "dt", kPositive + " (s)", kIsPositive, &s->dt);
  opt_number(c, m, "time_limit", kPositive + " (s)", kIsPositive, &s->time_limit);
  if (const auto vd = m.get("domain"))
    if (const auto d = integer(c, *vd, "an integer in [0, 232]", 0, 232))
      s->domain = static_cast<std::uint32_t>(*d);
  if (const auto vs = m.get("seed"))
    if (const auto d =
            integer(c, *vs, "an integer >= 0", 0, std::numeric_limits<std::uint64_t>::max()))
      s->seed = *d;

  if (const auto vs = m.get("strategy")) {
    const auto st = vs->node.IsScalar() ? parse_strategy(vs->node.Scalar()) : std::nullopt;
    if (!st)
      c.error(*vs, "expected one of lorenz, none, keep-right, got " + describe(vs->node));
    else
      s->strategy = *st;
  }
  if (const auto vc = m.get("coordinator")) {
    const auto mode =
        vc->node.IsScalar() ? parse_coordinator_mode(vc->node.Scalar()) : std::nullopt;
    if (!mode)
      c.error(*vc, "expected one of auto, on, off, got " + describe(vc->node));
    else
      s->coordinator = *mode;
  }

  TroopContext ctx;
  ctx.s = s;
  if (const auto v = m.get("robot")) read_robot(c, *v, &s->drive, &ctx.ok);
  if (const auto v = m.get("control")) read_control(c, *v, &s->sbc, &s->frenet, &ctx.ok);
  if (const auto v = m.get("sensing")) read_sensing(c, *v, &s->avoidance, &ctx.ok);
  if (const auto v = m.get("energy")) read_energy(c, *v, &s->energy);
  if (const auto v = m.get("method")) read_method(c, *v, &s->method, &ctx.ok);
  const auto vt = m.get("troops");
  const auto vg = m.get("generate");
  const auto vr = m.get("random_troops");
  if (vt) read_troops(c, ctx, *vt, &s->troops);
  if (vg) read_generate(c, ctx, *vg, vr.has_value(), &s->troops);
  if (vr) read_random_troops(c, ctx, *vr, vt.has_value(), s);
  if (!vt && !vg && !vr)
    m.require("troops",
              "a non-empty list of troops, generate to lay them out, or random_troops to draw "
              "them from the seed");
}

}  // namespace

Scenario parse_scenario(const std::string& text, const std::string& file) {
  Checker c(file);
  const YAML::Mark origin = YAML::Mark();  // 0:0, reported as 1:1
  const std::string top_expect =
      "a map with at least the keys name and troops (see docs/scenario.md)";
  Scenario s;
  try {
    const scenario_yaml::Documents docs = scenario_yaml::load_documents(text);
    if (docs.first.IsNull()) {
      c.error(origin, "", "empty scenario: expected " + top_expect);
    } else if (!docs.first.IsMap()) {
      c.error(origin, "",
              "expected " + top_expect + " at the top level, got " + describe(docs.first));
    } else {
      read_scenario(c, docs.first, &s);
    }
    for (const YAML::Mark& m : docs.others)
      c.error(m, "", "expected a single YAML document, got another one here");
  } catch (const YAML::Exception& e) {
    c.error(e.mark, "", "YAML syntax error: " + e.msg);
  }
  if (!c.empty()) throw ScenarioInvalid(c.take());
  return s;
}

std::string read_text_file(const std::string& path) {
  const auto fail = [&](const std::string& why) {
    ScenarioError e;
    e.file = path;
    e.message = "cannot read the file: " + why;
    return ScenarioInvalid({e});
  };
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw fail("it is a directory");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw fail(std::strerror(errno));
  std::ostringstream out;
  out << in.rdbuf();
  if (in.bad()) throw fail("read error");
  return out.str();
}

Scenario load_scenario_file(const std::string& path) {
  return parse_scenario(read_text_file(path), path);
}

}  // namespace shoal
