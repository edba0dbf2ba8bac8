#include "mrtt/report/svg_chart.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <sstream>

#include "mrtt/error.hpp"
#include "report/svg_writer.hpp"

namespace mrtt {
namespace {

// Filled shapes centred on the origin, so a <use x y> places them and inherits the fill.
constexpr std::array<const char*, 6> kMarkers = {
    "<circle r=\"4.5\"/>",
    "<rect x=\"-4\" y=\"-4\" width=\"8\" height=\"8\"/>",
    "<path d=\"M0 -5.5L5 3.5H-5Z\"/>",
    "<path d=\"M0 -5.5L5 0L0 5.5L-5 0Z\"/>",
    "<path d=\"M0 5.5L5 -3.5H-5Z\"/>",
    "<path d=\"M-1.6 -5H1.6V-1.6H5V1.6H1.6V5H-1.6V1.6H-5V-1.6H-1.6Z\"/>"};
constexpr double kInset = 10.0;  // keeps markers off the axis lines

void validate(const LineChart& chart) {
  using svg::general;
  for (std::size_t s = 0; s < chart.series.size(); ++s) {
    const ChartSeries& series = chart.series[s];
    for (std::size_t i = 0; i < series.points.size(); ++i) {
      const ChartPoint& p = series.points[i];
      const std::string where = "series[" + std::to_string(s) + "].points[" + std::to_string(i) + "].";
      if (!std::isfinite(p.x)) throw InvalidInput(where + "x", "not finite (" + general(p.x) + ")");
      if (!std::isfinite(p.y)) throw InvalidInput(where + "y", "not finite (" + general(p.y) + ")");
      if (!std::isfinite(p.error)) throw InvalidInput(where + "error", "not finite (" + general(p.error) + ")");
      if (p.error < 0.0) throw InvalidInput(where + "error", "negative (" + general(p.error) + ")");
    }
  }
}

}  // namespace

std::string render_svg(const LineChart& chart) {
  validate(chart);

  // Data extent, error bars included; an empty chart shows the unit square.
  double x_lo = std::numeric_limits<double>::infinity(), x_hi = -x_lo, y_lo = x_lo, y_hi = -x_lo;
  bool integer_x = true;
  for (const ChartSeries& series : chart.series) {
    for (const ChartPoint& p : series.points) {
      x_lo = std::min(x_lo, p.x);
      x_hi = std::max(x_hi, p.x);
      y_lo = std::min(y_lo, p.y - p.error);
      y_hi = std::max(y_hi, p.y + p.error);
      integer_x = integer_x && p.x == std::round(p.x);
    }
  }
  if (x_lo > x_hi) x_lo = y_lo = 0.0, x_hi = y_hi = 1.0;

  // Layout: title above, x label below, y tick labels left, legend outside the plot on the right
  // so it never hides data. The y axis comes first: its label widths set the left margin.
  const double width = std::max(chart.width, 200), height = std::max(chart.height, 150);
  const double top = chart.title.empty() ? 16.0 : 40.0;
  const double bottom = chart.x_label.empty() ? 32.0 : 54.0;
  svg::Plot plot{.top = top, .height = height - top - bottom, .inset = kInset};
  plot.y = svg::nice_scale(y_lo, y_hi, static_cast<int>(plot.height / 45.0), false, true, "series[].points[].y");
  std::size_t name_chars = 0;
  for (const ChartSeries& series : chart.series) name_chars = std::max(name_chars, svg::text_length(series.name));
  plot.left = (chart.y_label.empty() ? 12.0 : 34.0) + svg::kCharWidth * static_cast<double>(plot.y.label_chars());
  const double legend_w =
      chart.series.empty() ? 16.0 : std::min(width / 2.0, 56.0 + svg::kCharWidth * static_cast<double>(name_chars));
  plot.width = std::max(40.0, width - plot.left - legend_w);
  plot.x = svg::nice_scale(x_lo, x_hi, static_cast<int>(plot.width / 55.0), integer_x, true, "series[].points[].x");
  using svg::escape, svg::general, svg::px;

  std::ostringstream out;
  out << svg::open_document(width, height) << "<defs>\n";
  for (std::size_t m = 0; m < kMarkers.size(); ++m) {
    std::string shape = kMarkers[m];
    shape.insert(shape.find(' '), " id=\"marker-" + std::to_string(m) + "\"");
    out << shape << '\n';
  }
  out << "</defs>\n" << svg::kBackground;
  if (!chart.title.empty())
    out << "<text class=\"title\" x=\"" << px(plot.left + plot.width / 2)
        << "\" y=\"24\" text-anchor=\"middle\" font-size=\"15\" font-weight=\"bold\">" << escape(chart.title) << "</text>\n";
  out << svg::axes(plot, chart.x_label, chart.y_label);

  for (std::size_t s = 0; s < chart.series.size(); ++s) {
    const ChartSeries& series = chart.series[s];
    const std::string colour = svg::kPalette[s % svg::kPalette.size()];
    const std::string marker = "#marker-" + std::to_string(s % kMarkers.size());
    const std::string dash = series.dashed ? " stroke-dasharray=\"7 4\"" : "";
    const std::string name = escape(series.name);
    out << "<g class=\"series\" fill=\"" << colour << "\" stroke=\"" << colour << "\">\n";
    if (!series.points.empty()) {
      std::string points, bars;
      for (const ChartPoint& p : series.points) {
        const std::string x = px(plot.map_x(p.x));
        points += (points.empty() ? "" : " ") + x + "," + px(plot.map_y(p.y));
        if (p.error > 0.0) {
          const std::string lo = px(plot.map_y(p.y - p.error)), hi = px(plot.map_y(p.y + p.error));
          bars += "M" + x + " " + lo + "V" + hi + "M" + px(plot.map_x(p.x) - 4) + " " + lo + "h8M" +
                  px(plot.map_x(p.x) - 4) + " " + hi + "h8";
        }
      }
      if (!bars.empty()) out << "<path class=\"error-bars\" d=\"" << bars << "\" fill=\"none\" stroke-width=\"1.2\"/>\n";
      out << "<polyline points=\"" << points << "\" fill=\"none\" stroke-width=\"2\"" << dash << "><title>" << name
          << "</title></polyline>\n";
      if (!series.dashed) {
        // The white outline keeps a marker readable where it sits on its own error bar.
        for (const ChartPoint& p : series.points) {
          out << "<use class=\"marker\" href=\"" << marker << "\" x=\"" << px(plot.map_x(p.x)) << "\" y=\""
              << px(plot.map_y(p.y)) << "\" stroke=\"white\" stroke-width=\"1\"><title>" << name << ": " << general(p.x)
              << ", " << general(p.y) << (p.error > 0.0 ? " \u00B1 " + general(p.error) : "") << "</title></use>\n";
        }
      }
    }
    // Legend entry: a line sample (with marker unless dashed) and the name.
    const double ly = plot.top + 10.0 + 20.0 * static_cast<double>(s), lx = plot.right() + 14.0;
    out << "<path class=\"legend-line\" d=\"M" << px(lx) << " " << px(ly) << "h28\" stroke-width=\"2\"" << dash << "/>\n";
    if (!series.dashed)
      out << "<use href=\"" << marker << "\" x=\"" << px(lx + 14) << "\" y=\"" << px(ly)
          << "\" stroke=\"white\" stroke-width=\"1\"/>\n";
    out << svg::legend_text(lx + 36, ly, series.name) << "</g>\n";
  }
  out << "</svg>\n";
  return out.str();
}

}  // namespace mrtt
