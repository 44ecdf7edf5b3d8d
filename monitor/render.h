#pragma once
// The three ways `shoal monitor` shows a Snapshot: a table for a terminal,
// one JSON document for scripts, Prometheus's text exposition for scrapers.
#include <nlohmann/json.hpp>
#include <string>

#include "monitor_state.h"

namespace shoal::monitor {

/// The live view: one block per run (troops, latency, topic rates), then the
/// participants. `now` is the wall-clock time printed in the heading.
std::string render_table(const Snapshot& s, const std::string& now);

/// docs/monitor.md "JSON" describes every key.
nlohmann::json render_json(const Snapshot& s);

/// Prometheus text exposition format 0.0.4: shoal_* metrics with run, troop,
/// topic, partition and participant labels (docs/monitor.md "Prometheus").
std::string render_prometheus(const Snapshot& s);

}  // namespace shoal::monitor
