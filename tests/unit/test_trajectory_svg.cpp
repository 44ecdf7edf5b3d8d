// Unit tests of core/world/trajectory_svg's time ticks and scale bar: a dot
// every 5 s of simulated time on every path, as many as the poses last, the
// same size on every robot at one time; a bar of a round length near a fifth
// of the picture's width, below the drawing; a picture whose tags nest.
#include <gtest/gtest.h>

#include <cctype>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "scenario/scenario_loader.h"
#include "shipped_scenario.h"
#include "svg_count.h"
#include "world/svg_scale_bar.h"
#include "world/svg_time_ticks.h"
#include "world/trajectory_svg.h"

namespace shoal {
namespace {

using test::count_of;

Scenario one_troop() {
  return test::shipped_scenario("one-troop");
}

// Poses of a robot driving along +x from `from` at `v` m/s, one per tick of `dt`.
std::vector<Vec2> straight(Vec2 from, double v, double dt, std::size_t poses) {
  std::vector<Vec2> out;
  for (std::size_t k = 0; k < poses; ++k) out.push_back(from + Vec2(v * dt * k, 0));
  return out;
}

struct Dot {
  long tick = 0;
  double x = 0, y = 0, r = 0;
  std::string title;
};

// The value of attribute `name` in the tag `tag` ("" when it has none).
std::string attribute(const std::string& tag, const std::string& name) {
  const std::string head = " " + name + "=\"";
  const auto at = tag.find(head);
  if (at == std::string::npos) return "";
  const auto from = at + head.size();
  return tag.substr(from, tag.find('"', from) - from);
}

// Every tag of `svg`, '<' to '>', that holds `marker`, in order. The tests
// scan by hand rather than with std::regex: its compiler trips GCC 12's
// maybe-uninitialized warning under the sanitizers, and its matcher recurses
// once per character (a path's d attribute overflows the stack under ASan).
std::vector<std::string> tags_with(const std::string& svg, const std::string& marker) {
  std::vector<std::string> out;
  for (auto at = svg.find(marker); at != std::string::npos; at = svg.find(marker, at + 1)) {
    const auto open = svg.rfind('<', at);
    const auto close = svg.find('>', at);
    if (open == std::string::npos || close == std::string::npos) break;
    out.push_back(svg.substr(open, close + 1 - open));
    at = close;
  }
  return out;
}

// The dots of one robot's group of class time-ticks, in order.
std::vector<Dot> dots_of(const std::string& svg, RobotId robot) {
  const std::string head = "data-robot=\"" + std::to_string(robot) + "\" fill=";
  const auto at = svg.find(head);
  if (at == std::string::npos) return {};
  const std::string group = svg.substr(at, svg.find("</g>", at) - at);
  const std::string tag_head = "<circle class=\"time-tick\" data-tick=\"";
  const std::string title_head = "><title>t = ";
  std::vector<Dot> out;
  for (auto from = group.find(tag_head); from != std::string::npos;
       from = group.find(tag_head, from + 1)) {
    const auto end = group.find('>', from);
    const std::string tag = group.substr(from, end - from);
    EXPECT_EQ(group.compare(end, title_head.size(), title_head), 0) << tag;
    const auto title_at = end + title_head.size();
    const auto title_end = group.find("</title></circle>", title_at);
    EXPECT_NE(title_end, std::string::npos) << tag;
    out.push_back({std::stol(attribute(tag, "data-tick")), std::stod(attribute(tag, "cx")),
                   std::stod(attribute(tag, "cy")), std::stod(attribute(tag, "r")),
                   group.substr(title_at, title_end - title_at)});
  }
  return out;
}

// Every element closes, and closes in the order it opened ("" when so).
std::string nesting_error(const std::string& svg) {
  std::vector<std::string> open;
  for (std::size_t at = svg.find('<'); at != std::string::npos; at = svg.find('<', at + 1)) {
    const std::size_t end = svg.find('>', at);
    if (end == std::string::npos) return "a tag never ends";
    const bool closing = at + 1 < end && svg[at + 1] == '/';
    std::size_t name_end = at + (closing ? 2 : 1);
    while (name_end < end && std::isalpha(static_cast<unsigned char>(svg[name_end]))) ++name_end;
    const std::string name = svg.substr(at + (closing ? 2 : 1), name_end - at - (closing ? 2 : 1));
    if (name.empty()) continue;         // <?xml ...?>, <!-- ... -->
    if (svg[end - 1] == '/') continue;  // <circle .../>
    if (!closing) {
      open.push_back(name);
      continue;
    }
    if (open.empty() || open.back() != name)
      return "</" + name + "> closes " + (open.empty() ? "nothing" : "<" + open.back() + ">");
    open.pop_back();
  }
  return open.empty() ? "" : "<" + open.back() + "> never closes";
}

// one-troop's seven robots (dt 0.05 s, so a dot every 100 ticks) with paths
// of different lengths. The leader's runs from x = -1 to 3.7 m: with the 0.15
// m margins the picture is 5 m wide, 160 px per m, the others' lie within.
struct Picture {
  Scenario s = one_troop();
  World w = World::from_scenario(s);
  std::vector<std::size_t> lengths = {1001, 0, 1, 100, 101, 399, 401};
  std::vector<std::vector<Vec2>> poses;
  std::string svg;
  Picture() {
    poses.push_back(straight({-1, 0}, 4.7 / 50.0, s.dt, lengths[0]));
    for (std::size_t i = 1; i < lengths.size(); ++i)
      poses.push_back(straight(w.setups()[i].start.position(), 0.08, s.dt, lengths[i]));
    svg = trajectory_svg(s, w, poses);
  }
};

TEST(TrajectorySvg, OneDotEveryFiveSecondsWhileThePosesLast) {
  const Picture p;
  ASSERT_EQ(p.w.setups().size(), 7u);
  // Ticks 100, 200 ... below each length: 10 + 0 + 0 + 0 + 1 + 3 + 4.
  EXPECT_EQ(count_of(p.svg, "class=\"time-tick\""), 18);
  const std::vector<long> per_robot = {10, 0, 0, 0, 1, 3, 4};
  for (std::size_t i = 0; i < per_robot.size(); ++i) {
    const auto dots = dots_of(p.svg, p.w.setups()[i].id);
    ASSERT_EQ(static_cast<long>(dots.size()), per_robot[i]) << "robot " << p.w.setups()[i].id;
    for (std::size_t k = 0; k < dots.size(); ++k) EXPECT_EQ(dots[k].tick, 100 * (long(k) + 1));
  }
  const auto leader = dots_of(p.svg, 1);
  EXPECT_EQ(leader[2].title, "15 s");
  EXPECT_EQ(leader[3].title, "20 s");
}

TEST(TrajectorySvg, DotSpacingShowsSpeed) {
  const Picture p;
  // 5 s apart: 0.47 m for the leader, 0.4 m for the others, at 160 px per m.
  const auto leader = dots_of(p.svg, 1);
  for (std::size_t k = 1; k < leader.size(); ++k) {
    EXPECT_NEAR(leader[k].x - leader[k - 1].x, 0.47 * 160, 1e-3);
    EXPECT_NEAR(leader[k].y, leader[k - 1].y, 1e-9);
  }
  const auto follower = dots_of(p.svg, p.w.setups()[6].id);
  for (std::size_t k = 1; k < follower.size(); ++k)
    EXPECT_NEAR(follower[k].x - follower[k - 1].x, 0.4 * 160, 1e-3);
}

TEST(TrajectorySvg, DotsOfOneTimeAreAlikeAndEveryFourthIsLargerAndLabelledOnTheLeaderOnly) {
  const Picture p;
  std::map<long, std::set<double>> sizes;  // tick -> dot radii at it
  for (const auto& setup : p.w.setups())
    for (const Dot& d : dots_of(p.svg, setup.id)) sizes[d.tick].insert(d.r);
  ASSERT_EQ(sizes.size(), 10u);
  for (const auto& [tick, radii] : sizes) {
    EXPECT_EQ(radii.size(), 1u) << "tick " << tick;
    const bool major = tick % 400 == 0;
    EXPECT_EQ(*radii.begin() > *sizes.at(100).begin(), major) << "tick " << tick;
  }
  // The leader's dots at 20 s and 40 s, the leader's only; not robot 7's at 20 s.
  EXPECT_EQ(count_of(p.svg, "class=\"time-label\""), 2);
  EXPECT_EQ(count_of(p.svg, ">20 s</text>"), 1);
  EXPECT_EQ(count_of(p.svg, ">40 s</text>"), 1);
}

TEST(TrajectorySvg, AStepThatDoesNotDivideFiveSecondsTitlesTheTimeAsRun) {
  Picture p;
  p.s.dt = 0.03;  // round(5 / 0.03) = 167 ticks = 5.01 s
  EXPECT_EQ(time_tick_period(p.s.dt), 167u);
  const std::string svg = trajectory_svg(p.s, p.w, p.poses);
  const auto leader = dots_of(svg, 1);
  ASSERT_EQ(leader.size(), 5u);  // 1000 / 167
  EXPECT_EQ(leader[0].tick, 167);
  EXPECT_EQ(leader[0].title, "5.01 s");
  EXPECT_EQ(count_of(svg, "class=\"time-tick\""), 5 + 0 + 0 + 0 + 0 + 2 + 2);
}

TEST(TrajectorySvg, ScaleBarIsARoundFifthOfTheWidthBelowTheDrawing) {
  const Picture p;
  // 5 m wide: a fifth is 1 m, 160 px, from x = 8.
  EXPECT_EQ(count_of(p.svg, "<g class=\"scale-bar\" data-metres=\"1\""), 1);
  // The bar's path is "M8,y0 Vy1 Hx Vy0": it stands at y1 and runs to x.
  const auto bar_at = p.svg.find("class=\"scale-bar\"");
  ASSERT_NE(bar_at, std::string::npos);
  const auto path_at = p.svg.find("<path d=\"", bar_at);
  ASSERT_NE(path_at, std::string::npos);
  const std::string bar_path =
      attribute(p.svg.substr(path_at, p.svg.find('>', path_at) - path_at), "d");
  ASSERT_EQ(bar_path.rfind("M8,", 0), 0u) << bar_path;
  const auto v_at = bar_path.find(" V");
  const auto h_at = bar_path.find(" H");
  ASSERT_NE(v_at, std::string::npos) << bar_path;
  ASSERT_NE(h_at, std::string::npos) << bar_path;
  EXPECT_NEAR(std::stod(bar_path.substr(h_at + 2)) - 8, 160, 1e-6);
  EXPECT_EQ(count_of(p.svg, ">1 m</text>"), 1);
  EXPECT_EQ(count_of(p.svg, "class=\"time-legend\""), 1);
  EXPECT_EQ(count_of(p.svg, "dots every 5 s"), 1);
  // Below every dot and every start circle, and inside the picture.
  const double bar_y = std::stod(bar_path.substr(v_at + 2));
  for (const auto& setup : p.w.setups())
    for (const Dot& d : dots_of(p.svg, setup.id)) EXPECT_LT(d.y, bar_y);
  const auto starts = tags_with(p.svg, "class=\"start\"");
  EXPECT_FALSE(starts.empty());
  for (const std::string& start : starts) EXPECT_LT(std::stod(attribute(start, "cy")), bar_y);
  const auto svg_tag = tags_with(p.svg, "<svg ");
  ASSERT_EQ(svg_tag.size(), 1u);
  EXPECT_LT(bar_y, std::stod(attribute(svg_tag[0], "height")));
}

TEST(TrajectorySvg, ScaleBarOfPaperHeadOnIsHalfAMetre) {
  // 800 px at 254.777 px per m: 3.14 m wide, a fifth 0.63 m (a quarter would give 1 m).
  const std::string bar = svg_scale_bar(254.777, 800, 0);
  EXPECT_EQ(count_of(bar, "data-metres=\"0.5\""), 1);
  EXPECT_EQ(count_of(bar, ">0.5 m</text>"), 1);
  EXPECT_EQ(nesting_error(bar), "");
}

TEST(TrajectorySvg, RoundLengthIsTheNearestOneTwoOrFive) {
  EXPECT_DOUBLE_EQ(round_length(0.628), 0.5);  // paper-head-on: 3.14 m wide
  EXPECT_DOUBLE_EQ(round_length(0.14), 0.1);
  EXPECT_DOUBLE_EQ(round_length(0.15), 0.2);
  EXPECT_DOUBLE_EQ(round_length(0.84), 1.0);
  EXPECT_DOUBLE_EQ(round_length(3.3), 5.0);
  EXPECT_DOUBLE_EQ(round_length(8.0), 10.0);
}

TEST(TrajectorySvg, TagsNest) {
  const Picture p;
  EXPECT_EQ(nesting_error(p.svg), "");
  const long groups = count_of(p.svg, "<g ") + count_of(p.svg, "<g>");
  EXPECT_EQ(groups, count_of(p.svg, "</g>"));
  EXPECT_GT(groups, 14);  // a robot group and a time-ticks group per robot
  // The checker finds what it is for.
  EXPECT_NE(nesting_error("<svg><g><circle/></svg>"), "");
  EXPECT_NE(nesting_error("<svg><g></g>"), "");
}

}  // namespace
}  // namespace shoal
