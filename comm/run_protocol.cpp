#include "run_protocol.h"

#include <stdexcept>

#include "scenario/scenario_loader.h"
#include "wire_limits.h"
#include "world/recording.h"

namespace shoal::run {

const char* to_string(Mode m) {
  return m == Mode::realtime ? "realtime" : "lockstep";
}

ReceivedScenario from_msg(const msg::ScenarioText& m) {
  const std::string text = m.text().to_string();
  if (text.size() > wire::kMaxScenarioText)
    throw std::runtime_error("scenario text longer than its bound");
  if (m.mode() > 1) throw std::runtime_error("scenario message: unknown mode");
  if (fnv1a64_hex(text) != m.hash().to_string())
    throw std::runtime_error("scenario message: text does not match its hash");
  ReceivedScenario r;
  r.scenario = parse_scenario(text, "<scenario topic: " + m.name().to_string() + ">");
  r.text = text;
  r.hash = m.hash().to_string();
  r.run_id = m.run_id().to_string();
  r.mode = static_cast<Mode>(m.mode());
  r.rate_hz = m.rate_hz();
  return r;
}

msg::ScenarioText make_scenario_text(const std::string& name, const std::string& text, Mode mode,
                                     double rate_hz, const std::string& run_id) {
  // fixed_string would cut an oversized field silently: refuse it instead.
  auto bounded = [](const std::string& v, std::size_t max, const char* what) {
    if (v.size() > max)
      throw std::length_error(std::string(what) + " is " + std::to_string(v.size()) +
                              " bytes; at most " + std::to_string(max) +
                              " fit in a Scenario sample");
    return v;
  };
  msg::ScenarioText m;
  m.name(bounded(name, wire::kMaxScenarioName, "the scenario name"));
  m.text(bounded(text, wire::kMaxScenarioText, "the scenario text"));
  m.hash(fnv1a64_hex(text));
  m.mode(static_cast<std::uint8_t>(mode));
  m.rate_hz(rate_hz);
  m.run_id(bounded(run_id, wire::kMaxRunId, "the run id"));
  return m;
}

}  // namespace shoal::run
