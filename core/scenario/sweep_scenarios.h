#pragma once
// The scenarios `shoal sweep` runs, as YAML text the loader reads: two troops
// meeting at an angle, and many troops drawn at random in a square arena.
#include <string>

#include "scenario/scenario.h"

namespace shoal {

/// A two-troop cell: troop 1 (robots 1...) heads east, troop 2 (robots
/// 101...) at `angle_deg`; the faster moves at 0.10 m/s, the other at that
/// divided by `ratio` (v1 / v2); each centroid starts where, unchanged, it
/// would reach the meeting point after 12 s, its target 1.5 m beyond it.
struct MeetingSweepCell {
  int angle_deg = 0;
  double ratio = 1;
  int n_a = 3, n_b = 4;  ///< robots of troop 1 and 2, in wedges
  Strategy strategy = Strategy::lorenz;
};

/// "sweep-a90-r2.0-6x6-lorenz".
std::string meeting_scenario_name(const MeetingSweepCell& c);
std::string meeting_scenario_yaml(const MeetingSweepCell& c);

/// The arena's side (m) for n troops.
double many_troops_arena(int troops);
/// The time limit (s) for n troops: 30 s a troop, 240 s at least. The troops
/// of one cluster take turns where their ways cross; at 12 troops in
/// 5 m x 5 m one in five of the runs that brought every robot home took more
/// than 200 s, and 5 in 100 were still driving home at 240 s.
double many_troops_time_limit(int troops);

/// "many-n8-s3-lorenz", "-no-coordinator" after lorenz without one.
std::string many_troops_name(int troops, unsigned seed, Strategy st, bool coordinator);
/// `troops` random troops of three robots drawn from `seed` (random_troops).
std::string many_troops_yaml(int troops, unsigned seed, Strategy st, bool coordinator);

}  // namespace shoal
