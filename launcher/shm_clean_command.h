#pragma once
// `shoal shm-clean`: removes the Fast DDS shared-memory files that killed or
// finished processes left in /dev/shm, sparing every file a live process of
// any program still uses (node/shm_ports.h). `shoal run` does this at its end;
// this command is for what a killed launcher, or another program, left.
#include <CLI/CLI.hpp>
#include <vector>

namespace shoal {

struct ShmCleanOptions {
  std::vector<int> domains;  ///< whose closed ports to remove too
  bool quiet = false;
};

/// `shoal shm-clean [--domain D]... [--quiet]`.
CLI::App* add_shm_clean_command(CLI::App& app, ShmCleanOptions& o);
/// Prints what it removed; exit code 0.
int shm_clean_command(const ShmCleanOptions& o);

}  // namespace shoal
