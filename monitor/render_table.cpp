#include <iomanip>
#include <sstream>

#include "render.h"
#include "text/number_text.h"

namespace shoal::monitor {

namespace {

using text::fixed;

// Columns padded to a width, left-aligned: a table that a terminal and a
// diff both read.
class Row {
 public:
  explicit Row(std::ostringstream& o) : o_(o) { line_ << "  "; }
  ~Row() {
    std::string s = line_.str();
    s.erase(s.find_last_not_of(' ') + 1);
    o_ << s << "\n";
  }
  template <class T>
  Row& col(const T& v, int width) {
    line_ << std::left << std::setw(width) << v << " ";
    return *this;
  }

 private:
  std::ostringstream& o_;
  std::ostringstream line_;
};

std::string dash_if_empty(const std::string& s) {
  return s.empty() ? "-" : s;
}

// "troop/2" for "shoal/<run>/troop/2": the run is in the block's heading.
std::string short_partition(const std::string& partition) {
  const auto p = split_partition(partition);
  return p ? p->part : partition;
}

void troops(std::ostringstream& o, const RunView& r) {
  Row(o)
      .col("troop", 6)
      .col("leader", 7)
      .col("mode", 12)
      .col("maneuver", 10)
      .col("priority", 9)
      .col("rank", 5)
      .col("cluster", 9)
      .col("arrived", 8)
      .col("lost", 5)
      .col("tick", 7);
  for (const auto& t : r.troops)
    Row(o)
        .col(t.id, 6)
        .col(t.leader ? std::to_string(t.leader) : "-", 7)
        .col(t.mode, 12)
        .col(t.maneuver, 10)
        .col(t.priority ? (*t.priority ? "yes" : "no") : "-", 9)
        .col(t.rank ? std::to_string(t.rank) : "-", 5)
        .col(dash_if_empty(t.cluster_role), 9)
        .col(std::to_string(t.arrived) + "/" + std::to_string(t.robots), 8)
        .col(t.lost, 5)
        .col(t.tick, 7);
}

void topics(std::ostringstream& o, const RunView& r) {
  Row(o).col("topic", 24).col("partition", 12).col("writers", 8).col("Hz", 8).col("samples", 9);
  for (const auto& t : r.topics)
    Row(o)
        .col(t.topic, 24)
        .col(short_partition(t.partition), 12)
        .col(t.writers, 8)
        .col(t.reading ? fixed(t.rate_hz, 1) : "-", 8)
        .col(t.total, 9);
}

}  // namespace

std::string render_table(const Snapshot& s, const std::string& now) {
  std::ostringstream o;
  o << "shoal monitor: domain " << s.domain << ", rates over " << fixed(s.window_s, 1) << " s, "
    << now << "\n";
  if (s.runs.empty()) o << "\nno run seen yet\n";
  for (const auto& r : s.runs) {
    o << "\nrun " << r.run;
    if (!r.scenario.empty()) {
      o << " (" << r.scenario << ", " << r.mode;
      if (r.mode == "realtime") o << " " << fixed(r.rate_hz, 0) << " Hz";
      o << ")";
    }
    o << ": " << r.phase << ", tick " << r.tick << ", " << fixed(r.tick_rate_hz, 1) << " ticks/s\n";
    troops(o, r);
    const auto& l = r.latency;
    o << "  loop latency (RobotState -> WheelCommand): ";
    if (l.samples == 0)
      o << "no samples\n";
    else
      o << l.samples << " samples, median " << fixed(l.median_us, 0) << " us, p99 "
        << fixed(l.p99_us, 0) << " us, max " << fixed(l.max_us, 0) << " us\n";
    topics(o, r);
  }
  o << "\nparticipants (" << s.participants.size() << ")\n";
  Row(o).col("role", 12).col("of", 10).col("host", 24).col("pid", 8).col("runs", 20).col("guid", 0);
  for (const auto& p : s.participants) {
    std::string runs;
    for (const auto& r : p.runs) runs += (runs.empty() ? "" : ",") + r;
    Row(o)
        .col(p.role.empty() ? p.name.empty() ? "?" : p.name : p.role, 12)
        .col(dash_if_empty(p.of), 10)
        .col(dash_if_empty(p.host), 24)
        .col(dash_if_empty(p.pid), 8)
        .col(dash_if_empty(runs), 20)
        .col(p.guid, 0);
  }
  return o.str();
}

}  // namespace shoal::monitor
