#include "world/svg_time_ticks.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace shoal {
namespace {

struct Label {
  double x = 0, y = 0;
  const char* anchor = "start";
};

// Where a dot's label goes: beside the path, to the right of the robot's
// travel there (or of its whole path, where it stands still: at an apogee,
// whose mark is labelled above right), so that it covers neither the path
// nor, mostly, the troop's other paths, which run alongside.
Label label_at(const SvgFrame& f, const std::vector<Vec2>& path, std::size_t at) {
  const std::size_t reach = 10;  // ticks either side that give the heading
  Vec2 d = path[std::min(at + reach, path.size() - 1)] - path[at >= reach ? at - reach : 0];
  if (d.norm() < 1e-6) d = path.back() - path.front();
  const double x = f.x(path[at].x()), y = f.y(path[at].y()), gap = 9;
  if (d.norm() < 1e-6) return {x + 5, y - 5, "start"};
  // The world's right-hand normal (d.y, -d.x), in the picture's y-down axes.
  const double nx = d.y() / d.norm(), ny = d.x() / d.norm();
  return {x + gap * nx, y + gap * ny + 3, nx > 0.3 ? "start" : (nx < -0.3 ? "end" : "middle")};
}

}  // namespace

Tick time_tick_period(double dt) {
  return std::max<Tick>(1, static_cast<Tick>(std::llround(kTimeTickSeconds / dt)));
}

std::size_t time_tick_count(std::size_t poses, double dt) {
  const Tick period = time_tick_period(dt);
  return poses == 0 ? 0 : static_cast<std::size_t>((poses - 1) / period);
}

std::string svg_time_ticks(const SvgFrame& f, double dt, const std::vector<Vec2>& path,
                           const char* colour, RobotId robot, TroopId troop, bool labelled) {
  const Tick period = time_tick_period(dt);
  std::ostringstream o;
  o.precision(6);
  // A white rim keeps a dot visible on a path of its own colour.
  o << "<g class=\"time-ticks troop-" << troop << "\" data-robot=\"" << robot << "\" fill=\""
    << colour << "\" stroke=\"white\" stroke-width=\"0.6\">\n";
  const std::size_t n = time_tick_count(path.size(), dt);
  for (std::size_t k = 1; k <= n; ++k) {
    const Vec2& p = path[k * period];
    const double x = f.x(p.x()), y = f.y(p.y());
    // The dot's time as run (k * period * dt), not k * 5 s: at a dt that does
    // not divide 5 s the two differ, and the title says which tick it is.
    std::ostringstream t;
    t.precision(6);
    t << static_cast<double>(k * period) * dt << " s";
    const bool major = k % kTimeTickMajorEvery == 0;
    o << "<circle class=\"time-tick\" data-tick=\"" << k * period << "\" cx=\"" << x << "\" cy=\""
      << y << "\" r=\"" << (major ? 3.4 : 2.2) << "\"><title>t = " << t.str()
      << "</title></circle>\n";
    if (major && labelled) {
      const Label l = label_at(f, path, k * period);
      o << "<text class=\"time-label\" x=\"" << l.x << "\" y=\"" << l.y << "\" text-anchor=\""
        << l.anchor << "\" font-family=\"sans-serif\" font-size=\"9\" stroke-width=\"2.5\" "
        << "paint-order=\"stroke\">" << t.str() << "</text>\n";
    }
  }
  o << "</g>\n";
  return o.str();
}

}  // namespace shoal
