#pragma once
#include <string>

/// Run ids: the name every partition of a run is under (topics.h RunPartitions).
namespace shoal {

/// Whether `id` can name a run: 1 to 64 characters of [A-Za-z0-9._-]. A
/// partition is a pattern to DDS, so '*', '?', '[' or '/' in a run id would
/// make one run hear another.
bool valid_run_id(const std::string& id);

/// What a valid run id is, for error messages.
inline constexpr const char* kRunIdRule = "1 to 64 characters of letters, digits, '.', '_' and '-'";

/// A run id of this process's own: "<pid>-<unix seconds>".
std::string new_run_id();

}  // namespace shoal
