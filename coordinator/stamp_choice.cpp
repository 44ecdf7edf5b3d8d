#include "stamp_choice.h"

#include <algorithm>

namespace shoal {
namespace {

bool complete(const StampChoiceInput& in, Tick stamp) {
  if (in.status_tick < stamp) return false;  // who is lost at it is not known yet
  const auto it = in.heard.find(stamp);
  if (it == in.heard.end()) return false;
  const std::vector<TroopId> live = in.live(stamp);
  return std::all_of(live.begin(), live.end(), [&](TroopId t) { return it->second.count(t); });
}

}  // namespace

std::optional<Tick> stamp_to_arbitrate(const StampChoiceInput& in) {
  if (complete(in, in.next)) return in.next;
  if (!in.realtime) return std::nullopt;
  for (auto it = in.heard.rbegin(); it != in.heard.rend() && it->first > in.next; ++it)
    if (complete(in, it->first)) return it->first;
  return std::nullopt;
}

}  // namespace shoal
