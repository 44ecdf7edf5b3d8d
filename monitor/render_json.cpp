#include "render.h"

namespace shoal::monitor {

namespace {

nlohmann::json or_null(const std::optional<std::uint64_t>& v) {
  return v ? nlohmann::json(*v) : nlohmann::json(nullptr);
}

nlohmann::json troop_json(const TroopView& t) {
  return {{"id", t.id},
          {"leader", t.leader},
          {"mode", t.mode},
          {"maneuver", t.maneuver},
          {"priority", t.priority ? nlohmann::json(*t.priority) : nlohmann::json(nullptr)},
          {"rank", t.rank},
          {"cluster_role",
           t.cluster_role.empty() ? nlohmann::json(nullptr) : nlohmann::json(t.cluster_role)},
          {"robots", t.robots},
          {"arrived", t.arrived},
          {"lost", t.lost},
          {"tick", t.tick}};
}

}  // namespace

nlohmann::json render_json(const Snapshot& s) {
  nlohmann::json runs = nlohmann::json::array();
  for (const auto& r : s.runs) {
    nlohmann::json troops = nlohmann::json::array(), topics = nlohmann::json::array();
    for (const auto& t : r.troops) troops.push_back(troop_json(t));
    for (const auto& t : r.topics)
      topics.push_back({{"topic", t.topic},
                        {"partition", t.partition},
                        {"writers", t.writers},
                        {"reading", t.reading},
                        {"samples", t.samples},
                        {"rate_hz", t.rate_hz},
                        {"total", t.total}});
    const auto& l = r.latency;
    runs.push_back({{"run", r.run},
                    {"scenario", r.scenario},
                    {"mode", r.mode},
                    {"rate_hz", r.rate_hz},
                    {"phase", r.phase},
                    {"tick", r.tick},
                    {"window",
                     {{"first_tick", or_null(r.window_first_tick)},
                      {"last_tick", or_null(r.window_last_tick)},
                      {"ticks", r.window_ticks},
                      {"tick_rate_hz", r.tick_rate_hz}}},
                    {"troops", troops},
                    {"topics", topics},
                    {"loop_latency_us", l.samples == 0 ? nlohmann::json{{"samples", 0},
                                                                        {"median", nullptr},
                                                                        {"p99", nullptr},
                                                                        {"max", nullptr}}
                                                       : nlohmann::json{{"samples", l.samples},
                                                                        {"median", l.median_us},
                                                                        {"p99", l.p99_us},
                                                                        {"max", l.max_us}}}});
  }
  nlohmann::json participants = nlohmann::json::array();
  for (const auto& p : s.participants)
    participants.push_back({{"guid", p.guid},
                            {"name", p.name},
                            {"role", p.role},
                            {"of", p.of},
                            {"host", p.host},
                            {"user", p.user},
                            {"process", p.process},
                            {"pid", p.pid},
                            {"runs", p.runs}});
  return {{"domain", s.domain},
          {"window_s", s.window_s},
          {"runs", runs},
          {"participants", participants}};
}

}  // namespace shoal::monitor
