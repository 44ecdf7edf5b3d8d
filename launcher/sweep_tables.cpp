// The sweep's results as lines and tables (sweep_tables.h).
#include "sweep_tables.h"

#include <algorithm>
#include <cmath>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <utility>

#include "sweep_cost.h"
#include "text/number_text.h"

namespace fs = std::filesystem;
using nlohmann::json;

namespace shoal::sweep {
namespace {

double median(std::vector<double> v) {
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

// One strategy's two-troop cells summed up, for sweep.json and the first table.
json strategy_totals(const std::vector<Cell>& cells, Strategy st,
                     const std::vector<double>& ratios) {
  std::size_t meeting = 0, ok = 0, no_meeting = 0, degenerate = 0, conflicting = 0, deadlocks = 0,
              errors = 0;
  std::uint64_t collisions = 0, avoidance = 0;
  double min_inter = INFINITY, max_dev = 0;
  std::vector<double> makespans;
  for (const Cell& c : cells) {
    if (c.strategy != st || c.troops != 2) continue;
    if (c.status == Status::no_meeting) ++no_meeting;
    if (c.status == Status::degenerate) ++degenerate;
    if (c.status == Status::conflicting_targets) ++conflicting;
    if (c.status != Status::run) continue;
    if (!c.error.empty()) {
      ++errors;
      continue;
    }
    ++meeting;
    const auto& sm = c.report["summary"];
    ok += c.success;
    deadlocks += c.deadlock;
    collisions += sm["collisions"].get<std::uint64_t>();
    if (!sm["min_distance_inter_troop"].is_null())
      min_inter = std::min(min_inter, sm["min_distance_inter_troop"].get<double>());
    if (!sm["makespan"].is_null()) makespans.push_back(sm["makespan"].get<double>());
    if (!sm["priority_deviation"].is_null())
      max_dev = std::max(max_dev, sm["priority_deviation"].get<double>());
    for (const auto& r : c.report["robots"]) avoidance += r["avoidance_ticks"].get<std::uint64_t>();
  }
  return {{"meeting_cells", meeting},
          {"succeeded", ok},
          {"success_rate", meeting ? double(ok) / double(meeting) : 0.0},
          {"collisions", collisions},
          {"min_distance_inter_troop", std::isfinite(min_inter) ? json(min_inter) : json(nullptr)},
          {"median_makespan", makespans.empty() ? json(nullptr) : json(median(makespans))},
          {"avoidance_ticks", avoidance},
          {"deadlocks", deadlocks},
          {"max_priority_deviation", max_dev},
          {"no_meeting", no_meeting},
          {"degenerate_start", degenerate},
          {"conflicting_targets", conflicting},
          {"errors", errors},
          {"non_priority", non_priority_rows(cells, st, ratios)}};
}

// One cell as sweep.json lists it.
json cell_json(const Cell& c) {
  json j{{"name", c.name},
         {"angle_deg", c.angle_deg},
         {"ratio", c.ratio},
         {"sizes", std::to_string(c.n_a) + "+" + std::to_string(c.n_b)},
         {"strategy", to_string(c.strategy)},
         {"status", status_name(c.status)}};
  if (c.troops != 2) {
    j["troops"] = c.troops;
    j["seed"] = c.seed;
    j["coordinator"] = c.coordinator;
    j["arena"] = many_troops_arena(c.troops);
    j["rejected"] = c.rejected;
    j["longest_solo"] = c.longest_solo ? json(*c.longest_solo) : json(nullptr);
    if (!c.solo_error.empty()) j["solo_error"] = c.solo_error;
  }
  if (!c.error.empty()) j["error"] = c.error;
  if (c.status == Status::run && c.error.empty()) {
    const auto& sm = c.report["summary"];
    j["success"] = c.success;
    j["deadlock"] = c.deadlock;
    // (A const json's operator[] on a missing key is undefined: many-troop
    // cells have no priority deviation.)
    for (const char* k :
         {"collisions", "arrived", "min_distance_inter_troop", "makespan", "priority_deviation",
          "claim_violations", "ticks", "max_delay", "max_turn_back"})
      if (sm.contains(k)) j[k] = sm[k];
    if (const auto np = non_priority_cost(c))
      j["non_priority"] = {{"troop", np->troop},
                           {"delay", np->delay ? json(*np->delay) : json(nullptr)},
                           {"extra_path", np->extra_path ? json(*np->extra_path) : json(nullptr)},
                           {"max_turn_back", np->max_turn_back}};
    if (c.troops != 2) {
      const auto ratio = makespan_over_solo(c);
      j["makespan_over_solo"] = ratio ? json(*ratio) : json(nullptr);
    }
  }
  return j;
}

// The prose above the tables and the strategies' table.
void strategies_markdown(std::ostream& md, const json& per, std::size_t cells, const char* date,
                         const SweepRun& run) {
  md << "# Shoal sweep: two troops meeting at every angle\n\n"
     << "Produced by `shoal sweep` (part of `make bench`) on " << date << ", " << cells
     << " cells in-process (and the many-troop cells' troops alone, " << run.solo_scenarios
     << " scenarios) on " << run.jobs << " thread(s) in " << text::fixed(run.seconds, 0)
     << " s.\n\n"
     << "Each cell: troop 1 heads east, troop 2 at the meeting angle; the faster troop moves at "
     << "0.10 m/s and the other at 0.10 m/s divided by the speed ratio (ratio = v1 / v2, so 0.5 "
     << "makes troop 2 the faster); each centroid starts where, unchanged, it would reach the "
     << "meeting point after 12 s, and its target lies 1.5 m beyond that point. Angles 0-345 "
     << "deg in 15 deg steps x ratios {0.5, 1, 2} x sizes {3+4, 6+6} x every strategy. A cell "
     << "whose straight-line motion never brings the virtual circles together is \"no meeting\"; "
     << "one whose troops start with two robots closer than 2 body radii (touching: a "
     << "collision at tick 0) is a \"degenerate start\", "
     << "and one whose targets put two robots of different troops closer than 2 body radii "
     << "(parked there, they would touch: at 0 deg both targets lie 1.5 m past the meeting point "
     << "in the same direction) is \"conflicting targets\" -- all three are listed and left out "
        "of the "
     << "rates. Success: every robot arrived and 0 "
     << "collisions. Deadlock: not all arrived and none of those left got 1 cm closer to its "
     << "goal in the last 20 s.\n\n"
     << "| strategy | meeting cells | success rate | collisions | smallest inter-troop distance "
        "(m) "
        "| median makespan (s) | ticks with local avoidance | deadlocks | max priority deviation "
        "(m) "
        "| no meeting | degenerate start | conflicting targets "
        "|\n|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  for (const char* st : {"lorenz", "none", "keep-right"}) {
    const auto& p = per[st];
    md << "| " << st << " | " << p["meeting_cells"] << " | "
       << text::fixed(100.0 * p["success_rate"].get<double>(), 1) << " % (" << p["succeeded"]
       << ") | " << p["collisions"] << " | "
       << (p["min_distance_inter_troop"].is_null()
               ? "-"
               : text::fixed(p["min_distance_inter_troop"].get<double>(), 3))
       << " | "
       << (p["median_makespan"].is_null() ? "-"
                                          : text::fixed(p["median_makespan"].get<double>(), 1))
       << " | " << p["avoidance_ticks"] << " | " << p["deadlocks"] << " | "
       << text::fixed(p["max_priority_deviation"].get<double>(), 4) << " | " << p["no_meeting"]
       << " | " << p["degenerate_start"] << " | " << p["conflicting_targets"] << " |\n";
  }
}

// A mark per lorenz cell, by angle, speed ratio and troop sizes.
void lorenz_markdown(std::ostream& md, const std::vector<Cell>& cells, const SweepRun& run) {
  md << "\n## lorenz by angle\n\nOne mark per cell: `ok` success, `C` collision, `A` not all "
        "arrived, `D` deadlock, `-` no meeting, degenerate start or conflicting targets.\n\n| "
        "angle |";
  std::vector<std::pair<double, std::pair<int, int>>> columns;
  for (auto sz : {std::pair{3, 4}, std::pair{6, 6}})
    for (double r : run.ratios) columns.push_back({r, sz});
  for (const auto& [r, sz] : columns)
    md << " " << sz.first << "+" << sz.second << " r" << text::fixed(r, 1) << " |";
  md << "\n|---:|";
  for (std::size_t i = 0; i < columns.size(); ++i) md << "---|";
  md << "\n";
  for (int a = 0; a < 360; a += run.step) {
    md << "| " << a << " |";
    for (const auto& [r, sz] : columns)
      for (const Cell& c : cells)
        if (c.strategy == Strategy::lorenz && c.angle_deg == a && c.ratio == r &&
            c.n_a == sz.first) {
          std::string mark = "-";
          if (c.status == Status::run && c.error.empty()) {
            if (c.success)
              mark = "ok";
            else if (c.report["summary"]["collisions"].get<long>() > 0)
              mark = "C";
            else
              mark = c.deadlock ? "D" : "A";
          } else if (!c.error.empty()) {
            mark = "E";
          }
          md << " " << mark << " |";
        }
    md << "\n";
  }
}

void confirmations_markdown(std::ostream& md, const json& confirmations, std::uint64_t seed) {
  md << "\n## DDS confirmation\n\nA fixed sample (seed " << seed << "), one cell per strategy "
     << "and sector at least, re-run as real processes (`shoal run`, lockstep); its report must "
     << "equal the in-process one outside `wall_clock` and `meta`.\n\n| cell | sector | equal "
        "|\n|---|---|---|\n";
  for (const auto& c : confirmations)
    md << "| " << c["cell"].get<std::string>() << " | " << c["sector"].get<std::string>() << " | "
       << (c["equal"].get<bool>() ? "yes" : "**no**") << " |\n";
}

}  // namespace

void print_cell(std::ostream& os, const Cell& c) {
  os << c.name << ": ";
  if (c.status != Status::run) {
    os << status_name(c.status) << "\n";
    return;
  }
  if (!c.error.empty()) {
    os << "error: " << c.error << "\n";
    return;
  }
  const auto& sm = c.report["summary"];
  os << (c.success ? "ok" : (c.deadlock ? "DEADLOCK" : "FAILED")) << "  arrived " << sm["arrived"]
     << "/" << c.report["robots"].size() << ", collisions " << sm["collisions"]
     << ", min inter-troop " << sm["min_distance_inter_troop"] << ", makespan " << sm["makespan"];
  if (c.troops == 2) os << ", priority deviation " << sm["priority_deviation"];
  if (const auto np = non_priority_cost(c))
    os << ", troop " << np->troop << " delay " << (np->delay ? text::fixed(*np->delay, 2) : "-")
       << ", turn-back " << text::fixed(np->max_turn_back, 1) << ", apogee error "
       << (np->apogee_error ? text::fixed(*np->apogee_error, 3) : "-");
  if (c.troops != 2) {
    const auto ratio = makespan_over_solo(c);
    os << ", rejected draws " << c.rejected << ", makespan / longest solo "
       << (ratio ? text::fixed(*ratio, 3) : std::string("-"));
    if (sm.contains("claim_violations")) os << ", claim violations " << sm["claim_violations"];
  }
  if (sm.contains("held_ticks")) os << ", held " << sm["held_ticks"];
  os << "\n";
}

// The many-troop cells' results, for their tables (sweep_many.h).
std::vector<ManyTroopsResult> many_results(const std::vector<Cell>& cells) {
  std::vector<ManyTroopsResult> many;
  for (const Cell& c : cells) {
    if (c.troops == 2) continue;
    ManyTroopsResult m;
    m.troops = c.troops;
    m.seed = c.seed;
    m.strategy = c.strategy;
    m.coordinator = c.coordinator;
    m.recording_digest = c.recording_digest;
    m.ran = c.error.empty();
    if (m.ran) {
      const auto& sm = c.report["summary"];
      m.success = c.success;
      m.deadlock = c.deadlock;
      m.collisions = sm["collisions"].get<std::uint64_t>();
      m.arrived = sm["arrived"].get<std::size_t>();
      m.robots = c.report["robots"].size();
      m.rejected = c.rejected;
      m.makespan_over_solo = makespan_over_solo(c);
      // Another figure on its way into the report: absent from today's.
      if (sm.contains("claim_violations") && sm["claim_violations"].is_number_integer())
        m.claim_violations = sm["claim_violations"].get<std::int64_t>();
    }
    many.push_back(m);
  }
  return many;
}

void write_tables(const std::vector<Cell>& cells, const json& confirmations, const SweepRun& run,
                  const SweepOptions& o) {
  json out;
  out["cells"] = json::array();
  json per = json::object();
  for (Strategy st : {Strategy::lorenz, Strategy::none, Strategy::keep_right})
    per[to_string(st)] = strategy_totals(cells, st, run.ratios);
  for (const Cell& c : cells) out["cells"].push_back(cell_json(c));
  char date[32];
  const std::time_t now = std::time(nullptr);
  std::strftime(date, sizeof date, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&now));
  const std::vector<ManyTroopsResult> many = many_results(cells);
  out["strategies"] = per;
  out["many_troops"] = many_troops_json(many);
  out["confirmations"] = confirmations;
  out["meta"] = {{"date", date},
                 {"seconds", run.seconds},
                 {"threads", run.jobs},
                 {"quick", o.quick},
                 {"solo_scenarios", run.solo_scenarios}};
  fs::create_directories(o.out_dir);
  std::ofstream(o.out_dir + "/sweep.json") << out.dump(2) << "\n";

  std::ostringstream md;
  strategies_markdown(md, per, cells.size(), date, run);
  md << non_priority_markdown(per);
  lorenz_markdown(md, cells, run);
  md << many_troops_markdown(many);
  confirmations_markdown(md, confirmations, o.seed);
  std::ofstream(o.out_dir + "/sweep.md") << md.str();
  std::cout << md.str().substr(0, md.str().find("## lorenz by angle")) << "\nwrote " << o.out_dir
            << "/sweep.md and sweep.json\n";
}

}  // namespace shoal::sweep
