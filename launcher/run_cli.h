#pragma once
// `shoal run`'s command line.
#include <CLI/CLI.hpp>

#include "run_command.h"

namespace shoal {

/// Adds `shoal run` to `app`, its options into `o`. Call finish_run_options
/// once the command line is parsed.
CLI::App* add_run_command(CLI::App& app, RunOptions& o);

/// What only the parsed command line tells: whether --secure was given, with
/// or without its folder.
void finish_run_options(const CLI::App& run, RunOptions& o);

}  // namespace shoal
