#pragma once
#include <string>
#include <vector>

#include "control/sbc.h"
#include "geometry/pose.h"

namespace shoal {

/// A troop's shape: one SBC slot per follower, in the order of the troop's robot
/// list after its leader. Slots are measured from the leader's axle to the
/// follower's control point (d ahead of its axle).
struct Formation {
  std::string shape;  ///< wedge, line, column or custom
  std::vector<Slot> slots;
};

/// Builds the slots of a named shape for n_followers robots with neighbour
/// spacing (m): wedge (a V opening backwards, alternating left/right), line
/// (abreast, alternating left/right), column (one behind the other). d is the
/// control-point offset, so that axles, not control points, sit on the grid.
Formation make_formation(const std::string& shape, std::size_t n_followers, double spacing,
                         double d);

/// Axle position of every robot of the troop in the leader's frame (leader
/// first, at the origin), assuming everyone heads like the leader.
std::vector<Vec2> formation_axles(const Formation& f, double d);

/// The slot of `follower` (index into formation_axles) relative to robot `leader`
/// standing in as the troop's leader (used for succession).
Slot slot_relative(const Formation& f, std::size_t leader, std::size_t follower, double d);
/// The same from the formation's axles (formation_axles(f, d)), for callers
/// that ask every tick: the axles cost a sine and cosine per robot.
Slot slot_relative(const std::vector<Vec2>& axles, std::size_t leader, std::size_t follower,
                   double d);

}  // namespace shoal
