#pragma once
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace shoal::test {

/// One tick at which two troops of one risk cluster both moved as priority.
struct TwoPriorities {
  unsigned long tick = 0;
  unsigned first = 0, second = 0;
};

/// Issue 4's invariant, checked from a run folder: at every tick k, the risk
/// clusters recomputed from the recorded poses of k - 1 (the samples the
/// leaders decided on; a pair whose troops have passed one another raises no
/// edge) against each leader's own belief at k (report "priority_beliefs"):
/// no cluster holds two troops that believe they have priority and move.
/// `ticks_checked` gets the number of ticks compared.
std::vector<TwoPriorities> two_priorities_in_a_cluster(const std::string& run_dir,
                                                       unsigned long* ticks_checked = nullptr);

}  // namespace shoal::test
