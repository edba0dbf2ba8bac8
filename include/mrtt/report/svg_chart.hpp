#pragma once
/// Line charts with error bars as standalone SVG, for figures users can open in any browser.

#include <string>
#include <vector>

namespace mrtt {

struct ChartPoint {
  double x = 0.0;
  double y = 0.0;
  double error = 0.0;  ///< half-height of the error bar; 0: none
};

struct ChartSeries {
  std::string name{};
  std::vector<ChartPoint> points{};  ///< drawn in the given order
  bool dashed = false;               ///< reference lines (bounds) are dashed and have no markers
};

struct LineChart {
  std::string title{}, x_label{}, y_label{};  // {}: designated initializers may omit them
  std::vector<ChartSeries> series{};
  int width = 720, height = 480;
};

/// The chart as a complete SVG document. Axes with "nice" ticks (1-2-5 steps) covering every
/// point including error bars, integer x ticks when all x are integers, a legend, distinct colours
/// (colour-blind-safe palette) and marker shapes per series. Text is XML-escaped. Throws
/// InvalidInput located by series and point (`series[1].points[4].y`) on a non-finite coordinate
/// or negative error, or a range too wide to draw. An empty chart or series is drawn as axes only.
std::string render_svg(const LineChart& chart);

}  // namespace mrtt
