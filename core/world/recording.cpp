#include "world/recording.h"

#include <cstdio>

namespace shoal {

void Fnv1a64::update(const std::string& bytes) {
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
  char buf[512];
  for (std::size_t i = 0; i < states.size(); ++i) {
    const RobotState& s = states[i];
    const WheelCommand& c = held[i];
    const int n = std::snprintf(
        buf, sizeof buf, "%llu,%u,%u,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%d,%d,%d\n",
        static_cast<unsigned long long>(s.tick), s.id, s.troop, s.pose.x, s.pose.y, s.pose.theta,
        s.applied.v, s.applied.w, s.energy, c.wheels.left, c.wheels.right, c.avoiding ? 1 : 0,
        s.arrived ? 1 : 0, s.lost ? 1 : 0);
    const std::string line(buf, static_cast<std::size_t>(n));
    text_ += line;
    digest_.update(line);
    ++lines_;
  }
}

}  // namespace shoal
