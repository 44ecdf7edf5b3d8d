#include "world/svg_scale_bar.h"

#include <cmath>
#include <sstream>

#include "world/svg_time_ticks.h"

namespace shoal {

double round_length(double target) {
  const double decade = std::pow(10.0, std::floor(std::log10(target)));
  double best = decade;
  for (double m : {2.0, 5.0, 10.0})
    if (std::abs(std::log(m * decade / target)) < std::abs(std::log(best / target)))
      best = m * decade;
  return best;
}

std::string svg_scale_bar(double scale, double width, double top) {
  const double metres = round_length(width / scale / 5.0);
  const double x0 = 8, x1 = x0 + metres * scale, y = top + 12;
  std::ostringstream o;
  o.precision(6);
  o << "<g class=\"scale-bar\" data-metres=\"" << metres
    << "\" stroke=\"black\" stroke-width=\"1.5\" font-family=\"sans-serif\" font-size=\"12\">\n";
  o << "<path d=\"M" << x0 << "," << y - 4 << " V" << y << " H" << x1 << " V" << y - 4
    << "\" fill=\"none\"/>\n";
  o << "<text x=\"" << x1 + 6 << "\" y=\"" << y + 4 << "\" stroke=\"none\">" << metres
    << " m</text>\n";
  o << "</g>\n";
  // Past the bar's label (at most "0.005 m", about 50 px at 12 px).
  const double lx = x1 + 64;
  o << "<g class=\"time-legend\" font-family=\"sans-serif\" font-size=\"12\">\n";
  o << "<circle cx=\"" << lx << "\" cy=\"" << y << "\" r=\"2.2\" fill=\"#555555\"/>\n";
  o << "<text x=\"" << lx + 8 << "\" y=\"" << y + 4 << "\">dots every " << kTimeTickSeconds
    << " s, larger every " << kTimeTickSeconds * kTimeTickMajorEvery << " s</text>\n";
  o << "</g>\n";
  return o.str();
}

}  // namespace shoal
