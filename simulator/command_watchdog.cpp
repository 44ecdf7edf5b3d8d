#include "command_watchdog.h"

#include <cstdio>

namespace shoal {

std::string watchdog_range_error(const std::string& file, double watchdog_s,
                                 double loss_timeout_s) {
  if (watchdog_s > 0 && watchdog_s < loss_timeout_s) return "";
  char b[256];
  std::snprintf(b, sizeof b,
                "%s: command_watchdog: %g s; expected a number in (0, %g) s, below the loss "
                "timeout (--loss-timeout %g)",
                file.c_str(), watchdog_s, loss_timeout_s, loss_timeout_s);
  return b;
}

CommandWatchdog::CommandWatchdog(double limit_s, double period_s)
    : limit_s_(limit_s), period_s_(period_s) {}

bool CommandWatchdog::allows(RobotId robot, Tick k, std::optional<Tick> newest) {
  // Age by the command's stamp, not by when it came: a lagging agent that
  // still sends, but from states long gone, drives as blind as a silent one.
  // With none yet, the age counts from before tick 0.
  const double ticks_old =
      newest && *newest <= k ? static_cast<double>(k - *newest) : static_cast<double>(k) + 1;
  // A hair of tolerance: 0.25 s at 20 Hz is 5 ticks, not 4.999... of them.
  const bool fresh = ticks_old * period_s_ <= limit_s_ + 1e-9;
  Robot& r = robots_[robot];
  if (fresh) {
    if (r.stopped()) end(r, k, "rejoined");
    return true;
  }
  if (!r.stopped()) {
    r.episodes.push_back({k, k, nullptr});
    ++stops_;
  }
  ++r.stopped_ticks;
  ++stopped_ticks_;
  return false;
}

void CommandWatchdog::end(Robot& r, Tick k, const char* outcome) {
  r.episodes.back().to = k;
  r.episodes.back().outcome = outcome;
}

void CommandWatchdog::lost(RobotId robot, Tick k) {
  auto it = robots_.find(robot);
  if (it != robots_.end() && it->second.stopped()) end(it->second, k, "lost");
}

void CommandWatchdog::run_over(Tick k) {
  for (auto& [id, r] : robots_)
    if (r.stopped()) end(r, k, "run_over");
}

nlohmann::json CommandWatchdog::report() const {
  nlohmann::json robots = nlohmann::json::object();
  for (const auto& [id, r] : robots_) {
    if (r.episodes.empty()) continue;
    nlohmann::json episodes = nlohmann::json::array();
    for (const Episode& e : r.episodes)
      episodes.push_back({{"from_tick", e.from},
                          {"to_tick", e.to},
                          {"outcome", e.outcome ? e.outcome : "stopped"}});
    robots[std::to_string(id)] = {
        {"stops", r.episodes.size()}, {"stopped_ticks", r.stopped_ticks}, {"episodes", episodes}};
  }
  return {{"limit_s", limit_s_},
          {"stops", stops_},
          {"stopped_ticks", stopped_ticks_},
          {"robots", robots}};
}

}  // namespace shoal
