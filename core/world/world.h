#pragma once
#include <limits>
#include <optional>
#include <set>
#include <unordered_map>
#include <utility>
#include <vector>

#include "model/robot_state.h"
#include "world/spatial_grid.h"

namespace shoal {

/// Everything the World needs from a scenario (kept separate so benchmarks can
/// build worlds of any size).
struct WorldConfig {
  double dt = 0.05;
  DriveLimits drive;
  AvoidanceParams sensing;
  EnergyParams energy;
  MethodParams method;
};

struct RobotSetup {
  RobotId id = 0;
  TroopId troop = 0;
  Pose2 start;
  Pose2 goal;
};

/// Per-robot outcome, accumulated while stepping.
struct RobotTally {
  double path_length = 0;  ///< m
  std::optional<Tick> arrival_tick;
  std::optional<Tick> lost_tick;
  std::uint64_t avoidance_ticks = 0;
};

/// Run-wide safety figures, accumulated while stepping.
struct WorldMetrics {
  std::uint64_t collisions = 0;  ///< body overlaps, counted once per contact
  double min_distance_intra = std::numeric_limits<double>::infinity();  ///< centre to centre (m)
  double min_distance_inter = std::numeric_limits<double>::infinity();
};

/// The simulator's kinematic world: exact unicycle bodies, proximity rays over a
/// uniform grid, collision counting and the metrics of the run report (docs/report.md).
/// Pure and deterministic: the same commands give the same bits.
class World {
 public:
  World(WorldConfig config, std::vector<RobotSetup> robots);
  static World from_scenario(const Scenario& s);

  Tick tick() const { return tick_; }
  double time() const { return static_cast<double>(tick_) * cfg_.dt; }
  const WorldConfig& config() const { return cfg_; }
  /// States at the current tick (rays computed), in setup order.
  const std::vector<RobotState>& states() const { return states_; }
  const std::vector<RobotSetup>& setups() const { return setups_; }
  const std::vector<RobotTally>& tallies() const { return tallies_; }
  const WorldMetrics& metrics() const { return metrics_; }
  /// Index of a robot in states(); throws std::out_of_range for an unknown id.
  std::size_t index_of(RobotId id) const;

  /// Sets the command robot i applies from now on (held until replaced).
  void set_command(std::size_t i, const WheelCommand& c);
  const WheelCommand& command(std::size_t i) const { return commands_[i]; }
  /// Declares robot i lost: it stops where it is and stays as an obstacle. A
  /// robot of any troop whose goal it now blocks takes a lost troop-mate's
  /// goal over, or has its goal moved off the wreck (goals_given_wrecks):
  /// setups() then hold the goals the robots arrive at.
  void mark_lost(std::size_t i);
  /// Step k -> k+1 with every robot's held command.
  void step();

  bool all_settled() const;  ///< every robot arrived or lost
  std::size_t arrived_count() const;

 private:
  void move(std::size_t i);
  void check_arrival(std::size_t i);
  void sense();
  /// Casts robot i's rays against its neighbours near_[first, last).
  void cast_rays(std::size_t i, std::size_t first, std::size_t last, double r, double range);
  void account_pairs();
  /// Calls f(i, j, squared distance) for i < j, at least for every pair closer
  /// than `limit` (others are not needed): among every pair when there are few
  /// robots, else among those closer than `radius`.
  template <class F>
  void for_each_near_pair(double radius, double limit, F&& f);
  double reach() const;  ///< centre to centre distance at which a ray can see a body

  WorldConfig cfg_;
  std::vector<RobotSetup> setups_;
  /// Robot id -> index, the first robot with that id: the recorder and the
  /// runners ask it for every robot every tick.
  std::unordered_map<RobotId, std::size_t> index_;
  std::vector<Pose2> own_goals_;  ///< each robot's goal before any was handed over
  std::vector<RobotState> states_;
  std::vector<WheelCommand> commands_;
  std::vector<RobotTally> tallies_;
  WorldMetrics metrics_;
  std::vector<std::pair<std::size_t, std::size_t>> contacts_;  ///< touching pairs, sorted
  Tick tick_ = 0;

  // Per-step scratch, kept so that a step reuses its buffers instead of
  // allocating: positions, the two grids, each robot's neighbours within
  // reach (near_[near_start_[i], near_start_[i + 1]), near_ having room to
  // spare), this step's touching pairs.
  std::vector<Vec2> pts_;
  SpatialGrid ray_grid_;
  SpatialGrid pair_grid_;
  std::vector<std::uint32_t> near_start_;
  std::vector<std::uint32_t> near_;
  std::vector<std::pair<std::size_t, std::size_t>> touching_;
};

}  // namespace shoal
