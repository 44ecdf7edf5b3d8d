// Unit tests of core/world/run_recorder: the report of a run does not depend
// on when the leaders' samples reached the recorder, within the lag a
// lockstep simulator waits for (RunRecorder::kLag), nor in what order.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <string>

#include "scenario/scenario_loader.h"
#include "shipped_scenario.h"
#include "world/run_recorder.h"

namespace shoal {
namespace {

Scenario four_way() {
  return test::shipped_scenario("four-way");
}

// One leader sample, as a troop's leader would publish it at tick k: its
// mode, manoeuvre and decision change now and then, and it claims a square
// round where its troop starts.
struct Sample {
  LocalInfo local;
  GroupInfo group;
};

Sample sample_of(const TroopSpec& t, Tick k) {
  Sample s;
  s.local.troop = s.group.troop = t.id;
  s.local.tick = s.group.tick = k;
  s.local.leader = s.group.leader = t.robots.front();
  const Tick phase = (k / (7 + t.id)) % 3;
  s.local.mode = phase == 0   ? TroopMode::maintenance
                 : phase == 1 ? TroopMode::bifurcation
                              : TroopMode::unification;
  s.local.maneuver = phase == 1 ? Maneuver::split : Maneuver::none;
  s.local.risk = phase != 0;
  s.local.priority = t.id % 2 == 0;
  s.local.epoch = phase != 0 ? k / (7 + t.id) + 1 : 0;
  s.local.peer = t.id == 1 ? 2 : 1;
  s.group.claim.entries.push_back({k, k + 50, {{-9, -9}, {9, -9}, {9, 9}, {-9, 9}}});
  return s;
}

Arbitration arbitration_of(Tick k) {
  Arbitration a;
  a.cluster = 1;
  a.tick = k / 10 * 10;
  a.epoch = a.tick + 1;
  a.priority = 1 + (k / 10) % 4;
  a.active = 1 + (k / 10 + 1) % 4;
  return a;
}

// Steps a standing world for `ticks` ticks; each tick's samples reach the
// recorder `delay(k, troop)` ticks late (at most kLag), troops in `order`.
nlohmann::json run(const Scenario& s, Tick ticks, const std::function<Tick(Tick, TroopId)>& delay,
                   bool reverse) {
  World w = World::from_scenario(s);
  RunRecorder rec(s);
  rec.record(w);
  std::map<Tick, std::vector<std::pair<Tick, Sample>>> due;  // arrival tick -> samples
  std::vector<TroopSpec> troops = s.troops;
  if (reverse) std::reverse(troops.begin(), troops.end());
  for (Tick k = 0; k < ticks; ++k) {
    for (const TroopSpec& t : troops) due[k + delay(k, t.id)].emplace_back(k, sample_of(t, k));
    for (const auto& [tick, smp] : due[k]) {
      rec.observe(smp.group);
      rec.observe(smp.local);
      rec.observe(arbitration_of(tick), tick, "fallback");
    }
    due.erase(k);
    w.step();
    rec.record(w);
  }
  for (const auto& [at, list] : due)
    for (const auto& [tick, smp] : list) {
      rec.observe(smp.local);
      rec.observe(smp.group);
      rec.observe(arbitration_of(tick), tick, "fallback");
    }
  rec.flush();
  EXPECT_EQ(rec.late(), 0u);
  return rec.report(w, "hash", "lockstep", EndReason::time_limit);
}

TEST(RunRecorder, TheReportIsTheSameHoweverLateWithinTheLagAndInWhateverOrderSamplesCome) {
  const Scenario s = four_way();
  const Tick ticks = 120;
  const auto on_time = run(
      s, ticks, [](Tick, TroopId) { return Tick{0}; }, false);
  std::mt19937 rng(7);
  std::uniform_int_distribution<Tick> lag(0, RunRecorder::kLag);
  std::map<std::pair<Tick, TroopId>, Tick> drawn;
  const auto late = run(
      s, ticks,
      [&](Tick k, TroopId t) {
        auto [it, fresh] = drawn.try_emplace({k, t}, 0);
        if (fresh) it->second = lag(rng);
        return it->second;
      },
      true);
  EXPECT_EQ(on_time, late);
  // It is a real timeline: phases changed, decisions and claims are in it.
  ASSERT_EQ(on_time["troops"].size(), s.troops.size());
  EXPECT_GT(on_time["troops"][0]["phases"].size(), 3u);
  EXPECT_GT(on_time["troops"][0]["decisions"].size(), 1u);
  EXPECT_GT(on_time["summary"]["claims"]["judged"].get<long>(), 0);
  EXPECT_GT(on_time["arbitrations"].size(), 3u);
}

TEST(RunRecorder, ASampleLaterThanTheLagIsLeftOutAndCounted) {
  const Scenario s = four_way();
  World w = World::from_scenario(s);
  RunRecorder rec(s);
  rec.record(w);
  for (Tick k = 0; k < RunRecorder::kLag + 2; ++k) {
    w.step();
    rec.record(w);
  }
  // Tick 0 was taken in at the record of tick kLag + 1: its sample is late.
  rec.observe(sample_of(s.troops.front(), 0).local);
  EXPECT_EQ(rec.late(), 1u);
  EXPECT_TRUE(rec.holds(0, {s.troops.front().id}));  // nothing to wait for any more
  EXPECT_FALSE(rec.holds(RunRecorder::kLag + 1, {s.troops.front().id}));
}

}  // namespace
}  // namespace shoal
