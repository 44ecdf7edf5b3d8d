// How a sub-leader drives its bypass: its Lorenz lobe, the turn onto its lane
// and the lane (docs/method.md "Bypass"), to the lane's end, where it holds
// until its troop reunites.
#include <algorithm>

#include "method/bypass_lane.h"
#include "method/follower_room.h"
#include "method/lobe_yield.h"
#include "method/lorenz.h"
#include "method/motion.h"

namespace shoal {
namespace {

// m of its way left: the sub-leader is at its lane's end.
constexpr double kLaneEnd = 0.002;

}  // namespace

Twist TroopMotion::drive_bypass(const RobotState& st, const SubLeaderPlan& sp,
                                const LocalInfo& plan, const std::vector<RobotState>& troop) {
  const Tick split_tick = plan.split_tick;
  if (bypass_for_ != split_tick || !bypass_ || bypass_spot_ != sp.apogee) {
    // A new bypass, or its waiting spot pushed on (method/lobe_yield.h).
    const Bypass b =
        rebuild_bypass(sp.origin, plan.forward, sp.side, plan.sigma, sp.k, sp.i_start, sp.i_end);
    const bool fresh = bypass_for_ != split_tick || !bypass_;
    const double at = fresh ? 0.0 : bypass_->s();
    const double lobe_end = fresh ? 0.0 : lobe_way(b, bypass_spot_).length();
    const double lane = lane_length(sp.apogee, plan.forward, troop_->target);
    bypass_ = PathFollower(bypass_way(b, sp.apogee, plan.forward, lane), scenario_.frenet);
    // A robot that takes a lobe over from a lost sub-leader (a plan of a
    // later tick than the split) is somewhere along its path, not at its start.
    const double window = plan.tick > split_tick ? -1.0 : 0.1;
    if (fresh)
      bypass_->reset(bypass_->path().project(st.pose.position(), 0, window));
    else
      // Its spot pushed on past the apogee, the lane moves out with it: a robot
      // already past the old apogee goes on from where it stands on the new
      // way (kept at its arc length, one at the old lane's end counted as at
      // the new one's, and held in P's way for good).
      bypass_->reset(at < lobe_end ? at : bypass_->path().project(st.pose.position(), lobe_end));
    bypass_for_ = split_tick;
    bypass_spot_ = sp.apogee;
  }
  const double remaining = bypass_->remaining();
  // Hold at the lane's end until the troop's leader calls unification; a
  // lane moved out since (its spot pushed on) is driven to first.
  if (remaining < kLaneEnd) {
    const Vec2 end = bypass_->path().points().back();
    if ((end - st.pose.position()).norm() < kViaReached) return {};
    return drive_at(
        st, end,
        std::min(sp.speed, scenario_.method.final_gain * (end - st.pose.position()).norm() +
                               scenario_.drive.v_min));
  }
  const double top = lobe_speed_ceiling(bypass_->path(), bypass_->s(), scenario_.drive);
  const double ceiling = roomy_speed(std::min(kLobeSpeedShare * scenario_.drive.v_max, top), top,
                                     flock_room(scenario_, *troop_, troop, index_, plan, top));
  const double v = std::min(
      {sp.speed, ceiling, scenario_.method.final_gain * remaining + scenario_.drive.v_min});
  Twist u = bypass_->step(st.pose, v, scenario_.dt);
  if (u.v < 0) u = {};
  return u;
}

}  // namespace shoal
