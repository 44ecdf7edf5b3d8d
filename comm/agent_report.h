#pragma once
#include <cstdint>
#include <map>
#include <string>

#include "convert.h"
#include "shoal.h"

namespace shoal {

/// An agent's end-of-run account of the samples it rejected, by cause: the
/// simulator writes the report, but agents read most of what a foreign or
/// faulty writer can send (RobotState, LocalInfo, GroupInfo), so their
/// counts must reach it. Causes beyond the IDL's bound are summed under one.
msg::AgentReport to_agent_report(const std::string& participant, const std::string& run,
                                 const std::map<std::string, std::uint64_t>& by_cause);

/// Adds an AgentReport's counts to `into` (cause -> count). An out-of-bounds
/// report (too many causes, a cause too long) adds nothing and is counted in
/// `rejects` as "agent_report: out of bounds"; returns whether it was added.
bool add_agent_report(const msg::AgentReport& m, std::map<std::string, std::uint64_t>& into,
                      RejectCounter& rejects);

}  // namespace shoal
