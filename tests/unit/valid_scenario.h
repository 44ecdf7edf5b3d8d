#pragma once
// The valid scenario the loader's error tests break one thing at a time.
#include <string>
#include <utility>

#include "scenario_errors.h"

namespace shoal::test {

// A valid scenario; tests break one thing in it at a time. Line numbers:
// 1 name, 2 troops, 3 id, 4 robots, 5 start, 6 target, 7 cruise_speed, 8 formation.
inline const std::string kBase = R"(name: t
troops:
  - id: 1
    robots: [1, 2, 3]
    start: {x: 0, y: 0}
    target: {x: 1, y: 0}
    cruise_speed: 0.08
    formation: {shape: wedge, spacing: 0.12}
)";

/// kBase with the first occurrence of `from` replaced by `to`.
inline std::string with(const std::string& from, const std::string& to, std::string base = kBase) {
  return replaced_once(std::move(base), from, to);
}

}  // namespace shoal::test
