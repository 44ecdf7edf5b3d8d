#pragma once
#include <optional>
#include <utility>
#include <vector>

#include "control/frenet.h"
#include "method/messages.h"
#include "method/strategy.h"
#include "method/troop_claim.h"
#include "scenario/scenario.h"

namespace shoal {

struct Observation;

/// m beyond formation and body kept round a parked troop (a detour, a reunion's way).
inline constexpr double kDetourMargin = 0.03;

/// m, centre to centre, a robot keeps from a wreck (a lost robot, which stops
/// where it is): room to turn on its tightest arc either way (2 r + 2 b, a
/// pivot on one wheel) and 2 cm. Local avoidance stops a robot short of what
/// it sees ahead, but it never turns on the spot nor reverses: nose to a
/// robot that never moves, it would stand there for good.
double wreck_keep(const Scenario& s);
/// The troop's goals once the run's losses are known (`troop`: its states, in
/// its robot order; `wrecks`: every lost robot of the run, where it stands):
/// each robot's own, a lost troop-mate's handed over, or its own moved off a
/// wreck that blocks it (method/goal_handover, as the World judges arrival).
/// `own`: the troop's own goals (goal_poses), which do not change.
std::vector<Pose2> goals_given_losses(const Scenario& s, const std::vector<Pose2>& own,
                                      const std::vector<RobotState>& troop,
                                      const std::vector<std::pair<RobotId, Vec2>>& wrecks);
/// The robots lost by the observation's tick, where they stand: RunStatus's,
/// and the own troop's lost robots in any case.
std::vector<std::pair<RobotId, Vec2>> wrecks_in(const Observation& obs);

/// m, centre to centre, a troop's hull carried rigidly along its way must keep
/// from the robots of a troop that stands for the way to count as clear of it
/// (no detour): the 0.02 m a run's success asks between troops, and the
/// drift bound of a claim (ClaimParams::drift), by which followers stray from
/// a rigid hull in the turns. With more than two troops only.
inline constexpr double kViaReached =
    0.02;  ///< m from its corner: a reuniting robot has reached it
inline constexpr double kSuccessMargin = 0.02;  ///< m past 2 r a run's success asks between troops
inline constexpr double kPassMargin = kSuccessMargin + 0.02;  ///< and ClaimParams::drift
double pass_keep(const Scenario& s);
/// m, centre to centre, a follower keeps from a robot of another troop that
/// stands (LocalInfo::standing), and from an earlier troop-mate in its way:
/// pass_keep, the margin a troop's way keeps past what stands.
double standing_keep(const Scenario& s);
/// The robots of `groups` that stand still (arrived, or a standing claim) as
/// points to keep clear of, nearest `at` first, at most kMaxStanding within
/// kStandingReach of it: their hull robots and points along the hull's edges
/// (parked_outline: inner robots lie within). For LocalInfo::standing.
inline constexpr double kStandingReach = 1.5;  ///< m
std::vector<Vec2> standing_near(const std::vector<GroupInfo>& groups, const Vec2& at,
                                const ClaimParams& p);

/// The index of robot `id` in troop t's robot order (t.robots.size() when not in it).
std::size_t robot_index(const TroopSpec& t, RobotId id);
/// The radius of a troop's formation about its centroid (its goals are the
/// formation, placed at the target).
double formation_radius(const Scenario& s, const TroopSpec& t);

/// How one robot moves on its troop's plan (docs/method.md "Lorenz bypass",
/// "Proximity sets and reunion", "Route following"): the leader on its route (straight,
/// shifted, or a detour round a parked troop), followers in their slots or
/// flocking, sub-leaders on their bypass paths, every robot of a parking troop
/// on its own path, and each robot's drive home. Holds the paths it follows.
class TroopMotion {
 public:
  TroopMotion(const Scenario& s, const TroopSpec& t, std::size_t index);

  /// The twist robot `index` wants at this tick on `plan`, `leader` leading.
  Twist execute(const Observation& obs, std::size_t leader, const LocalInfo& plan);

  /// The troop the leader crosses behind, if it is still in its way: the
  /// one it was last released from yielding to (PairDecision::released_from).
  void set_released_from(TroopId p) { released_from_ = p; }

  /// The troop the leader's detour goes round (0: none).
  TroopId detour_around() const { return detour_around_; }
  /// The leader's path to its goal round an arrived troop (false: none found).
  bool plan_detour(const GroupInfo& own, const GroupInfo& parked);
  /// A detour round what stands on the straight way on, decision or not
  /// (`own`: the leader's GroupInfo(k-1), if any): lost robots (wrecks, any
  /// troop's: they stop where they were lost), and with more than two troops
  /// an arrived or waiting troop.
  void go_round_parked(const Observation& obs, TroopMode mode, const GroupInfo* own,
                       const StrategyRules& rules);
  /// The leader's path to its goal round several standing troops (and the wrecks).
  bool plan_detour(const GroupInfo& own, const std::vector<const GroupInfo*>& parked);
  /// Back to a straight route once the way on is clear of every standing troop.
  void end_detour(const Observation& obs, TroopMode mode, const GroupInfo* own);
  /// More than two troops, as leader: go to `spot` and stand there while the
  /// troop makes way (nullopt: back on its own way, on a fresh route from
  /// where it then is).
  void make_way(const std::optional<Vec2>& spot);
  /// The leader's way from where it stands, as it drives it now: to its
  /// make-way spot, else way_on.
  std::vector<Vec2> way_ahead(const RobotState& me) const;
  /// The troop's goals at this tick, in its robot order (goals_given_losses;
  /// set by execute).
  const std::vector<Pose2>& goals() const { return goals_.empty() ? own_goals_ : goals_; }
  /// The leader's way to its goal from where it stands: its detour's rest, or straight.
  std::vector<Vec2> way_on(const RobotState& me) const;

 private:
  /// What execute works out for the robot at this tick, for its steps below.
  struct Step {
    const Observation& obs;
    const RobotState& me;
    const LocalInfo& plan;
    const Assignment* mine;  ///< its assignment in the plan (none: a plan without roles)
    Role role;
    std::size_t anchor;  ///< the robot on the route: every slot is relative to it
    const std::vector<std::pair<RobotId, Vec2>>& wrecks;  ///< wrecks_in(obs)
  };
  /// The anchor on its route, every other robot to its slot (drive_slot).
  Twist slot_or_route(const Step& s);
  /// A follower to its slot behind the anchor, round what stands on its way.
  Twist drive_slot(const Step& s);
  /// The troop-mates a follower on its way to `to` goes round rather than follows.
  std::vector<Vec2> mates_going_first(const Step& s, const Vec2& to) const;
  /// A flocker behind the robot its assignment names (to its slot once that one is gone).
  Twist drive_flock(const Step& s);
  std::vector<const GroupInfo*> standing_troops(const Observation& obs, const GroupInfo& own) const;
  /// The wrecks that the troop's hull, going straight on, would pass too close to.
  std::vector<RobotId> wrecks_on_way(const GroupInfo& own) const;
  /// Whether `way` (the detour ahead) keeps the formation and a body
  /// (detour_reach + 2 r) from every robot of `parked` and every wreck, or no
  /// nearer than it is now from one nearer already.
  bool detour_clear_of(const GroupInfo& own, const std::vector<const GroupInfo*>& parked,
                       const std::vector<Vec2>& way) const;
  /// The centres a detour keeps clear of: the robots of `parked`, and wrecks_.
  std::vector<Vec2> standing_points(const std::vector<const GroupInfo*>& parked) const;
  /// m from the leader's centre its detours keep round its formation.
  double detour_reach(const GroupInfo& own) const;
  /// Robot i's goal at this tick (goals_given_losses, set by execute).
  Pose2 goal_of(std::size_t i) const;
  /// The leader on its route at up to `cruise` (route_speed: its cruise
  /// speed, or faster catching up).
  Twist drive_route(const RobotState& st, double speed_cap, double shift, double cruise);
  Twist drive_park(const RobotState& st, TroopId parked,
                   const std::vector<std::pair<RobotId, Vec2>>& wrecks);
  /// A follower's way to its slot round what stands on it, each of `points`
  /// kept `keep` (centre to centre) (nullopt: none on it). With `outward` (a
  /// unit vector) it passes each on that side, else on the side of its way
  /// away from it.
  std::optional<Twist> go_round(const RobotState& st, const Vec2& slot,
                                const std::vector<Vec2>& points, double keep,
                                const std::optional<Vec2>& outward = std::nullopt) const;
  /// go_round the wrecks (wreck_keep), else the plan's standing robots and
  /// the troop-mates that go first (standing_keep), else the anchor at `lead`
  /// (less, if the slot lies nearer it).
  std::optional<Twist> round_obstacles(const RobotState& st, const Vec2& slot,
                                       const std::vector<std::pair<RobotId, Vec2>>& wrecks,
                                       const LocalInfo& plan, const std::vector<Vec2>& mates_first,
                                       const std::optional<Vec2>& lead) const;
  /// A flocker's way to its flock point `to` round the wrecks (wreck_keep),
  /// a point on a wreck moved off it along `outward` (a unit vector; none:
  /// to the nearest point clear of it). nullopt: none on the way, flock on.
  std::optional<Twist> flock_round_wrecks(const RobotState& st, Vec2 to,
                                          const std::vector<std::pair<RobotId, Vec2>>& wrecks,
                                          const std::optional<Vec2>& outward) const;
  /// As the anchor, heading within kMateWayTurned of its way: when one of its
  /// followers is ahead of it, within 2 r + kSuccessMargin of the first
  /// kMateWayReach m of that way, the twist it waits with: standing, or, when
  /// every such follower stands in its slot, first a turn about its inner
  /// wheel toward the way. nullopt: no mate in the way.
  /// `wrecks`: wrecks_in(obs), as execute has them.
  std::optional<Twist> wait_for_mate(const Observation& obs, const RobotState& me,
                                     const std::vector<std::pair<RobotId, Vec2>>& wrecks) const;
  /// Straight at the robot's own goal on forward arcs, at most v; stops well
  /// inside the arrival radius, or inside it with the goal off its nose.
  Twist drive_home(const RobotState& st, double v) const;
  /// Straight at `point` on forward arcs, at most v.
  Twist drive_at(const RobotState& st, const Vec2& point, double v) const;
  /// drive_at, for a robot going round `obstacle`: turned more than a right
  /// angle off `point`, it turns about the side away from the obstacle.
  Twist drive_round(const RobotState& st, const Vec2& point, double v, const Vec2& obstacle) const;
  /// A sub-leader on its lobe, as fast as its path and its flock (of
  /// `troop`, the troop's states) allow (flock_room).
  Twist drive_bypass(const RobotState& st, const SubLeaderPlan& sp, const LocalInfo& plan,
                     const std::vector<RobotState>& troop);

  const Scenario& scenario_;
  const TroopSpec* troop_;
  std::size_t index_;  ///< own index in the troop
  // The formation's axles and the troop's own goals never change: computed
  // once, not for every robot at every tick (a sine and cosine per robot).
  std::vector<Vec2> axles_;
  std::vector<Pose2> own_goals_;
  std::vector<Pose2> goals_;                ///< the troop's goals at this tick, by index
  std::optional<double> formation_radius_;  ///< more than two troops: the own formation's
  double successor_reach_ = 0;  ///< m its slots reach farther from it, leading, than from the first
  // Route following (as the troop's leader).
  std::optional<PathFollower> route_;
  std::optional<std::size_t> route_for_;
  Vec2 route_from_ = Vec2::Zero();
  double route_shift_ = 0;
  // More than two troops: the leader's way round an arrived troop on its route.
  std::optional<Polyline> detour_;
  TroopId detour_around_ = 0;
  TroopId released_from_ = 0;        ///< set_released_from
  std::vector<TroopId> detour_for_;  ///< the standing troops on the way it was planned round
  /// The wrecks (lost robots, any troop's), where they stand (from the last go_round_parked).
  std::vector<std::pair<RobotId, Vec2>> wrecks_;
  std::vector<RobotId> wrecks_for_;  ///< the wrecks on the way it was planned round
  bool route_is_detour_ = false;
  bool on_route_ = false;
  // More than two troops: the spot the leader makes way to, and whether its
  // route is to start afresh from where the troop stands once it is left.
  std::optional<Vec2> make_way_;
  bool fresh_route_ = false;
  // Parking among a parked troop: its own path, planned once.
  std::optional<PathFollower> park_;
  std::optional<TroopId> park_for_;
  // Bypass following (as a sub-leader).
  std::optional<PathFollower> bypass_;
  std::optional<Tick> bypass_for_;
  Vec2 bypass_spot_ = Vec2::Zero();  ///< the waiting spot bypass_ ends at
};

}  // namespace shoal
