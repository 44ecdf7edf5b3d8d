#pragma once
// A benchmark's helper processes: this same binary run again in another role,
// dying with its parent so that no helper outlives a benchmark killed midway.
#include <sys/types.h>

#include <string>
#include <vector>

namespace bare {

/// Forks and runs /proc/self/exe with `args` (args[0] names the process).
/// The child gets `death_signal` when its parent dies. Throws
/// std::runtime_error(`fork_error`) when fork fails.
pid_t spawn_self(std::vector<std::string> args, int death_signal, const char* fork_error);

}  // namespace bare
