#pragma once
#include <optional>
#include <utility>

#include "method/messages.h"

namespace shoal {

/// A troop's virtual circle (docs/method.md "Virtual circles and risk"): centre at the hull
/// centroid, radius hull radius + R_g, moving with its leader's velocity.
struct VirtualCircle {
  Vec2 centre = Vec2::Zero();
  double radius = 0;
  Vec2 velocity = Vec2::Zero();  ///< m/s
};

struct RiskParams {
  double r_g = 0.30;         ///< m, the paper's value
  double horizon = 10.0;     ///< s, T_h
  double clearance = 0.124;  ///< m, 2 body radii + 0.05
};

VirtualCircle virtual_circle(const GroupInfo& g, double r_g);
/// The two circles the risk tests use: R_g as margin while both troops move,
/// half the clearance each when either stands still (an obstacle of known extent).
std::pair<VirtualCircle, VirtualCircle> risk_circles(const GroupInfo& a, const GroupInfo& b,
                                                     const RiskParams& p);

/// Closest approach of two constant-velocity centres over t in [0, horizon]:
/// the time and the centre distance then.
struct Approach {
  double t = 0;
  double distance = 0;
};
Approach closest_approach(const VirtualCircle& a, const VirtualCircle& b, double horizon);

/// The same when each centre stops after stop_a / stop_b seconds (it reaches its target).
Approach closest_approach_with_stops(const VirtualCircle& a, double stop_a, const VirtualCircle& b,
                                     double stop_b, double horizon);

bool circles_overlap(const VirtualCircle& a, const VirtualCircle& b);
/// True when the centres' distance is decreasing (relative velocity against relative position).
bool approaching(const VirtualCircle& a, const VirtualCircle& b);

/// Raised: (overlap now, or overlap at the closest approach within the horizon,
/// each troop stopping at its target) and approaching. A troop standing still
/// gets half the clearance as margin instead of R_g.
bool risk_raised(const GroupInfo& a, const GroupInfo& b, const RiskParams& p);
/// Cleared by geometry: the circles do not overlap and the distance grows.
bool risk_cleared(const GroupInfo& a, const GroupInfo& b, const RiskParams& p);
/// n as it will move once a risk clears: from its centroid straight toward its
/// target at its cruise speed (unchanged when it has arrived). The clearing
/// test uses it, so that a troop halted for P is not cleared only to raise
/// the same risk again as soon as it moves.
GroupInfo as_resumed(const GroupInfo& n);

/// P has passed N: every hull robot of P is ahead of every hull robot of N
/// along P's velocity by at least the clearance. False when P is not moving.
bool priority_has_passed(const GroupInfo& p, const GroupInfo& n, double clearance);

/// alpha = wrap_[0, 2pi)(heading_j - heading_i) of the troops' velocity
/// directions (their leaders' headings).
double meeting_angle(const GroupInfo& i, const GroupInfo& j);

struct PriorityWeights {
  double w_v = 1.0 / 3, w_d = 1.0 / 3, w_e = 1.0 / 3;
};
/// f_i = w_v (v_i / V_m) + w_d (d_i / d_mi) + w_e (E_i / (n_i e_0)), with v_i the
/// troop's cruise speed and V_m the straight-line speed ceiling (docs/method.md "Priority").
double priority_score(const GroupInfo& g, double v_ceiling, double e0, const PriorityWeights& w);
/// The troop of larger f; ties go to the lower troop id.
TroopId priority_troop(const GroupInfo& a, const GroupInfo& b, double v_ceiling, double e0,
                       const PriorityWeights& w);

}  // namespace shoal
