#include "world/trajectory_svg.h"

#include <algorithm>
#include <cstdio>
#include <limits>
#include <optional>
#include <sstream>

#include "world/svg_scale_bar.h"
#include "world/svg_time_ticks.h"

namespace shoal {
namespace {

const char* troop_colour(std::size_t i) {
  static const char* kColours[] = {"#1f77b4", "#d62728", "#2ca02c", "#ff7f0e",
                                   "#9467bd", "#8c564b", "#e377c2", "#17becf"};
  return kColours[i % (sizeof kColours / sizeof *kColours)];
}

// Which robots' time ticks carry labels: one per troop, so that the picture
// stays readable — the troop's leader, or its first robot if the World has no
// robot of that id.
std::vector<bool> time_labelled(const Scenario& s, const World& w) {
  std::vector<bool> out(w.setups().size(), false);
  for (const TroopSpec& t : s.troops) {
    std::optional<std::size_t> pick;
    for (std::size_t i = 0; i < w.setups().size(); ++i) {
      if (w.setups()[i].troop != t.id) continue;
      if (!t.robots.empty() && w.setups()[i].id == t.robots.front()) {
        pick = i;
        break;
      }
      if (!pick) pick = i;
    }
    if (pick) out[*pick] = true;
  }
  return out;
}

}  // namespace

std::string trajectory_svg(const Scenario& s, const World& w,
                           const std::vector<std::vector<Vec2>>& poses,
                           const std::vector<SvgMark>& marks, const std::vector<SvgClaim>& claims) {
  double x0 = std::numeric_limits<double>::infinity(), y0 = x0, x1 = -x0, y1 = -x0;
  auto grow = [&](const Vec2& p) {
    x0 = std::min(x0, p.x());
    y0 = std::min(y0, p.y());
    x1 = std::max(x1, p.x());
    y1 = std::max(y1, p.y());
  };
  for (const auto& path : poses)
    for (const auto& p : path) grow(p);
  for (const auto& st : w.setups()) grow(st.goal.position());
  const double margin = 0.15;
  x0 -= margin, y0 -= margin, x1 += margin, y1 += margin;
  const double scale = 800.0 / std::max(x1 - x0, y1 - y0);
  const double width = (x1 - x0) * scale, height = (y1 - y0) * scale;
  const SvgFrame frame{x0, y1, scale};
  auto X = [&](double x) { return frame.x(x); };
  auto Y = [&](double y) { return frame.y(y); };

  std::ostringstream o;
  o.precision(6);
  const double full = height + 30 + kScaleBarBand;
  o << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << width << "\" height=\"" << full
    << "\" viewBox=\"0 0 " << width << " " << full << "\">\n";
  o << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  o << "<text x=\"8\" y=\"" << height + 20 << "\" font-family=\"sans-serif\" font-size=\"14\">"
    << s.name << " — " << w.setups().size() << " robots, " << w.tick() << " ticks, 1 m = " << scale
    << " px</text>\n";
  o << svg_scale_bar(scale, width, height + 30);
  const auto colour_of = [&](TroopId t) {
    std::size_t index = 0;
    for (std::size_t i = 0; i < s.troops.size(); ++i)
      if (s.troops[i].id == t) index = i;
    return troop_colour(index);
  };
  for (const SvgClaim& c : claims) {
    o << "<g class=\"claim troop-" << c.troop << "\" data-troop=\"" << c.troop << "\" data-tick=\""
      << c.tick << "\" fill=\"" << colour_of(c.troop) << "\" fill-opacity=\"0.05\" stroke=\""
      << colour_of(c.troop) << "\" stroke-opacity=\"0.3\" stroke-width=\"0.5\">\n";
    for (const ClaimEntry& e : c.claim.entries) {
      o << "<polygon class=\"claim-entry\" data-from=\"" << e.from << "\" data-to=\"" << e.to
        << "\" points=\"";
      for (const Vec2& v : e.region) o << X(v.x()) << "," << Y(v.y()) << " ";
      o << "\"/>\n";
    }
    o << "</g>\n";
  }
  const double r = s.drive.body_radius * scale;
  for (std::size_t i = 0; i < poses.size(); ++i) {
    const auto& setup = w.setups()[i];
    std::size_t troop_index = 0;
    for (std::size_t t = 0; t < s.troops.size(); ++t)
      if (s.troops[t].id == setup.troop) troop_index = t;
    const char* colour = troop_colour(troop_index);
    o << "<g class=\"robot troop-" << setup.troop << "\" data-robot=\"" << setup.id << "\">\n";
    o << "<polyline class=\"path\" fill=\"none\" stroke=\"" << colour
      << "\" stroke-width=\"1.5\" points=\"";
    for (std::size_t k = 0; k < poses[i].size(); k += 2)
      o << X(poses[i][k].x()) << "," << Y(poses[i][k].y()) << " ";
    if (!poses[i].empty()) o << X(poses[i].back().x()) << "," << Y(poses[i].back().y());
    o << "\"/>\n";
    o << "<circle class=\"start\" cx=\"" << X(setup.start.x) << "\" cy=\"" << Y(setup.start.y)
      << "\" r=\"" << r << "\" fill=\"none\" stroke=\"" << colour << "\"/>\n";
    const double gx = X(setup.goal.x), gy = Y(setup.goal.y), c = r * 0.7;
    o << "<path class=\"goal\" d=\"M" << gx - c << "," << gy - c << " L" << gx + c << "," << gy + c
      << " M" << gx - c << "," << gy + c << " L" << gx + c << "," << gy - c << "\" stroke=\""
      << colour << "\" stroke-width=\"1.5\"/>\n";
    if (w.states()[i].lost) {
      const auto& p = w.states()[i].pose;
      o << "<circle class=\"lost\" cx=\"" << X(p.x) << "\" cy=\"" << Y(p.y) << "\" r=\"" << r
        << "\" fill=\"black\" opacity=\"0.6\"/>\n";
    }
    o << "</g>\n";
  }
  // Over every path, so that no robot's dots hide under another's line.
  const auto labelled = time_labelled(s, w);
  for (std::size_t i = 0; i < poses.size(); ++i) {
    const auto& setup = w.setups()[i];
    o << svg_time_ticks(frame, s.dt, poses[i], colour_of(setup.troop), setup.id, setup.troop,
                        labelled[i]);
  }
  for (const SvgMark& m : marks) {
    const double x = X(m.at.x()), y = Y(m.at.y());
    const char* colour = m.cls == "split" ? "#000000" : (m.cls == "apogee" ? "#9467bd" : "#2ca02c");
    if (m.cls == "apogee")
      o << "<path class=\"apogee\" d=\"M" << x << "," << y - 7 << " L" << x + 6 << "," << y + 5
        << " L" << x - 6 << "," << y + 5 << " Z\" fill=\"" << colour << "\" opacity=\"0.8\"/>\n";
    else
      o << "<rect class=\"" << m.cls << "\" x=\"" << x - 5 << "\" y=\"" << y - 5
        << "\" width=\"10\" height=\"10\" fill=\"none\" stroke=\"" << colour
        << "\" stroke-width=\"2\"/>\n";
    o << "<text class=\"label\" x=\"" << x + 8 << "\" y=\"" << y - 6
      << "\" font-family=\"sans-serif\" font-size=\"11\" fill=\"" << colour << "\">" << m.label
      << "</text>\n";
  }
  o << "</svg>\n";
  return o.str();
}

}  // namespace shoal
