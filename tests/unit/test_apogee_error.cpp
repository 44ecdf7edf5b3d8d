// The report's apogee_error: how far a lobe's flock is off its frozen places
// where its sub-leader passes its apogee (world/apogee_error.h).
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "brain_samples.h"
#include "world/apogee_error.h"
#include "world/world.h"

namespace shoal {
namespace {

// The sub-leader (World setup 0) drives +x from the origin, 0.1 m a tick, the
// follower (setup 1) flocks 0.15 m behind its control point's place, and
// at tick `off_at` it stands `off` m to the side of it.
struct FlockRun {
  Scenario s = test::head_on();
  World w = World::from_scenario(s);
  PoseTrails trails = PoseTrails(w.setups().size());
  LocalInfo split;
  SubLeaderPlan sp;

  FlockRun(Tick off_at, double off) {
    const RobotId lead = w.setups()[0].id, follower = w.setups()[1].id;
    for (Tick k = 0; k <= 10; ++k) {
      const double x = 0.1 * static_cast<double>(k);
      trails[0].push_back({x, 0, 0});
      trails[1].push_back({x - 0.15 - s.sbc.d, k == off_at ? off : 0.0, 0});
    }
    split.forward = {1, 0};
    Assignment a;
    a.robot = follower;
    a.role = Role::flock;
    a.ref = lead;
    a.l_d = 0.15;
    a.psi_d = M_PI;
    split.assignments = {a};
    sp.robot = lead;
    sp.apogee = {0.5, 0.05};
  }
};

TEST(ApogeeError, IsTheFlocksErrorWhereItsSubLeaderPassesNearestItsApogee) {
  const FlockRun r(5, 0.02);
  const auto e = apogee_error(r.s, r.w, r.trails, r.split, r.sp, 0, 10);
  ASSERT_TRUE(e);
  EXPECT_NEAR(*e, 0.02, 1e-12);
  // Off its place elsewhere, it counts for nothing.
  const FlockRun elsewhere(8, 0.02);
  const auto none = apogee_error(elsewhere.s, elsewhere.w, elsewhere.trails, elsewhere.split,
                                 elsewhere.sp, 0, 10);
  ASSERT_TRUE(none);
  EXPECT_NEAR(*none, 0.0, 1e-12);
}

TEST(ApogeeError, WithinTheBypassOnly) {
  // The bypass over before tick 5: its nearest tick is its last, 3.
  const FlockRun r(3, 0.04);
  const auto e = apogee_error(r.s, r.w, r.trails, r.split, r.sp, 0, 3);
  ASSERT_TRUE(e);
  EXPECT_NEAR(*e, 0.04, 1e-12);
}

TEST(ApogeeError, LostRobotsAreLeftOut) {
  // The follower lost (at tick 0): its wreck is no flock's error.
  FlockRun follower(5, 0.02);
  follower.w.mark_lost(1);
  EXPECT_FALSE(
      apogee_error(follower.s, follower.w, follower.trails, follower.split, follower.sp, 0, 10));
  // The sub-leader lost: no lobe to judge.
  FlockRun lead(5, 0.02);
  lead.w.mark_lost(0);
  EXPECT_FALSE(apogee_error(lead.s, lead.w, lead.trails, lead.split, lead.sp, 0, 10));
}

TEST(ApogeeError, NoneForASubLeaderWithoutAFlock) {
  FlockRun r(5, 0.02);
  r.split.assignments.front().ref = 999;  // it flocks behind another robot
  EXPECT_FALSE(apogee_error(r.s, r.w, r.trails, r.split, r.sp, 0, 10));
}

}  // namespace
}  // namespace shoal
