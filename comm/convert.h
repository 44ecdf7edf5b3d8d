#pragma once
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include "method/arbitration.h"
#include "method/messages.h"
#include "scenario/scenario.h"
#include "shoal.h"

namespace shoal {

/// Counts samples rejected at the wire boundary, by cause, and logs each cause
/// once (a flood of bad samples must not flood the log). Thread-safe.
class RejectCounter {
 public:
  void reject(const std::string& topic, const std::string& cause);
  std::uint64_t total() const;
  std::map<std::string, std::uint64_t> by_cause() const;

 private:
  mutable std::mutex m_;
  std::map<std::string, std::uint64_t> counts_;
};

/// Run-wide facts the boundary checks against: which robot and troop ids exist.
struct WireContext {
  const Scenario* scenario = nullptr;
  RejectCounter* rejects = nullptr;
  /// Robot id -> index of its troop in scenario->troops (Scenario::troop_of's
  /// answer, looked up rather than searched: every sample names robots, and
  /// 2000 robots' states and commands each tick made that search quadratic).
  /// Null: troop_of.
  std::shared_ptr<const std::unordered_map<RobotId, std::size_t>> troop_index;
};
/// The context for scenario s, with its troop_index.
WireContext wire_context(const Scenario& s, RejectCounter* rejects);

/// core -> IDL. Values are copied as they are; core guarantees they are valid.
msg::RobotState to_msg(const RobotState& s);
msg::WheelCommand to_msg(const WheelCommand& c);
msg::LocalInfo to_msg(const LocalInfo& l);
msg::GroupInfo to_msg(const GroupInfo& g);
/// `stamp`: the tick of the GroupInfo samples the arbitration answers;
/// `decided_by`: 0 for the coordinator, else the troop whose leader's fallback took it.
msg::Arbitration to_msg(const Arbitration& a, Tick stamp, TroopId decided_by = 0);

/// IDL -> core, validated: a non-finite number, an unknown robot or troop id,
/// a robot in the wrong troop, an oversized sequence or an out-of-range enum
/// rejects the sample (nullopt), counted in ctx.rejects. Never throws.
std::optional<RobotState> from_msg(const msg::RobotState& m, const WireContext& ctx);
std::optional<WheelCommand> from_msg(const msg::WheelCommand& m, const WireContext& ctx);
std::optional<LocalInfo> from_msg(const msg::LocalInfo& m, const WireContext& ctx);
std::optional<GroupInfo> from_msg(const msg::GroupInfo& m, const WireContext& ctx);
/// An Arbitration, with the stamp it answers. Also rejected: a troop twice,
/// a priority troop that is also active, an epoch that is not tick + 1.
struct StampedArbitration {
  Tick stamp = 0;
  TroopId decided_by = 0;  ///< 0: the coordinator
  Arbitration arbitration;
};
std::optional<StampedArbitration> from_msg(const msg::Arbitration& m, const WireContext& ctx);

/// A CoordinatorTick: the stamp it has answered, and how many Arbitrations
/// it wrote for it. Rejected: more than one per cluster can be (kMaxOrders,
/// and no more than the scenario's troops), which leaders would wait for.
struct CoordinatorMark {
  Tick stamp = 0;
  std::size_t answers = 0;
};
std::optional<CoordinatorMark> from_msg(const msg::CoordinatorTick& m, const WireContext& ctx);

}  // namespace shoal
