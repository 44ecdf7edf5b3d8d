#include "sweep_many.h"

#include <algorithm>
#include <map>
#include <sstream>
#include <tuple>

#include "text/number_text.h"

namespace shoal {
namespace {

struct Tally {
  std::size_t cells = 0, ok = 0, deadlocks = 0, errors = 0, arrived = 0, robots = 0;
  std::uint64_t collisions = 0;
  std::size_t rejected = 0;
  std::vector<double> over_solo;  ///< makespan / longest solo time, where defined
  std::int64_t claim_violations = 0;
  std::size_t with_claims = 0;  ///< cells whose report has claim_violations
};

// The three ways a many-troop cell runs, in the table's order.
struct Variant {
  Strategy strategy;
  bool coordinator;
  const char* label;
};
constexpr Variant kVariants[] = {{Strategy::lorenz, true, "lorenz, coordinator"},
                                 {Strategy::lorenz, false, "lorenz, no coordinator"},
                                 {Strategy::none, false, "none"}};

using Key = std::tuple<int, Strategy, bool>;

std::map<Key, Tally> tally(const std::vector<ManyTroopsResult>& results) {
  std::map<Key, Tally> t;
  for (const ManyTroopsResult& r : results) {
    Tally& x = t[{r.troops, r.strategy, r.coordinator}];
    ++x.cells;
    if (!r.ran) {
      ++x.errors;
      continue;
    }
    x.ok += r.success;
    x.deadlocks += r.deadlock;
    x.collisions += r.collisions;
    x.arrived += r.arrived;
    x.robots += r.robots;
    x.rejected += r.rejected;
    if (r.makespan_over_solo) x.over_solo.push_back(*r.makespan_over_solo);
    if (r.claim_violations) {
      x.claim_violations += *r.claim_violations;
      ++x.with_claims;
    }
  }
  for (auto& [key, x] : t) std::sort(x.over_solo.begin(), x.over_solo.end());
  return t;
}

// The median of a sorted list (the mean of the middle two when even).
double median_of(const std::vector<double>& sorted) {
  const std::size_t n = sorted.size();
  return n % 2 ? sorted[n / 2] : (sorted[n / 2 - 1] + sorted[n / 2]) / 2;
}

// Per troop count: (seeds run both with and without the coordinator, of them
// the ones whose recordings are equal).
std::map<int, std::pair<std::size_t, std::size_t>> alike(
    const std::vector<ManyTroopsResult>& results) {
  std::map<std::pair<int, unsigned>, std::map<bool, std::string>> digests;
  for (const ManyTroopsResult& r : results)
    if (r.ran && r.strategy == Strategy::lorenz)
      digests[{r.troops, r.seed}][r.coordinator] = r.recording_digest;
  std::map<int, std::pair<std::size_t, std::size_t>> out;
  for (const auto& [key, d] : digests) {
    if (d.size() != 2) continue;
    auto& [both, equal] = out[key.first];
    ++both;
    equal += d.at(true) == d.at(false);
  }
  return out;
}

std::string percent(std::size_t part, std::size_t whole) {
  return text::fixed(whole ? 100.0 * double(part) / double(whole) : 0.0, 0) + " %";
}

std::string metres(double side) {
  return text::general(side) + " m x " + text::general(side) + " m";
}

}  // namespace

nlohmann::json many_troops_json(const std::vector<ManyTroopsResult>& results) {
  nlohmann::json out = nlohmann::json::array();
  const auto same = alike(results);
  for (const auto& [key, x] : tally(results)) {
    const auto [n, st, coordinator] = key;
    nlohmann::json row = {{"troops", n},
                          {"arena", many_troops_arena(n)},
                          {"strategy", to_string(st)},
                          {"coordinator", coordinator},
                          {"cells", x.cells},
                          {"succeeded", x.ok},
                          {"collisions", x.collisions},
                          {"deadlocks", x.deadlocks},
                          {"robots_arrived", x.arrived},
                          {"robots", x.robots},
                          {"rejected_draws", x.rejected},
                          {"cells_with_makespan_over_solo", x.over_solo.size()},
                          {"median_makespan_over_solo", nullptr},
                          {"max_makespan_over_solo", nullptr},
                          {"claim_violations", nullptr},
                          {"cells_with_claim_violations", x.with_claims},
                          {"errors", x.errors}};
    if (!x.over_solo.empty()) {
      row["median_makespan_over_solo"] = median_of(x.over_solo);
      row["max_makespan_over_solo"] = x.over_solo.back();
    }
    if (x.with_claims) row["claim_violations"] = x.claim_violations;
    if (st == Strategy::lorenz && same.count(n)) {
      row["seeds_run_both_ways"] = same.at(n).first;
      row["seeds_moving_alike"] = same.at(n).second;
    }
    out.push_back(row);
  }
  return out;
}

std::string many_troops_markdown(const std::vector<ManyTroopsResult>& results) {
  if (results.empty()) return "";
  const auto t = tally(results);
  const auto same = alike(results);
  std::ostringstream md;
  md << "\n## More than two troops\n\nN troops of three robots, starts and targets drawn from "
        "the seed (1 to "
     << kManySeeds
     << ") by the generator of scenarios/eight-random.yaml (docs/scenario.md) across a "
        "4 m x 4 m arena, 5 m x 5 m for 12 troops, 30 s a troop and 240 s at least ("
     << many_troops_time_limit(12)
     << " s for 12); in-process. `lorenz, coordinator`: "
        "the coordinator's Arbiter hosted in the run, its Arbitrations handed to the leaders "
        "one tick later, as the coordinator process does; `lorenz, no coordinator`: the leaders "
        "arbitrating among themselves (its fallback, docs/method.md \"Clusters and their order\"); "
        "`none`: formation "
        "and local avoidance only. Success: every robot arrived, 0 collisions, robots of "
        "different troops never closer than 2 body radii + "
     << text::fixed(kManyInterTroopMargin, 2)
     << " m, and no deadlock. Rejected draws: the generator's, summed over the seeds (the same "
        "troops, so the same count, for every strategy). Makespan / solo: the cell's makespan "
        "over the longest of its troops' times alone (each troop run by itself, in-process), "
        "median and maximum over the cells where every robot arrived (how many in brackets). "
        "Claim violations: summary.claim_violations summed over the cells, n/a where the "
        "reports do not have it. \"moved alike\": seeds whose recordings (every pose of every "
        "tick) are equal with and without the coordinator.\n\n"
        "| troops | arena | strategy | success | collisions | deadlocks | arrived | rejected "
        "draws | makespan / solo, median | makespan / solo, max | claim violations | moved "
        "alike |\n|---:|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  for (int n : kManyTroops) {
    for (const Variant& v : kVariants) {
      const auto it = t.find({n, v.strategy, v.coordinator});
      if (it == t.end()) continue;
      const Tally& a = it->second;
      md << "| " << n << " | " << metres(many_troops_arena(n)) << " | " << v.label << " | "
         << percent(a.ok, a.cells) << " (" << a.ok << "/" << a.cells << ")";
      if (a.errors) md << ", " << a.errors << " errors";
      md << " | " << a.collisions << " | " << a.deadlocks << " | " << percent(a.arrived, a.robots)
         << " (" << a.arrived << "/" << a.robots << ") | " << a.rejected << " | ";
      if (a.over_solo.empty())
        md << "- | - | ";
      else
        md << text::fixed(median_of(a.over_solo), 2) << " (" << a.over_solo.size() << ") | "
           << text::fixed(a.over_solo.back(), 2) << " | ";
      const std::size_t ran = a.cells - a.errors;
      if (a.with_claims == 0)
        md << "n/a";
      else if (a.with_claims == ran)
        md << a.claim_violations;
      else
        md << a.claim_violations << " (" << a.with_claims << " of " << ran << " cells)";
      const auto s = same.find(n);
      if (v.strategy != Strategy::lorenz || s == same.end())
        md << " | - |\n";
      else
        md << " | " << s->second.second << "/" << s->second.first << " |\n";
    }
  }
  return md.str();
}

}  // namespace shoal
