// The scenario loader's YAML reading helpers (yaml_checks.h).
#include "scenario/yaml_checks.h"
#include "text/number_text.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <string_view>
#include <utility>

namespace shoal::scenario_yaml {

namespace {

constexpr std::size_t kMaxShownText = 40;  // characters of a bad value quoted back

bool is_quoted(const YAML::Node& n) {
  return n.Tag() == "!" || n.Tag() == "tag:yaml.org,2002:str";
}

std::string shown(const std::string& text) {
  if (text.size() <= kMaxShownText) return text;
  return text.substr(0, kMaxShownText) + "...";
}

enum class Parse { ok, not_number, not_finite };

/// A YAML float (decimal or exponent form, optional sign) as a double.
Parse parse_double(const std::string& text, double* out) {
  std::string_view s = text;
  std::string_view body = s;
  if (!body.empty() && (body.front() == '+' || body.front() == '-')) body.remove_prefix(1);
  static constexpr std::string_view kSpecial[] = {".inf", ".Inf", ".INF", ".nan", ".NaN", ".NAN"};
  for (auto sp : kSpecial)
    if (body == sp) return Parse::not_finite;
  if (body.empty() || body.front() == '+' || body.front() == '-') return Parse::not_number;
  if (s.front() == '+') s.remove_prefix(1);
  double v = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec == std::errc::result_out_of_range && end == s.data() + s.size()) return Parse::not_finite;
  if (ec != std::errc() || end != s.data() + s.size()) return Parse::not_number;
  if (!std::isfinite(v)) return Parse::not_finite;
  *out = v;
  return Parse::ok;
}

/// A decimal integer with optional sign: magnitude and sign, so that the whole
/// uint64 range is representable.
struct Integer {
  bool negative = false;
  std::uint64_t magnitude = 0;
};

enum class IntParse { ok, not_integer, too_large };

IntParse parse_integer(const std::string& text, Integer* out) {
  std::string_view s = text;
  Integer v;
  if (!s.empty() && (s.front() == '+' || s.front() == '-')) {
    v.negative = s.front() == '-';
    s.remove_prefix(1);
  }
  if (s.empty() || s.front() < '0' || s.front() > '9') return IntParse::not_integer;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v.magnitude);
  if (end != s.data() + s.size()) return IntParse::not_integer;
  if (ec == std::errc::result_out_of_range) return IntParse::too_large;
  if (ec != std::errc()) return IntParse::not_integer;
  if (v.magnitude == 0) v.negative = false;
  *out = v;
  return IntParse::ok;
}

}  // namespace

std::string describe(const YAML::Node& n) {
  switch (n.Type()) {
    case YAML::NodeType::Null:
    case YAML::NodeType::Undefined:
      return "nothing";
    case YAML::NodeType::Sequence:
      return "a list";
    case YAML::NodeType::Map:
      return "a map";
    case YAML::NodeType::Scalar:
      break;
  }
  const std::string& text = n.Scalar();
  if (is_quoted(n)) return "the string \"" + shown(text) + "\"";
  double d = 0;
  if (parse_double(text, &d) == Parse::ok) return shown(text);
  return "'" + shown(text) + "'";
}

std::string num(double v) {
  return text::general(v);
}

std::string join(const std::vector<std::string>& items, const char* sep) {
  std::string out;
  for (const auto& s : items) {
    if (!out.empty()) out += sep;
    out += s;
  }
  return out;
}

std::string child_path(const std::string& parent, const std::string& key) {
  return parent.empty() ? key : parent + "." + key;
}

std::string index_path(const std::string& parent, std::size_t i) {
  return parent + "[" + std::to_string(i) + "]";
}

void Checker::error(const YAML::Mark& m, const std::string& key, const std::string& message) {
  ScenarioError e;
  e.file = file_;
  if (m.line >= 0 && m.column >= 0) {
    e.line = m.line + 1;
    e.column = m.column + 1;
  }
  e.key = key;
  e.message = message;
  errors_.push_back(std::move(e));
}

void Checker::place_unplaced(std::size_t from, const YAML::Mark& m) {
  for (std::size_t i = from; i < errors_.size(); ++i) {
    if (errors_[i].line != 0) continue;
    errors_[i].line = m.line + 1;
    errors_[i].column = m.column + 1;
  }
}

std::vector<ScenarioError> Checker::take() {
  std::stable_sort(errors_.begin(), errors_.end(),
                   [](const ScenarioError& a, const ScenarioError& b) {
                     return std::pair(a.line, a.column) < std::pair(b.line, b.column);
                   });
  return std::move(errors_);
}

std::optional<double> as_number(Checker& c, const Value& v, const std::string& expect) {
  if (v.node.IsScalar() && !is_quoted(v.node)) {
    double d = 0;
    switch (parse_double(v.node.Scalar(), &d)) {
      case Parse::ok:
        return d;
      case Parse::not_finite:
        c.error(v,
                "expected " + expect + ", got " + describe(v.node) + " (numbers must be finite)");
        return std::nullopt;
      case Parse::not_number:
        break;
    }
  }
  c.error(v, "expected " + expect + ", got " + describe(v.node));
  return std::nullopt;
}

std::optional<std::uint64_t> integer(Checker& c, const Value& v, const std::string& expect,
                                     std::uint64_t lo, std::uint64_t hi) {
  Integer i;
  if (!v.node.IsScalar() || is_quoted(v.node)) {
    c.error(v, "expected " + expect + ", got " + describe(v.node));
    return std::nullopt;
  }
  switch (parse_integer(v.node.Scalar(), &i)) {
    case IntParse::ok:
      if (!i.negative && i.magnitude >= lo && i.magnitude <= hi) return i.magnitude;
      [[fallthrough]];
    case IntParse::too_large:
      c.error(v, "expected " + expect + ", got " + describe(v.node) + " (out of range)");
      return std::nullopt;
    case IntParse::not_integer:
      break;
  }
  c.error(v, "expected " + expect + ", got " + describe(v.node));
  return std::nullopt;
}

MapReader::MapReader(Checker& c, const Value& v, std::initializer_list<const char*> allowed,
                     const std::string& what)
    : c_(c), self_(v) {
  for (const char* k : allowed) allowed_.emplace_back(k);
  if (!v.node.IsMap()) {
    c.error(v,
            "expected " + what + " (keys: " + join(allowed_, ", ") + "), got " + describe(v.node));
    return;
  }
  is_map_ = true;
  for (auto it = v.node.begin(); it != v.node.end(); ++it) {
    const YAML::Node k = it->first;  // copies: it-> yields a temporary
    if (!k.IsScalar()) {
      c.error(k.Mark(), v.path, "expected a key name, got " + describe(k));
      continue;
    }
    const std::string& name = k.Scalar();
    const std::string path = child_path(v.path, name);
    if (std::find(allowed_.begin(), allowed_.end(), name) == allowed_.end()) {
      c.error(k.Mark(), path, "unknown key; expected one of: " + join(allowed_, ", "));
      continue;
    }
    const auto dup = std::find_if(entries_.begin(), entries_.end(),
                                  [&](const Value& e) { return e.path == path; });
    if (dup != entries_.end()) {
      c.error(k.Mark(), path,
              "duplicate key (first given at line " + std::to_string(first_line(*dup)) + ")");
      continue;
    }
    // An empty value has no useful mark of its own (yaml-cpp puts it on the
    // next token): point at its key instead.
    const YAML::Node val = it->second;
    entries_.push_back({val, val.IsNull() ? k.Mark() : val.Mark(), path});
    key_lines_.push_back(k.Mark().line + 1);
  }
}

std::optional<Value> MapReader::get(const std::string& key) const {
  const std::string path = child_path(self_.path, key);
  for (const auto& e : entries_)
    if (e.path == path) return e;
  return std::nullopt;
}

std::optional<Value> MapReader::require(const std::string& key, const std::string& expect) const {
  auto v = get(key);
  if (!v && is_map_)
    c_.error(self_.mark, child_path(self_.path, key), "missing required key: expected " + expect);
  return v;
}

}  // namespace shoal::scenario_yaml
