#pragma once
#include <string>

namespace shoal {

/// Height (px) of the band below trajectories.svg's caption that holds the
/// scale bar and the legend of the time ticks: below the drawing, it covers no path.
inline constexpr double kScaleBarBand = 28;

/// The round length (1, 2 or 5 times a power of ten, m) nearest to `target`
/// m on a logarithmic scale; `target` > 0.
double round_length(double target);

/// The scale bar, a group of class `scale-bar`: a bar of the round length
/// nearest a fifth of the picture's width (`width` px at `scale` px per m),
/// labelled with it ("0.5 m"), and beside it the legend of the time ticks
/// (class `time-legend`), in the band starting `top` px from the picture's top.
std::string svg_scale_bar(double scale, double width, double top);

}  // namespace shoal
