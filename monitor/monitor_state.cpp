#include "monitor_state.h"

#include <algorithm>

namespace shoal::monitor {

namespace {

// A robot's RobotState ticks kept for matching its WheelCommands: a command
// answers the state of its own tick, a few ticks at most after it.
constexpr std::size_t kStatesKept = 32;

bool starts_with(const std::string& s, const std::string& p) {
  return s.compare(0, p.size(), p) == 0;
}

// Nearest rank, as the simulator and the bench compute loop_latency_us.
Latency summarize(std::vector<double> v) {
  Latency l;
  l.samples = v.size();
  if (v.empty()) return l;
  std::sort(v.begin(), v.end());
  const auto rank = [&](double q) {
    return v[std::min(v.size() - 1, static_cast<std::size_t>(q * static_cast<double>(v.size())))];
  };
  l.median_us = rank(0.5);
  l.p99_us = rank(0.99);
  l.max_us = v.back();
  return l;
}

}  // namespace

std::optional<RunPartition> split_partition(const std::string& partition) {
  if (!starts_with(partition, "shoal/")) return std::nullopt;
  const auto slash = partition.find('/', 6);
  if (slash == std::string::npos || slash == 6 || slash + 1 == partition.size())
    return std::nullopt;
  RunPartition p{partition.substr(6, slash - 6), partition.substr(slash + 1)};
  // Patterns are readers' business: a writer's partition is a name.
  if (p.run.find_first_of("*?[") != std::string::npos) return std::nullopt;
  return p;
}

Role role_of(const std::string& name) {
  if (!starts_with(name, "shoal-")) return {"", ""};
  const std::string rest = name.substr(6);
  const auto cut = rest.find_first_of(" -");
  if (cut == std::string::npos) return {rest, ""};
  return {rest.substr(0, cut), rest.substr(cut + 1)};
}

std::string pid_of(const std::string& process) {
  const auto colon = process.rfind(':');
  std::string tail = colon == std::string::npos ? process : process.substr(colon + 1);
  if (tail.empty() || tail.find_first_not_of("0123456789") != std::string::npos) return "";
  return tail;
}

std::string phase_name(std::uint8_t phase) {
  switch (phase) {
    case 0:
      return "waiting";
    case 1:
      return "running";
    case 2:
      return "finished";
    case 3:
      return "failed";
    default:
      return "unknown";
  }
}

MonitorState::MonitorState(std::uint32_t domain, std::string run, double window_s)
    : domain_(domain), run_(std::move(run)), window_s_(window_s) {}

MonitorState::Run& MonitorState::run(const std::string& id) {
  return runs_[id];
}

void MonitorState::forget_before(std::deque<Seconds>& d, Seconds at) const {
  while (!d.empty() && d.front() <= at - window_s_) d.pop_front();
}

template <class T>
void MonitorState::forget_before(std::deque<std::pair<Seconds, T>>& d, Seconds at) const {
  while (!d.empty() && d.front().first <= at - window_s_) d.pop_front();
}

void MonitorState::participant(const std::string& guid, const std::string& name,
                               const std::map<std::string, std::string>& properties) {
  std::lock_guard lk(m_);
  auto& p = participants_[guid];
  p.guid = guid;
  p.name = name;
  const Role r = role_of(name);
  p.role = r.role;
  p.of = r.of;
  saw_shoal_ = saw_shoal_ || !p.role.empty();
  const auto prop = [&](const char* key) {
    const auto it = properties.find(key);
    return it == properties.end() ? std::string() : it->second;
  };
  p.host = prop("fastdds.physical_data.host");
  p.user = prop("fastdds.physical_data.user");
  p.process = prop("fastdds.physical_data.process");
  p.pid = pid_of(p.process);
}

void MonitorState::participant_gone(const std::string& guid) {
  std::lock_guard lk(m_);
  participants_.erase(guid);
}

void MonitorState::writer(const std::string& guid, const std::string& participant_guid,
                          const std::string& topic, const std::vector<std::string>& partitions) {
  std::lock_guard lk(m_);
  writers_[guid] = {participant_guid, topic, partitions};
  for (const auto& part : partitions) {
    const auto rp = split_partition(part);
    saw_shoal_ = saw_shoal_ || rp.has_value();
    if (!rp || !wants(rp->run)) continue;
    topics_[{topic, part}];  // listed (0 Hz) from the moment a writer is seen
    auto it = participants_.find(participant_guid);
    if (it != participants_.end()) it->second.runs.insert(rp->run);
  }
}

void MonitorState::writer_gone(const std::string& guid) {
  std::lock_guard lk(m_);
  writers_.erase(guid);
}

bool MonitorState::saw_shoal() const {
  std::lock_guard lk(m_);
  return saw_shoal_;
}

void MonitorState::scenario(const std::string& id, const std::string& name, const std::string& mode,
                            double rate_hz,
                            const std::vector<std::pair<std::uint32_t, std::uint32_t>>& troops) {
  if (!wants(id)) return;
  std::lock_guard lk(m_);
  Run& r = run(id);
  r.scenario = name;
  r.mode = mode;
  r.rate_hz = rate_hz;
  for (const auto& [troop, robots] : troops) r.troops[troop].expected = robots;
}

void MonitorState::run_status(const std::string& id, std::uint64_t tick, std::uint8_t phase,
                              Seconds at) {
  if (!wants(id)) return;
  std::lock_guard lk(m_);
  Run& r = run(id);
  r.phase = phase;
  r.tick = std::max(r.tick, tick);
  r.statuses.emplace_back(at, tick);
  forget_before(r.statuses, at);
}

void MonitorState::robot_state(const std::string& id, std::uint32_t troop, std::uint32_t robot,
                               std::uint64_t tick, bool arrived, bool lost, Seconds at) {
  if (!wants(id)) return;
  std::lock_guard lk(m_);
  Run& r = run(id);
  Robot& b = r.robots[robot];
  b.troop = troop;
  b.arrived = arrived;
  b.lost = lost;
  b.states.emplace_back(tick, at);
  if (b.states.size() > kStatesKept) b.states.pop_front();
  Troop& t = r.troops[troop];
  t.tick = std::max(t.tick, tick);
}

void MonitorState::wheel_command(const std::string& id, std::uint32_t robot, std::uint64_t tick,
                                 Seconds at) {
  if (!wants(id)) return;
  std::lock_guard lk(m_);
  Run& r = run(id);
  const auto it = r.robots.find(robot);
  if (it == r.robots.end()) return;
  for (const auto& [k, received] : it->second.states)
    if (k == tick) {
      r.latencies.emplace_back(at, (at - received) * 1e6);
      break;
    }
  forget_before(r.latencies, at);
}

void MonitorState::local_info(const std::string& id, std::uint32_t troop, std::uint32_t leader,
                              const std::string& mode, bool priority, const std::string& maneuver) {
  if (!wants(id)) return;
  std::lock_guard lk(m_);
  Troop& t = run(id).troops[troop];
  t.leader = leader;
  t.mode = mode;
  t.priority = priority;
  t.maneuver = maneuver;
}

void MonitorState::group_info(const std::string& id, std::uint32_t troop, std::uint32_t leader,
                              const std::string& mode, std::uint32_t rank) {
  if (!wants(id)) return;
  std::lock_guard lk(m_);
  Troop& t = run(id).troops[troop];
  t.leader = leader;
  if (t.mode == "-") t.mode = mode;  // LocalInfo's, when heard, is the leader's own
  t.rank = rank;
}

void MonitorState::arbitration(const std::string& id, std::uint32_t, std::uint32_t priority,
                               std::uint32_t active, const std::vector<std::uint32_t>& standby) {
  if (!wants(id)) return;
  std::lock_guard lk(m_);
  Run& r = run(id);
  r.troops[priority].cluster_role = "priority";
  if (active != 0) r.troops[active].cluster_role = "active";
  for (std::uint32_t s : standby) r.troops[s].cluster_role = "standby";
}

void MonitorState::reading(const std::string& topic, const std::string& partition) {
  std::lock_guard lk(m_);
  topics_[{topic, partition}].reading = true;
}

void MonitorState::sample(const std::string& topic, const std::string& partition, Seconds at) {
  std::lock_guard lk(m_);
  Topic& t = topics_[{topic, partition}];
  ++t.total;
  t.received.push_back(at);
  forget_before(t.received, at);
}

std::set<std::string> MonitorState::started_runs() const {
  std::lock_guard lk(m_);
  std::set<std::string> out;
  for (const auto& [id, r] : runs_)
    if (r.phase >= 1 && r.phase <= 3) out.insert(id);
  return out;
}

std::set<std::string> MonitorState::runs() const {
  std::lock_guard lk(m_);
  std::set<std::string> out;
  for (const auto& [id, r] : runs_) out.insert(id);
  return out;
}

Snapshot MonitorState::snapshot(Seconds at) const {
  std::lock_guard lk(m_);
  Snapshot s;
  s.domain = domain_;
  s.window_s = window_s_;
  const auto in_window = [&](Seconds t) { return t > at - window_s_ && t <= at; };
  std::map<std::string, RunView> views;
  for (const auto& [id, r] : runs_) {
    RunView v;
    v.run = id;
    v.scenario = r.scenario;
    v.mode = r.mode;
    v.rate_hz = r.rate_hz;
    v.phase = phase_name(r.phase);
    v.tick = r.tick;
    for (const auto& [t, tick] : r.statuses) {
      if (!in_window(t)) continue;
      ++v.window_ticks;
      if (!v.window_first_tick) v.window_first_tick = tick;
      v.window_last_tick = tick;
    }
    v.tick_rate_hz = static_cast<double>(v.window_ticks) / window_s_;
    std::map<std::uint32_t, TroopView> troops;
    for (const auto& [tid, t] : r.troops) {
      TroopView& tv = troops[tid];
      tv.id = tid;
      tv.leader = t.leader;
      tv.mode = t.mode;
      tv.maneuver = t.maneuver;
      tv.priority = t.priority;
      tv.rank = t.rank;
      tv.cluster_role = t.cluster_role;
      tv.robots = t.expected;
      tv.tick = t.tick;
    }
    std::map<std::uint32_t, std::uint32_t> heard;
    for (const auto& [rid, b] : r.robots) {
      TroopView& tv = troops[b.troop];
      tv.id = b.troop;
      ++heard[b.troop];
      tv.arrived += b.arrived;
      tv.lost += b.lost;
    }
    for (auto& [tid, tv] : troops) {
      if (tv.robots == 0) tv.robots = heard[tid];
      v.troops.push_back(tv);
    }
    std::vector<double> lat;
    for (const auto& [t, us] : r.latencies)
      if (in_window(t)) lat.push_back(us);
    v.latency = summarize(std::move(lat));
    views[id] = std::move(v);
  }
  std::map<std::pair<std::string, std::string>, std::size_t> writers;
  for (const auto& [g, w] : writers_)
    for (const auto& part : w.partitions) ++writers[{w.topic, part}];
  for (const auto& [key, t] : topics_) {
    const auto rp = split_partition(key.second);
    if (!rp || !wants(rp->run)) continue;
    TopicRate tr;
    tr.topic = key.first;
    tr.partition = key.second;
    const auto w = writers.find(key);
    tr.writers = w == writers.end() ? 0 : w->second;
    tr.reading = t.reading;
    tr.total = t.total;
    tr.samples =
        static_cast<std::size_t>(std::count_if(t.received.begin(), t.received.end(), in_window));
    tr.rate_hz = static_cast<double>(tr.samples) / window_s_;
    auto& v = views[rp->run];
    v.run = rp->run;
    v.topics.push_back(tr);
  }
  for (auto& [id, v] : views) s.runs.push_back(std::move(v));
  for (const auto& [g, p] : participants_) s.participants.push_back(p);
  return s;
}

}  // namespace shoal::monitor
