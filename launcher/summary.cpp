#include "summary.h"

#include <cstdint>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

#include "text/number_text.h"

namespace shoal {
namespace {

// v with `decimals` digits and then `unit`; "-" for null.
std::string num(const nlohmann::json& v, int decimals, const char* unit = "") {
  if (v.is_null()) return "-";
  return text::fixed(v.get<double>(), decimals) + unit;
}

// obj[key] as a T, or an error naming it: nlohmann's get<unsigned>() of 1e30
// is a float cast out of range, undefined behaviour (found by tests/fuzz
// fuzz_report), and of -1 a wrap to 4294967295.
template <class T>
T whole(const nlohmann::json& obj, const char* key, const std::string& where) {
  const nlohmann::json& v = obj.at(key);
  if (v.is_number_unsigned()) {
    const auto u = v.get<std::uint64_t>();
    if (std::in_range<T>(u)) return static_cast<T>(u);
  } else if (v.is_number_integer()) {
    const auto i = v.get<std::int64_t>();
    if (std::in_range<T>(i)) return static_cast<T>(i);
  }
  throw std::invalid_argument(where + key + ": expected a whole number from " +
                              std::to_string(std::numeric_limits<T>::min()) + " to " +
                              std::to_string(std::numeric_limits<T>::max()) + ", got " + v.dump());
}

}  // namespace

void print_summary(std::ostream& out, const nlohmann::json& r) {
  char line[256];
  std::snprintf(line, sizeof line, "%6s %6s %-9s %-8s %9s %8s %9s %6s %6s\n", "robot", "troop",
                "role", "arrived", "arrival", "path", "energy", "avoid", "lost");
  out << line;
  std::size_t i = 0;
  for (const auto& b : r.at("robots")) {
    const std::string where = "robots[" + std::to_string(i++) + "].";
    std::snprintf(
        line, sizeof line, "%6u %6u %-9s %-8s %9s %8s %9s %6llu %6s\n",
        whole<unsigned>(b, "id", where), whole<unsigned>(b, "troop", where),
        b.at("role").get<std::string>().c_str(), b.at("arrived").get<bool>() ? "yes" : "NO",
        num(b.at("arrival_time"), 2, "s").c_str(), num(b.at("path_length"), 3, "m").c_str(),
        num(b.at("energy"), 2, "J").c_str(), whole<unsigned long long>(b, "avoidance_ticks", where),
        b.at("lost").get<bool>()
            ? ("@" + std::to_string(whole<unsigned long long>(b, "lost_tick", where))).c_str()
            : "-");
    out << line;
  }
  const auto& s = r.at("summary");
  out << "\n";
  out << "  all arrived         " << (s.at("all_arrived").get<bool>() ? "yes" : "NO") << " ("
      << s.at("arrived") << "/" << s.at("robots") << ")\n";
  out << "  collisions          " << s.at("collisions") << "\n";
  out << "  min distance, troop " << num(s.at("min_distance_intra_troop"), 4, " m") << "\n";
  out << "  min distance, inter " << num(s.at("min_distance_inter_troop"), 4, " m") << "\n";
  out << "  makespan            " << num(s.at("makespan"), 2, " s") << "\n";
  out << "  formation rms       " << num(s.at("formation_rms"), 5, " m") << " (cruise)\n";
  out << "  ticks               " << s.at("ticks") << " (" << r.at("mode").get<std::string>()
      << ", ended: " << s.at("end").get<std::string>() << ")\n";
  if (s.contains("claims")) {  // schema 2 on
    const auto& c = s.at("claims");
    // Schema 3 judges the committed claims (and counts the ticks held); 2, the nominal ones.
    const bool committed = s.contains("held_ticks");
    out << (committed ? "  committed claims    " : "  claims              ") << c.at("conflicts")
        << " troop-pair ticks in conflict, " << c.at("outside")
        << " robot-ticks outside (docs/method.md)\n";
    if (committed)
      out << "  held                " << s.at("held_ticks")
          << " troop-ticks (an intent not committed)\n";
  }
  if (r.contains("wall_clock")) {
    const auto& w = r.at("wall_clock");
    out << "  wall clock          " << num(w.at("seconds"), 2, " s") << ", "
        << num(w.at("ticks_per_second"), 1) << " ticks/s, " << w.at("held_commands")
        << " commands held\n";
  }
  if (!s.at("lost").empty()) {
    out << "  lost robots        ";
    for (const auto& l : s.at("lost")) out << " " << l.at("id") << "@tick " << l.at("tick");
    out << "\n";
  }
}

bool report_succeeded(const nlohmann::json& r) {
  const auto& s = r.at("summary");
  return s.at("all_arrived").get<bool>() && whole<long long>(s, "collisions", "summary.") == 0;
}

}  // namespace shoal
