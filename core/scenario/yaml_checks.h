#pragma once
// The scenario loader's YAML reading helpers (internal to core/scenario): a
// checker that collects every error, a map reader that rejects unknown and
// duplicate keys, and strict number and integer readers. Shared by the loader
// and the scenario generator so that both report errors alike.
#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <initializer_list>
#include <optional>
#include <string>
#include <vector>

#include "scenario/scenario_bounds.h"
#include "scenario/scenario_loader.h"

namespace shoal::scenario_yaml {

/// A number as the loader quotes it back ("%.6g").
std::string num(double v);
std::string join(const std::vector<std::string>& items, const char* sep);
std::string child_path(const std::string& parent, const std::string& key);
std::string index_path(const std::string& parent, std::size_t i);

/// A value to check: the node, where to point at it, and its dotted path.
struct Value {
  YAML::Node node;
  YAML::Mark mark;
  std::string path;
};

class Checker {
 public:
  explicit Checker(std::string file) : file_(std::move(file)) {}

  void error(const YAML::Mark& m, const std::string& key, const std::string& message);
  void error(const Value& v, const std::string& message) { error(v.mark, v.path, message); }

  bool empty() const { return errors_.empty(); }
  std::size_t count() const { return errors_.size(); }

  /// Gives the errors from index `from` on that have no place in the file
  /// (nodes built by the generator) the place `m`.
  void place_unplaced(std::size_t from, const YAML::Mark& m);

  /// The errors in file order (stable: same-place errors keep their order).
  std::vector<ScenarioError> take();

 private:
  std::string file_;
  std::vector<ScenarioError> errors_;
};

/// What a node is, for "got ..." in messages.
std::string describe(const YAML::Node& n);

/// Reads a finite number (a plain YAML scalar); reports and returns nullopt
/// otherwise. `expect` says what was expected, e.g. "a number > 0 (m)".
std::optional<double> as_number(Checker& c, const Value& v, const std::string& expect);

/// A number that must satisfy ok(); `expect` describes the rule.
template <class Pred>
std::optional<double> number(Checker& c, const Value& v, const std::string& expect, Pred ok) {
  const auto d = as_number(c, v, expect);
  if (!d) return std::nullopt;
  if (!ok(*d)) {
    c.error(v, "expected " + expect + ", got " + describe(v.node));
    return std::nullopt;
  }
  return d;
}

/// An integer in [lo, hi].
std::optional<std::uint64_t> integer(Checker& c, const Value& v, const std::string& expect,
                                     std::uint64_t lo, std::uint64_t hi);

/// The keys of one YAML map, checked against the allowed ones (unknown,
/// duplicate and non-string keys are reported on construction).
class MapReader {
 public:
  MapReader(Checker& c, const Value& v, std::initializer_list<const char*> allowed,
            const std::string& what);

  bool ok() const { return is_map_; }
  std::optional<Value> get(const std::string& key) const;
  /// The value of a required key; a missing one is reported at the map.
  std::optional<Value> require(const std::string& key, const std::string& expect) const;

 private:
  int first_line(const Value& e) const {
    return key_lines_[static_cast<std::size_t>(&e - entries_.data())];
  }

  Checker& c_;
  Value self_;
  bool is_map_ = false;
  std::vector<std::string> allowed_;
  std::vector<Value> entries_;
  std::vector<int> key_lines_;
};

inline const std::string kPositive = "a number > 0";
inline const auto kIsPositive = [](double x) { return x > 0; };
inline const auto kNonNegative = [](double x) { return x >= 0; };
inline const auto kAny = [](double) { return true; };
/// A length or size (m) within the arena bound (scenario_bounds.h).
inline const std::string kLength = "a number in (0, " + num(kArenaBound) + "] (m)";
inline const auto kIsLength = [](double x) { return x > 0 && x <= kArenaBound; };
/// A coordinate (m) within the arena bound.
inline const std::string kCoordinate =
    "a number in [-" + num(kArenaBound) + ", " + num(kArenaBound) + "] (m)";
inline const auto kIsCoordinate = [](double x) { return x >= -kArenaBound && x <= kArenaBound; };

/// Optional key: number satisfying ok into *out (left unchanged otherwise).
/// Returns true when the value is usable (absent or valid).
template <class Pred>
bool opt_number(Checker& c, const MapReader& m, const std::string& key, const std::string& expect,
                Pred ok, double* out, bool* given = nullptr) {
  const auto v = m.get(key);
  if (given) *given = v.has_value();
  if (!v) return true;
  const auto d = number(c, *v, expect, ok);
  if (d) *out = *d;
  return d.has_value();
}

}  // namespace shoal::scenario_yaml
