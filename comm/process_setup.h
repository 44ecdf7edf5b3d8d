#pragma once
#include <CLI/CLI.hpp>
#include <string>

namespace shoal {

/// One logger per process, named for it, to stderr; level from the flag, else
/// $SHOAL_LOG_LEVEL, else info. An unknown level name is an error (exit 2).
void setup_logging(const std::string& process, const std::string& level_flag);

/// Handles a CLI11 parse error as Shoal's executables do: --help prints usage
/// and returns 0; anything else prints the error and the usage and returns 2.
int usage_exit(const CLI::App& app, const CLI::ParseError& e);

}  // namespace shoal
