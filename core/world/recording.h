#pragma once
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "model/robot_state.h"

namespace shoal {

/// FNV-1a 64-bit, incremental: the recording digest and the scenario hash.
class Fnv1a64 {
 public:
  void update(std::string_view bytes);
  std::uint64_t value() const { return h_; }
  std::string hex() const;

 private:
  std::uint64_t h_ = 0xcbf29ce484222325ull;
};
std::string fnv1a64_hex(const std::string& bytes);

/// The per-tick recording: one CSV line per robot per tick, every double
/// printed with 17 significant digits so equal bits give equal text, and a
/// running digest of the whole text.
class Recording {
 public:
  static const char* header();
  void record(const std::vector<RobotState>& states, const std::vector<WheelCommand>& held);
  const std::string& text() const { return text_; }
  std::string digest() const { return digest_.hex(); }
  std::uint64_t lines() const { return lines_; }

 private:
  std::string text_;
  Fnv1a64 digest_;
  std::uint64_t lines_ = 0;
};

}  // namespace shoal
