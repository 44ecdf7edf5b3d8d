#include "node_rounds.h"

#include <spdlog/spdlog.h>

#include <chrono>

namespace shoal {

int run_rounds(Wakeup& wake, const std::atomic<bool>& stop, const IdleLimit& limit,
               const std::function<Round()>& round) {
  using Clock = std::chrono::steady_clock;
  auto last_data = Clock::now();
  bool stepped_once = false;
  while (!stop) {
    const Round r = round();
    if (r.exit) return *r.exit;
    const auto now = Clock::now();
    if (r.progressed) {
      last_data = now;
      stepped_once = true;
    }
    const double s =
        stepped_once ? limit.idle_timeout_s : limit.idle_timeout_s + limit.scenario_wait_s;
    if (now - last_data > std::chrono::duration<double>(s)) {
      spdlog::error("{} for {} s: the simulator is gone", limit.silence, s);
      return 1;
    }
    wake.wait_until(now + std::chrono::milliseconds(100));
  }
  return 0;
}

bool run_over(run::Phase phase, const RejectCounter& rejects) {
  if (phase != run::Phase::finished && phase != run::Phase::failed) return false;
  spdlog::info("run over (phase {}), {} samples rejected", static_cast<int>(phase),
               rejects.total());
  return true;
}

}  // namespace shoal
