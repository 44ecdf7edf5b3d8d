#include "method/commitment.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <tuple>

namespace shoal {
namespace {

// Boxes first (ClaimBox).
using Box = ClaimBox;

bool meet(const Claim& a, const Box& ba, const Claim& b, const Box& bb) {
  return ba.meets(bb) && claims_conflict(a, b);
}

// Corners of the box a robot's centre stays in over a reach (reach_region).
void reach_corners(const Pose2& pose, double reach, const ReachParams& p, std::vector<Vec2>& out,
                   double& grow) {
  const Vec2 c = pose.position();
  if (reach <= 0) {
    out.push_back(c);
    return;
  }
  if (p.half_axle <= 0 || reach / p.half_axle > std::numbers::pi / 2) {
    out.push_back(c);  // the disc of radius `reach`
    grow = std::max(grow, reach);
    return;
  }
  const double side = p.half_axle * (1 - std::cos(reach / p.half_axle));
  const Vec2 f = pose.heading();
  const Vec2 n{-f.y(), f.x()};
  const Vec2 front = c + reach * f;
  out.push_back(c - side * n);
  out.push_back(front - side * n);
  out.push_back(front + side * n);
  out.push_back(c + side * n);
}

std::tuple<std::uint32_t, TroopId> commit_key(const GroupInfo& g) {
  std::uint32_t r = g.plan_rank;
  if (r == 0 && g.decision_epoch != 0) r = g.decision_priority == g.troop ? 1 : 2;
  if (r == 0) r = std::numeric_limits<std::uint32_t>::max();
  return {r, g.troop};
}

}  // namespace

ReachParams reach_params(const Scenario& s) {
  ReachParams p;
  p.dt = s.dt;
  p.v_max = std::min(s.drive.v_max, s.drive.wheel_speed_max);
  p.half_axle = s.drive.half_axle;
  p.inflate = s.drive.body_radius;
  return p;
}

Region reach_region(const Pose2& pose, double reach, const ReachParams& p) {
  std::vector<Vec2> corners;
  double grow = 0;
  reach_corners(pose, reach, p, corners, grow);
  return octagon_around(corners, p.inflate + grow);
}

Claim reach_claim(const std::vector<Pose2>& poses, const std::vector<double>& reach, Tick from,
                  const ReachParams& p) {
  if (reach.size() != poses.size()) throw std::invalid_argument("reach_claim: one reach per pose");
  Claim c;
  const std::size_t n = poses.size();
  if (n == 0) return c;
  // Neighbours in the list share an entry once there are more robots than
  // entries: ceil(n / kMaxClaimEntries) to an entry.
  const std::size_t per = (n + kMaxClaimEntries - 1) / kMaxClaimEntries;
  for (std::size_t i = 0; i < n; i += per) {
    std::vector<Vec2> corners;
    double grow = 0;
    for (std::size_t j = i; j < std::min(n, i + per); ++j)
      reach_corners(poses[j], reach[j], p, corners, grow);
    c.entries.push_back({from, kForever, octagon_around(corners, p.inflate + grow)});
  }
  return c;
}

bool claim_within(const Claim& inner, const Claim& outer) {
  return std::all_of(inner.entries.begin(), inner.entries.end(), [&](const ClaimEntry& e) {
    return std::any_of(outer.entries.begin(), outer.entries.end(), [&](const ClaimEntry& o) {
      return o.from <= e.from && e.to <= o.to &&
             std::all_of(e.region.begin(), e.region.end(),
                         [&](const Vec2& v) { return region_contains(o.region, v); });
    });
  });
}

bool commits_before(const GroupInfo& a, const GroupInfo& b) {
  return commit_key(a) < commit_key(b);
}

namespace {

// The rule for one sample, memoised: 0 not worked out, 1 committed, 2 not.
class CommitRule {
 public:
  explicit CommitRule(const std::vector<const GroupInfo*>& samples) : s_(samples) {
    for (const GroupInfo* g : s_) {
      intent_box_.emplace_back(g->intent);
      commit_box_.emplace_back(g->commit);
    }
    state_.assign(s_.size(), 0);
  }
  bool committed(std::size_t i) {
    if (state_[i] == 0) state_[i] = work_out(i) ? 1 : 2;
    return state_[i] == 1;
  }

 private:
  bool work_out(std::size_t i) {
    for (std::size_t j = 0; j < s_.size(); ++j)
      if (j != i && meet(s_[i]->intent, intent_box_[i], s_[j]->commit, commit_box_[j]))
        return false;
    // Ahead of it in the order, only the troops whose intents meet its own
    // matter; each of those is worked out from the troops ahead of it.
    for (std::size_t j = 0; j < s_.size(); ++j)
      if (j != i && commits_before(*s_[j], *s_[i]) &&
          meet(s_[i]->intent, intent_box_[i], s_[j]->intent, intent_box_[j]) && committed(j))
        return false;
    return true;
  }
  const std::vector<const GroupInfo*>& s_;
  std::vector<Box> intent_box_, commit_box_;
  std::vector<std::uint8_t> state_;
};

}  // namespace

bool intent_committed(const std::vector<const GroupInfo*>& samples, std::size_t which) {
  return CommitRule(samples).committed(which);
}

std::vector<TroopId> committed_intents(const std::vector<const GroupInfo*>& samples) {
  CommitRule rule(samples);
  std::vector<TroopId> out;
  for (std::size_t i = 0; i < samples.size(); ++i)
    if (rule.committed(i)) out.push_back(samples[i]->troop);
  std::sort(out.begin(), out.end());
  return out;
}

Commitment commit_tick(const CommitInput& in, const GroupInfo* own,
                       const std::vector<GroupInfo>& others, const ReachParams& p) {
  if (in.arrived.size() != in.poses.size())
    throw std::invalid_argument("commit_tick: one arrived flag per pose");
  // How far each robot may get from where it is now at the speeds (m/s) of
  // the ticks it may still move: an arrived robot never moves again.
  const auto claim_for = [&](double speeds) {
    std::vector<double> reach;
    for (std::size_t i = 0; i < in.poses.size(); ++i)
      reach.push_back(in.arrived[i] ? 0.0 : speeds * p.dt);
    return reach_claim(in.poses, reach, in.k + 1, p);
  };
  std::vector<const GroupInfo*> samples;
  if (own) samples.push_back(own);
  for (const GroupInfo& g : others)
    if (!own || g.troop != own->troop) samples.push_back(&g);
  Commitment c;
  // A robot moves at k at the speed its plan of k - 1 allows, at k + 1 at
  // the speed decided now, and at k + 2 at the speed the intent asks for.
  if (!own && in.k == 0) {
    c.speed = p.v_max;  // the run's first tick: taken on trust
    c.commit = claim_for(in.speed + c.speed);
  } else if (own && own->tick + 1 == in.k && intent_committed(samples, 0)) {
    c.speed = own->intent_speed;
    c.commit = own->intent;
  } else {
    // Refused, or a new leader with no sample of its predecessor's to go on
    // from (it fell silent): stand, where the robots come to rest.
    c.hold = true;
    c.speed = 0;
    Claim rest = claim_for(in.speed);
    if (!own || claim_within(rest, own->commit))
      c.commit = std::move(rest);
    else
      c.commit = own->commit;
  }
  // The fastest speed (a ladder down from v_max, then standing) whose intent
  // meets none of the other troops' committed claims as they stand: the
  // troop slows down to squeeze past another rather than stop short of it.
  std::vector<Box> theirs;
  for (std::size_t i = own ? 1 : 0; i < samples.size(); ++i)
    theirs.emplace_back(samples[i]->commit);
  const double most = in.ask < 0 ? p.v_max : std::min(in.ask, p.v_max);
  for (int rung = 0;; ++rung) {
    const double ask = rung < kIntentRungs ? std::min(most, std::ldexp(p.v_max, -rung)) : 0.0;
    c.intent = claim_for(in.speed + c.speed + ask);
    c.intent_speed = ask;
    const Box mine(c.intent);
    bool clear = true;
    for (std::size_t i = own ? 1 : 0; clear && i < samples.size(); ++i)
      clear = !meet(c.intent, mine, samples[i]->commit, theirs[i - (own ? 1 : 0)]);
    if (clear || ask == 0) break;
  }
  return c;
}

}  // namespace shoal
