#pragma once
// The coordinator's state in a run: InputBook::Coordinator on every side, a
// number only in RunStatus (0 none in this run, 1 live, 2 declared lost).
#include <cstdint>
#include <optional>

#include "method/input_book.h"

namespace shoal {

using CoordinatorState = InputBook::Coordinator;

inline std::uint8_t to_wire(CoordinatorState c) {
  switch (c) {
    case CoordinatorState::live:
      return 1;
    case CoordinatorState::lost:
      return 2;
    case CoordinatorState::none:
      break;
  }
  return 0;
}

/// None for a number RunStatus does not define.
inline std::optional<CoordinatorState> coordinator_from_wire(std::uint8_t v) {
  switch (v) {
    case 0:
      return CoordinatorState::none;
    case 1:
      return CoordinatorState::live;
    case 2:
      return CoordinatorState::lost;
    default:
      return std::nullopt;
  }
}

}  // namespace shoal
