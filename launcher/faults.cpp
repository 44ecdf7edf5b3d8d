#include "faults.h"

#include "scenario/scenario_bounds.h"
#include "text/number_text.h"

#include <cmath>
#include <stdexcept>

namespace shoal {
namespace {

/// Seconds at most: one day, the longest run (core/scenario/scenario_bounds.h).
constexpr double kMaxSeconds = kMaxTimeLimit;

/// All of t as a finite decimal number in [0, kMaxSeconds], or throws (inf and
/// nan included: a stall for ever is a kill).
double non_negative(const std::string& t) {
  std::size_t used = 0;
  const double v = std::stod(t, &used);
  if (used != t.size() || !(v >= 0) || !std::isfinite(v)) throw std::invalid_argument(t);
  return v;
}

}  // namespace

double silence_limit_s(double loss_timeout_s) {
  return loss_timeout_s + 5.0;
}

Fault parse_fault(const std::string& text, bool stall, const Scenario& s, bool coordinator_runs,
                  const std::string& why_no_coordinator) {
  Fault f;
  const std::string flag = stall ? "--stall" : "--kill";
  const std::string form = stall ? "ROBOT@SECONDS:DURATION or coordinator@SECONDS:DURATION, "
                                   "DURATION in (0, 86400] s, e.g. 4@3.5:2"
                                 : "ROBOT@SECONDS, coordinator@SECONDS or sim@SECONDS, e.g. 4@3.5";
  const std::string where = flag + " " + text + ": ";
  try {
    const auto at = text.find('@');
    if (at == std::string::npos) throw std::invalid_argument(text);
    const std::string who = text.substr(0, at);
    if (who == "sim") {
      // A frozen simulator is the whole run paused, not a fault of the swarm.
      if (stall) throw std::invalid_argument(text);
      f.simulator = true;
    } else if (who != "coordinator") {
      std::size_t used = 0;
      const unsigned long robot = std::stoul(who, &used);
      if (used != who.size() || robot == 0 || who[0] == '-' || who[0] == '+')
        throw std::invalid_argument(text);
      f.robot = static_cast<RobotId>(robot);
    }
    std::string when = text.substr(at + 1);
    if (stall) {
      const auto colon = when.find(':');
      if (colon == std::string::npos) throw std::invalid_argument(text);
      f.for_s = non_negative(when.substr(colon + 1));
      when = when.substr(0, colon);
      if (f.for_s <= 0 || f.for_s > kMaxSeconds) throw std::invalid_argument(text);
    }
    f.at_s = non_negative(when);
  } catch (const std::logic_error&) {
    throw std::invalid_argument(where + "expected " + form);
  }
  // The run's clock never gets there: the fault would silently not happen.
  if (f.at_s >= s.time_limit)
    throw std::invalid_argument(where + "at " + text::general(f.at_s) + " s, not before scenario " +
                                s.name + "'s time limit of " + text::general(s.time_limit) + " s");
  if (f.robot == 0 && !f.simulator && !coordinator_runs)
    throw std::invalid_argument(where + "no coordinator runs in scenario " + s.name +
                                why_no_coordinator);
  if (f.robot != 0 && !s.troop_of(f.robot))
    throw std::invalid_argument(flag + ": robot " + std::to_string(f.robot) +
                                " is not in scenario " + s.name);
  return f;
}

}  // namespace shoal
