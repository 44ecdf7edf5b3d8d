#include <map>
#include <sstream>

#include "render.h"

namespace shoal::monitor {

namespace {

// Label values escaped as the exposition format asks: backslash, quote, newline.
std::string escape(const std::string& v) {
  std::string out;
  for (char c : v) {
    if (c == '\\' || c == '"') out += '\\';
    if (c == '\n') {
      out += "\\n";
      continue;
    }
    out += c;
  }
  return out;
}

using Labels = std::vector<std::pair<std::string, std::string>>;

// Every sample of one metric together, after its HELP and TYPE lines, as the
// format requires: the metrics are gathered first, then written in order.
class Exposition {
 public:
  void add(const std::string& name, const std::string& type, const std::string& help,
           const Labels& labels, double value) {
    auto& m = metrics_[name];
    m.type = type;
    m.help = help;
    std::ostringstream line;
    line << name;
    if (!labels.empty()) {
      line << "{";
      for (std::size_t i = 0; i < labels.size(); ++i)
        line << (i ? "," : "") << labels[i].first << "=\"" << escape(labels[i].second) << "\"";
      line << "}";
    }
    line << " " << value << "\n";
    m.lines += line.str();
  }
  std::string text() const {
    std::string out;
    for (const auto& [name, m] : metrics_)
      out.append("# HELP ")
          .append(name)
          .append(" ")
          .append(m.help)
          .append("\n# TYPE ")
          .append(name)
          .append(" ")
          .append(m.type)
          .append("\n")
          .append(m.lines);
    return out;
  }

 private:
  struct Metric {
    std::string type, help, lines;
  };
  std::map<std::string, Metric> metrics_;
};

}  // namespace

std::string render_prometheus(const Snapshot& s) {
  Exposition e;
  for (const auto& r : s.runs) {
    const Labels run{{"run", r.run}};
    e.add("shoal_run_tick", "gauge", "The newest tick of the run's RunStatus.", run,
          static_cast<double>(r.tick));
    e.add("shoal_run_info", "gauge", "1 for every run seen, its scenario, mode and phase.",
          {{"run", r.run}, {"scenario", r.scenario}, {"mode", r.mode}, {"phase", r.phase}}, 1);
    e.add("shoal_run_tick_rate_hz", "gauge", "RunStatus samples per second over the window.", run,
          r.tick_rate_hz);
    for (const auto& t : r.troops) {
      const Labels troop{{"run", r.run}, {"troop", std::to_string(t.id)}};
      e.add("shoal_troop_robots", "gauge", "Robots of the troop.", troop, t.robots);
      e.add("shoal_troop_arrived_robots", "gauge", "Robots of the troop that have arrived.", troop,
            t.arrived);
      e.add("shoal_troop_lost_robots", "gauge", "Robots of the troop declared lost.", troop,
            t.lost);
      e.add("shoal_troop_leader", "gauge", "The troop's leader's robot id (0: not heard yet).",
            troop, t.leader);
      e.add("shoal_troop_rank", "gauge", "The troop's rank in its cluster (0: in none).", troop,
            t.rank);
      e.add("shoal_troop_tick", "gauge", "The newest RobotState tick of the troop.", troop,
            static_cast<double>(t.tick));
      e.add("shoal_troop_mode", "gauge", "1 for the troop's mode and maneuver as its leader says.",
            {{"run", r.run},
             {"troop", std::to_string(t.id)},
             {"mode", t.mode},
             {"maneuver", t.maneuver}},
            1);
      if (t.priority)
        e.add("shoal_troop_priority", "gauge", "1 when the troop has priority (two troops).", troop,
              *t.priority ? 1 : 0);
    }
    for (const auto& t : r.topics) {
      const Labels topic{{"run", r.run}, {"topic", t.topic}, {"partition", t.partition}};
      e.add("shoal_topic_writers", "gauge", "Writers discovered on the topic and partition.", topic,
            static_cast<double>(t.writers));
      if (!t.reading) continue;
      e.add("shoal_topic_rate_hz", "gauge", "Samples per second over the window.", topic,
            t.rate_hz);
      e.add("shoal_topic_samples_total", "counter", "Samples received since the monitor started.",
            topic, static_cast<double>(t.total));
    }
    const auto& l = r.latency;
    e.add("shoal_loop_latency_samples", "gauge",
          "RobotState to WheelCommand pairs seen over the window.", run,
          static_cast<double>(l.samples));
    if (l.samples > 0)
      for (const auto& [q, v] :
           {std::pair{"0.5", l.median_us}, {"0.99", l.p99_us}, {"1", l.max_us}})
        e.add("shoal_loop_latency_seconds", "gauge",
              "RobotState(k) received to that robot's WheelCommand(k) received, over the window.",
              {{"run", r.run}, {"quantile", q}}, v * 1e-6);
  }
  for (const auto& p : s.participants)
    e.add("shoal_participant_info", "gauge", "1 for every participant discovered on the domain.",
          {{"participant", p.name},
           {"guid", p.guid},
           {"role", p.role},
           {"of", p.of},
           {"host", p.host},
           {"process", p.process},
           {"pid", p.pid}},
          1);
  e.add("shoal_participants", "gauge", "Participants discovered on the domain.",
        {{"domain", std::to_string(s.domain)}}, static_cast<double>(s.participants.size()));
  return e.text();
}

}  // namespace shoal::monitor
