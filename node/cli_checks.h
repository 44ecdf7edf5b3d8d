#pragma once
// The checks every Shoal program's options go through (CLI11 validators), so
// that a bad value is refused the same way everywhere: CLI11 prefixes the
// option's name, the check says the value and what was expected
// ("--rate: expected a rate in (0, 1000] Hz, got 1e9"), and usage_exit
// (process_setup.h) exits 2.
#include <CLI/CLI.hpp>
#include <cstdint>
#include <string>

namespace shoal::cli {

/// A realtime run's tick rate at most (Hz): one tick per millisecond, the
/// shortest dt a scenario may have (core/scenario/scenario_bounds.h).
inline constexpr double kMaxRateHz = 1000.0;
/// A timeout or a wait at most (s): one day, the longest run.
inline constexpr double kMaxWaitSeconds = 86400.0;

/// A finite number in [lo, hi] (or (lo, hi] with lo_open); `what` names it,
/// with its unit: "expected a number of seconds in (0, 86400], got inf".
CLI::Validator number_in(double lo, double hi, bool lo_open, const std::string& what,
                         const std::string& unit);
/// Seconds in (0, kMaxWaitSeconds]: timeouts and waits.
CLI::Validator wait_seconds();
/// The whole value an unsigned integer in [lo, hi]: no sign, no fraction, no
/// trailing text (CLI11 alone takes -1 for 2^64 - 1).
CLI::Validator integer_in(std::uint64_t lo, std::uint64_t hi, const std::string& what);
/// A DDS domain id, [0, kMaxDomainId] (core/scenario/scenario_bounds.h).
CLI::Validator domain_id();
/// A random seed: any unsigned 64-bit integer.
CLI::Validator seed();
/// A log level spdlog knows (trace, debug, info, warn, error, critical, off).
CLI::Validator log_level();
/// IPv4:PORT, the form --discovery-address takes.
CLI::Validator ipv4_port();
/// Not empty.
CLI::Validator non_empty(const std::string& what);

}  // namespace shoal::cli
