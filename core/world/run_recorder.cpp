#include "world/run_recorder.h"

#include <filesystem>
#include <fstream>

#include "method/troop_claim.h"
#include "world/trajectory_svg.h"

namespace shoal {
namespace {

void write_file(const std::filesystem::path& p, const std::string& text) {
  std::ofstream f(p, std::ios::binary);
  f << text;
  if (!f) throw std::runtime_error("cannot write " + p.string());
}

}  // namespace

RunRecorder::RunRecorder(const Scenario& s)
    : s_(s), claims_(claim_params(s).horizon), formation_(s) {}

void RunRecorder::record(const World& w) {
  if (w.tick() > kLag) take_in(w.tick() - 1 - kLag);
  std::vector<WheelCommand> held;
  held.reserve(w.states().size());
  for (std::size_t i = 0; i < w.states().size(); ++i) held.push_back(w.command(i));
  recording_.record(w.states(), held);
  claims_.record(w.tick(), w.states());
  formation_.record(w);
  trail_.resize(w.states().size());
  poses_.resize(w.states().size());
  for (std::size_t i = 0; i < trail_.size(); ++i) {
    trail_[i].push_back(w.states()[i].pose.position());
    poses_[i].push_back(w.states()[i].pose);
  }
}

void RunRecorder::observe(const Arbitration& a, Tick stamp, const std::string& by) {
  // Once per decision, membership and active troop (a newcomer on standby is
  // a change, and so is an active troop handed over).
  std::string key = by + ":" + std::to_string(a.active);
  for (TroopId t : a.members()) key += "," + std::to_string(t);
  nlohmann::json record = {{"stamp", stamp},       {"tick", a.tick},         {"epoch", a.epoch},
                           {"cluster", a.cluster}, {"priority", a.priority}, {"active", a.active},
                           {"standby", a.standby}, {"decided_by", by}};
  // The earliest stamp wins, whatever came first; at one stamp, the smaller record.
  auto [it, fresh] = arbitrations_.try_emplace({a.cluster, a.epoch, key}, stamp, record);
  if (!fresh &&
      std::pair(stamp, record.dump()) < std::pair(it->second.first, it->second.second.dump()))
    it->second = {stamp, std::move(record)};
}

bool RunRecorder::holds(Tick j, const std::vector<TroopId>& troops) const {
  if (taken_through_ && j <= *taken_through_) return true;  // taken in: waiting for it is over
  const auto at = filed_.find(j);
  for (TroopId t : troops)
    if (at == filed_.end() || !at->second.count(t) || !claims_.holds(j, t)) return false;
  return true;
}

void RunRecorder::flush() {
  if (!filed_.empty()) take_in(filed_.rbegin()->first);
}

void RunRecorder::take_in(Tick through) {
  while (!filed_.empty() && filed_.begin()->first <= through) {
    for (const auto& [t, l] : filed_.begin()->second) take(l);
    filed_.erase(filed_.begin());
  }
  if (!taken_through_ || through > *taken_through_) taken_through_ = through;
}

void RunRecorder::observe(const GroupInfo& g) {
  claims_.observe(g);
  if (has_clusters(s_)) plans_[g.troop][g.tick] = {g.plan_rank, g.plan_option, g.plan_against};
}

void RunRecorder::observe(const LocalInfo& l) {
  if (taken_through_ && l.tick <= *taken_through_) {
    ++late_;  // its tick is taken in without it
    return;
  }
  filed_[l.tick].emplace(l.troop, l);
}

void RunRecorder::take(const LocalInfo& l) {
  auto& timeline = phases_[l.troop];
  auto& newest = newest_local_[l.troop];
  // Samples of one writer arrive in order; an older one changes nothing.
  if (!timeline.empty() && l.tick <= newest) return;
  newest = l.tick;
  if (l.stand_still) ++held_[l.troop];
  if (timeline.empty() || timeline.back().first != l.mode) timeline.emplace_back(l.mode, l.tick);
  auto& moves = maneuvers_[l.troop];
  if (moves.empty() || moves.back().first != l.maneuver) {
    moves.emplace_back(l.maneuver, l.tick);
    claims_.keep(l.troop, l.tick);  // the claim the troop made as it changed course
  }
  if (l.risk && l.priority) {
    auto& b = priority_beliefs_[l.troop];
    if (!b.empty() && b.back().second + 1 == l.tick)
      b.back().second = l.tick;
    else
      b.emplace_back(l.tick, l.tick);
  }
  const auto prev = last_local_.find(l.troop);
  const bool had = prev != last_local_.end();
  using nlohmann::json;
  if (l.risk && l.epoch > 0 && (!had || prev->second.epoch != l.epoch)) {
    auto& d = decisions_[l.troop];
    if (d.is_null()) d = json::array();
    d.push_back({{"tick", l.tick},
                 {"epoch", l.epoch},
                 {"peer", l.peer},
                 {"priority", l.priority},
                 {"f_self", l.f_self},
                 {"f_peer", l.f_peer},
                 {"alpha", l.alpha}});
  }
  if (l.mode == TroopMode::bifurcation && (!had || prev->second.mode != TroopMode::bifurcation)) {
    auto& b = bypasses_[l.troop];
    if (b.is_null()) b = json::array();
    json subs = json::array();
    for (const auto& sp : l.subleaders)
      subs.push_back({{"robot", sp.robot},
                      {"side", sp.side},
                      {"k", sp.k},
                      {"apogee", {{"x", sp.apogee.x()}, {"y", sp.apogee.y()}}}});
    splits_[l.troop].push_back(l);
    b.push_back({{"split_tick", l.split_tick},
                 {"kind", to_string(l.maneuver)},
                 {"sigma", l.sigma},
                 {"alpha", l.alpha},
                 {"forward", {{"x", l.forward.x()}, {"y", l.forward.y()}}},
                 {"subgroups", l.subleaders.size()},
                 {"subleaders", subs}});
  }
  last_local_[l.troop] = l;
}

nlohmann::json RunRecorder::report(const World& w, const std::string& scenario_hash,
                                   const std::string& mode, EndReason end) const {
  using nlohmann::json;
  if (!filed_.empty()) throw std::logic_error("RunRecorder::report() before flush()");
  // The state at tick k results from the plan of k - 1: it holds its formation
  // unless the troop's mode at k - 1 was a bypass or a reunion.
  const FormationTracker::InFormation held = [this](TroopId t, Tick k) {
    const auto it = phases_.find(t);
    if (it == phases_.end() || k == 0) return true;
    TroopMode then = TroopMode::maintenance;
    for (const auto& [m, from] : it->second)
      if (from <= k - 1) then = m;
    return then != TroopMode::bifurcation && then != TroopMode::unification;
  };
  json report = build_report(s_, scenario_hash, mode, w, formation_, recording_, end, held);
  claims_.finish();
  report["summary"]["claims"] = claims_.summary();
  report["summary"]["claim_violations"] = claims_.outside() + claims_.conflicts();
  report["claims"] = {{"file", "claims.csv"}, {"lines", claims_.lines()}};
  std::uint64_t held_ticks = 0;
  std::optional<double> max_apogee_error;
  for (auto& t : report["troops"]) {
    const TroopId id = t["id"].get<TroopId>();
    const auto h = held_.find(id);
    t["held_ticks"] = h == held_.end() ? 0 : h->second;
    held_ticks += t["held_ticks"].get<std::uint64_t>();
    json timeline = json::array();
    if (auto it = phases_.find(id); it != phases_.end())
      for (const auto& [m, tick] : it->second)
        timeline.push_back({{"phase", to_string(m)}, {"tick", tick}});
    // The troop's arrival is the simulator's to judge: the tick its last robot arrived.
    bool all_arrived = true;
    Tick arrived_at = 0;
    for (std::size_t i = 0; i < w.states().size(); ++i) {
      if (w.states()[i].troop != id) continue;
      const auto& at = w.tallies()[i].arrival_tick;
      all_arrived = all_arrived && at.has_value();
      if (at) arrived_at = std::max(arrived_at, *at);
    }
    if (all_arrived && (timeline.empty() || timeline.back()["phase"] != "arrived"))
      timeline.push_back({{"phase", "arrived"}, {"tick", arrived_at}});
    t["phases"] = timeline;
    json moves = json::array();
    if (auto it = maneuvers_.find(id); it != maneuvers_.end())
      for (const auto& [m, tick] : it->second)
        moves.push_back({{"maneuver", to_string(m)}, {"tick", tick}});
    t["maneuvers"] = moves;
    if (has_clusters(s_)) {
      // Each change of rank, option or the troop it is held by, in tick order.
      json plans = json::array();
      std::optional<std::tuple<std::uint32_t, PlanOption, TroopId>> last;
      if (auto it = plans_.find(id); it != plans_.end())
        for (const auto& [tick, p] : it->second) {
          if (last == p) continue;
          last = p;
          plans.push_back({{"tick", tick},
                           {"rank", std::get<0>(p)},
                           {"option", to_string(std::get<1>(p))},
                           {"against", std::get<2>(p)}});
        }
      t["plans"] = plans;
    }
    const auto d = decisions_.find(id);
    t["decisions"] = d == decisions_.end() ? json::array() : d->second;
    t["bypasses"] = bypasses_of(w, id);
    for (const auto& b : t["bypasses"])
      for (const auto& sl : b["subleaders"])
        if (!sl["apogee_error"].is_null())
          max_apogee_error =
              std::max(max_apogee_error.value_or(0.0), sl["apogee_error"].get<double>());
  }
  report["summary"]["max_apogee_error"] =
      max_apogee_error ? json(*max_apogee_error) : json(nullptr);
  report["summary"]["held_ticks"] = held_ticks;
  if (has_clusters(s_)) {
    // In the order of the samples they answer, then of cluster and epoch.
    std::vector<std::pair<Tick, const nlohmann::json*>> order;
    for (const auto& [key, first] : arbitrations_) order.emplace_back(first.first, &first.second);
    std::stable_sort(order.begin(), order.end(),
                     [](const auto& a, const auto& b) { return a.first < b.first; });
    nlohmann::json arbs = nlohmann::json::array();
    for (const auto& [stamp, rec] : order) arbs.push_back(*rec);
    report["arbitrations"] = arbs;
    report["coordinator_lost_tick"] =
        coordinator_lost_ ? nlohmann::json(*coordinator_lost_) : nlohmann::json(nullptr);
    nlohmann::json beliefs = nlohmann::json::object();
    for (const auto& [t, spans] : priority_beliefs_) {
      nlohmann::json list = nlohmann::json::array();
      for (const auto& [from, to] : spans) list.push_back({from, to});
      beliefs[std::to_string(t)] = list;
    }
    report["priority_beliefs"] = beliefs;
  }
  return report;
}

nlohmann::json RunRecorder::bypasses_of(const World& w, TroopId id) const {
  const auto b = bypasses_.find(id);
  if (b == bypasses_.end()) return nlohmann::json::array();
  nlohmann::json out = b->second;
  const std::vector<LocalInfo>& splits = splits_.at(id);
  const auto& timeline = phases_.at(id);
  for (std::size_t j = 0; j < out.size() && j < splits.size(); ++j) {
    const LocalInfo& split = splits[j];
    // The bypass lasts until the troop's next phase.
    Tick to = w.tick();
    for (const auto& [mode, from] : timeline)
      if (from > split.tick && mode != TroopMode::bifurcation) {
        to = from;
        break;
      }
    for (std::size_t i = 0; i < split.subleaders.size() && i < out[j]["subleaders"].size(); ++i) {
      const auto e = apogee_error(s_, w, poses_, split, split.subleaders[i], split.split_tick, to);
      out[j]["subleaders"][i]["apogee_error"] = e ? nlohmann::json(*e) : nlohmann::json(nullptr);
    }
  }
  return out;
}

Vec2 RunRecorder::troop_centroid(const World& w, TroopId t, Tick k) const {
  Vec2 sum = Vec2::Zero();
  std::size_t n = 0;
  for (std::size_t i = 0; i < w.setups().size(); ++i) {
    if (w.setups()[i].troop != t || trail_[i].empty()) continue;
    sum += trail_[i][std::min<std::size_t>(k, trail_[i].size() - 1)];
    ++n;
  }
  return n ? Vec2(sum / static_cast<double>(n)) : Vec2::Zero();
}

std::vector<SvgMark> RunRecorder::marks(const World& w) const {
  std::vector<SvgMark> out;
  for (const auto& [troop, splits] : bypasses_)
    for (const auto& b : splits) {
      const Tick k = b.at("split_tick").get<Tick>();
      out.push_back({"split", troop_centroid(w, troop, k),
                     "troop " + std::to_string(troop) + " " + b.at("kind").get<std::string>()});
      for (const auto& sl : b.at("subleaders"))
        out.push_back(
            {"apogee",
             {sl.at("apogee").at("x").get<double>(), sl.at("apogee").at("y").get<double>()},
             "apogee " + std::to_string(sl.at("robot").get<RobotId>())});
    }
  for (const auto& [troop, timeline] : phases_)
    for (std::size_t i = 1; i < timeline.size(); ++i)
      if (timeline[i].first == TroopMode::reaching)
        out.push_back({"reunion", troop_centroid(w, troop, timeline[i].second),
                       "troop " + std::to_string(troop) + " reunited"});
  return out;
}

void RunRecorder::write(const std::string& dir, const World& w,
                        const nlohmann::json& report) const {
  const std::filesystem::path out(dir);
  std::filesystem::create_directories(out);
  write_file(out / "recording.csv", recording_.text());
  claims_.finish();
  write_file(out / "claims.csv", std::string(ClaimCheck::header()) + claims_.text());
  std::vector<SvgClaim> drawn;
  for (const auto& [troop, tick, claim] : claims_.kept()) drawn.push_back({troop, tick, claim});
  write_file(out / "trajectories.svg", trajectory_svg(s_, w, trail_, marks(w), drawn));
  write_file(out / "report.json", report.dump(2) + "\n");
}

}  // namespace shoal
