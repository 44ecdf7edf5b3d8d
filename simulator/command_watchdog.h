#pragma once
// The simulator's command watchdog (realtime only): a robot whose newest
// command is older than the scenario's command_watchdog is stopped, wheels 0,
// rather than driven blind on a command computed from where it used to be
// (before, a paused agent's robot drove on for the whole loss timeout). It
// drives again on the first fresh command. Every stop is an episode the report
// lists, with how it ended: the robot rejoined, was declared lost, or the run
// ended first.
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "model/robot_state.h"

namespace shoal {

/// Empty when a scenario's command_watchdog fits the run's loss timeout: in
/// (0, loss timeout), so a silent robot is stopped before it is lost; else
/// the message saying so, naming the file.
std::string watchdog_range_error(const std::string& file, double watchdog_s, double loss_timeout_s);

class CommandWatchdog {
 public:
  /// limit_s: the scenario's command_watchdog; period_s: the realtime tick period.
  CommandWatchdog(double limit_s, double period_s);

  /// Whether `robot` may be driven at tick k on its newest command, stamped
  /// `newest` (nullopt: none yet); false: the simulator stops it this tick.
  bool allows(RobotId robot, Tick k, std::optional<Tick> newest);
  /// The simulator declared `robot` lost at tick k: a stop in course ends so.
  void lost(RobotId robot, Tick k);
  /// The run ended at tick k: stops in course end so.
  void run_over(Tick k);

  std::uint64_t stops() const { return stops_; }
  std::uint64_t stopped_ticks() const { return stopped_ticks_; }
  /// {limit_s, stops, stopped_ticks, robots: {"<id>": {stops, stopped_ticks,
  /// episodes: [{from_tick, to_tick, outcome}]}}}: to_tick is the first tick
  /// it drove again (rejoined), the tick it was lost, or the last tick.
  nlohmann::json report() const;

 private:
  struct Episode {
    Tick from = 0, to = 0;
    const char* outcome = nullptr;  ///< nullptr while the robot is stopped
  };
  struct Robot {
    std::uint64_t stopped_ticks = 0;
    std::vector<Episode> episodes;
    bool stopped() const { return !episodes.empty() && !episodes.back().outcome; }
  };
  void end(Robot& r, Tick k, const char* outcome);

  double limit_s_, period_s_;
  std::map<RobotId, Robot> robots_;
  std::uint64_t stops_ = 0, stopped_ticks_ = 0;
};

}  // namespace shoal
