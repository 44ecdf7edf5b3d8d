// The options' checks (cli_checks.h).
#include "cli_checks.h"

#include <arpa/inet.h>
#include <spdlog/common.h>

#include <charconv>
#include <cmath>
#include <limits>

#include "text/number_text.h"

#include "scenario/scenario_bounds.h"

namespace shoal::cli {
namespace {

/// All of v as an unsigned decimal integer.
bool whole_unsigned(const std::string& v, std::uint64_t* out) {
  const auto [end, ec] = std::from_chars(v.data(), v.data() + v.size(), *out);
  return !v.empty() && ec == std::errc() && end == v.data() + v.size();
}

}  // namespace

CLI::Validator number_in(double lo, double hi, bool lo_open, const std::string& what,
                         const std::string& unit) {
  const std::string expect = "expected " + what + " in " + (lo_open ? "(" : "[") +
                             text::general(lo) + ", " + text::general(hi) + "]" +
                             (unit.empty() ? "" : " " + unit);
  return CLI::Validator(
      [=](std::string& v) {
        double x = 0;
        const auto [end, ec] = std::from_chars(v.data(), v.data() + v.size(), x);
        const bool ok = !v.empty() && ec == std::errc() && end == v.data() + v.size() &&
                        std::isfinite(x) && (lo_open ? x > lo : x >= lo) && x <= hi;
        return ok ? std::string() : expect + ", got " + v;
      },
      "");
}

CLI::Validator wait_seconds() {
  return number_in(0, kMaxWaitSeconds, true, "a number of seconds", "");
}

CLI::Validator integer_in(std::uint64_t lo, std::uint64_t hi, const std::string& what) {
  const std::string expect = "expected " + what + ", an integer in [" + std::to_string(lo) + ", " +
                             std::to_string(hi) + "]";
  return CLI::Validator(
      [=](std::string& v) {
        std::uint64_t n = 0;
        return whole_unsigned(v, &n) && n >= lo && n <= hi ? std::string() : expect + ", got " + v;
      },
      "");
}

CLI::Validator domain_id() {
  return integer_in(0, kMaxDomainId, "a DDS domain id");
}

CLI::Validator seed() {
  return integer_in(0, std::numeric_limits<std::uint64_t>::max(), "a seed");
}

CLI::Validator log_level() {
  return CLI::Validator(
      [](std::string& v) {
        const bool ok = spdlog::level::from_str(v) != spdlog::level::off || v == "off";
        return ok ? std::string()
                  : "expected trace, debug, info, warn, error, critical or off, got " + v;
      },
      "");
}

CLI::Validator ipv4_port() {
  return CLI::Validator(
      [](std::string& v) {
        const auto colon = v.rfind(':');
        in_addr addr{};
        std::uint64_t port = 0;
        const bool ok = colon != std::string::npos &&
                        ::inet_pton(AF_INET, v.substr(0, colon).c_str(), &addr) == 1 &&
                        whole_unsigned(v.substr(colon + 1), &port) && port >= 1 && port <= 65535;
        return ok ? std::string()
                  : "expected IPv4:PORT (e.g. 10.42.7.10:11818, PORT in [1, 65535]), got " + v;
      },
      "");
}

CLI::Validator non_empty(const std::string& what) {
  return CLI::Validator(
      [=](std::string& v) { return v.empty() ? "expected " + what + ", got an empty value" : ""; },
      "");
}

}  // namespace shoal::cli
