#pragma once
// The cells `shoal sweep` runs: every two-troop meeting and every many-troop
// draw the options ask for, built and filtered by name.
#include <optional>
#include <regex>
#include <vector>

#include "sweep_cell.h"
#include "sweep_command.h"

namespace shoal::sweep {

/// The two-troop cells' axes: speed ratios and degrees between meeting angles.
struct SweepAxes {
  std::vector<double> ratios;
  int step = 15;
};

SweepAxes sweep_axes(const SweepOptions& o);

/// Every cell whose name `filter` finds (all without one), with o.no_catch_up's key.
std::vector<Cell> sweep_cells(const SweepOptions& o, const SweepAxes& axes,
                              const std::optional<std::regex>& filter);

}  // namespace shoal::sweep
