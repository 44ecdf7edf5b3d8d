#pragma once
// `shoal sweep`'s command line.
#include <CLI/CLI.hpp>

#include "sweep_command.h"

namespace shoal {

/// Adds `shoal sweep` to `app`, its options into `o`.
CLI::App* add_sweep_command(CLI::App& app, SweepOptions& o);

}  // namespace shoal
