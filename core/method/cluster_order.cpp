#include "method/cluster_order.h"

#include "method/claim_planner.h"
#include "method/lorenz.h"
#include "method/risk.h"

#include <algorithm>
#include <map>
#include <optional>
#include <set>

namespace shoal {
namespace {

bool moving(const GroupInfo& g) {
  return g.mode != TroopMode::arrived && !g.hull.empty();
}

// By f descending, ties to the lower id.
void sort_by_f(std::vector<const GroupInfo*>& v, const ArbiterParams& ap) {
  std::stable_sort(v.begin(), v.end(), [&](const GroupInfo* a, const GroupInfo* b) {
    const double fa = priority_score(*a, ap.v_ceiling, ap.e0, ap.weights);
    const double fb = priority_score(*b, ap.v_ceiling, ap.e0, ap.weights);
    if (fa != fb) return fa > fb;
    return a->troop < b->troop;
  });
}

// Union-find over troop ids.
struct Components {
  std::map<TroopId, TroopId> up;
  TroopId find(TroopId t) {
    auto it = up.find(t);
    if (it == up.end()) return up[t] = t;
    if (it->second == t) return t;
    return it->second = find(it->second);
  }
  void join(TroopId a, TroopId b) {
    a = find(a), b = find(b);
    if (a != b) up[std::max(a, b)] = std::min(a, b);
  }
};

// The octagon where troop n stands now, at rest, as cannot_wait_in takes it.
Region standing_region(const GroupInfo& n, const ClaimParams& p) {
  std::vector<Vec2> here;
  for (const Posture& q : n.hull) here.push_back(q.pose.position());
  const double stopping = std::abs(n.leader_twist.v) * p.dt;
  return octagon_around(here, p.body_radius + p.inflate() + stopping);
}

}  // namespace

bool stands_where_parks(const GroupInfo& b, const GroupInfo& a, const ClaimParams& p) {
  if (b.hull.empty() || !moving(a) || a.hull.empty()) return false;
  return regions_intersect(standing_region(b, p), remaining_way(a, p).back());
}

bool waits_where_parks(const GroupInfo& b, const GroupInfo& a, const ClaimParams& p) {
  return b.plan_option == PlanOption::wait && stands_where_parks(b, a, p);
}

void raise_blockers(std::vector<TroopId>& order, const std::map<TroopId, const GroupInfo*>& at,
                    const ClaimParams& p) {
  // One pass from the top: each troop is tested against those above it as
  // they stand then, and moves up at most once a tick.
  for (std::size_t i = 1; i < order.size(); ++i) {
    const GroupInfo& b = *at.at(order[i]);
    for (std::size_t j = 0; j < i; ++j) {
      const GroupInfo& a = *at.at(order[j]);
      // Two that each stand where the other parks stay as they are: either
      // order leaves one in the other's target area. (Whatever a's option: on
      // top, a goes on, and b moved above it would have a wait where b parks,
      // and move up again the tick after, for good.)
      if (waits_where_parks(b, a, p) && !stands_where_parks(a, b, p)) {
        const TroopId t = order[i];
        order.erase(order.begin() + static_cast<std::ptrdiff_t>(i));
        order.insert(order.begin() + static_cast<std::ptrdiff_t>(j), t);
        break;
      }
    }
  }
}

namespace {

// The samples, in place.
std::vector<const GroupInfo*> pointers(const std::vector<GroupInfo>& groups) {
  std::vector<const GroupInfo*> out;
  out.reserve(groups.size());
  for (const GroupInfo& g : groups) out.push_back(&g);
  return out;
}

}  // namespace

std::vector<std::pair<TroopId, TroopId>> nominal_conflicts(const std::vector<GroupInfo>& groups,
                                                           const ClaimParams& p) {
  return nominal_conflicts(pointers(groups), p);
}

std::vector<std::pair<TroopId, TroopId>> nominal_conflicts(
    const std::vector<const GroupInfo*>& groups, const ClaimParams& p) {
  std::vector<const GroupInfo*> live;
  for (const GroupInfo* g : groups)
    if (moving(*g)) live.push_back(g);
  std::sort(live.begin(), live.end(),
            [](const GroupInfo* a, const GroupInfo* b) { return a->troop < b->troop; });
  // Boxes first: with 40 troops, 780 pairs of four claim tests each, and
  // every leader's fallback runs them too. A nominal claim is drawn only
  // once its reach (nominal_claim_reach) meets another claim's box.
  struct Side {
    const Claim* claim;
    ClaimBox box;
  };
  std::vector<Side> published;
  std::vector<ClaimBox> reach;
  for (const GroupInfo* g : live) {
    published.push_back({&g->claim, ClaimBox(g->claim)});
    reach.push_back(nominal_claim_reach(*g, p));
  }
  std::vector<std::optional<Claim>> drawn(live.size());
  std::vector<ClaimBox> drawn_box(live.size());
  const auto nominal = [&](std::size_t i) {
    if (!drawn[i]) {
      drawn[i] = nominal_claim(*live[i], p);
      drawn_box[i] = ClaimBox(*drawn[i]);
    }
    return Side{&*drawn[i], drawn_box[i]};
  };
  const auto conflict = [](const Side& a, const Side& b) {
    return a.box.meets(b.box, kClaimBoxSlack) && claims_conflict(*a.claim, *b.claim);
  };
  const auto near = [](const ClaimBox& a, const ClaimBox& b) { return a.meets(b, kClaimBoxSlack); };
  std::vector<std::pair<TroopId, TroopId>> out;
  // The claims they publish count too: a troop that goes round another, or
  // slows, moves elsewhere than its nominal claim says.
  for (std::size_t i = 0; i < live.size(); ++i)
    for (std::size_t j = i + 1; j < live.size(); ++j) {
      const Side& pi = published[i];
      const Side& pj = published[j];
      if ((near(reach[i], reach[j]) && conflict(nominal(i), nominal(j))) || conflict(pi, pj) ||
          (near(reach[i], pj.box) && conflict(nominal(i), pj)) ||
          (near(pi.box, reach[j]) && conflict(pi, nominal(j))))
        out.push_back({live[i]->troop, live[j]->troop});
    }
  return out;
}

bool cannot_wait_in(const GroupInfo& n, const std::vector<const GroupInfo*>& others,
                    const ClaimParams& p) {
  if (n.hull.empty()) return false;
  const Claim standing{{{n.tick, n.tick + p.horizon + 1, standing_region(n, p)}}};
  for (const GroupInfo* o : others) {
    if (o->troop == n.troop || !moving(*o)) continue;
    if (claims_conflict(standing, nominal_claim(*o, p))) return true;
    // Standing in the way of a troop that crosses its own (one that comes
    // straight at it, or from behind, goes round it as it stands).
    if (sector_of(meeting_angle(*o, n)) == Sector::crossing)
      for (const Region& way : remaining_way(*o, p))
        if (regions_intersect(standing.entries.front().region, way)) return true;
  }
  return false;
}

std::vector<TroopId> rank_cluster(const std::vector<const GroupInfo*>& members,
                                  const ClaimParams& p, const ArbiterParams& ap) {
  std::vector<const GroupInfo*> first, rest;
  for (const GroupInfo* g : members) (cannot_wait_in(*g, members, p) ? first : rest).push_back(g);
  sort_by_f(first, ap);
  sort_by_f(rest, ap);
  std::vector<TroopId> out;
  out.reserve(members.size());
  for (const GroupInfo* g : first) out.push_back(g->troop);
  for (const GroupInfo* g : rest) out.push_back(g->troop);
  return out;
}

void ClusterOrders::update(Tick stamp, const std::vector<GroupInfo>& groups) {
  update(stamp, pointers(groups));
}

void ClusterOrders::update(Tick stamp, const std::vector<const GroupInfo*>& groups) {
  std::map<TroopId, const GroupInfo*> at;
  for (const GroupInfo* g : groups)
    if (moving(*g)) at[g->troop] = g;
  const auto edges = nominal_conflicts(groups, cp_);

  // Members that arrived or are gone leave; a conflict among those left keeps it alive.
  for (RankedCluster& c : current_) {
    std::erase_if(c.order, [&](TroopId t) { return !at.count(t); });
    const std::set<TroopId> in(c.order.begin(), c.order.end());
    for (const auto& [a, b] : edges)
      if (in.count(a) && in.count(b)) c.last_conflict = stamp;
  }
  std::erase_if(current_, [&](const RankedCluster& c) {
    return c.order.size() < 2 || stamp > c.last_conflict + cp_.horizon;
  });

  // Components of (standing clusters + this tick's conflicts).
  Components comp;
  for (const RankedCluster& c : current_)
    for (TroopId t : c.order) comp.join(c.order.front(), t);
  for (const auto& [a, b] : edges) comp.join(a, b);
  std::map<TroopId, std::vector<TroopId>> members;  // root -> troops, ascending
  for (const auto& [t, g] : at) members[comp.find(t)].push_back(t);

  std::vector<RankedCluster> next;
  for (const auto& [root, troops] : members) {
    if (troops.size() < 2) continue;
    std::vector<const RankedCluster*> old;  // the clusters inside, oldest first
    for (const RankedCluster& c : current_)
      if (comp.find(c.order.front()) == root) old.push_back(&c);
    std::sort(old.begin(), old.end(), [](const RankedCluster* a, const RankedCluster* b) {
      return a->formed != b->formed ? a->formed < b->formed : a->cluster < b->cluster;
    });
    std::vector<const GroupInfo*> all;
    for (TroopId t : troops) all.push_back(at.at(t));
    RankedCluster r;
    r.last_conflict = stamp;
    if (old.empty()) {
      r.cluster = troops.front();
      r.formed = stamp;
      r.order = rank_cluster(all, cp_, ap_);
      raise_blockers(r.order, at, cp_);
      next.push_back(std::move(r));
      continue;
    }
    r.cluster = old.front()->cluster;
    r.formed = old.front()->formed;
    r.last_conflict = 0;
    for (const RankedCluster* c : old) {
      r.order.insert(r.order.end(), c->order.begin(), c->order.end());
      r.last_conflict = std::max(r.last_conflict, c->last_conflict);
    }
    // A conflict between two old clusters, or with a joiner, is a conflict now.
    for (const auto& [a, b] : edges)
      if (comp.find(a) == root) r.last_conflict = stamp;
    std::vector<const GroupInfo*> urgent, patient;
    for (const GroupInfo* g : all)
      if (std::find(r.order.begin(), r.order.end(), g->troop) == r.order.end())
        (cannot_wait_in(*g, all, cp_) ? urgent : patient).push_back(g);
    sort_by_f(urgent, ap_);
    sort_by_f(patient, ap_);
    // Joiners that cannot wait go after the members that cannot wait either.
    if (!urgent.empty()) {
      auto pos = r.order.begin();
      while (pos != r.order.end() && cannot_wait_in(*at.at(*pos), all, cp_)) ++pos;
      std::vector<TroopId> ins;
      ins.reserve(urgent.size());
      for (const GroupInfo* g : urgent) ins.push_back(g->troop);
      r.order.insert(pos, ins.begin(), ins.end());
    }
    for (const GroupInfo* g : patient) r.order.push_back(g->troop);
    raise_blockers(r.order, at, cp_);
    next.push_back(std::move(r));
  }
  std::sort(next.begin(), next.end(),
            [](const RankedCluster& a, const RankedCluster& b) { return a.cluster < b.cluster; });
  current_ = std::move(next);
}

const RankedCluster* ClusterOrders::of(TroopId t) const {
  for (const RankedCluster& c : current_)
    if (std::find(c.order.begin(), c.order.end(), t) != c.order.end()) return &c;
  return nullptr;
}

std::size_t ClusterOrders::rank_of(TroopId t) const {
  const RankedCluster* c = of(t);
  if (!c) return 0;
  return static_cast<std::size_t>(std::find(c->order.begin(), c->order.end(), t) -
                                  c->order.begin()) +
         1;
}

void ClusterOrders::assign(const RankedCluster& c) {
  std::erase_if(current_, [&](const RankedCluster& x) {
    for (TroopId t : x.order)
      if (std::find(c.order.begin(), c.order.end(), t) != c.order.end()) return true;
    return false;
  });
  current_.push_back(c);
  std::sort(current_.begin(), current_.end(),
            [](const RankedCluster& a, const RankedCluster& b) { return a.cluster < b.cluster; });
}

void ClusterOrders::restore(std::vector<RankedCluster> orders) {
  std::sort(orders.begin(), orders.end(),
            [](const RankedCluster& a, const RankedCluster& b) { return a.cluster < b.cluster; });
  current_ = std::move(orders);
}

Arbitration to_arbitration(const RankedCluster& c) {
  Arbitration a;
  a.cluster = c.cluster;
  a.tick = c.formed;
  a.epoch = c.formed + 1;
  if (!c.order.empty()) a.priority = c.order[0];
  if (c.order.size() > 1) a.active = c.order[1];
  if (c.order.size() > 2) a.standby.assign(c.order.begin() + 2, c.order.end());
  return a;
}

RankedCluster from_arbitration(const Arbitration& a) {
  RankedCluster c;
  c.cluster = a.cluster;
  c.formed = a.tick;
  c.last_conflict = a.tick;
  c.order = a.order();
  return c;
}

bool Arbiter::update(Tick stamp, const std::vector<GroupInfo>& groups,
                     const std::vector<TroopId>& live) {
  return update(stamp, pointers(groups), live);
}

bool Arbiter::update(Tick stamp, const std::vector<const GroupInfo*>& groups,
                     const std::vector<TroopId>& live) {
  // Only live troops count: a troop just declared lost may still have a sample.
  std::map<TroopId, const GroupInfo*> at;
  for (const GroupInfo* g : groups)
    if (g->tick == stamp && std::find(live.begin(), live.end(), g->troop) != live.end())
      at[g->troop] = g;
  for (TroopId t : live)
    if (!at.count(t)) return false;  // a sample for this tick is missing: hold
  std::vector<const GroupInfo*> now;
  now.reserve(at.size());
  for (const auto& [t, g] : at) now.push_back(g);  // once each, even if `live` repeats one
  orders_.update(stamp, now);
  publish();
  return true;
}

void Arbiter::inherit(const std::vector<Arbitration>& in_force) {
  for (const Arbitration& a : in_force) orders_.assign(from_arbitration(a));
  publish();
}

void Arbiter::take_over(const std::vector<RankedCluster>& orders) {
  orders_.restore(orders);
  publish();
}

void Arbiter::adopt(const Arbitration& a) {
  RankedCluster c = from_arbitration(a);
  // The cluster's own record of its last conflict stands: only the order is the coordinator's.
  if (const RankedCluster* mine = orders_.of(a.priority)) c.last_conflict = mine->last_conflict;
  orders_.assign(c);
  publish();
}

const Arbitration* Arbiter::of(TroopId t) const {
  for (const Arbitration& a : current_) {
    const auto m = a.order();
    if (std::find(m.begin(), m.end(), t) != m.end()) return &a;
  }
  return nullptr;
}

void Arbiter::publish() {
  current_.clear();
  for (const RankedCluster& c : orders_.current()) current_.push_back(to_arbitration(c));
}

}  // namespace shoal
