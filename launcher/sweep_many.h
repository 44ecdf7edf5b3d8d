#pragma once
#include <cstddef>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "scenario/scenario.h"

namespace shoal {

/// The sweep's cells with more than two troops (issue 4): N troops of three
/// robots with seeded random starts and targets across a 4 m x 4 m arena (the
/// generator of scenarios/eight-random.yaml), run in-process: lorenz with the
/// coordinator's Arbiter and without it (the leaders arbitrating among
/// themselves), and none.
inline constexpr int kManyTroops[] = {3, 4, 6, 8};
inline constexpr unsigned kManySeeds = 10;

std::string many_troops_name(int troops, unsigned seed, Strategy st, bool coordinator);
std::string many_troops_yaml(int troops, unsigned seed, Strategy st, bool coordinator);

struct ManyTroopsResult {
  int troops = 0;
  unsigned seed = 0;
  Strategy strategy = Strategy::lorenz;
  bool coordinator = false;
  std::string recording_digest;  ///< of recording.csv: equal runs move alike
  bool ran = false;              ///< false: the cell raised an error
  bool success = false, deadlock = false;
  std::uint64_t collisions = 0;
  std::size_t arrived = 0, robots = 0;
};

/// Per troop count, strategy and coordinator: cells, successes, collisions,
/// deadlocks, robots arrived; and how many seeds moved alike with and without it.
nlohmann::json many_troops_json(const std::vector<ManyTroopsResult>& results);
/// The sweep.md section: one row per troop count, lorenz with and without the
/// coordinator next to none.
std::string many_troops_markdown(const std::vector<ManyTroopsResult>& results);

}  // namespace shoal
