#pragma once
#include <optional>
#include <vector>

#include "method/messages.h"
#include "method/risk.h"
#include "scenario/scenario.h"

namespace shoal {

/// P's swept corridor as N sees it (docs/method.md "Bypass", "Corridor").
struct Corridor {
  Vec2 centre = Vec2::Zero();  ///< P's hull centroid, on the centre line
  Vec2 dir = Vec2::UnitX();    ///< v_P / |v_P| (P's heading when it stands still)
  double speed = 0;            ///< |v_P|
  double half_width = 0;       ///< w_P: hull extent across dir, plus a body radius
  double front = 0, rear = 0;  ///< extreme projections of P's bodies on dir
};
Corridor corridor_of(const GroupInfo& p, double body_radius);

/// The risk test's parameters for a scenario (the clearance is two body radii
/// and a margin), the same for every leader and the coordinator.
RiskParams risk_params(const Scenario& s);

/// A candidate bypass for the non-priority troop at this tick: sides from the
/// robots' current positions, sub-leaders, their Lorenz paths, the assignment
/// of every robot, and whether it is time to start (docs/method.md "Bypass", "When").
struct BypassCandidate {
  Maneuver maneuver = Maneuver::split;  ///< split or one_lobe
  Vec2 forward = Vec2::UnitX();
  double sigma = 0;
  std::vector<SubLeaderPlan> subleaders;
  std::vector<Assignment> assignments;
  double time_left = 0;    ///< s before P's front reaches the first apogee station
  double time_needed = 0;  ///< s for the slowest sub-leader to reach its apogee
  bool start_now = false;
  bool feasible = true;
};

struct BypassSettings {
  double margin = 2.0;  ///< s added to the time needed
};

BypassCandidate plan_troop_bypass(const Scenario& s, const TroopSpec& t,
                                  const std::vector<RobotState>& troop, const GroupInfo& p,
                                  double alpha, const BypassSettings& settings);

/// The synchronised speed of a sub-leader (docs/method.md
/// "Synchronised speed"): remaining arc over the time before P's front reaches its
/// apogee station, clamped to [floor, ceiling] (the floor is bypass_speed's:
/// early, it drives on along its lane; the ceiling is lobe_speed_ceiling's).
/// With the floor at v_max it is the ceiling, but where P comes up from
/// behind (the floor is then the troop's cruise speed).
double synchronised_speed(double remaining_arc, double ceiling, const Corridor& c,
                          const Vec2& apogee, double floor);

/// The speed ceiling of a troop that yields at a crossing: it stops short of
/// P's corridor (plus clearance) along its own route; -1 when it is clear of
/// the corridor's path already or must cross ahead (already inside it).
double yield_speed_cap(const Scenario& s, const TroopSpec& t, const std::vector<RobotState>& troop,
                       const GroupInfo& p, double clearance);

/// How troop n approaches p's corridor: whether it closes on P's line, and
/// the smallest lateral gap of its hull to the corridor's edge plus clearance
/// (negative: some robot is inside already).
struct CorridorApproach {
  bool closing = false;
  double gap = 0;
};
CorridorApproach approach_to_corridor(const GroupInfo& n, const GroupInfo& p, double body_radius,
                                      double clearance);

/// Whether troop n, at a crossing, can still stop with its whole hull (plus
/// clearance) outside p's corridor, or is moving along or away from it. From
/// the two GroupInfo samples alone, so both leaders get the same answer.
bool can_stop_short(const GroupInfo& n, const GroupInfo& p, double body_radius, double clearance);

/// Same direction, n ahead of p in its corridor: whether n, moving sideways as
/// fast as a Lorenz lobe for sigma(alpha) lets it at V_m, gets its hull out of
/// p's corridor before p's front reaches n's rear: each half to its own side
/// when n's robots lie on both sides of p's line (a split), the whole hull
/// across when they lie on one (one lobe). From the pair alone.
bool can_clear_ahead(const GroupInfo& n, const GroupInfo& p, double alpha, const DriveLimits& drive,
                     double clearance);

/// Whether n, translating its hull straight to its target, keeps every one of
/// its hull robots at least `clearance` (centre to centre) from every hull
/// robot of p where p stands. For a p that has arrived: circles are too
/// coarse to tell a troop parked beside n's route from one parked on it.
bool path_clear_of(const GroupInfo& n, const GroupInfo& p, double clearance);
/// path_clear_of an arrived p at the distance kept past a parked troop: 2
/// body radii + 0.02 m, centre to centre (closer than from a moving one).
bool way_past_parked_clear(const GroupInfo& n, const GroupInfo& p, double body_radius);
/// Whether n's hull, carried rigidly along `way` (its leader's way ahead, the
/// leader's position first: a detour's rest, or straight to its target),
/// keeps `keep` (centre to centre) from p's hull robots. Along the way, not
/// straight: a troop on a detour drives the detour, and a troop that parks
/// beside it once it was planned may stand on it though not on the straight way.
bool way_along_clear_of(const GroupInfo& n, const GroupInfo& p, double keep,
                        const std::vector<Vec2>& way);
/// path_clear_of a robot that stands where it was lost (a wreck) at `q`,
/// keeping `keep` centre to centre.
bool way_past_wreck_clear(const GroupInfo& n, const Vec2& q, double keep);
/// Where a parked troop stands, as centres to keep clear of: its hull robots
/// and points every `step` m along the hull's edges (its inner robots, which
/// GroupInfo does not carry, are inside them).
std::vector<Vec2> parked_outline(const GroupInfo& p, double step);
/// Whether the straight way from a to b passes through corridor c, widened
/// by `keep` on each side, where its troop has not yet been (ahead of its rear).
bool way_crosses_corridor(const Vec2& a, const Vec2& b, const Corridor& c, double keep);

constexpr double kHeadsForTargetAngle = 0.15;  ///< rad
constexpr double kHeadsForTargetNear = 0.2;    ///< m: this close, any heading will do
/// Whether n's leader heads for its target (within kHeadsForTargetAngle), or
/// is too near it for that to matter, or n is not in formation (split, its
/// sets reunite on their own way; or arrived).
bool heads_for_target(const GroupInfo& n);

/// Whether n must park among p: p has arrived and n's formation, once at its
/// target, would come within `clearance` of p's (their circles about n's
/// target and p's centroid). Going around p cannot help n then; its robots
/// have to find their own way in between (Maneuver::park).
bool parks_among(const GroupInfo& n, const GroupInfo& p, double clearance);
/// Whether n must park among p now: it parks among it (parks_among) and
/// its formation cannot slide past p whole (way_past_parked_clear).
bool must_park_among(const GroupInfo& n, const GroupInfo& p, double clearance, double body_radius);
/// Either of the pair parks among the other: the pair raises no troop risk.
bool parking_pair(const GroupInfo& a, const GroupInfo& b, double clearance);

/// Whether the risk a decision answers has cleared (docs/method.md
/// "Clearing"): P has passed N (not for a follower, behind P by design); or
/// the circles part and the pair raises no risk, neither as N moves now nor as
/// it will move on toward its target; or P has arrived clear of N's way, or
/// where N has to park among it. Both
/// leaders, a coordinator and a fallback all clear by this one rule.
/// `parks` says whether N parks among an arrived P (the method does; the
/// baselines do not, and keep to formation and local avoidance); the method
/// also holds a decision against an arrived P until N is past it and heads
/// for its target (heads_for_target).
bool decision_cleared(const GroupInfo& p, const GroupInfo& n, bool follows, const RiskParams& rp,
                      double body_radius, bool parks = true);

/// How the non-priority troop n answers p (docs/method.md "Lorenz bypass"
/// and "Other sectors"): a function of the decision pair and the latched
/// angle alone, so both leaders know it. Crossing: yield. Same direction: yield
/// when n converges on p's line and can still stop short of its corridor,
/// else follow when n is behind p, else bypass (n is overtaken). Frontal: bypass.
enum class Resolution { bypass, yield, follow };
Resolution resolution_of(const GroupInfo& p, const GroupInfo& n, double alpha, double body_radius,
                         double clearance);

/// The speed ceiling of a troop following P in the same direction: keep the
/// centre distance at least rho_P + rho_N.
double follow_speed_cap(const Scenario& s, const TroopSpec& t, const GroupInfo& self,
                        const GroupInfo& p, const RiskParams& rp);

}  // namespace shoal
