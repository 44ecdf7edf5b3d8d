#pragma once
// The ranges a scenario's values must lie in (docs/scenario.md, "Ranges"):
// physical ones, so that an absurd value (dt: 1e-300, x: 1e308) is refused
// with its place in the file instead of running for ever, and the wire's, so
// that a scenario the processes could not carry is refused before it starts.
// core knows nothing of DDS: comm checks its bounds against these
// (comm/wire_limits.h's static_asserts).
#include <cstddef>
#include <cstdint>
#include <limits>

namespace shoal {

/// The tick length (s): below 1 ms a run of any length is millions of ticks
/// of DDS traffic; above 1 s the controllers and the collision check see the
/// robots jump.
inline constexpr double kMinDt = 1e-3;
inline constexpr double kMaxDt = 1.0;
/// The longest run (s): one day.
inline constexpr double kMaxTimeLimit = 86400.0;
/// The most ticks a run can have, from the two bounds above. Ticks travel as
/// unsigned 64-bit integers and the report writes them as JSON numbers, exact
/// up to 2^53: the bounds keep every tick count far inside both.
inline constexpr std::uint64_t kMaxTicks = 86'400'000;
static_assert(kMaxTimeLimit / kMinDt <= static_cast<double>(kMaxTicks));
static_assert(kMaxTicks < (std::uint64_t{1} << 53));

/// Every coordinate lies in [-kArenaBound, kArenaBound] and every length or
/// size in (0, kArenaBound] (m): a kilometre, a thousand times an e-puck
/// troop's routes, and where double positions still resolve far below a micrometre.
inline constexpr double kArenaBound = 1000.0;
/// The fastest wheel (m/s) a robot model may declare: two orders of magnitude
/// above an e-puck's 0.129 m/s, so that a typo in units is caught.
inline constexpr double kMaxWheelSpeed = 10.0;

/// Robots in one troop at most: the wire bound of a troop's assignments and
/// hull (shoal.idl), shared by troops written out, generated and drawn.
inline constexpr std::uint64_t kMaxTroopRobots = 64;
/// Robots (and so troops) in a scenario at most: the instances the
/// simulator's WheelCommand reader keeps, one per robot (wire::kMaxInstances,
/// the XML profiles' max_instances). A larger scenario could not start.
inline constexpr std::uint64_t kMaxScenarioRobots = 4096;
/// The scenario's name travels in every report and in ScenarioText (wire::kMaxScenarioName).
inline constexpr std::size_t kMaxScenarioNameLength = 256;
/// The simulator publishes the scenario file whole (wire::kMaxScenarioText).
inline constexpr std::size_t kMaxScenarioBytes = 60000;

/// The highest DDS domain id a run may use: the RTPS ports of a higher one
/// (7400 + 250 per domain, plus the participants' offsets) overflow UDP's 65535.
inline constexpr std::uint32_t kMaxDomainId = 232;

}  // namespace shoal
