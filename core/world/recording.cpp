#include "world/recording.h"

#include <charconv>
#include <cstdio>

namespace shoal {

void Fnv1a64::update(std::string_view bytes) {
  for (unsigned char c : bytes) {
    h_ ^= c;
    h_ *= 0x100000001b3ull;
  }
}

std::string Fnv1a64::hex() const {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h_));
  return buf;
}

std::string fnv1a64_hex(const std::string& bytes) {
  Fnv1a64 h;
  h.update(bytes);
  return h.hex();
}

const char* Recording::header() {
  // The schema line first (a reader skips lines that begin with '#'); version
  // 1, before it, began with the column names.
  return "# shoal.recording/2\n"
         "tick,robot,troop,x,y,theta,v,w,energy,v_left,v_right,avoiding,arrived,lost\n";
}

void Recording::record(const std::vector<RobotState>& states,
                       const std::vector<WheelCommand>& held) {
  if (lines_ == 0) {
    text_ += header();
    digest_.update(header());
  }
  // The text of "%llu,%u,%u,%.17g x 8,%d,%d,%d\n": std::to_chars with a
  // precision prints as printf does, without its locale and format parsing
  // (snprintf was most of the recorder's time with 2000 robots).
  char buf[512];                           // a line is at most 3 x 20 + 8 x 24 + 3 + 14 separators
  char* const end = buf + sizeof buf - 1;  // a byte left for the separator after each field
  for (std::size_t i = 0; i < states.size(); ++i) {
    const RobotState& s = states[i];
    const WheelCommand& c = held[i];
    char* p = buf;
    const auto integer = [&](unsigned long long v) {
      p = std::to_chars(p, end, v).ptr;
      *p++ = ',';
    };
    const auto real = [&](double v) {
      p = std::to_chars(p, end, v, std::chars_format::general, 17).ptr;
      *p++ = ',';
    };
    integer(s.tick);
    integer(s.id);
    integer(s.troop);
    for (double v : {s.pose.x, s.pose.y, s.pose.theta, s.applied.v, s.applied.w, s.energy,
                     c.wheels.left, c.wheels.right})
      real(v);
    integer(c.avoiding ? 1 : 0);
    integer(s.arrived ? 1 : 0);
    integer(s.lost ? 1 : 0);
    p[-1] = '\n';
    const std::string_view line(buf, static_cast<std::size_t>(p - buf));
    text_ += line;
    digest_.update(line);
    ++lines_;
  }
}

}  // namespace shoal
