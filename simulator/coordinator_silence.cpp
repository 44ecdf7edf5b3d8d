#include "coordinator_silence.h"

#include <algorithm>

namespace shoal {

bool coordinator_silent(const CoordinatorSilence& c, CoordinatorSilence::Time now) {
  if (c.tick == 0) return false;
  const auto limit = std::chrono::duration<double>(c.limit_s);
  // Every stamp it can answer answered: lost only when it is heard no more.
  if (c.answered && *c.answered + 1 >= c.tick) return now - c.heard_at >= limit;
  auto due = c.answered_at;
  if (c.answerable_at) due = std::max(due, *c.answerable_at);
  return now - due >= limit;
}

}  // namespace shoal
