#include "mrtt/report/svg_chart.hpp"

#include "test_support.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <locale>
#include <map>
#include <string>
#include <vector>

namespace mrtt {
namespace {

/// A paper-style figure: three algorithms with ±std bars and a dashed bound, x = 1..8.
LineChart sample_chart() {
  LineChart chart{.title = "Tracking quality vs number of targets", .x_label = "targets", .y_label = "quality"};
  const char* names[] = {"greedy", "optimal", "random"};
  for (int s = 0; s < 3; ++s) {
    ChartSeries series{.name = names[s]};
    for (int x = 1; x <= 8; ++x)
      series.points.push_back({static_cast<double>(x), (3.0 - 0.6 * s) * x, 0.3 * x + 0.1 * s});
    chart.series.push_back(series);
  }
  ChartSeries bound{.name = "optimal / 3", .dashed = true};
  for (int x = 1; x <= 8; ++x) bound.points.push_back({static_cast<double>(x), 2.4 * x / 3.0, 0.0});
  chart.series.push_back(bound);
  return chart;
}

/// Tag balance, quoted attributes and entity-only '&': enough to catch what a string-built SVG
/// gets wrong. Returns "" when well-formed, else what is wrong.
std::string xml_problem(const std::string& xml) {
  std::vector<std::string> open;
  std::size_t roots = 0;
  for (std::size_t i = 0; i < xml.size();) {
    if (xml[i] == '&') {
      const std::size_t semicolon = xml.find(';', i);
      const std::string entity = xml.substr(i, semicolon == std::string::npos ? 1 : semicolon - i + 1);
      if (entity != "&lt;" && entity != "&gt;" && entity != "&amp;" && entity != "&quot;" && entity != "&apos;")
        return "bad entity at " + std::to_string(i);
      i += entity.size();
      continue;
    }
    if (xml[i] == '>') return "stray '>' at " + std::to_string(i);  // legal XML, but never emitted unescaped
    if (xml[i] != '<') {
      if (open.empty() && !std::isspace(static_cast<unsigned char>(xml[i]))) return "text outside root";
      ++i;
      continue;
    }
    if (xml.compare(i, 2, "<?") == 0) {
      const std::size_t end = xml.find("?>", i);
      if (end == std::string::npos || i != 0) return "bad processing instruction";
      i = end + 2;
      continue;
    }
    // A tag: scan to its '>' outside quotes.
    std::size_t j = i + 1;
    char quote = 0;
    for (; j < xml.size() && (quote || xml[j] != '>'); ++j) {
      if (quote && xml[j] == '<') return "'<' in attribute at " + std::to_string(j);
      if (xml[j] == '"' || xml[j] == '\'') quote = quote == xml[j] ? 0 : (quote ? quote : xml[j]);
    }
    if (j == xml.size()) return "unterminated tag at " + std::to_string(i);
    const std::string tag = xml.substr(i + 1, j - i - 1);
    i = j + 1;
    const bool closing = tag.starts_with('/'), empty = tag.ends_with('/');
    const std::string name = tag.substr(closing, tag.find_first_of(" \t\n/", closing) - closing);
    if (name.empty()) return "tag without name";
    if (closing) {
      if (open.empty() || open.back() != name) return "unbalanced </" + name + ">";
      open.pop_back();
    } else {
      if (open.empty() && ++roots > 1) return "more than one root";
      if (!empty) open.push_back(name);
    }
  }
  return open.empty() && roots == 1 ? "" : "unclosed <" + (open.empty() ? std::string("?") : open.back()) + ">";
}

/// Attributes of every `<name ...>` element.
std::vector<test::SvgAttributes> elements(const std::string& xml, const std::string& name) {
  return test::svg_tags(xml, "<" + name + " ");
}

/// The text of every `<text class="cls" ...>...</text>`.
std::vector<std::string> texts(const std::string& xml, const std::string& cls) {
  std::vector<std::string> found;
  for (const auto& [attributes, text] : test::svg_texts(xml, cls)) found.push_back(text);
  return found;
}

using test::count;

std::vector<double> numbers(const std::vector<std::string>& labels) {
  std::vector<double> values;
  for (const std::string& label : labels) values.push_back(std::stod(label));
  return values;
}

/// Consecutive ticks differ by one step of 1, 2 or 5 times a power of ten, and are multiples of it.
void expect_nice(const std::vector<double>& ticks) {
  ASSERT_GE(ticks.size(), 2U);
  const double step = ticks[1] - ticks[0];
  ASSERT_GT(step, 0.0);
  const double mantissa = step / std::pow(10.0, std::floor(std::log10(step) + 1e-9));
  EXPECT_TRUE(std::abs(mantissa - 1) < 1e-6 || std::abs(mantissa - 2) < 1e-6 || std::abs(mantissa - 5) < 1e-6)
      << "step " << step;
  for (std::size_t i = 0; i < ticks.size(); ++i) {
    EXPECT_NEAR(ticks[i] - ticks[0], step * static_cast<double>(i), step * 1e-6);
    EXPECT_NEAR(ticks[i] / step, std::round(ticks[i] / step), 1e-6);
  }
}

TEST(SvgChart, CheckerRejectsMalformedXml) {
  EXPECT_EQ(xml_problem("<svg><g/><text>a &amp; b</text></svg>"), "");
  EXPECT_NE(xml_problem("<svg><g></svg>"), "");
  EXPECT_NE(xml_problem("<svg><text>a & b</text></svg>"), "");
  EXPECT_NE(xml_problem("<svg><text x=\"<\"/></svg>"), "");
  EXPECT_NE(xml_problem("<svg/><svg/>"), "");
}

TEST(SvgChart, OutputIsWellFormedXml) {
  LineChart chart = sample_chart();
  chart.title = "A <b> & \"c\" 'd' \xC2\xB1";
  const std::string svg = render_svg(chart);
  EXPECT_TRUE(svg.starts_with("<?xml"));
  EXPECT_EQ(xml_problem(svg), "");
  // and a real parser
  const auto path = std::filesystem::temp_directory_path() / ("mrtt-chart-" + std::to_string(::getpid()) + ".svg");
  std::ofstream(path) << svg;
  EXPECT_EQ(std::system((std::string(MRTT_XMLLINT) + " --noout " + path.string()).c_str()), 0);
  std::filesystem::remove(path);
}

TEST(SvgChart, OneLinePerSeriesAndLegendNames) {
  const LineChart chart = sample_chart();
  const std::string svg = render_svg(chart);
  EXPECT_EQ(count(svg, "<polyline "), chart.series.size());
  EXPECT_EQ(texts(svg, "legend"), (std::vector<std::string>{"greedy", "optimal", "random", "optimal / 3"}));
  EXPECT_EQ(count(svg, "stroke-dasharray"), 2U);  // the bound's line and its legend sample
  // Markers for the three solid series only, each with a tooltip.
  EXPECT_EQ(elements(svg, "use").size() - 3, 24U);  // minus the legend samples
  EXPECT_NE(svg.find("<title>greedy: 2, 6 \xC2\xB1 0.6</title>"), std::string::npos);
  // Distinct colours.
  std::vector<std::string> colours;
  for (const auto& group : elements(svg, "g")) colours.push_back(group.at("fill"));
  std::sort(colours.begin(), colours.end());
  EXPECT_EQ(std::unique(colours.begin(), colours.end()), colours.end());
}

TEST(SvgChart, EscapesText) {
  LineChart chart = sample_chart();
  chart.series[0].name = "a<b & \"c\">";
  chart.x_label = "x < 1";
  const std::string svg = render_svg(chart);
  EXPECT_EQ(svg.find("a<b"), std::string::npos);
  EXPECT_EQ(svg.find("x < 1"), std::string::npos);
  EXPECT_NE(svg.find(">a&lt;b &amp; &quot;c&quot;&gt;</text>"), std::string::npos);
  EXPECT_NE(svg.find("<title>a&lt;b &amp; &quot;c&quot;&gt;: 1, 3"), std::string::npos);
  EXPECT_EQ(xml_problem(svg), "");
}

/// A locale that writes 1234.5 as "1.234,5", as German users' processes do.
struct CommaDecimals : std::numpunct<char> {
  char do_decimal_point() const override { return ','; }
  char do_thousands_sep() const override { return '.'; }
  std::string do_grouping() const override { return "\3"; }
};

// Streams take the global locale: a number written through one would change with the user's.
TEST(SvgChart, OutputDoesNotDependOnTheGlobalLocale) {
  const std::string classic = render_svg(sample_chart());
  const std::locale saved = std::locale::global(std::locale(std::locale::classic(), new CommaDecimals));
  const std::string commas = render_svg(sample_chart());
  std::locale::global(saved);
  EXPECT_EQ(commas, classic);
}

TEST(SvgChart, MarkersInsidePlotAreaAndMonotoneInX) {
  const std::string svg = render_svg(sample_chart());
  const auto area = elements(svg, "rect");
  ASSERT_EQ(area.size(), 3U);  // the square marker's definition, the background, the plot area
  const auto& box = area[2];
  ASSERT_EQ(box.at("class"), "plot-area");
  const double left = std::stod(box.at("x")), top = std::stod(box.at("y"));
  const double right = left + std::stod(box.at("width")), bottom = top + std::stod(box.at("height"));
  std::vector<std::map<std::string, std::string>> markers;
  for (const auto& use : elements(svg, "use"))
    if (use.contains("class")) markers.push_back(use);
  ASSERT_EQ(markers.size(), 24U);
  for (std::size_t s = 0; s < 3; ++s) {
    double previous_x = left, previous_y = bottom;
    for (std::size_t i = 0; i < 8; ++i) {
      const double x = std::stod(markers[8 * s + i].at("x")), y = std::stod(markers[8 * s + i].at("y"));
      EXPECT_GT(x, left);
      EXPECT_LT(x, right);
      EXPECT_GT(y, top);
      EXPECT_LT(y, bottom);
      EXPECT_GT(x, previous_x) << "series " << s << " point " << i;
      EXPECT_LT(y, previous_y) << "y grows upwards, and every sample series increases";
      previous_x = x;
      previous_y = y;
    }
  }
  // Tick labels stay clear of the plot box and the legend sits right of it.
  for (const auto& label : elements(svg, "text")) {
    const std::string& cls = label.at("class");
    if (cls == "tick-y") {
      EXPECT_LT(std::stod(label.at("x")), left);
    } else if (cls == "tick-x") {
      EXPECT_GT(std::stod(label.at("y")), bottom);
    } else if (cls == "legend") {
      EXPECT_GT(std::stod(label.at("x")), right);
    }
  }
}

TEST(SvgChart, TicksAreNiceNumbers) {
  const std::string svg = render_svg(sample_chart());
  const auto x_ticks = numbers(texts(svg, "tick-x"));
  expect_nice(x_ticks);
  EXPECT_EQ(x_ticks, (std::vector<double>{1, 2, 3, 4, 5, 6, 7, 8}));  // integer x: integer ticks
  expect_nice(numbers(texts(svg, "tick-y")));

  LineChart fractional;
  fractional.series.push_back({.name = "f", .points = {{0.013, -0.7, 0.0}, {0.0345, 0.21, 0.0}}});
  const std::string small = render_svg(fractional);
  const auto small_x = numbers(texts(small, "tick-x")), small_y = numbers(texts(small, "tick-y"));
  expect_nice(small_x);
  expect_nice(small_y);
  EXPECT_LE(small_x.front(), 0.013);
  EXPECT_GE(small_x.back(), 0.0345);
  EXPECT_LT(small_x[1] - small_x[0], 1.0);
  for (const std::string& label : texts(small, "tick-y")) EXPECT_NE(label, "-0.0");

  // Integer x far apart keeps integer, few ticks; a single point still gets an axis.
  LineChart wide;
  wide.series.push_back({.name = "w", .points = {{0, 1, 0}, {1000, 2, 0}}});
  const auto wide_x = numbers(texts(render_svg(wide), "tick-x"));
  expect_nice(wide_x);
  EXPECT_LE(wide_x.size(), 12U);
  LineChart single;
  single.series.push_back({.name = "s", .points = {{3, 5, 0}}});
  const std::string one = render_svg(single);
  expect_nice(numbers(texts(one, "tick-x")));
  expect_nice(numbers(texts(one, "tick-y")));
}

TEST(SvgChart, YAxisCoversErrorBars) {
  LineChart chart = sample_chart();
  chart.series[2].points[0].error = 5.0;  // reaches below zero: 1.8 - 5
  const std::string svg = render_svg(chart);
  const auto y_ticks = numbers(texts(svg, "tick-y"));
  double lowest = 1e9, highest = -1e9;
  for (const ChartSeries& series : chart.series) {
    for (const ChartPoint& p : series.points) {
      lowest = std::min(lowest, p.y - p.error);
      highest = std::max(highest, p.y + p.error);
    }
  }
  EXPECT_LE(y_ticks.front(), lowest + 1e-9);
  EXPECT_GE(y_ticks.back(), highest - 1e-9);
  EXPECT_LT(y_ticks.front(), 0.0);
  // Every bar's ends, as drawn, are inside the plot box.
  const auto box = elements(svg, "rect")[2];
  const double top = std::stod(box.at("y")), bottom = top + std::stod(box.at("height"));
  EXPECT_EQ(count(svg, "class=\"error-bars\""), 3U);  // the bound has none
  for (const auto& bars : elements(svg, "path")) {
    if (!bars.contains("class") || bars.at("class") != "error-bars") continue;
    const std::string& d = bars.at("d");
    for (std::size_t v = d.find('V'); v != std::string::npos; v = d.find('V', v + 1)) {
      const double y = std::stod(d.substr(v + 1));
      EXPECT_GE(y, top);
      EXPECT_LE(y, bottom);
    }
  }
}

TEST(SvgChart, NonFiniteInputIsRefusedNamingSeriesAndPoint) {
  const auto message = [](const LineChart& chart) { return test::refusal_message([&] { render_svg(chart); }); };
  LineChart chart = sample_chart();
  chart.series[1].points[4].y = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(message(chart), "series[1].points[4].y: not finite (nan)");
  chart = sample_chart();
  chart.series[0].points[2].x = std::numeric_limits<double>::infinity();
  EXPECT_EQ(message(chart), "series[0].points[2].x: not finite (inf)");
  chart = sample_chart();
  chart.series[3].points[7].error = -0.5;
  EXPECT_EQ(message(chart), "series[3].points[7].error: negative (-0.5)");
  chart = sample_chart();
  chart.series[2].points[0].error = std::numeric_limits<double>::infinity();
  EXPECT_EQ(message(chart), "series[2].points[0].error: not finite (inf)");
  // Finite values whose span overflows a double cannot be scaled onto an axis.
  chart = sample_chart();
  chart.series[0].points[0].y = -1e308, chart.series[0].points[1].y = 1e308;
  EXPECT_EQ(message(chart), "series[].points[].y: data range too large to draw");
}

TEST(SvgChart, EmptyChartAndSeriesDrawAxesOnly) {
  for (const LineChart& chart : {LineChart{}, LineChart{.title = "t", .series = {{.name = "none"}}}}) {
    const std::string svg = render_svg(chart);
    EXPECT_EQ(xml_problem(svg), "");
    EXPECT_NE(svg.find("class=\"plot-area\""), std::string::npos);
    EXPECT_EQ(count(svg, "<polyline "), 0U);
    EXPECT_EQ(count(svg, "class=\"marker\""), 0U);
    expect_nice(numbers(texts(svg, "tick-x")));
    expect_nice(numbers(texts(svg, "tick-y")));
  }
  EXPECT_EQ(texts(render_svg({.series = {{.name = "none"}}}), "legend"), std::vector<std::string>{"none"});
}

}  // namespace
}  // namespace mrtt
