#include "world/claim_check.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace shoal {
namespace {

// A tick is judged once positions `settle` ticks newer are in (20 by
// default): by then every leader's GroupInfo of it has reached a simulator's
// reader in lockstep (each tick since was a round trip through every agent).
// The claims followed over their whole horizon: those of every tenth tick (a
// claim of every tick would be 200 claims per troop to test each tick, five
// times the cost of the run itself).
constexpr Tick kFollowEvery = 10;

}  // namespace

const char* ClaimCheck::header() {
  return "tick,troop,from,to,region\n";
}

void ClaimCheck::observe(const GroupInfo& g) {
  if (judged_any_ && g.tick <= judged_through_) {
    ++late_;  // its tick was judged without it
    return;
  }
  waiting_[g.tick][g.troop] = {g.claim, g.commit};
}

bool ClaimCheck::holds(Tick k, TroopId t) const {
  if (judged_any_ && k <= judged_through_) return true;  // judged: waiting for it is over
  const auto it = waiting_.find(k);
  return it != waiting_.end() && it->second.count(t);
}

void ClaimCheck::record(Tick k, const std::vector<RobotState>& states) {
  auto& at = centres_[k];
  for (const RobotState& s : states)
    if (!s.lost) at[s.troop].push_back(s.pose.position());
  follow(k, at);
  newest_position_ = std::max(newest_position_, k);
  while (!waiting_.empty() && waiting_.begin()->first + settle_ <= newest_position_)
    judge(waiting_.begin()->first);
  // Positions are needed one tick past the claims still waiting, and past
  // those that may still come: any of the last `settle` ticks.
  Tick keep_from = newest_position_ + 1 - std::min(newest_position_ + 1, settle_);
  if (!waiting_.empty()) keep_from = std::min(keep_from, waiting_.begin()->first + 1);
  while (!centres_.empty() && centres_.begin()->first < keep_from) centres_.erase(centres_.begin());
}

void ClaimCheck::finish() {
  while (!waiting_.empty() && waiting_.begin()->first + settle_ <= newest_position_)
    judge(waiting_.begin()->first);
}

void ClaimCheck::hold(const std::map<TroopId, Claim>& claims, Tick p, const Centres& at) {
  for (const auto& [troop, claim] : claims) {
    const auto here = at.find(troop);
    if (here == at.end()) continue;
    for (const Vec2& where : here->second) {
      const double out = claim_excursion(claim, p, where);
      if (out <= 0) continue;
      ++horizon_outside_;
      if (std::isfinite(out)) horizon_max_outside_ = std::max(horizon_max_outside_, out);
    }
  }
}

void ClaimCheck::follow(Tick p, const Centres& at) {
  for (auto it = following_.begin(); it != following_.end();) {
    if (p > it->first + horizon_) {
      it = following_.erase(it);
      continue;
    }
    if (p > it->first) hold(it->second, p, at);
    ++it;
  }
}

void ClaimCheck::judge(Tick k) {
  const auto claims = std::move(waiting_.begin()->second);
  waiting_.erase(waiting_.begin());
  judged_through_ = std::max(judged_through_, k);
  judged_any_ = true;
  // Followed over its horizon from here on; the centres already in first.
  if (k % kFollowEvery == 0) {
    std::map<TroopId, Claim> nominal;
    for (const auto& [troop, both] : claims) nominal[troop] = both.nominal;
    for (auto it = centres_.upper_bound(k); it != centres_.end() && it->first <= k + horizon_; ++it)
      hold(nominal, it->first, it->second);
    following_[k] = std::move(nominal);
  }
  const auto pos = centres_.find(k + 1);
  if (pos == centres_.end()) return;  // the run ended at k: nothing to answer for
  for (const auto& [troop, both] : claims) {
    ++judged_;
    if (keep_.erase({troop, k})) kept_.emplace_back(troop, k, both.nominal);
    if (const auto here = pos->second.find(troop); here != pos->second.end())
      for (const Vec2& where : here->second) {
        const double out = claim_excursion(both.commit, k + 1, where);
        if (out > 0) {
          ++outside_;
          if (std::isfinite(out)) max_outside_ = std::max(max_outside_, out);
        }
      }
    for (const ClaimEntry& e : both.commit.entries)
      if (e.from <= k + 1 && k + 1 < e.to) held_.push_back({k + 1, troop, e});
  }
  conflicts_ += pairs_in_conflict(claims, &Claims::commit);
  nominal_conflicts_ += pairs_in_conflict(claims, &Claims::nominal);
}

std::uint64_t ClaimCheck::pairs_in_conflict(const std::map<TroopId, Claims>& claims,
                                            Claim Claims::*which) {
  std::vector<const Claim*> list;
  std::vector<ClaimBox> boxes;
  for (const auto& [troop, both] : claims) {
    list.push_back(&(both.*which));
    boxes.emplace_back(both.*which);
  }
  std::uint64_t n = 0;
  for (std::size_t i = 0; i < list.size(); ++i)
    for (std::size_t j = i + 1; j < list.size(); ++j)
      if (boxes[i].meets(boxes[j]) && claims_conflict(*list[i], *list[j])) ++n;
  return n;
}

std::string ClaimCheck::text() const {
  std::string out;
  char buf[64];
  for (const Held& h : held_) {
    std::snprintf(buf, sizeof buf, "%llu,%u,%llu,%llu", static_cast<unsigned long long>(h.tick),
                  h.troop, static_cast<unsigned long long>(h.entry.from),
                  static_cast<unsigned long long>(h.entry.to));
    out += buf;
    for (const Vec2& v : h.entry.region) {
      std::snprintf(buf, sizeof buf, ",%.6f,%.6f", v.x(), v.y());
      out += buf;
    }
    out += '\n';
  }
  return out;
}

nlohmann::json ClaimCheck::summary() const {
  return {{"judged", judged_},
          {"horizon_outside", horizon_outside_},
          {"horizon_max_outside", horizon_max_outside_},
          {"outside", outside_},
          {"max_outside", max_outside_},
          {"conflicts", conflicts_},
          {"nominal_conflicts", nominal_conflicts_},
          {"late", late_}};
}

}  // namespace shoal
