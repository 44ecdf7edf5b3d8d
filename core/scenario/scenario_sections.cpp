// The scenario's parameter sections (scenario_sections.h).
#include "scenario/scenario_sections.h"

#include "geometry/angle.h"

namespace shoal::scenario_yaml {

void read_robot(Checker& c, const Value& v, DriveLimits* d, Validity* ok) {
  const MapReader m(c, v, {"body_radius", "half_axle", "wheel_speed_max", "v_max", "v_min"},
                    "a map of drive limits");
  if (!m.ok()) {
    ok->geometry = ok->v_max = false;
    return;
  }
  ok->geometry &= opt_number(c, m, "body_radius", kLength, kIsLength, &d->body_radius);
  opt_number(c, m, "half_axle", kLength, kIsLength, &d->half_axle);
  bool vmax_given = false, vmin_given = false;
  const bool wheel_ok = opt_number(
      c, m, "wheel_speed_max", "a number in (0, " + num(kMaxWheelSpeed) + "] (m/s)",
      [](double x) { return x > 0 && x <= kMaxWheelSpeed; }, &d->wheel_speed_max);
  d->v_max = d->wheel_speed_max;  // default: the wheels' limit
  ok->v_max = opt_number(c, m, "v_max", kPositive + " (m/s)", kIsPositive, &d->v_max, &vmax_given);
  if (!vmax_given) ok->v_max = wheel_ok;
  // The paper's V_m = wheel_speed_max / (1 + b |kappa|) is wheel_speed_max on a
  // straight path: no robot of the model drives faster.
  if (vmax_given && ok->v_max && wheel_ok && d->v_max > d->wheel_speed_max) {
    c.error(*m.get("v_max"),
            "expected a number > 0 and <= wheel_speed_max = " + num(d->wheel_speed_max) +
                " m/s (V_m on a straight path), got " + num(d->v_max));
    ok->v_max = false;
  }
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
      ok->geometry &= opt_number(c, ms, "d", kLength, kIsLength, &sbc->d);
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
      opt_number(c, m, "ray_range", kLength, kIsLength, &a->ray_range, &range_given);
  const bool avoid_ok = opt_number(c, m, "d_avoid", kLength, kIsLength, &a->d_avoid, &avoid_given);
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

void read_method(Checker& c, const Value& v, const DriveLimits& d, MethodParams* p, Validity* ok) {
  const MapReader m(c, v, {"arrive_radius", "arrive_speed", "final_gain", "r_proximity"},
                    "a map of method parameters");
  if (!m.ok()) {
    ok->geometry = false;
    return;
  }
  opt_number(c, m, "arrive_radius", kLength, kIsLength, &p->arrive_radius);
  bool speed_given = false;
  if (opt_number(c, m, "arrive_speed", kPositive + " (m/s)", kIsPositive, &p->arrive_speed,
                 &speed_given) &&
      speed_given && ok->v_max && p->arrive_speed > d.v_max)
    c.error(*m.get("arrive_speed"), "expected " + kPositive + " and <= v_max = " + num(d.v_max) +
                                        " m/s, got " + num(p->arrive_speed));
  opt_number(c, m, "final_gain", kPositive + " (1/s)", kIsPositive, &p->final_gain);
  ok->geometry &= opt_number(c, m, "r_proximity", kLength, kIsLength, &p->r_proximity);
}

}  // namespace shoal::scenario_yaml
