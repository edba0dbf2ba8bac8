#include "report/svg_writer.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>

#include "mrtt/error.hpp"

namespace mrtt::svg {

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

std::string general(double value) {
  std::array<char, 64> buffer{};
  const auto result = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value,
                                    std::chars_format::general, 6);
  return std::string(buffer.data(), result.ptr);
}

std::string escape(std::string_view text) {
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

std::size_t text_length(std::string_view text) {
  return static_cast<std::size_t>(std::count_if(text.begin(), text.end(), [](char c) {
    return (static_cast<unsigned char>(c) & 0xC0U) != 0x80U;
  }));
}

std::string open_document(double width, double height) {
  return std::string("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n") +
         "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + px(width) + "\" height=\"" + px(height) +
         "\" viewBox=\"0 0 " + px(width) + " " + px(height) +
         "\" font-family=\"DejaVu Sans, Arial, Helvetica, sans-serif\" font-size=\"12\">\n";
}

double Scale::fraction(double value) const {
  if (logarithmic) return (std::log10(value) - std::log10(lo)) / (std::log10(hi) - std::log10(lo));
  return (value - lo) / (hi - lo);
}

std::size_t Scale::label_chars() const {
  std::size_t chars = 0;
  for (const Tick& tick : ticks) chars = std::max(chars, text_length(tick.label));
  return chars;
}

double nice_step(double lo, double hi, int max_intervals, bool integer) {
  max_intervals = std::max(max_intervals, 1);
  double base = std::pow(10.0, std::floor(std::log10((hi - lo) / max_intervals)));
  for (;; base *= 10.0) {
    for (const double multiple : {1.0, 2.0, 5.0}) {
      const double step = multiple * base;
      if (integer && step < 1.0) continue;
      // The tolerance absorbs quotients such as 0.6 / 0.2 = 2.9999999999999996.
      const auto first = static_cast<long long>(std::floor(lo / step + 1e-9));
      const auto last = static_cast<long long>(std::ceil(hi / step - 1e-9));
      if (last - first <= max_intervals) return step;
    }
  }
}

Scale linear_scale(double lo, double hi, double step, bool cover) {
  const auto outside_first = static_cast<long long>(std::floor(lo / step + 1e-9));
  const auto outside_last = std::max(outside_first + 1, static_cast<long long>(std::ceil(hi / step - 1e-9)));
  const auto first = cover ? outside_first : static_cast<long long>(std::ceil(lo / step - 1e-9));
  const auto last = cover ? outside_last : static_cast<long long>(std::floor(hi / step + 1e-9));
  const int decimals = std::max(0, -static_cast<int>(std::floor(std::log10(step) + 1e-9)));
  Scale scale;
  scale.lo = cover ? static_cast<double>(outside_first) * step : lo;
  scale.hi = cover ? static_cast<double>(outside_last) * step : hi;
  for (long long k = first; k <= last; ++k) {
    const double value = static_cast<double>(k) * step;
    scale.ticks.push_back({value, fixed(value, decimals, false)});
  }
  return scale;
}

Scale nice_scale(double lo, double hi, int max_intervals, bool integer, bool cover, std::string_view context) {
  if (hi - lo <= 0.0) {  // a single value still gets a readable span around it
    const double pad = lo != 0.0 ? std::abs(lo) * 0.1 : 1.0;
    lo -= pad;
    hi += pad;
  }
  if (!std::isfinite(hi - lo)) throw InvalidInput(std::string(context), "data range too large to draw");
  return linear_scale(lo, hi, nice_step(lo, hi, max_intervals, integer), cover);
}

Scale log_scale(double lo, double hi, int max_intervals) {
  const auto first = static_cast<long long>(std::floor(std::log10(lo) + 1e-9));
  const auto last = std::max(first + 1, static_cast<long long>(std::ceil(std::log10(hi) - 1e-9)));
  // Label every 1, 2, 5, 10, ... decades: the first that needs at most max_intervals intervals.
  long long decades = 1;
  for (long long base = 1; decades == 1 && (last - first) > std::max(max_intervals, 1); base *= 10) {
    for (const long long multiple : {2LL, 5LL, 10LL}) {
      if ((last - first + multiple * base - 1) / (multiple * base) <= std::max(max_intervals, 1)) {
        decades = multiple * base;
        break;
      }
    }
  }
  Scale scale{.lo = std::pow(10.0, static_cast<double>(first)), .hi = std::pow(10.0, static_cast<double>(last)),
              .logarithmic = true};
  for (long long k = first; k <= last; ++k) {
    if (k % decades != 0) continue;
    // Plain decimals where they stay short; exponents beyond.
    const std::string label =
        k >= -4 && k <= 5 ? fixed(std::pow(10.0, static_cast<double>(k)), static_cast<int>(std::max(0LL, -k)), false)
                          : std::string("1e") + std::to_string(k);
    scale.ticks.push_back({std::pow(10.0, static_cast<double>(k)), label});
  }
  return scale;
}

double Plot::map_x(double value) const { return left + inset + x.fraction(value) * (width - 2.0 * inset); }

double Plot::map_y(double value) const { return bottom() - inset - y.fraction(value) * (height - 2.0 * inset); }

std::string axes(const Plot& plot, std::string_view x_label, std::string_view y_label, bool x_tick_labels) {
  const double x0 = plot.left, x1 = plot.right(), y0 = plot.top, y1 = plot.bottom();
  std::string grid, ticks, labels;
  for (const Tick& tick : plot.x.ticks) {
    const std::string x = px(plot.map_x(tick.value));
    grid += std::string("M") + x + " " + px(y0) + "V" + px(y1);
    ticks += std::string("M") + x + " " + px(y1) + "v5";
    if (x_tick_labels)
      labels += "<text class=\"tick-x\" x=\"" + x + "\" y=\"" + px(y1 + 19) + "\" text-anchor=\"middle\">" +
                escape(tick.label) + "</text>\n";
  }
  for (const Tick& tick : plot.y.ticks) {
    const std::string y = px(plot.map_y(tick.value));
    grid += std::string("M") + px(x0) + " " + y + "H" + px(x1);
    ticks += std::string("M") + px(x0) + " " + y + "h-5";
    labels += "<text class=\"tick-y\" x=\"" + px(x0 - 8) + "\" y=\"" + y + "\" dy=\"0.35em\" text-anchor=\"end\">" +
              escape(tick.label) + "</text>\n";
  }
  std::string out = "<path class=\"grid\" d=\"" + grid + "\" stroke=\"#e6e6e6\" fill=\"none\"/>\n";
  out += "<path class=\"ticks\" d=\"" + ticks + "\" stroke=\"#333\" fill=\"none\"/>\n";
  out += labels;
  out += "<rect class=\"plot-area\" x=\"" + px(x0) + "\" y=\"" + px(y0) + "\" width=\"" + px(plot.width) +
         "\" height=\"" + px(plot.height) + "\" fill=\"none\" stroke=\"#333\"/>\n";
  if (!x_label.empty())
    out += "<text class=\"x-label\" x=\"" + px(x0 + plot.width / 2) + "\" y=\"" + px(y1 + 42) +
           "\" text-anchor=\"middle\">" + escape(x_label) + "</text>\n";
  if (!y_label.empty()) {
    // Clear of the widest tick label, which is right-aligned 8 px left of the frame.
    const double x = x0 - 18.0 - kCharWidth * static_cast<double>(plot.y.label_chars());
    out += "<text class=\"y-label\" transform=\"translate(" + px(x) + " " + px(y0 + plot.height / 2) +
           ") rotate(-90)\" text-anchor=\"middle\">" + escape(y_label) + "</text>\n";
  }
  return out;
}

std::string legend_text(double x, double y, std::string_view label) {
  return "<text class=\"legend\" x=\"" + px(x) + "\" y=\"" + px(y) + "\" dy=\"0.35em\" stroke=\"none\" fill=\"#222\">" +
         escape(label) + "</text>\n";
}

}  // namespace mrtt::svg
