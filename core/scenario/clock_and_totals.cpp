// A scenario's name, clock and totals (clock_and_totals.h).
#include "scenario/clock_and_totals.h"

#include <string>

#include "scenario/scenario_bounds.h"

namespace shoal::scenario_yaml {

void read_name(Checker& c, const MapReader& m, Scenario* s) {
  const std::string expect =
      "a non-empty string of at most " + std::to_string(kMaxScenarioNameLength) + " characters";
  const auto vn = m.require("name", expect);
  if (!vn) return;
  if (!vn->node.IsScalar() || vn->node.Scalar().empty())
    c.error(*vn, "expected " + expect + ", got " +
                     (vn->node.IsScalar() ? std::string("an empty string") : describe(vn->node)));
  else if (vn->node.Scalar().size() > kMaxScenarioNameLength)
    c.error(*vn, "expected " + expect + ", got " + std::to_string(vn->node.Scalar().size()) +
                     " (the name travels in the report and on the wire)");
  else
    s->name = vn->node.Scalar();
}

void read_clock(Checker& c, const MapReader& m, Scenario* s) {
  const bool dt_ok = opt_number(
      c, m, "dt", "a number in [" + num(kMinDt) + ", " + num(kMaxDt) + "] (s)",
      [](double x) { return x >= kMinDt && x <= kMaxDt; }, &s->dt);
  bool limit_given = false;
  const bool limit_ok = opt_number(
      c, m, "time_limit", "a number in (0, " + num(kMaxTimeLimit) + "] (s), one day at most",
      [](double x) { return x > 0 && x <= kMaxTimeLimit; }, &s->time_limit, &limit_given);
  // Below the loss timeout too, which the simulator and `shoal run` check.
  opt_number(
      c, m, "command_watchdog", "a number in (0, " + num(kMaxTimeLimit) + "] (s)",
      [](double x) { return x > 0 && x <= kMaxTimeLimit; }, &s->command_watchdog);
  // A limit shorter than one tick runs no tick at all.
  if (dt_ok && limit_ok && s->time_limit < s->dt) {
    const Value at = *m.get(limit_given ? "time_limit" : "dt");
    c.error(at, "expected time_limit >= dt = " + num(s->dt) + " s (at least one tick), got " +
                    num(s->time_limit));
  }
}

void check_totals(Checker& c, const Value& at, const Scenario& s) {
  const std::size_t robots = s.robot_count();
  if (robots > kMaxScenarioRobots)
    c.error(at, "expected at most " + std::to_string(kMaxScenarioRobots) + " robots in all, got " +
                    std::to_string(robots) + " in " + std::to_string(s.troops.size()) +
                    " troops: a scenario this large cannot start (the simulator keeps one "
                    "WheelCommand instance per robot, " +
                    std::to_string(kMaxScenarioRobots) + " at most)");
}

}  // namespace shoal::scenario_yaml
