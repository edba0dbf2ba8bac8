#pragma once
/// Building blocks of the library's SVG figures (svg_chart.cpp, simulation_figures.cpp): text and
/// number formatting, nice axes, and a plot frame that maps data to pixels. Private to src/io.

#include <array>
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace mrtt::svg {

/// Okabe-Ito: distinguishable with the common colour-vision deficiencies; yellow last, it is
/// faint on white.
inline constexpr std::array<const char*, 8> kPalette = {"#0072B2", "#D55E00", "#009E73", "#CC79A7",
                                                        "#E69F00", "#56B4E9", "#000000", "#F0E442"};
inline constexpr double kCharWidth = 7.0;  ///< generous average glyph width of 12px sans-serif

/// Locale-independent fixed-point text; `trim` drops trailing zeros for compact coordinates.
std::string fixed(double value, int decimals, bool trim);
/// Pixel coordinates: two decimals at most.
std::string px(double value);
/// Data values in messages and tooltips: six significant digits, like printf("%g").
std::string general(double value);
std::string escape(std::string_view text);
/// Characters, not bytes, so UTF-8 text gets a box of the right width.
std::size_t text_length(std::string_view text);

/// The XML declaration and the opening <svg> (namespace, size, viewBox, font); close with "</svg>\n".
std::string open_document(double width, double height);
/// A white page, so viewers with dark backgrounds show the figure as printed.
inline constexpr std::string_view kBackground = "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";

struct Tick {
  double value = 0.0;
  std::string label{};
};

/// One axis: the data values at its two ends and its labelled ticks.
struct Scale {
  double lo = 0.0, hi = 1.0;
  bool logarithmic = false;  ///< positions are linear in log10(value); lo > 0
  std::vector<Tick> ticks{};
  /// Where `value` lies between the ends: 0 at lo, 1 at hi.
  double fraction(double value) const;
  /// The longest tick label, in characters.
  std::size_t label_chars() const;
};

/// The smallest 1-2-5 step whose tick-aligned cover of [lo, hi] (lo < hi) has at most
/// `max_intervals` intervals; at least 1 when `integer`.
double nice_step(double lo, double hi, int max_intervals, bool integer);

/// Linear axis with ticks at the integer multiples of `step`, so they never accumulate rounding
/// error. `cover`: the ends are the ticks just outside [lo, hi] (charts); otherwise the ends are lo
/// and hi and the ticks those inside (maps, whose extent is fixed by the aspect ratio).
Scale linear_scale(double lo, double hi, double step, bool cover);

/// linear_scale with nice_step, after widening an empty range around its value. `context` names
/// the values drawn (`series[].points[].y`): the InvalidInput thrown when the range overflows
/// is located there.
Scale nice_scale(double lo, double hi, int max_intervals, bool integer, bool cover, std::string_view context);

/// Logarithmic axis from the power of ten at or below lo to the one at or above hi (0 < lo ≤ hi),
/// ticks every 1, 2, 5, ... decades so that at most `max_intervals` are needed.
Scale log_scale(double lo, double hi, int max_intervals);

/// A rectangle of the page that shows data. Data ends `inset` pixels inside the frame so markers
/// stay off the axis lines.
struct Plot {
  double left = 0.0, top = 0.0, width = 1.0, height = 1.0;
  double inset = 0.0;
  Scale x{}, y{};
  double right() const { return left + width; }
  double bottom() const { return top + height; }
  double map_x(double value) const;
  double map_y(double value) const;  ///< upwards: larger values higher on the page
};

/// Grid, tick marks, tick labels (text classes "tick-x", "tick-y"), the frame (rect class
/// "plot-area") and the axis labels ("x-label" 42 px below the frame, "y-label" rotated left of the
/// tick labels; none when empty). `x_tick_labels` false: marks only, for panels sharing the x axis
/// of the one below.
std::string axes(const Plot& plot, std::string_view x_label, std::string_view y_label, bool x_tick_labels = true);

/// A legend's text, vertically centred on y (text class "legend").
std::string legend_text(double x, double y, std::string_view label);

}  // namespace mrtt::svg
