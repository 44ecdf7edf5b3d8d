#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "model/robot_state.h"
#include "scenario/scenario.h"
#include "shoal.h"

/// The run-level messages of the tick protocol (docs/architecture.md
/// "Start and loss"): the Scenario text the simulator publishes, Ready, RunStatus.
namespace shoal::run {

enum class Phase : std::uint8_t { waiting = 0, running = 1, finished = 2, failed = 3 };
enum class Mode : std::uint8_t { lockstep = 0, realtime = 1 };
const char* to_string(Mode m);

/// A scenario as received: the text validated again on this side, so an agent
/// never acts on a scenario it did not check itself.
struct ReceivedScenario {
  Scenario scenario;
  std::string text, hash, run_id;
  Mode mode = Mode::lockstep;
  double rate_hz = 20;
};

/// Checks bounds and validates the text (throws ScenarioInvalid or std::runtime_error).
ReceivedScenario from_msg(const msg::ScenarioText& m);
/// The Ready of this process: its participant's GUID, its pid, the run and
/// its role ("agent", "coordinator"); an agent adds its robots.
msg::Ready make_ready(const std::string& participant, const std::string& run_id,
                      const std::string& role);
msg::ScenarioText make_scenario_text(const std::string& name, const std::string& text, Mode mode,
                                     double rate_hz, const std::string& run_id);

/// s: how often a coordinator with nothing new to answer sends its last
/// CoordinatorTick again, so that the simulator hears it is alive; well inside
/// any half loss timeout a run uses (simulator/coordinator_silence.h).
inline constexpr double kCoordinatorBeaconSeconds = 0.2;

/// `--lose ROBOT@TICK`: the simulator (or the in-process runner) declares
/// robot ROBOT lost at tick TICK, as it declares a robot whose command does
/// not come (World::mark_lost, stamped TICK), but before RunStatus(TICK) goes
/// out: every robot learns of it from RunStatus(TICK) and RobotState(TICK), the
/// lost robot computes nothing for TICK or after, and nothing it would send
/// from TICK on is heard. Its last command and samples are those of TICK - 1.
struct Loss {
  RobotId robot = 0;
  Tick tick = 0;
};
/// Parses each ROBOT@TICK and checks it against s: ROBOT one of its robots
/// (not the coordinator), TICK a whole number below time_limit / dt, each
/// robot once. Throws std::invalid_argument("--lose VALUE: what was wrong;
/// what was expected").
std::vector<Loss> parse_losses(const std::vector<std::string>& values, const Scenario& s);

}  // namespace shoal::run
