// The non-priority troop's cost in the sweep's tables (sweep_cost.h).
#include "sweep_cost.h"

#include <algorithm>
#include <sstream>
#include <utility>

#include "text/number_text.h"
#include "troop_cost.h"

using nlohmann::json;

namespace shoal::sweep {
namespace {

std::optional<double> number_at(const json& j, const char* key) {
  if (!j.contains(key) || !j[key].is_number()) return std::nullopt;
  return j[key].get<double>();
}

json median_or_null(const std::vector<double>& v) {
  return v.empty() ? json(nullptr) : json(median_value(v));
}

json max_or_null(const std::vector<double>& v) {
  return v.empty() ? json(nullptr) : json(*std::max_element(v.begin(), v.end()));
}

std::string cell_text(const json& v, int prec) {
  return v.is_null() ? "-" : text::fixed(v.get<double>(), prec);
}

}  // namespace

std::optional<NonPriorityCost> non_priority_cost(const Cell& c) {
  if (c.troops != 2 || c.status != Status::run || !c.error.empty()) return std::nullopt;
  const json& priority = c.report.at("summary").value("priority_troop", json(nullptr));
  if (!priority.is_number()) return std::nullopt;
  for (const auto& t : c.report.at("troops")) {
    if (t.at("id") == priority) continue;
    NonPriorityCost out;
    out.troop = t.at("id").get<TroopId>();
    out.delay = number_at(t, "delay");
    out.extra_path = number_at(t, "extra_path");
    out.max_turn_back = number_at(t, "max_turn_back").value_or(0.0);
    for (const auto& b : t.value("bypasses", json::array()))
      for (const auto& sl : b.at("subleaders"))
        if (const auto e = number_at(sl, "apogee_error"))
          out.apogee_error = std::max(out.apogee_error.value_or(0.0), *e);
    return out;
  }
  return std::nullopt;
}

json non_priority_rows(const std::vector<Cell>& cells, Strategy st,
                       const std::vector<double>& ratios) {
  json rows = json::array();
  for (auto [na, nb] : {std::pair{3, 4}, std::pair{6, 6}})
    for (double ratio : ratios) {
      std::size_t ran = 0, no_priority = 0, not_arrived = 0;
      std::vector<double> delays, extra, turns, apogee;
      for (const Cell& c : cells) {
        if (c.troops != 2 || c.strategy != st || c.n_a != na || c.n_b != nb || c.ratio != ratio ||
            c.status != Status::run || !c.error.empty())
          continue;
        ++ran;
        const auto cost = non_priority_cost(c);
        if (!cost) {
          ++no_priority;
          continue;
        }
        turns.push_back(cost->max_turn_back);
        if (cost->apogee_error) apogee.push_back(*cost->apogee_error);
        if (!cost->delay) {
          ++not_arrived;
          continue;
        }
        delays.push_back(*cost->delay);
        if (cost->extra_path) extra.push_back(*cost->extra_path);
      }
      rows.push_back({{"sizes", std::to_string(na) + "+" + std::to_string(nb)},
                      {"ratio", ratio},
                      {"cells", ran},
                      {"no_priority", no_priority},
                      {"not_arrived", not_arrived},
                      {"median_delay", median_or_null(delays)},
                      {"max_delay", max_or_null(delays)},
                      {"median_extra_path", median_or_null(extra)},
                      {"median_max_turn_back", median_or_null(turns)},
                      {"max_turn_back", max_or_null(turns)},
                      {"max_apogee_error", max_or_null(apogee)}});
    }
  return rows;
}

std::string non_priority_markdown(const json& strategies) {
  bool any = false;
  for (const auto& [st, p] : strategies.items())
    for (const auto& r : p.value("non_priority", json::array()))
      any = any || r["cells"].get<std::size_t>() > 0;
  if (!any) return "";  // no two-troop cell ran
  std::ostringstream md;
  md << "\n## What the bypass costs the non-priority troop\n\n"
     << "Against the same troop run alone in-process (`shoal run` adds these figures to every "
        "report: docs/report.md). Delay: its last robot's arrival minus its last robot's "
        "arrival alone (s). Turn-back: the largest angle between a robot's heading and its "
        "troop's route, over its robots and every tick from the split to the reunion (deg; 0 "
        "for a troop that never enters bifurcation, as one that yields). Extra path: the "
        "median over its robots of the path driven minus the path driven alone (m). Apogee "
        "error: the largest distance of a flocking robot from its place behind its "
        "sub-leader as the sub-leader passes its apogee (m; report `apogee_error`). The "
        "non-priority troop is the one that is not `summary.priority_troop`. Over the meeting "
        "cells that ran: a cell where no troop took priority is left out (\"no priority\"); "
        "one where the non-priority troop did not arrive, in the cell or alone, is left out "
        "of delay and extra path and counted under \"not arrived\", its turn-back and apogee "
        "error still counted. Medians of an even count are the mean of the middle two.\n\n"
     << "| strategy | troops | ratio | cells | no priority | not arrived | delay, median (s) | "
        "delay, max (s) | turn-back, median (deg) | turn-back, max (deg) | extra path, median "
        "(m) | apogee error, max (m) "
        "|\n|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  for (const char* st : {"lorenz", "none", "keep-right"}) {
    if (!strategies.contains(st)) continue;
    for (const auto& r : strategies[st].value("non_priority", json::array()))
      if (r["cells"].get<std::size_t>() > 0)
        md << "| " << st << " | " << r["sizes"].get<std::string>() << " | "
           << text::fixed(r["ratio"].get<double>(), 1) << " | " << r["cells"] << " | "
           << r["no_priority"] << " | " << r["not_arrived"] << " | "
           << cell_text(r["median_delay"], 2) << " | " << cell_text(r["max_delay"], 2) << " | "
           << cell_text(r["median_max_turn_back"], 1) << " | " << cell_text(r["max_turn_back"], 1)
           << " | " << cell_text(r["median_extra_path"], 3) << " | "
           << cell_text(r.value("max_apogee_error", json(nullptr)), 3) << " |\n";
  }
  return md.str();
}

}  // namespace shoal::sweep
