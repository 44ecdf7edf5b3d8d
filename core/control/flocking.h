#pragma once
#include "control/drive.h"
#include "control/sbc.h"

namespace shoal {

/// The modified SBC of a bypass (docs/method.md "Lorenz bypass"): the bearing to the
/// sub-leader k is measured in the world frame against a fixed reference
/// heading theta_f, so the subgroup does not swing round as its sub-leader
/// turns. phi = atan2(P_j - p_k), psi' = wrap(phi - theta_f), gamma = phi - theta_j,
/// A = a1 (l_d - l) + v_k cos(phi - theta_k), B = a2 l wrap(psi'_d - psi') - v_k sin(phi -
/// theta_k), v = A cos gamma - B sin gamma, w = (A sin gamma + B cos gamma) / d. Raw law, before
/// saturation: l' = a1 (l_d - l), psi'' = a2 (psi'_d - psi').
Twist flock_law(const Pose2& subleader, const Twist& subleader_u, const Pose2& follower, double l_d,
                double psi_d, double theta_f, const SbcGains& g);

/// flock_law, then the forward-turn rule for a v < 0 demand and saturate(), as sbc_command.
Twist flock_command(const Pose2& subleader, const Twist& subleader_u, const Pose2& follower,
                    double l_d, double psi_d, double theta_f, const SbcGains& g,
                    const DriveLimits& lim);

/// The (l, psi') a follower holds now behind a sub-leader, to freeze at the split.
Slot flock_slot_now(const Pose2& subleader, const Pose2& follower, double theta_f, double d);

}  // namespace shoal
