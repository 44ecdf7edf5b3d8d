// Scenario YAML loading and validation (docs/scenario.md is the user's view).
//
// The whole file is checked: every problem becomes one ScenarioError, an
// invalid value keeps its default so that later checks can go on, and checks
// that combine several values (v_min < v_max, formation geometry, ...) run only
// when all the values they use are valid, so that one mistake is reported once.
#include "scenario/scenario_loader.h"

#include <yaml-cpp/yaml.h>

#include <cerrno>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <utility>

#include "scenario/clock_and_totals.h"
#include "scenario/random_troops_reader.h"
#include "scenario/scenario_sections.h"
#include "scenario/troop_reader.h"
#include "scenario/yaml_checks.h"
#include "scenario/yaml_documents.h"

namespace shoal {

std::string ScenarioError::format() const {
  std::string out = file;
  if (line > 0) out += ":" + std::to_string(line) + ":" + std::to_string(column);
  out += ": ";
  if (!key.empty()) out += key + ": ";
  out += message;
  return out;
}

namespace {

std::string join_errors(const std::vector<ScenarioError>& errors) {
  if (errors.empty()) return "invalid scenario";
  std::string out;
  for (const auto& e : errors) {
    if (!out.empty()) out += '\n';
    out += e.format();
  }
  return out;
}

}  // namespace

ScenarioInvalid::ScenarioInvalid(std::vector<ScenarioError> errors)
    : std::runtime_error(join_errors(errors)), errors_(std::move(errors)) {}

namespace {

using namespace scenario_yaml;

void read_scenario(Checker& c, const YAML::Node& root, Scenario* s) {
  const Value top{root, root.Mark(), ""};
  const MapReader m(c, top,
                    {"name", "dt", "time_limit", "command_watchdog", "catch_up", "domain", "seed",
                     "strategy", "coordinator", "robot", "control", "sensing", "energy", "method",
                     "troops", "random_troops", "generate"},
                    "a scenario map");
  if (!m.ok()) return;

  read_name(c, m, s);
  read_clock(c, m, s);
  if (const auto vd = m.get("domain"))
    if (const auto d = integer(c, *vd, "an integer in [0, " + std::to_string(kMaxDomainId) + "]", 0,
                               kMaxDomainId))
      s->domain = static_cast<std::uint32_t>(*d);
  if (const auto vs = m.get("seed"))
    if (const auto d =
            integer(c, *vs, "an integer >= 0", 0, std::numeric_limits<std::uint64_t>::max()))
      s->seed = *d;

  if (const auto vs = m.get("strategy")) {
    const auto st = vs->node.IsScalar() ? parse_strategy(vs->node.Scalar()) : std::nullopt;
    if (!st)
      c.error(*vs, "expected one of lorenz, none, keep-right, got " + describe(vs->node));
    else
      s->strategy = *st;
  }
  if (const auto vc = m.get("coordinator")) {
    const auto mode =
        vc->node.IsScalar() ? parse_coordinator_mode(vc->node.Scalar()) : std::nullopt;
    if (!mode)
      c.error(*vc, "expected one of auto, on, off, got " + describe(vc->node));
    else
      s->coordinator = *mode;
  }

  if (const auto vc = m.get("catch_up")) {
    const std::string v = vc->node.IsScalar() ? vc->node.Scalar() : "";
    if (v == "true" || v == "false")
      s->catch_up = v == "true";
    else
      c.error(*vc, "expected true or false, got " + describe(vc->node));
  }

  TroopContext ctx;
  ctx.s = s;
  if (const auto v = m.get("robot")) read_robot(c, *v, &s->drive, &ctx.ok);
  if (const auto v = m.get("control")) read_control(c, *v, &s->sbc, &s->frenet, &ctx.ok);
  if (const auto v = m.get("sensing")) read_sensing(c, *v, &s->avoidance, &ctx.ok);
  if (const auto v = m.get("energy")) read_energy(c, *v, &s->energy);
  if (const auto v = m.get("method")) read_method(c, *v, s->drive, &s->method, &ctx.ok);
  const auto vt = m.get("troops");
  const auto vg = m.get("generate");
  const auto vr = m.get("random_troops");
  if (vt) read_troops(c, ctx, *vt, &s->troops);
  if (vg) read_generate(c, ctx, *vg, vr.has_value(), &s->troops);
  if (vr) read_random_troops(c, ctx, *vr, vt.has_value(), s);
  if (!vt && !vg && !vr)
    m.require("troops",
              "a non-empty list of troops, generate to lay them out, or random_troops to draw "
              "them from the seed");
  else
    check_totals(c, vt ? *vt : vg ? *vg : *vr, *s);
}

}  // namespace

Scenario parse_scenario(const std::string& text, const std::string& file) {
  Checker c(file);
  const YAML::Mark origin = YAML::Mark();  // 0:0, reported as 1:1
  const std::string top_expect =
      "a map with at least the keys name and troops (see docs/scenario.md)";
  Scenario s;
  try {
    const scenario_yaml::Documents docs = scenario_yaml::load_documents(text);
    if (docs.first.IsNull()) {
      c.error(origin, "", "empty scenario: expected " + top_expect);
    } else if (!docs.first.IsMap()) {
      c.error(origin, "",
              "expected " + top_expect + " at the top level, got " + describe(docs.first));
    } else {
      read_scenario(c, docs.first, &s);
    }
    for (const YAML::Mark& m : docs.others)
      c.error(m, "", "expected a single YAML document, got another one here");
    // Once it parses (a syntax error says more about a huge file than its size).
    if (text.size() > kMaxScenarioBytes)
      c.error(origin, "",
              std::to_string(text.size()) + " bytes; expected at most " +
                  std::to_string(kMaxScenarioBytes) +
                  " (the simulator publishes the scenario whole, in one ScenarioText sample)");
  } catch (const YAML::Exception& e) {
    c.error(e.mark, "", "YAML syntax error: " + e.msg);
  }
  if (!c.empty()) throw ScenarioInvalid(c.take());
  return s;
}

std::string read_text_file(const std::string& path) {
  const auto fail = [&](const std::string& why) {
    ScenarioError e;
    e.file = path;
    e.message = "cannot read the file: " + why;
    return ScenarioInvalid({e});
  };
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw fail("it is a directory");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw fail(std::strerror(errno));
  std::ostringstream out;
  out << in.rdbuf();
  if (in.bad()) throw fail("read error");
  return out.str();
}

Scenario load_scenario_file(const std::string& path) {
  return parse_scenario(read_text_file(path), path);
}

}  // namespace shoal
