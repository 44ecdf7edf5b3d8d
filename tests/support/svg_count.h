#pragma once
// Counting what a run's picture (trajectories.svg) holds: its elements are
// marked by class (path, start, goal, split, apogee, time-tick ...).
#include <string>

namespace shoal::test {

/// Non-overlapping occurrences of `what` in `text`.
inline long count_of(const std::string& text, const std::string& what) {
  long n = 0;
  for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + what.size()))
    ++n;
  return n;
}

/// Elements of class `cls` in an SVG picture.
inline long count_class(const std::string& svg, const std::string& cls) {
  return count_of(svg, "class=\"" + cls + "\"");
}

}  // namespace shoal::test
