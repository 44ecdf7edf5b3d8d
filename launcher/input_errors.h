#pragma once
// Bad input to a command that reads a scenario: the loader's own message
// (it names the file and the place), any other after "shoal COMMAND: ", and
// exit code 2.
#include <iostream>
#include <optional>
#include <stdexcept>

#include "scenario/scenario_loader.h"

namespace shoal {

/// Runs read(); when it throws, prints why and gives 2, else nullopt.
template <class Read>
std::optional<int> read_input_or_2(const char* command, const Read& read) {
  try {
    read();
  } catch (const ScenarioInvalid& e) {
    std::cerr << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "shoal " << command << ": " << e.what() << "\n";
    return 2;
  }
  return std::nullopt;
}

}  // namespace shoal
