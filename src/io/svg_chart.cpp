#include "mrtt/io/svg_chart.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace mrtt {
namespace {

// Okabe-Ito: distinguishable with the common colour-vision deficiencies; yellow last, it is
// faint on white.
constexpr std::array<const char*, 8> kColours = {"#0072B2", "#D55E00", "#009E73", "#CC79A7",
                                                 "#E69F00", "#56B4E9", "#000000", "#F0E442"};
// Filled shapes centred on the origin, so a <use x y> places them and inherits the fill.
constexpr std::array<const char*, 6> kMarkers = {
    "<circle r=\"4.5\"/>",
    "<rect x=\"-4\" y=\"-4\" width=\"8\" height=\"8\"/>",
    "<path d=\"M0 -5.5L5 3.5H-5Z\"/>",
    "<path d=\"M0 -5.5L5 0L0 5.5L-5 0Z\"/>",
    "<path d=\"M0 5.5L5 -3.5H-5Z\"/>",
    "<path d=\"M-1.6 -5H1.6V-1.6H5V1.6H1.6V5H-1.6V1.6H-5V-1.6H-1.6Z\"/>"};
constexpr double kCharWidth = 7.0;  // generous average glyph width of 12px sans-serif
constexpr double kInset = 10.0;     // keeps markers off the axis lines

/// Locale-independent fixed-point text; `trim` drops trailing zeros for compact coordinates.
std::string fixed(double value, int decimals, bool trim) {
  std::array<char, 512> buffer{};
  const auto result = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value,
                                    std::chars_format::fixed, decimals);
  std::string text(buffer.data(), result.ptr);
  if (trim && text.find('.') != std::string::npos) {
    text.erase(text.find_last_not_of('0') + 1);
    if (text.back() == '.') text.pop_back();
  }
  if (text[0] == '-' && text.find_first_not_of("-0.") == std::string::npos) text.erase(0, 1);  // no "-0"
  return text;
}

std::string px(double value) { return fixed(value, 2, true); }

/// Data values in messages and tooltips: six significant digits, like printf("%g").
std::string general(double value) {
  std::array<char, 64> buffer{};
  const auto result = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value,
                                    std::chars_format::general, 6);
  return std::string(buffer.data(), result.ptr);
}

std::string escape(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    switch (c) {
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '&': out += "&amp;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      default: out += c;
    }
  }
  return out;
}

/// Characters, not bytes, so UTF-8 names get a legend of the right width.
std::size_t text_length(const std::string& text) {
  return static_cast<std::size_t>(std::count_if(text.begin(), text.end(), [](char c) {
    return (static_cast<unsigned char>(c) & 0xC0U) != 0x80U;
  }));
}

struct Axis {
  double step = 1.0;
  long long first = 0, last = 1;  ///< ticks are k * step for k in [first, last]
  int decimals = 0;
  double lo() const { return static_cast<double>(first) * step; }
  double hi() const { return static_cast<double>(last) * step; }
  double tick(long long k) const { return static_cast<double>(k) * step; }
};

/// The smallest 1-2-5 step whose tick-aligned cover of [lo, hi] has at most `max_intervals`
/// intervals. Ticks are integer multiples of the step so they never accumulate rounding error.
Axis nice_axis(double lo, double hi, int max_intervals, bool integer) {
  if (hi - lo <= 0.0) {  // a single value still gets a readable span around it
    const double pad = lo != 0.0 ? std::abs(lo) * 0.1 : 1.0;
    lo -= pad;
    hi += pad;
  }
  if (!std::isfinite(hi - lo)) throw std::invalid_argument("render_svg: data range too large to draw");
  max_intervals = std::max(max_intervals, 1);
  double base = std::pow(10.0, std::floor(std::log10((hi - lo) / max_intervals)));
  for (;; base *= 10.0) {
    for (const double multiple : {1.0, 2.0, 5.0}) {
      const double step = multiple * base;
      if (integer && step < 1.0) continue;
      // The tolerance absorbs quotients such as 0.6 / 0.2 = 2.9999999999999996.
      const auto first = static_cast<long long>(std::floor(lo / step + 1e-9));
      const auto last = static_cast<long long>(std::ceil(hi / step - 1e-9));
      if (last - first <= max_intervals) {
        const int decimals = std::max(0, -static_cast<int>(std::floor(std::log10(step) + 1e-9)));
        return {step, first, std::max(last, first + 1), decimals};
      }
    }
  }
}

void validate(const LineChart& chart) {
  for (std::size_t s = 0; s < chart.series.size(); ++s) {
    const ChartSeries& series = chart.series[s];
    for (std::size_t i = 0; i < series.points.size(); ++i) {
      const ChartPoint& p = series.points[i];
      const auto fail = [&](const std::string& what) {
        throw std::invalid_argument("render_svg: series " + std::to_string(s) + " (\"" + series.name +
                                    "\"), point " + std::to_string(i) + ": " + what);
      };
      if (!std::isfinite(p.x)) fail("x is not finite (" + general(p.x) + ")");
      if (!std::isfinite(p.y)) fail("y is not finite (" + general(p.y) + ")");
      if (!std::isfinite(p.error)) fail("error is not finite (" + general(p.error) + ")");
      if (p.error < 0.0) fail("error is negative (" + general(p.error) + ")");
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
  const double plot_h = height - top - bottom;
  const Axis y_axis = nice_axis(y_lo, y_hi, static_cast<int>(plot_h / 45.0), false);
  std::size_t y_label_chars = 0;
  for (long long k = y_axis.first; k <= y_axis.last; ++k)
    y_label_chars = std::max(y_label_chars, fixed(y_axis.tick(k), y_axis.decimals, false).size());
  std::size_t name_chars = 0;
  for (const ChartSeries& series : chart.series) name_chars = std::max(name_chars, text_length(series.name));
  const double left = (chart.y_label.empty() ? 12.0 : 34.0) + kCharWidth * static_cast<double>(y_label_chars);
  const double legend_w =
      chart.series.empty() ? 16.0 : std::min(width / 2.0, 56.0 + kCharWidth * static_cast<double>(name_chars));
  const double plot_w = std::max(40.0, width - left - legend_w);
  const Axis x_axis = nice_axis(x_lo, x_hi, static_cast<int>(plot_w / 55.0), integer_x);
  const double x0 = left, x1 = left + plot_w, y0 = top, y1 = top + plot_h;

  const auto map_x = [&](double x) {
    return x0 + kInset + (x - x_axis.lo()) / (x_axis.hi() - x_axis.lo()) * (plot_w - 2.0 * kInset);
  };
  const auto map_y = [&](double y) {
    return y1 - kInset - (y - y_axis.lo()) / (y_axis.hi() - y_axis.lo()) * (plot_h - 2.0 * kInset);
  };

  std::ostringstream svg;
  svg << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << px(width) << "\" height=\"" << px(height)
      << "\" viewBox=\"0 0 " << px(width) << ' ' << px(height)
      << "\" font-family=\"DejaVu Sans, Arial, Helvetica, sans-serif\" font-size=\"12\">\n<defs>\n";
  for (std::size_t m = 0; m < kMarkers.size(); ++m) {
    std::string shape = kMarkers[m];
    shape.insert(shape.find(' '), " id=\"marker-" + std::to_string(m) + "\"");
    svg << shape << '\n';
  }
  svg << "</defs>\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  if (!chart.title.empty())
    svg << "<text class=\"title\" x=\"" << px(x0 + plot_w / 2)
        << "\" y=\"24\" text-anchor=\"middle\" font-size=\"15\" font-weight=\"bold\">" << escape(chart.title) << "</text>\n";

  // Grid, tick marks and tick labels; the labels carry classes so tools (and tests) can read them.
  std::string grid, ticks, labels;
  for (long long k = x_axis.first; k <= x_axis.last; ++k) {
    const std::string x = px(map_x(x_axis.tick(k)));
    grid += std::string("M") + x + " " + px(y0) + "V" + px(y1);
    ticks += std::string("M") + x + " " + px(y1) + "v5";
    labels += "<text class=\"tick-x\" x=\"" + x + "\" y=\"" + px(y1 + 19) + "\" text-anchor=\"middle\">" +
              fixed(x_axis.tick(k), x_axis.decimals, false) + "</text>\n";
  }
  for (long long k = y_axis.first; k <= y_axis.last; ++k) {
    const std::string y = px(map_y(y_axis.tick(k)));
    grid += std::string("M") + px(x0) + " " + y + "H" + px(x1);
    ticks += std::string("M") + px(x0) + " " + y + "h-5";
    labels += "<text class=\"tick-y\" x=\"" + px(x0 - 8) + "\" y=\"" + y + "\" dy=\"0.35em\" text-anchor=\"end\">" +
              fixed(y_axis.tick(k), y_axis.decimals, false) + "</text>\n";
  }
  svg << "<path class=\"grid\" d=\"" << grid << "\" stroke=\"#e6e6e6\" fill=\"none\"/>\n"
      << "<path class=\"ticks\" d=\"" << ticks << "\" stroke=\"#333\" fill=\"none\"/>\n"
      << labels << "<rect class=\"plot-area\" x=\"" << px(x0) << "\" y=\"" << px(y0) << "\" width=\"" << px(plot_w)
      << "\" height=\"" << px(plot_h) << "\" fill=\"none\" stroke=\"#333\"/>\n";
  if (!chart.x_label.empty())
    svg << "<text class=\"x-label\" x=\"" << px(x0 + plot_w / 2) << "\" y=\"" << px(height - 12)
        << "\" text-anchor=\"middle\">" << escape(chart.x_label) << "</text>\n";
  if (!chart.y_label.empty())
    svg << "<text class=\"y-label\" transform=\"translate(16 " << px(y0 + plot_h / 2)
        << ") rotate(-90)\" text-anchor=\"middle\">" << escape(chart.y_label) << "</text>\n";

  for (std::size_t s = 0; s < chart.series.size(); ++s) {
    const ChartSeries& series = chart.series[s];
    const std::string colour = kColours[s % kColours.size()];
    const std::string marker = "#marker-" + std::to_string(s % kMarkers.size());
    const std::string dash = series.dashed ? " stroke-dasharray=\"7 4\"" : "";
    const std::string name = escape(series.name);
    svg << "<g class=\"series\" fill=\"" << colour << "\" stroke=\"" << colour << "\">\n";
    if (!series.points.empty()) {
      std::string points, bars;
      for (const ChartPoint& p : series.points) {
        const std::string x = px(map_x(p.x));
        points += (points.empty() ? "" : " ") + x + "," + px(map_y(p.y));
        if (p.error > 0.0) {
          const std::string lo = px(map_y(p.y - p.error)), hi = px(map_y(p.y + p.error));
          bars += "M" + x + " " + lo + "V" + hi + "M" + px(map_x(p.x) - 4) + " " + lo + "h8M" +
                  px(map_x(p.x) - 4) + " " + hi + "h8";
        }
      }
      if (!bars.empty()) svg << "<path class=\"error-bars\" d=\"" << bars << "\" fill=\"none\" stroke-width=\"1.2\"/>\n";
      svg << "<polyline points=\"" << points << "\" fill=\"none\" stroke-width=\"2\"" << dash << "><title>" << name
          << "</title></polyline>\n";
      if (!series.dashed) {
        // The white outline keeps a marker readable where it sits on its own error bar.
        for (const ChartPoint& p : series.points) {
          svg << "<use class=\"marker\" href=\"" << marker << "\" x=\"" << px(map_x(p.x)) << "\" y=\""
              << px(map_y(p.y)) << "\" stroke=\"white\" stroke-width=\"1\"><title>" << name << ": " << general(p.x)
              << ", " << general(p.y) << (p.error > 0.0 ? " \u00B1 " + general(p.error) : "") << "</title></use>\n";
        }
      }
    }
    // Legend entry: a line sample (with marker unless dashed) and the name.
    const double ly = y0 + 10.0 + 20.0 * static_cast<double>(s), lx = x1 + 14.0;
    svg << "<path class=\"legend-line\" d=\"M" << px(lx) << " " << px(ly) << "h28\" stroke-width=\"2\"" << dash << "/>\n";
    if (!series.dashed)
      svg << "<use href=\"" << marker << "\" x=\"" << px(lx + 14) << "\" y=\"" << px(ly)
          << "\" stroke=\"white\" stroke-width=\"1\"/>\n";
    svg << "<text class=\"legend\" x=\"" << px(lx + 36) << "\" y=\"" << px(ly) << "\" dy=\"0.35em\" stroke=\"none\" fill=\"#222\">"
        << name << "</text>\n</g>\n";
  }
  svg << "</svg>\n";
  return svg.str();
}

}  // namespace mrtt
