#include "method/input_book.h"

#include <set>

#include "method/arbitration.h"

namespace shoal {

void InputBook::set_status(Tick k, const std::map<RobotId, Tick>& lost_at,
                           const std::map<RobotId, Vec2>& wrecks, const std::set<RobotId>& silent) {
  if (!status_tick_ || k > *status_tick_) status_tick_ = k;
  for (const auto& [id, t] : lost_at) lost_at_.emplace(id, t);
  for (const auto& [id, at] : wrecks) wrecks_.emplace(id, at);
  silent_.insert(silent.begin(), silent.end());
}

void InputBook::set_coordinator(Coordinator c, Tick lost_at) {
  if (coordinator_ == Coordinator::lost) return;  // a lost coordinator stays lost
  coordinator_ = c;
  coordinator_lost_at_ = lost_at;
}

std::optional<Tick> InputBook::oldest_state_tick() const {
  if (states_.empty()) return std::nullopt;
  return states_.begin()->first;
}

std::optional<Tick> InputBook::newest_state_tick() const {
  if (states_.empty()) return std::nullopt;
  return states_.rbegin()->first;
}

std::optional<std::vector<RobotState>> InputBook::troop_states(const TroopBrain& b, Tick k) const {
  auto it = states_.find(k);
  if (it == states_.end()) return std::nullopt;
  std::vector<RobotState> out;
  out.reserve(b.troop_robots().size());
  for (RobotId id : b.troop_robots()) {
    auto s = it->second.find(id);
    if (s == it->second.end()) return std::nullopt;
    out.push_back(s->second);
  }
  return out;
}

std::optional<Needs> InputBook::needs(const TroopBrain& b, Tick k) const {
  auto it = states_.find(k);
  if (it == states_.end()) return std::nullopt;
  // The leader: the first robot not lost (TroopBrain::leader_index), else the first.
  std::optional<std::size_t> leader;
  const std::vector<RobotId>& ids = b.troop_robots();
  for (std::size_t i = 0; i < ids.size(); ++i) {
    auto s = it->second.find(ids[i]);
    if (s == it->second.end()) return std::nullopt;
    if (!leader && !s->second.lost) leader = i;
  }
  return b.needs(k, leader.value_or(0));
}

namespace {

// The sample of exactly `k` (exact), else the newest one not after it.
template <class T>
const T* sample_of(const std::map<Tick, T>& m, Tick k, bool exact) {
  if (exact) {
    auto it = m.find(k);
    return it == m.end() ? nullptr : &it->second;
  }
  auto it = m.upper_bound(k);
  return it == m.begin() ? nullptr : &std::prev(it)->second;
}

}  // namespace

const GroupInfo* InputBook::group_sample(TroopId t, Tick k, bool exact) const {
  const auto of_t =
      [t](const std::map<TroopId, std::shared_ptr<const GroupInfo>>& at) -> const GroupInfo* {
    const auto j = at.find(t);
    return j == at.end() ? nullptr : j->second.get();
  };
  if (exact) {
    const auto it = groups_.find(k);
    return it == groups_.end() ? nullptr : of_t(it->second);
  }
  for (auto it = groups_.upper_bound(k); it != groups_.begin();)
    if (const GroupInfo* g = of_t((--it)->second)) return g;
  return nullptr;
}

std::optional<Observation> InputBook::assemble(const TroopBrain& b, Tick k, bool strict) const {
  auto troop = troop_states(b, k);
  if (!troop) return std::nullopt;
  const Needs needs = b.needs(k, *troop);
  Observation obs;
  obs.tick = k;
  obs.troop = std::move(*troop);
  // RunStatus(k), which the simulator publishes before RobotState(k), says
  // which robots are lost by k, where they stand, and so which troops'
  // samples of k - 1 to wait for.
  if (strict && (!status_tick_ || *status_tick_ < k)) return std::nullopt;
  // After a succession the predecessor's last samples are waited for only if
  // it published at k - 1.
  const bool exact = strict && (!needs.succession ||
                                published_at(*s_.troop_of(b.self()), lost_at_, silent_, k - 1));
  if (needs.local_prev) {
    if (const LocalInfo* li = sample_of(local_, k - 1, exact))
      obs.local_prev = *li;
    else if (exact)
      return std::nullopt;
  }
  if (needs.own_prev) {
    if (const GroupInfo* own = group_sample(b.troop(), k - 1, exact))
      obs.own_prev = *own;
    else if (exact)
      return std::nullopt;
  }
  for (const auto& [id, t] : lost_at_)
    if (const auto w = wrecks_.find(id); t <= k && w != wrecks_.end())
      obs.wrecks.emplace_back(id, w->second);
  if (needs.groups_prev) {
    std::set<TroopId> live;
    for (const auto& t : s_.troops)
      if (published_at(t, lost_at_, silent_, k - 1)) live.insert(t.id);
    live.erase(b.troop());
    obs.groups_prev.reserve(live.size());
    for (TroopId t : live) {
      const GroupInfo* g = group_sample(t, k - 1, strict);
      if (g)
        obs.groups_prev.push_back(*g);
      else if (strict)
        return std::nullopt;
    }
    // A live coordinator answers the same samples of k - 1: in lockstep the
    // leader waits for its answer (until the simulator declares it lost).
    const bool answers = coordinator_ == Coordinator::live ||
                         (coordinator_ == Coordinator::lost && k < coordinator_lost_at_);
    if (answers && has_clusters(s_)) {
      const auto mark = coordinator_ticks_.find(k - 1);
      const auto it = arbitrations_.find(k - 1);
      const std::size_t held = it == arbitrations_.end() ? 0 : it->second.size();
      if (mark != coordinator_ticks_.end() && held >= mark->second) {
        obs.arbitrations_prev.emplace();
        if (held)
          for (const auto& [c, a] : it->second) obs.arbitrations_prev->push_back(a);
      } else if (strict) {
        return std::nullopt;
      }
    }
  }
  return obs;
}

void InputBook::forget_through(Tick k) {
  states_.erase(states_.begin(), states_.upper_bound(k));
  local_.erase(local_.begin(), local_.lower_bound(k));
  groups_.erase(groups_.begin(), groups_.lower_bound(k));
  arbitrations_.erase(arbitrations_.begin(), arbitrations_.lower_bound(k));
  coordinator_ticks_.erase(coordinator_ticks_.begin(), coordinator_ticks_.lower_bound(k));
}

}  // namespace shoal
