// libFuzzer target: raw bytes as one sample of a Shoal wire type, deserialized
// by the type support Shoal registers (the fastddsgen PubSubType, via
// TopicType<M>::Support), then handed to the from_msg an agent, the simulator
// or the coordinator calls. Either step may refuse the bytes; none may crash,
// throw, leak or trip UB. A sample from_msg accepts must survive to_msg and
// from_msg again: what a process forwards, its peers accept.
#include <fastdds/rtps/common/SerializedPayload.h>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <map>
#include <optional>
#include <stdexcept>

#include "agent_report.h"
#include "convert.h"
#include "participant.h"
#include "run_protocol.h"
#include "scenario/scenario_loader.h"
#include "wire_types.h"

namespace {

using shoal::fuzz::WireKind;

const shoal::Scenario& scenario() {
  static const shoal::Scenario s =
      shoal::load_scenario_file(std::string(SHOAL_SOURCE_DIR) + "/" + shoal::fuzz::kWireScenario);
  return s;
}

template <class M>
std::optional<M> deserialize(const std::uint8_t* data, std::size_t size) {
  static typename shoal::TopicType<M>::Support support;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(static_cast<std::uint32_t>(size));
  if (size > 0) std::memcpy(payload.data, data, size);
  payload.length = static_cast<std::uint32_t>(size);
  M m;
  if (!support.deserialize(&payload, &m)) return std::nullopt;
  return m;
}

void must(bool ok) {
  if (!ok) __builtin_trap();
}

// Deserializes M and checks it with from_msg; an accepted one goes round again.
template <class M>
void check(const std::uint8_t* data, std::size_t size, const shoal::WireContext& ctx) {
  const auto m = deserialize<M>(data, size);
  if (!m) return;
  const auto core = shoal::from_msg(*m, ctx);
  if (!core) return;
  if constexpr (std::is_same_v<M, shoal::msg::Arbitration>) {
    must(shoal::from_msg(shoal::to_msg(core->arbitration, core->stamp, core->decided_by), ctx)
             .has_value());
  } else if constexpr (!std::is_same_v<M, shoal::msg::CoordinatorTick>) {
    must(shoal::from_msg(shoal::to_msg(*core), ctx).has_value());
  }
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  scenario();  // once, outside the measured inputs (it throws if the file is missing)
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const auto kind = static_cast<WireKind>(data[0] % shoal::fuzz::kWireKinds);
  shoal::RejectCounter rejects;
  const shoal::WireContext ctx = data[0] < shoal::fuzz::kNoScenario
                                     ? shoal::wire_context(scenario(), &rejects)
                                     : shoal::WireContext{nullptr, &rejects, nullptr};
  ++data;
  --size;
  switch (kind) {
    case WireKind::robot_state:
      check<shoal::msg::RobotState>(data, size, ctx);
      break;
    case WireKind::wheel_command:
      check<shoal::msg::WheelCommand>(data, size, ctx);
      break;
    case WireKind::local_info:
      check<shoal::msg::LocalInfo>(data, size, ctx);
      break;
    case WireKind::group_info:
      check<shoal::msg::GroupInfo>(data, size, ctx);
      break;
    case WireKind::arbitration:
      check<shoal::msg::Arbitration>(data, size, ctx);
      break;
    case WireKind::coordinator_tick:
      check<shoal::msg::CoordinatorTick>(data, size, ctx);
      break;
    case WireKind::scenario_text:
      if (const auto m = deserialize<shoal::msg::ScenarioText>(data, size)) {
        try {
          shoal::run::from_msg(*m);
        } catch (const shoal::ScenarioInvalid&) {
        } catch (const std::runtime_error&) {  // bounds, mode, hash or run id refused
        }
      }
      break;
    case WireKind::agent_report:
      if (const auto m = deserialize<shoal::msg::AgentReport>(data, size)) {
        std::map<std::string, std::uint64_t> into;
        shoal::add_agent_report(*m, into, rejects);
      }
      break;
    // Checked where they are read (simulator, agents, coordinator), not by a
    // from_msg: here only their deserialization is.
    case WireKind::run_status:
      deserialize<shoal::msg::RunStatus>(data, size);
      break;
    case WireKind::ready:
      deserialize<shoal::msg::Ready>(data, size);
      break;
  }
  return 0;
}
