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
  msg::ScenarioText m;
  m.name(name);
  m.text(text);
  m.hash(fnv1a64_hex(text));
  m.mode(static_cast<std::uint8_t>(mode));
  m.rate_hz(rate_hz);
  m.run_id(run_id);
  return m;
}

}  // namespace shoal::run
