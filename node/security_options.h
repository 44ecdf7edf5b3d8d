#pragma once
#include <CLI/CLI.hpp>
#include <string>

#include "participant.h"

namespace shoal {

/// --secure DIR and --identity NAME, the same in every Shoal process: the
/// participant uses identity NAME of keystore DIR (security.h). `role` is what
/// the process's identity is by default ("simulator", "coordinator", ...;
/// empty for agents, whose default comes from their robots: default_identity).
void add_security_options(CLI::App& app, DdsOptions& dds, const std::string& role);

/// Sets dds.identity to `fallback` when --secure was given without --identity.
void default_identity(DdsOptions& dds, const std::string& fallback);

}  // namespace shoal
