// Risk clusters and their arbitration when more than two troops meet
// (ALGORITHM.md section 5): one pure rule for the coordinator and for every
// leader's fallback, fed the same tick-stamped samples.
#include "method/arbitration.h"

#include <algorithm>
#include <map>
#include <numeric>
#include <tuple>

#include "method/troop_plan.h"

namespace shoal {
namespace {

/// Union-find over indices, with the smaller root kept (deterministic).
class Components {
 public:
  explicit Components(std::size_t n) : parent_(n) { std::iota(parent_.begin(), parent_.end(), 0); }
  std::size_t find(std::size_t i) {
    while (parent_[i] != i) i = parent_[i] = parent_[parent_[i]];
    return i;
  }
  void join(std::size_t a, std::size_t b) {
    a = find(a);
    b = find(b);
    if (a != b) parent_[std::max(a, b)] = std::min(a, b);
  }

 private:
  std::vector<std::size_t> parent_;
};

/// Groups by ascending troop id, then the components of `joined` pairs.
std::vector<std::vector<std::size_t>> components(
    std::size_t n, const std::vector<std::pair<std::size_t, std::size_t>>& joined) {
  Components c(n);
  for (const auto& [a, b] : joined) c.join(a, b);
  std::map<std::size_t, std::vector<std::size_t>> by_root;
  for (std::size_t i = 0; i < n; ++i) by_root[c.find(i)].push_back(i);
  std::vector<std::vector<std::size_t>> out;
  for (auto& [root, members] : by_root) out.push_back(std::move(members));
  return out;
}

std::vector<const GroupInfo*> sorted_by_id(const std::vector<GroupInfo>& groups) {
  std::vector<const GroupInfo*> out;
  for (const GroupInfo& g : groups) out.push_back(&g);
  std::sort(out.begin(), out.end(),
            [](const GroupInfo* a, const GroupInfo* b) { return a->troop < b->troop; });
  return out;
}

}  // namespace

std::vector<TroopId> Arbitration::members() const {
  std::vector<TroopId> m = standby;
  m.push_back(priority);
  if (active) m.push_back(active);
  std::sort(m.begin(), m.end());
  return m;
}

std::vector<std::vector<TroopId>> risk_clusters(const std::vector<GroupInfo>& groups,
                                                const RiskParams& rp) {
  const auto g = sorted_by_id(groups);
  std::vector<std::pair<std::size_t, std::size_t>> edges;
  for (std::size_t i = 0; i < g.size(); ++i)
    for (std::size_t j = i + 1; j < g.size(); ++j)
      if (risk_raised(*g[i], *g[j], rp)) edges.emplace_back(i, j);
  std::vector<std::vector<TroopId>> out;
  for (const auto& comp : components(g.size(), edges)) {
    std::vector<TroopId> ids;
    for (std::size_t i : comp) ids.push_back(g[i]->troop);
    out.push_back(std::move(ids));
  }
  return out;
}

Arbitration arbitrate(const std::vector<const GroupInfo*>& cluster, Tick tick,
                      const ArbiterParams& p) {
  std::vector<const GroupInfo*> order = cluster;
  const auto key = [&](const GroupInfo* g) {
    return std::make_tuple(g->mode == TroopMode::arrived ? 0 : 1,
                           -priority_score(*g, p.v_ceiling, p.e0, p.weights), g->troop);
  };
  std::sort(order.begin(), order.end(),
            [&](const GroupInfo* a, const GroupInfo* b) { return key(a) < key(b); });
  Arbitration a;
  a.tick = tick;
  a.epoch = tick + 1;
  a.cluster = order.empty() ? 0 : order.front()->troop;
  for (const GroupInfo* g : order) a.cluster = std::min(a.cluster, g->troop);
  if (order.empty()) return a;
  a.priority = order.front()->troop;
  const GroupInfo* active = nullptr;
  for (std::size_t i = 1; i < order.size(); ++i) {
    if (!active && order[i]->mode != TroopMode::arrived) {
      active = order[i];
      continue;
    }
    a.standby.push_back(order[i]->troop);
  }
  std::sort(a.standby.begin(), a.standby.end());
  if (active) {
    a.active = active->troop;
    const GroupInfo& P = *order.front();
    a.follows = resolution_of(P, *active, meeting_angle(P, *active), p.body_radius,
                              p.risk.clearance) == Resolution::follow;
  }
  return a;
}

const Arbitration* Arbiter::of(TroopId t) const {
  for (const Arbitration& a : current_) {
    const auto m = a.members();
    if (std::binary_search(m.begin(), m.end(), t)) return &a;
  }
  return nullptr;
}

bool Arbiter::update(Tick stamp, const std::vector<GroupInfo>& groups,
                     const std::vector<TroopId>& live) {
  // Only live troops count: a troop just declared lost may still have a sample.
  std::map<TroopId, const GroupInfo*> at;
  for (const GroupInfo& g : groups)
    if (g.tick == stamp && std::find(live.begin(), live.end(), g.troop) != live.end())
      at[g.troop] = &g;
  for (TroopId t : live)
    if (!at.count(t)) return false;  // a sample for this tick is missing: hold
  std::vector<GroupInfo> now;
  for (const auto& [t, g] : at) now.push_back(*g);  // once each, even if `live` repeats one

  // Decisions still in force: both of the pair alive and their risk not cleared.
  std::vector<Arbitration> kept;
  for (Arbitration a : current_) {
    if (!at.count(a.priority) || (a.active && !at.count(a.active))) continue;
    if (a.active &&
        decision_cleared(*at.at(a.priority), *at.at(a.active), a.follows, p_.risk, p_.body_radius))
      continue;
    std::erase_if(a.standby, [&](TroopId t) { return !at.count(t); });
    if (a.members().size() < 3) continue;  // two troops left: the two-troop rule
    kept.push_back(std::move(a));
  }

  // Clusters: the risk graph, with the members of a decision in force bound together.
  const auto g = sorted_by_id(now);
  std::map<TroopId, std::size_t> index;
  for (std::size_t i = 0; i < g.size(); ++i) index[g[i]->troop] = i;
  std::vector<std::pair<std::size_t, std::size_t>> edges;
  for (std::size_t i = 0; i < g.size(); ++i)
    for (std::size_t j = i + 1; j < g.size(); ++j)
      if (risk_raised(*g[i], *g[j], p_.risk)) edges.emplace_back(i, j);
  for (const Arbitration& a : kept) {
    const auto m = a.members();
    for (TroopId t : m) edges.emplace_back(index.at(m.front()), index.at(t));
  }

  std::vector<Arbitration> next;
  for (const auto& comp : components(g.size(), edges)) {
    if (comp.size() < 3) continue;
    std::vector<TroopId> ids;
    std::vector<const GroupInfo*> members;
    for (std::size_t i : comp) ids.push_back(g[i]->troop), members.push_back(g[i]);
    std::vector<const Arbitration*> inside;
    for (const Arbitration& a : kept)
      if (std::binary_search(ids.begin(), ids.end(), a.priority)) inside.push_back(&a);
    if (inside.empty()) {
      next.push_back(arbitrate(members, stamp, p_));
      continue;
    }
    // The oldest decision stands; every other troop of the cluster (newcomers,
    // and the troops of a younger decision merged into it) waits on standby.
    const Arbitration* base = *std::min_element(
        inside.begin(), inside.end(), [](const Arbitration* x, const Arbitration* y) {
          return std::tie(x->epoch, x->cluster) < std::tie(y->epoch, y->cluster);
        });
    Arbitration a = *base;
    a.standby.clear();
    for (TroopId t : ids)
      if (t != a.priority && t != a.active) a.standby.push_back(t);
    next.push_back(std::move(a));
  }
  std::sort(next.begin(), next.end(),
            [](const Arbitration& x, const Arbitration& y) { return x.cluster < y.cluster; });
  current_ = std::move(next);
  return true;
}

}  // namespace shoal
