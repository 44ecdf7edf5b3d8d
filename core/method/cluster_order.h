#pragma once
#include <cstdint>
#include <map>
#include <vector>

#include "method/arbitration.h"
#include "method/messages.h"
#include "method/troop_claim.h"

namespace shoal {

/// Pairs of troops whose claims intersect, nominal or published (docs/method.md
/// "Order"), each pair ascending, in ascending order. Arrived troops are
/// stopped obstacles to everyone: they conflict with no one here.
std::vector<std::pair<TroopId, TroopId>> nominal_conflicts(const std::vector<GroupInfo>& groups,
                                                           const ClaimParams& p);
/// The same on samples held elsewhere: every leader's fallback steps on its
/// observation's GroupInfo, claims and all, which are not copied for it.
std::vector<std::pair<TroopId, TroopId>> nominal_conflicts(
    const std::vector<const GroupInfo*>& groups, const ClaimParams& p);

/// Whether troop n cannot wait for the others of its cluster: where it stands
/// now (its hull at rest, widened by how far it goes before it can stop: one
/// tick at its speed) already lies inside another's nominal claim, or in the
/// remaining way of one whose way crosses its own.
bool cannot_wait_in(const GroupInfo& n, const std::vector<const GroupInfo*>& others,
                    const ClaimParams& p);

/// Whether troop b stands where troop a (moving) parks: where b stands meets
/// a's target area, which a cannot go round.
bool stands_where_parks(const GroupInfo& b, const GroupInfo& a, const ClaimParams& p);

/// Whether troop b waits (its plan's option: it found no spot to make way
/// to) where troop a parks (stands_where_parks).
bool waits_where_parks(const GroupInfo& b, const GroupInfo& a, const ClaimParams& p);

/// Priority inheritance: a troop that waits where one above it parks moves
/// up to just ahead of it (unless that one stands where it parks too), so it
/// goes on out of there and the other makes way for it. Without it the one
/// above parks beside it and both stand for good.
void raise_blockers(std::vector<TroopId>& order, const std::map<TroopId, const GroupInfo*>& at,
                    const ClaimParams& p);

/// The order of a cluster as it forms: first the troops that cannot wait, by
/// f descending, ties to the lower id; then the others the same way.
std::vector<TroopId> rank_cluster(const std::vector<const GroupInfo*>& members,
                                  const ClaimParams& p, const ArbiterParams& ap);

/// The orders of all clusters, carried from tick to tick: the coordinator
/// runs one and every leader's fallback another, on the same tick-stamped
/// samples, so that they agree. An order is computed once when its cluster
/// forms (rank_cluster); a troop that joins ranks below every member (they are
/// moving on their options already) unless it cannot wait, when it ranks
/// after the members that cannot wait either; two clusters that merge keep
/// their orders, the older first; a troop that waits where one above it
/// parks moves up ahead of it (raise_blockers). Arrived and lost troops leave
/// the order.
/// A cluster lasts until no nominal conflict has remained among its members
/// for the horizon.
class ClusterOrders {
 public:
  ClusterOrders(ClaimParams cp, ArbiterParams ap) : cp_(cp), ap_(ap) {}

  /// Steps on every live troop's sample stamped `stamp`.
  void update(Tick stamp, const std::vector<GroupInfo>& groups);
  void update(Tick stamp, const std::vector<const GroupInfo*>& groups);
  const std::vector<RankedCluster>& current() const { return current_; }
  /// The cluster that ranks troop t, if any.
  const RankedCluster* of(TroopId t) const;
  /// t's rank in its cluster, 1 first; 0 when it is in none.
  std::size_t rank_of(TroopId t) const;
  /// Takes an order decided elsewhere (a live coordinator's, or the last one
  /// heard from it) in place of the one holding any of its troops.
  void assign(const RankedCluster& c);
  /// Takes every order over as another holder of the same history holds
  /// them (a successor from its predecessor's echo).
  void restore(std::vector<RankedCluster> orders);

 private:
  ClaimParams cp_;
  ArbiterParams ap_;
  std::vector<RankedCluster> current_;
};

/// A cluster's order in its wire form (Arbitration: rank 1 the priority
/// troop, rank 2 the active one, the others on standby in rank order), and back.
Arbitration to_arbitration(const RankedCluster& c);
RankedCluster from_arbitration(const Arbitration& a);

/// The orders of every cluster as the coordinator runs them, and every
/// leader as its fallback, on the same tick-stamped samples, so that they
/// agree; a leader takes a live coordinator's order over its own.
class Arbiter {
 public:
  Arbiter(const ClaimParams& cp, const ArbiterParams& ap) : orders_(cp, ap) {}

  /// Steps on the samples stamped `stamp` of every live troop (`live`: their
  /// ids). Returns false and changes nothing (hold) when a live troop's sample
  /// for that tick is missing.
  bool update(Tick stamp, const std::vector<GroupInfo>& groups, const std::vector<TroopId>& live);
  bool update(Tick stamp, const std::vector<const GroupInfo*>& groups,
              const std::vector<TroopId>& live);
  /// Takes over orders decided elsewhere (a restarted coordinator, or a
  /// leader whose coordinator was lost): the last ones it heard.
  void inherit(const std::vector<Arbitration>& in_force);
  /// Becomes the fallback its troop's last leader held (the orders echoed in
  /// its last GroupInfo), so that a successor agrees with every other leader.
  void take_over(const std::vector<RankedCluster>& orders);
  /// Takes one cluster's order from a live coordinator, in place of its own.
  void adopt(const Arbitration& a);

  const std::vector<Arbitration>& current() const { return current_; }
  /// The order that ranks troop t, if any.
  const Arbitration* of(TroopId t) const;
  const ClusterOrders& orders() const { return orders_; }

 private:
  void publish();

  ClusterOrders orders_;
  std::vector<Arbitration> current_;
};

}  // namespace shoal
