#pragma once
namespace shoal {

/// How trajectories.svg maps the world onto the picture: `scale` px per m,
/// the world's (x0, y1) at the picture's top left. SVG's y axis points down,
/// the world's up.
struct SvgFrame {
  double x0 = 0, y1 = 0, scale = 1;
  double x(double wx) const { return (wx - x0) * scale; }
  double y(double wy) const { return (y1 - wy) * scale; }
};

}  // namespace shoal
