#include "run_protocol.h"

#include <unistd.h>

#include <charconv>
#include <optional>
#include <set>
#include <stdexcept>

#include "run_id.h"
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
  // The run id names the partitions the receiver joins: a pattern character
  // in it would have the receiver hear other runs.
  if (!valid_run_id(r.run_id))
    throw std::runtime_error("scenario message: run id '" + r.run_id + "' is not one; expected " +
                             kRunIdRule);
  r.mode = static_cast<Mode>(m.mode());
  r.rate_hz = m.rate_hz();
  return r;
}

msg::Ready make_ready(const std::string& participant, const std::string& run_id,
                      const std::string& role) {
  msg::Ready m;
  m.participant(participant);
  m.pid(static_cast<std::uint32_t>(getpid()));
  m.run_id(run_id);
  m.role(role);
  return m;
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

namespace {

// The whole of v as an unsigned number (no sign, no space, no fraction), or nullopt.
template <class T>
std::optional<T> whole_number(const std::string& v) {
  T n = 0;
  const auto [end, ec] = std::from_chars(v.data(), v.data() + v.size(), n);
  if (v.empty() || ec != std::errc() || end != v.data() + v.size()) return std::nullopt;
  return n;
}

}  // namespace

std::vector<Loss> parse_losses(const std::vector<std::string>& values, const Scenario& s) {
  const Tick limit = static_cast<Tick>(s.time_limit / s.dt);  // as the run loops count
  std::vector<Loss> out;
  std::set<RobotId> seen;
  for (const std::string& v : values) {
    auto refuse = [&](const std::string& why) {
      std::string what = "--lose " + v;
      what.append(": ").append(why);
      throw std::invalid_argument(what);
    };
    const auto at = v.find('@');
    if (at == std::string::npos)
      refuse("expected ROBOT@TICK (a robot id and a whole tick number), e.g. 101@200");
    const std::string who = v.substr(0, at);
    if (who == "coordinator")
      refuse("the coordinator cannot be --lose'd (it is no robot); use --kill coordinator@SECONDS");
    const auto robot = whole_number<RobotId>(who);
    const auto tick = whole_number<Tick>(v.substr(at + 1));
    if (!robot || !tick)
      refuse("expected ROBOT@TICK (a robot id and a whole tick number >= 0), e.g. 101@200");
    if (!s.troop_of(*robot))
      refuse("robot " + who + " is not in scenario " + s.name + "; expected one of its robots");
    if (*tick >= limit)
      refuse("tick " + std::to_string(*tick) + " is not before scenario " + s.name +
             "'s time limit; expected a tick below " + std::to_string(limit) +
             " (time_limit / dt)");
    if (!seen.insert(*robot).second)
      refuse("robot " + who + " is --lose'd twice; expected each robot at most once");
    out.push_back({*robot, *tick});
  }
  return out;
}

}  // namespace shoal::run
