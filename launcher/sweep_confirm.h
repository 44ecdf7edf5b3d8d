#pragma once
// The sweep's DDS confirmation: a seeded sample of cells re-run as real
// processes, whose reports must equal the in-process ones.
#include <nlohmann/json.hpp>
#include <vector>

#include "sweep_cell.h"
#include "sweep_command.h"

namespace shoal::sweep {

struct Confirmations {
  nlohmann::json table = nlohmann::json::array();  ///< {cell, sector, equal} per cell re-run
  bool all_equal = true;
};

/// A fixed seeded sample (o.seed), at least one cell per strategy and per
/// sector and o.confirm in all, run by `shoal run` on o.domain (or one of its own).
Confirmations confirm_over_dds(const std::vector<Cell>& cells, const SweepOptions& o);

}  // namespace shoal::sweep
