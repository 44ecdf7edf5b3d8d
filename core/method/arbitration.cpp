// Risk clusters and their arbitration when more than two troops meet
// (ALGORITHM.md section 5): one pure rule for the coordinator and for every
// leader's fallback, fed the same tick-stamped samples.
#include "method/arbitration.h"

#include <algorithm>
#include <map>
#include <numeric>
#include <set>
#include <tuple>

#include "control/drive.h"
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

namespace {
// Whether x's conflict with p is already over (the two-troop clearing rule).
bool clear_of(const GroupInfo& p, const GroupInfo& x, const ArbiterParams& ap) {
  const bool follows = resolution_of(p, x, meeting_angle(p, x), ap.body_radius,
                                     ap.risk.clearance) == Resolution::follow;
  return decision_cleared(p, x, follows, ap.risk, ap.body_radius);
}
}  // namespace

ArbiterParams arbiter_params(const Scenario& s) {
  ArbiterParams ap;
  ap.risk = risk_params(s);
  ap.v_ceiling = speed_ceiling(0, s.drive);
  ap.e0 = s.energy.e0;
  ap.body_radius = s.drive.body_radius;
  return ap;
}

std::vector<TroopId> live_troops(const Scenario& s, const std::map<RobotId, Tick>& lost_at,
                                 Tick k) {
  std::vector<TroopId> live;
  for (const TroopSpec& t : s.troops)
    for (RobotId r : t.robots)
      if (!lost_at.count(r) || lost_at.at(r) > k) {
        live.push_back(t.id);
        break;
      }
  return live;
}

Arbitration arbitrate(const std::vector<const GroupInfo*>& cluster, Tick tick,
                      const ArbiterParams& p, TroopId keeps_priority,
                      const std::set<std::pair<TroopId, TroopId>>& through) {
  Arbitration a;
  a.tick = tick;
  a.epoch = tick + 1;
  if (cluster.empty()) return a;
  a.cluster = cluster.front()->troop;
  for (const GroupInfo* g : cluster) a.cluster = std::min(a.cluster, g->troop);
  const auto ordered = [&](TroopId keeps) {
    std::vector<const GroupInfo*> order = cluster;
    // A troop standing where another member is to end goes before it: the
    // other would wait short of its target for ever.
    const auto blocks_a_target = [&](const GroupInfo* g) {
      return std::any_of(cluster.begin(), cluster.end(), [&](const GroupInfo* t) {
        return t->mode != TroopMode::arrived && stands_on_target(*g, *t, p.risk.clearance);
      });
    };
    // A troop another member is half-way round (by their two-troop decision)
    // goes on first: that bypass is finished before anything else.
    // (Not one that is itself half-way round another: it finishes that first.)
    const auto bypassed = [&](const GroupInfo* g) {
      return g->mode != TroopMode::bifurcation &&
             std::any_of(cluster.begin(), cluster.end(), [&](const GroupInfo* t) {
               return t->mode == TroopMode::bifurcation && t->decision_epoch > 0 &&
                      t->decision_peer == g->troop && t->decision_priority == g->troop;
             });
    };
    const auto key = [&](const GroupInfo* g) {
      const int rank = g->troop == keeps               ? 0
                       : g->mode == TroopMode::arrived ? 1
                       : bypassed(g)                   ? 2
                       : blocks_a_target(g)            ? 3
                                                       : 4;
      return std::make_tuple(rank, -priority_score(*g, p.v_ceiling, p.e0, p.weights), g->troop);
    };
    std::sort(order.begin(), order.end(),
              [&](const GroupInfo* x, const GroupInfo* y) { return key(x) < key(y); });
    return order;
  };
  // The active troop: among those after the priority one that still move and
  // whose conflict with it is not over, the first in formation that cannot
  // wait for it (a leader would make it active anyway), else the first: then
  // the one that can wait does, rather than two troops going round the
  // priority troop at once, each blind to the other. (Head-on ones only: 26
  // succeed, 39 contacts on the sweep's 40 lorenz cells, against 27 and 34.)
  const auto active_of = [&](const std::vector<const GroupInfo*>& order) -> const GroupInfo* {
    const GroupInfo* first = nullptr;
    for (std::size_t i = 1; i < order.size(); ++i) {
      const GroupInfo& x = *order[i];
      if (x.mode == TroopMode::arrived || through.count({order.front()->troop, x.troop})) continue;
      if (clear_of(*order.front(), x, p)) continue;
      if (in_formation(x.mode) && cannot_wait(x, *order.front(), p.body_radius, p.risk.clearance))
        return &x;
      if (!first) first = &x;
    }
    return first;
  };
  std::vector<const GroupInfo*> order = ordered(keeps_priority);
  // A priority troop kept from a cleared decision with nothing left to answer
  // here has no claim to the cluster any more.
  if (keeps_priority && !active_of(order)) order = ordered(0);
  // Nor has a troop that has arrived, once nothing of the cluster has to go
  // round it: the first troop that someone has to avoid leads (else the
  // first that moves), and the arrived one waits where it stands.
  for (std::size_t i = 0; i + 1 < order.size() && !active_of(order); ++i) {
    if (order.front()->mode != TroopMode::arrived) break;
    std::rotate(order.begin(), order.begin() + 1, order.end());
  }
  const GroupInfo* active = active_of(order);
  a.priority = order.front()->troop;
  for (std::size_t i = 1; i < order.size(); ++i)
    if (order[i] != active) a.standby.push_back(order[i]->troop);
  std::sort(a.standby.begin(), a.standby.end());
  if (active) {
    a.active = active->troop;
    const GroupInfo& P = *order.front();
    a.follows = resolution_of(P, *active, meeting_angle(P, *active), p.body_radius,
                              p.risk.clearance) == Resolution::follow;
  }
  return a;
}

void Arbiter::adopt(const Arbitration& a) {
  const auto mine = a.members();
  // Every decision sharing a troop with it gives way.
  std::erase_if(current_, [&](const Arbitration& x) {
    for (TroopId t : x.members())
      if (std::binary_search(mine.begin(), mine.end(), t)) return true;
    return false;
  });
  current_.push_back(a);
  std::sort(current_.begin(), current_.end(),
            [](const Arbitration& x, const Arbitration& y) { return x.cluster < y.cluster; });
}

const Arbitration* Arbiter::of(TroopId t) const {
  for (const Arbitration& a : current_) {
    const auto m = a.members();
    if (std::binary_search(m.begin(), m.end(), t)) return &a;
  }
  return nullptr;
}

// A troop on standby in formation that cannot wait for the priority troop
// would be made active by its own leader; while the active troop, in
// formation too, can still wait and has not begun to go round, the first such
// troop by f takes its place, rather than two troops going round the priority
// troop at once, each blind to the other. Once per decision: two troops each
// at the edge of the corridor would otherwise trade the role tick by tick.
// The decision keeps its epoch (it is as old as it was), so that merges and
// the order of the next arbitration still see it as the oldest.
void Arbiter::hand_over_active(Arbitration& a, const std::map<TroopId, const GroupInfo*>& at) {
  if (!a.active || !at.count(a.active) || handed_over_.count({a.epoch, a.priority})) return;
  const GroupInfo& P = *at.at(a.priority);
  const GroupInfo& A = *at.at(a.active);
  if (P.mode == TroopMode::arrived || !in_formation(A.mode) ||
      cannot_wait(A, P, p_.body_radius, p_.risk.clearance))
    return;
  const GroupInfo* next = nullptr;
  const auto key = [&](const GroupInfo* g) {
    return std::make_pair(-priority_score(*g, p_.v_ceiling, p_.e0, p_.weights), g->troop);
  };
  for (TroopId s : a.standby) {
    const GroupInfo& x = *at.at(s);
    if (!in_formation(x.mode) || through_.count({a.priority, s}) || clear_of(P, x, p_) ||
        !cannot_wait(x, P, p_.body_radius, p_.risk.clearance))
      continue;
    if (!next || key(&x) < key(next)) next = &x;
  }
  if (!next) return;
  std::replace(a.standby.begin(), a.standby.end(), next->troop, a.active);
  std::sort(a.standby.begin(), a.standby.end());
  a.active = next->troop;
  a.follows = resolution_of(P, *next, meeting_angle(P, *next), p_.body_radius, p_.risk.clearance) ==
              Resolution::follow;
  handed_over_.insert({a.epoch, a.priority});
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
  // The priority troop of one that clears goes on: if it is still in a cluster,
  // it keeps priority there (it never changes its behaviour mid-way).
  std::vector<Arbitration> kept;
  std::vector<std::pair<std::uint64_t, TroopId>> going_on;  // (epoch, priority troop)
  for (Arbitration a : current_) {
    if (!at.count(a.priority) || (a.active && !at.count(a.active))) continue;
    // (A decision with no active troop ends at once: the cluster is arbitrated again.)
    bool done = !a.active || decision_cleared(*at.at(a.priority), *at.at(a.active), a.follows,
                                              p_.risk, p_.body_radius);
    // It holds until the priority troop is through against every troop of the
    // cluster and none is still out on its bypass: a new priority troop would
    // otherwise start across troops that are still reshaping in its way.
    // (A priority troop that has arrived is an obstacle, no longer a mover:
    // its decision ends with its active troop's, and the next one avoids it.)
    if (done && at.at(a.priority)->mode != TroopMode::arrived)
      for (TroopId s : a.standby)
        if (at.count(s) && (at.at(s)->mode == TroopMode::bifurcation ||
                            !clear_of(*at.at(a.priority), *at.at(s), p_)))
          done = false;
    if (done) {
      going_on.emplace_back(a.epoch, a.priority);
      if (a.active) through_.insert({a.priority, a.active});
      // The troops that went round the priority troop and are reuniting or on
      // their way again stand in the middle of the cluster: they go first in
      // its next arbitration (after the priority troop, if that still meets
      // anything there), rather than waiting in everybody else's corridor.
      for (TroopId t : a.members())
        if (t != a.priority && at.count(t) &&
            (at.at(t)->mode == TroopMode::unification || at.at(t)->mode == TroopMode::reaching))
          going_on.emplace_back(a.epoch + 1, t);
      continue;
    }
    std::erase_if(a.standby, [&](TroopId t) { return !at.count(t); });
    // A troop on standby (or made active by its own leader) that the priority
    // troop has gone past is through against it, as the active one would be.
    for (TroopId s : a.standby)
      if (clear_of(*at.at(a.priority), *at.at(s), p_) &&
          priority_has_passed(*at.at(a.priority), *at.at(s), p_.risk.clearance))
        through_.insert({a.priority, s});
    if (a.members().size() < 3) continue;  // two troops left: the two-troop rule
    kept.push_back(std::move(a));
  }

  // Clusters: the risk graph, with the members of a decision in force bound together.
  const auto g = sorted_by_id(now);
  std::map<TroopId, std::size_t> index;
  for (std::size_t i = 0; i < g.size(); ++i) index[g[i]->troop] = i;
  // A pair whose decision has cleared raises no new risk while its priority
  // troop stays past the other (the two-troop rule's "still passed").
  std::erase_if(through_, [&](const std::pair<TroopId, TroopId>& pa) {
    return !at.count(pa.first) || !at.count(pa.second) ||
           !priority_has_passed(*at.at(pa.first), *at.at(pa.second), p_.risk.clearance);
  });
  const auto passed = [&](TroopId x, TroopId y) {
    return through_.count({x, y}) > 0 || through_.count({y, x}) > 0;
  };
  std::vector<std::pair<std::size_t, std::size_t>> edges;
  for (std::size_t i = 0; i < g.size(); ++i)
    for (std::size_t j = i + 1; j < g.size(); ++j)
      if (!passed(g[i]->troop, g[j]->troop) && risk_raised(*g[i], *g[j], p_.risk))
        edges.emplace_back(i, j);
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
      TroopId keeps = 0;
      std::uint64_t oldest = 0;
      for (const auto& [epoch, t] : going_on)
        if (std::binary_search(ids.begin(), ids.end(), t) && (keeps == 0 || epoch < oldest))
          keeps = t, oldest = epoch;
      next.push_back(arbitrate(members, stamp, p_, keeps, through_));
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
    hand_over_active(a, at);
    next.push_back(std::move(a));
  }
  std::sort(next.begin(), next.end(),
            [](const Arbitration& x, const Arbitration& y) { return x.cluster < y.cluster; });
  current_ = std::move(next);
  std::erase_if(handed_over_, [&](const std::pair<std::uint64_t, TroopId>& h) {
    return std::none_of(current_.begin(), current_.end(), [&](const Arbitration& a) {
      return a.epoch == h.first && a.priority == h.second;
    });
  });
  return true;
}

}  // namespace shoal
