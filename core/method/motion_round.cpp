// How a follower goes round what stands on its way to its slot, and how a
// leader waits for a follower on its own way (docs/method.md "Followers go
// round what stands", "Troop-mates in a strict order").
#include <algorithm>
#include <cmath>

#include "control/sbc.h"
#include "geometry/angle.h"
#include "geometry/polyline.h"
#include "method/motion.h"
#include "method/troop_brain.h"

namespace shoal {
namespace {

/// rad ahead on the circle round what stands on a follower's way that it
/// aims at (about 6 cm on: a point its tightest arc can reach).
constexpr double kRoundStep = 0.6;
// m of the leader's way ahead kept clear of its followers (wait_for_mate):
// room for one to turn past it at the tightest arc, twice what a follower
// keeps from a robot it goes round.
constexpr double kMateWayReach = 0.23;
// rad: heading further off its way, the leader turns toward it first.
constexpr double kMateWayTurned = 1.0;
// rad: a leader that waits for a follower standing in its slot on its way
// turns toward the way until it heads along it within this.
constexpr double kMateWayAligned = 0.1;
// m between a follower's control point and its slot: it stands in its slot.
constexpr double kInSlot = 0.03;
// The share of its slot's distance from the anchor that a follower keeps from
// the anchor when it goes round it: the slot stays outside the circle.
constexpr double kLeadKeepShare = 0.9;

// `aim` pushed out of every disc of radius `keep` about `points`: a point
// on the edge of their union. Standing troops are points along their hulls'
// edges, a robot's width apart: aiming round the nearest alone, past abeam of
// it the aim curves back in toward the next, and the robot scallops along
// the edge 2 cm inside `keep` (eight-random seed 32 at 12 troops: 0.0934 m).
Vec2 clear_of(const std::vector<Vec2>& points, Vec2 aim, double keep) {
  for (int pass = 0; pass < 3; ++pass)
    for (const Vec2& q : points) {
      const Vec2 d = aim - q;
      const double n = d.norm();
      if (n < keep && n > 1e-9) aim = q + keep * d / n;
    }
  return aim;
}

// Whether a point `to_w` off a robot at `pose`, whose way on is `way`, is
// passed: behind its way, and either behind its heading too, or abeam of it
// no more than a circle's step ahead (kRoundStep; as a robot going round it
// on its circle has it) with the way on the other side of its heading.
// Behind the way but ahead of the heading, it drives its heading first,
// turning toward the way, and until then can close on the point (eight-random
// seed 14 at 12 troops: 0.0935 m). But a robot going round a point on its
// circle has it abeam and a little ahead for as long as it circles: asked to
// have it behind its heading as well, a lobe's flocker circled a troop-mate's
// wreck to the time limit, its flock point well clear on the other side
// (paper-same-direction, robot 2 lost at ticks 60-220: 0-2 of 6 home).
// Turning toward a way on the side away from it, it draws away.
bool passed(const Pose2& pose, const Vec2& to_w, const Vec2& way) {
  if (to_w.dot(way) > 0) return false;
  const Vec2 h = pose.heading();
  const double ahead = to_w.dot(h);
  if (ahead <= 0) return true;
  const double point_side = cross(h, to_w);
  const double way_side = cross(h, way);
  return point_side * way_side < 0 && ahead <= std::sin(kRoundStep) * to_w.norm();
}

}  // namespace

// The SBC law drives a follower straight for its slot; a wreck or a standing
// robot of another troop on that way would stop it nose to a robot that does
// not move (a follower off its slot, after a wait, takes a way its leader's
// detour does not cover). It goes round first: for the point `keep` off the
// nearest one on the side of the way away from it, until the way on is clear.
// A slot on it cannot be reached: it waits `keep` off it, on its own side, for
// its leader to move the slot on.
std::optional<Twist> TroopMotion::round_obstacles(
    const RobotState& st, const Vec2& slot, const std::vector<std::pair<RobotId, Vec2>>& wrecks,
    const LocalInfo& plan, const std::vector<Vec2>& mates_first,
    const std::optional<Vec2>& lead) const {
  std::vector<Vec2> at;
  at.reserve(wrecks.size());
  for (const auto& w : wrecks) at.push_back(w.second);
  if (auto round = go_round(st, slot, at, wreck_keep(scenario_))) return round;
  std::vector<Vec2> standing = plan.standing;
  standing.insert(standing.end(), mates_first.begin(), mates_first.end());
  if (auto round = go_round(st, slot, standing, standing_keep(scenario_))) return round;
  if (!lead) return std::nullopt;
  // The slot hangs off the anchor, as near it as the formation's spacing: gone
  // round at standing_keep, a slot within that would have the follower wait
  // for the anchor to move it on, while the anchor waits for the follower.
  const double keep = std::min(standing_keep(scenario_), kLeadKeepShare * (slot - *lead).norm());
  return go_round(st, slot, {*lead}, keep);
}

// A lobe is shaped before a loss: a robot flocking behind its sub-leader
// whose flock point passes over a troop-mate lost in the lobe would stand
// nose to the wreck for good, so it goes round it. A flock point on the wreck
// itself (closer than pass_keep: no robot can stand there) is moved off it
// along `outward`, the way the lobe leaves P's corridor, to wreck_keep (with
// no outward, to the nearest point that far). Waiting beside the wreck where
// it stands, as a follower waits for a slot on a wreck, it stayed behind in
// the priority troop's way while the lobe waited with its point there
// (paper-oblique-6x6, robot 1 lost at tick 125: 2 stood 0.08 m nose to nose
// with P's last robot for good); moved to the nearest point clear, it stood
// there in P's way when the wreck lay on P's side of it (paper-oblique 1@175).
// A point merely near a wreck is waited for beside it.
std::optional<Twist> TroopMotion::flock_round_wrecks(
    const RobotState& st, Vec2 to, const std::vector<std::pair<RobotId, Vec2>>& wrecks,
    const std::optional<Vec2>& outward) const {
  const double keep = wreck_keep(scenario_);
  const double clear = keep + kViaReached;
  std::vector<Vec2> at;
  bool moved = false;
  for (const auto& w : wrecks) {
    at.push_back(w.second);
    const Vec2 off = to - w.second;
    if (off.norm() >= pass_keep(scenario_)) continue;
    Vec2 dir = off.norm() > 1e-9 ? Vec2(off.normalized())
                                 : Vec2((st.pose.position() - w.second).normalized());
    // Never toward P's corridor: mirrored onto the side the lobe leaves it by.
    if (outward && dir.dot(*outward) < 0) dir -= 2 * dir.dot(*outward) * *outward;
    to = w.second + clear * dir;
    moved = true;
  }
  if (auto round = go_round(st, to, at, keep, outward)) return round;
  if (!moved) return std::nullopt;
  const double left = (to - st.pose.position()).norm();
  if (left < kViaReached) return Twist{};
  return drive_at(st, to, std::min(troop_->cruise_speed, scenario_.method.final_gain * left));
}

// A follower ahead of the leader, less than 2 r + 2 cm off the first
// kMateWayReach metres of its way: a troop that turned back has it in front.
// The leader waits for it to come round (the anchor goes first for every
// follower); driving on, it would meet it nose to nose, and neither could
// back off. One abeam or further off the way is passed: the leader drives
// clear of it, and waiting for it would hold up a follower that waits for
// the leader's slot to move on.
// A follower that stands in its slot on that way is another matter: its slot
// hangs off the leader's heading, and it stays there for as long as the
// leader waits for it (four-way, troop 1's leader lost at 350: 102 waited
// 0.98 rad off its way for 103, in its slot on that way, to the time limit).
// For it the leader turns toward its way on its tightest arc (about the inner
// wheel: the centre moves a few millimetres), so that the slot swings off the
// way. It does not turn for a follower on its way to its slot: turning moves
// it toward that follower's way round it (eight-random seed 12 at 8 troops:
// 7 mm inside 2 r).
std::optional<Twist> TroopMotion::wait_for_mate(
    const Observation& obs, const RobotState& me,
    const std::vector<std::pair<RobotId, Vec2>>& wrecks) const {
  const std::vector<Vec2> way = way_until(way_ahead(me), kMateWayReach);
  // Its heading on: the first step of its way that is not on the spot.
  std::size_t first = 1;
  while (first < way.size() && (way[first] - way[0]).norm() < 1e-3) ++first;
  if (first >= way.size()) return std::nullopt;
  const Vec2 along = (way[first] - way[0]).normalized();
  // Turned further off its way, it drives its route, which turns it toward
  // the way before anything else.
  const double err = wrap_pi(std::atan2(along.y(), along.x()) - me.pose.theta);
  if (std::abs(err) > kMateWayTurned) return std::nullopt;
  const double keep = 2 * scenario_.drive.body_radius + kSuccessMargin;
  bool in_way = false, coming = false;
  for (std::size_t i = 0; i < obs.troop.size(); ++i) {
    if (i == index_ || obs.troop[i].lost) continue;
    const Vec2 q = obs.troop[i].pose.position();
    if ((q - way[0]).dot(along) <= 0) continue;  // abeam or behind: passed
    bool on_way = false;
    for (std::size_t j = 0; j + 1 < way.size(); ++j)
      if (distance_to_segment(q, way[j], way[j + 1]) < keep) on_way = true;
    if (!on_way) continue;
    const Vec2 slot = slot_point(me.pose, slot_relative(axles_, index_, i, scenario_.sbc.d));
    // A follower whose slot a wreck blocks waits beside the wreck for the
    // leader to move the slot on (go_round): waiting for it, the leader would
    // wait for good (four-way, troop 4's leader lost at tick 125: its
    // successor and a follower so, to the time limit, and troop 2 behind them).
    // It passes it, as one abeam.
    if (std::any_of(wrecks.begin(), wrecks.end(), [&](const auto& w) {
          return (w.second - slot).norm() < wreck_keep(scenario_);
        }))
      continue;
    in_way = true;
    if ((control_point(obs.troop[i].pose, scenario_.sbc.d) - slot).norm() > kInSlot) coming = true;
  }
  if (!in_way) return std::nullopt;
  if (coming || std::abs(err) <= kMateWayAligned) return Twist{};
  // About the inner wheel (v = b |w|), the outer at the cruise speed at most,
  // and no further than the way's heading in one tick.
  const double b = scenario_.drive.half_axle;
  const double w = std::min(std::abs(err) / scenario_.dt, troop_->cruise_speed / (2 * b));
  return Twist{b * w, std::copysign(w, err)};
}

std::optional<Twist> TroopMotion::go_round(const RobotState& st, const Vec2& slot,
                                           const std::vector<Vec2>& points, double keep,
                                           const std::optional<Vec2>& outward) const {
  const Vec2 from = st.pose.position();
  const Vec2 way = slot - from;
  const double len2 = way.squaredNorm();
  if (len2 < 1e-12) return std::nullopt;
  const Vec2* nearest = nullptr;
  for (const Vec2& q : points) {
    const Vec2 to_w = q - from;
    if (passed(st.pose, to_w, way)) continue;
    if (distance_to_segment(q, from, slot) >= keep) continue;
    if (!nearest || to_w.norm() < (*nearest - from).norm()) nearest = &q;
  }
  if (!nearest) return std::nullopt;
  const Vec2 w = *nearest;
  const Vec2 out = from - w;
  if ((slot - w).norm() < keep) {
    const Vec2 via =
        w + keep * (out.norm() > 1e-9 ? Vec2(out.normalized()) : Vec2(-way.normalized()));
    const double left_to_go = (via - from).norm();
    if (left_to_go < kViaReached) return Twist{};
    return drive_round(st, via,
                       std::min(troop_->cruise_speed, scenario_.method.final_gain * left_to_go), w);
  }
  const Vec2 u = way.normalized();
  const Vec2 left(-u.y(), u.x());
  // > 0: w on the left (passed on its right). A lobe's flocker passes a
  // wreck on the side its lobe leaves P's corridor by: the side of its way
  // away from the wreck follows the flock point as it moves, and flipped
  // with it, circling beside the wreck (paper-head-on, the leader lost before
  // the split: the rear follower circled, then passed on P's side and met
  // P's robot going round the same wreck nose to nose).
  const double side =
      outward ? -left.dot(*outward) : u.x() * (w - from).y() - u.y() * (w - from).x();
  const double speed =
      std::min(troop_->cruise_speed, scenario_.method.final_gain * std::sqrt(len2));
  if (out.norm() < keep + kViaReached) {
    // On the circle `keep` round it already: on along the circle, keeping it
    // on the side it passes it, until the way to the slot clears it (at the
    // abeam point the way on can still cut the circle: stopping there, it
    // would stand for good).
    const double turn = (side > 0 ? 1.0 : -1.0) * kRoundStep;
    const Vec2 radial = out.norm() > 1e-9 ? Vec2(out.normalized()) : Vec2(-left);
    const Vec2 ahead(std::cos(turn) * radial.x() - std::sin(turn) * radial.y(),
                     std::sin(turn) * radial.x() + std::cos(turn) * radial.y());
    return drive_round(st, clear_of(points, w + keep * ahead, keep), speed, w);
  }
  return drive_at(st, w + (side > 0 ? -keep : keep) * left, speed);
}

// A robot that turns round drives an arc of the tightest radius forward:
// turned toward the obstacle it goes round, that arc takes it into it
// (eight-random seed 32 at 12 troops: a follower 0.103 m off a parked robot
// on its right turned right for an aim behind it, to 0.081 m).
Twist TroopMotion::drive_round(const RobotState& st, const Vec2& point, double v,
                               const Vec2& obstacle) const {
  double err = wrap_pi(std::atan2(point.y() - st.pose.y, point.x() - st.pose.x) - st.pose.theta);
  const Vec2 h = st.pose.heading();
  const Vec2 to = obstacle - st.pose.position();
  const double obstacle_side = h.x() * to.y() - h.y() * to.x();  // > 0: on the left
  if (std::abs(err) > M_PI / 2 && err * obstacle_side > 0) err -= std::copysign(2 * M_PI, err);
  return {std::max(scenario_.drive.v_min, v * std::cos(err)), 4.0 * err};
}

}  // namespace shoal
