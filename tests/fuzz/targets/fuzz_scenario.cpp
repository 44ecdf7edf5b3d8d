// libFuzzer target: the bytes are a scenario file's text. The loader must
// return a Scenario or throw ScenarioInvalid with located errors; anything
// else (another exception, a crash, a leak, UB) is a finding.
#include <cstddef>
#include <cstdint>
#include <string>

#include "scenario/scenario_loader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const shoal::Scenario s = shoal::parse_scenario(text, "fuzz.yaml");
    // What a run asks of a loaded scenario first: its robots and their troops.
    for (const auto& t : s.troops)
      for (shoal::RobotId id : t.robots)
        if (!s.troop_of(id)) __builtin_trap();
  } catch (const shoal::ScenarioInvalid& e) {
    // An error a user cannot act on is a finding too.
    if (e.errors().empty()) __builtin_trap();
    for (const auto& err : e.errors())
      if (err.message.empty() || err.format().empty()) __builtin_trap();
  }
  return 0;
}
