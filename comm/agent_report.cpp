#include "agent_report.h"

#include "wire_limits.h"

namespace shoal {

namespace {
constexpr const char* kBeyond = "agent_report: causes beyond the report's bound";
}

msg::AgentReport to_agent_report(const std::string& participant, const std::string& run,
                                 const std::map<std::string, std::uint64_t>& by_cause) {
  msg::AgentReport m;
  m.participant(participant);
  m.run_id(run);
  std::uint64_t beyond = 0;
  for (const auto& [cause, n] : by_cause) {
    if (m.rejected().size() + 1 >= wire::kMaxRejectCauses) {
      beyond += n;
      continue;
    }
    msg::RejectCount c;
    c.cause(cause.substr(0, wire::kMaxRejectCause));
    c.count(n);
    m.rejected().push_back(c);
  }
  if (beyond > 0) {
    msg::RejectCount c;
    c.cause(kBeyond);
    c.count(beyond);
    m.rejected().push_back(c);
  }
  return m;
}

bool add_agent_report(const msg::AgentReport& m, std::map<std::string, std::uint64_t>& into,
                      RejectCounter& rejects) {
  bool in_bounds = m.rejected().size() <= wire::kMaxRejectCauses;
  for (const auto& c : m.rejected())
    in_bounds = in_bounds && c.cause().size() <= wire::kMaxRejectCause;
  if (!in_bounds) {
    rejects.reject("agent_report", "out of bounds");
    return false;
  }
  for (const auto& c : m.rejected()) into[c.cause().to_string()] += c.count();
  return true;
}

}  // namespace shoal
