// BandChartSvg: well-formed standalone SVG, one bar per finite value, escaped text, 10 dB ticks
// chosen from the data, byte-identical output for equal charts, marked bands shaded and listed in
// the legend. LineChartSvg: the same for a line plot on a log-frequency axis with 1-2-5 ticks, on
// a linear axis with fractional ticks when min_y_step allows them, and on log–log axes with
// markers.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "io/svg_plot.hpp"

namespace tpn::io {
namespace {

size_t Count(const std::string& text, const std::string& piece) {
  size_t n = 0;
  for (size_t at = text.find(piece); at != std::string::npos; at = text.find(piece, at + 1)) ++n;
  return n;
}

// Empty if `xml` has balanced, properly nested tags and only the five predefined entities;
// otherwise what is wrong. Enough for generated SVG (no CDATA, no '>' inside attributes).
std::string XmlProblem(const std::string& xml) {
  std::vector<std::string> open;
  for (size_t i = 0; i < xml.size(); ++i) {
    if (xml[i] == '&') {
      bool known = false;
      for (const char* entity : {"&amp;", "&lt;", "&gt;", "&quot;", "&apos;"}) {
        known = known || xml.compare(i, std::char_traits<char>::length(entity), entity) == 0;
      }
      if (!known) return "bare '&' at " + std::to_string(i);
      continue;
    }
    if (xml[i] == '>') return "stray '>' at " + std::to_string(i);
    if (xml[i] != '<') continue;
    const size_t end = xml.find('>', i);
    if (end == std::string::npos) return "unclosed tag at " + std::to_string(i);
    const std::string tag = xml.substr(i + 1, end - i - 1);
    i = end;
    if (tag.front() == '?' || tag.front() == '!') continue;
    if (tag.find('<') != std::string::npos) return "'<' inside tag " + tag;
    if (tag.front() == '/') {
      if (open.empty() || open.back() != tag.substr(1))
        return "mismatched </" + tag.substr(1) + ">";
      open.pop_back();
    } else if (tag.back() != '/') {
      open.push_back(tag.substr(0, tag.find_first_of(" \n\t")));
    }
  }
  return open.empty() ? std::string() : "unclosed <" + open.back() + ">";
}

BandChart ExampleChart() {
  BandChart chart;
  chart.title = "CPX rear, 80 km/h";
  chart.y_label = "Level (dB(A))";
  chart.band_labels = {"315", "400", "500", "630", "800", "1000", "1250", "1600", "2000", "2500"};
  chart.series = {
      {"measured", {71.2, 74.0, 78.3, 83.5, 90.1, 95.2, 92.4, 88.0, 84.6, 80.3}, "#1f77b4"},
      {"simulated", {70.0, 75.5, 79.9, 84.1, 88.7, 93.9, 93.0, 87.2, NAN, 78.8}, ""}};
  chart.footnote = "Welch PSD, Hann window, 50 % overlap\nA-weighting per IEC 61672-1";
  return chart;
}

TEST(BandChartSvg, IsWellFormedStandaloneSvg) {
  const std::string svg = BandChartSvg(ExampleChart());
  EXPECT_EQ(svg.rfind("<?xml version=\"1.0\"", 0), 0u);
  EXPECT_NE(svg.find("<svg xmlns=\"http://www.w3.org/2000/svg\""), std::string::npos);
  EXPECT_NE(svg.find("viewBox=\"0 0 "), std::string::npos);
  EXPECT_EQ(Count(svg, "<svg"), 1u);
  EXPECT_EQ(svg.substr(svg.size() - 7), "</svg>\n");
  EXPECT_EQ(XmlProblem(svg), "");
}

TEST(BandChartSvg, HasOneRectPerBarPlusBackground) {
  const std::string svg = BandChartSvg(ExampleChart());
  EXPECT_EQ(Count(svg, "<rect"), 19u + 1u);       // 20 values, one NaN, plus the background
  EXPECT_EQ(Count(svg, "fill=\"#1f77b4\""), 2u);  // bar group and legend swatch
  EXPECT_NE(svg.find("fill=\"#f28e2b\""), std::string::npos)
      << "empty colour: palette entry of the series index";
}

TEST(BandChartSvg, ShowsTitleLabelsLegendAndFootnote) {
  const std::string svg = BandChartSvg(ExampleChart());
  for (const char* piece :
       {">CPX rear, 80 km/h</text>", ">Level (dB(A))</text>", ">measured</text>",
        ">simulated</text>", ">1250</text>", "rotate(-45)", ">A-weighting per IEC 61672-1</text>",
        ">One-third-octave band (Hz)</text>", "<title>measured | 1000: 95.2 dB</title>"}) {
    EXPECT_NE(svg.find(piece), std::string::npos) << piece;
  }
}

TEST(BandChartSvg, EscapesXmlInAllText) {
  BandChart chart = ExampleChart();
  chart.title = "L<sub> & \"more\"";
  chart.series[0].name = "a<b";
  chart.footnote = "x > y & z";
  const std::string svg = BandChartSvg(chart);
  EXPECT_NE(svg.find("L&lt;sub&gt; &amp; &quot;more&quot;"), std::string::npos);
  EXPECT_NE(svg.find(">a&lt;b</text>"), std::string::npos);
  EXPECT_NE(svg.find("x &gt; y &amp; z"), std::string::npos);
  EXPECT_EQ(svg.find("L<sub>"), std::string::npos);
  EXPECT_EQ(XmlProblem(svg), "");
}

TEST(BandChartSvg, ChoosesTenDecibelTicksFromTheData) {
  BandChart chart;
  chart.band_labels = {"100", "125"};
  chart.series = {{"a", {43.0, 78.0}, ""}};
  const std::string svg = BandChartSvg(chart);
  for (const char* tick : {">40</text>", ">50</text>", ">60</text>", ">70</text>", ">80</text>"}) {
    EXPECT_NE(svg.find(tick), std::string::npos) << tick;
  }
  EXPECT_EQ(svg.find(">30</text>"), std::string::npos);
  EXPECT_EQ(svg.find(">90</text>"), std::string::npos);
  // A minimum on a tick moves the axis down one tick so that its bar still shows.
  chart.series[0].values_dB = {40.0, 60.0};
  EXPECT_NE(BandChartSvg(chart).find(">30</text>"), std::string::npos);
}

TEST(BandChartSvg, IsDeterministic) {
  EXPECT_EQ(BandChartSvg(ExampleChart()), BandChartSvg(ExampleChart()));
}

TEST(BandChartSvg, MarkedBandsAreShadedTaggedAndInTheLegend) {
  BandChart chart = ExampleChart();
  chart.marks.push_back({"element-passing tone (artefact)", {1, 4, 99}, {"×1", "×2", "×9"}});
  const std::string svg = BandChartSvg(chart);
  EXPECT_EQ(XmlProblem(svg), "");
  EXPECT_EQ(Count(svg, "<rect"), 1u + 19u) << "marks are paths, not bars";
  const size_t mark = svg.find("<path class=\"band-mark\"");
  ASSERT_NE(mark, std::string::npos);
  const std::string d = svg.substr(mark, svg.find("</path>", mark) - mark);
  EXPECT_EQ(Count(d, "M"), 2u) << "one column per band in range; index 99 is ignored: " << d;
  EXPECT_NE(d.find("fill=\"#fbd5a5\""), std::string::npos);
  EXPECT_NE(d.find("<title>element-passing tone (artefact)</title>"), std::string::npos);
  EXPECT_LT(mark, svg.find("class=\"grid\"")) << "shading under the gridlines and bars";
  EXPECT_NE(svg.find(">×1</text>"), std::string::npos);
  EXPECT_NE(svg.find(">×2</text>"), std::string::npos);
  EXPECT_EQ(svg.find(">×9</text>"), std::string::npos);
  EXPECT_NE(svg.find(">element-passing tone (artefact)</text>"), std::string::npos);
  EXPECT_EQ(BandChartSvg(ExampleChart()).find("band-mark"), std::string::npos);
}

TEST(BandChartSvg, EmptyChartIsStillValid) {
  const std::string svg = BandChartSvg(BandChart{});
  EXPECT_EQ(XmlProblem(svg), "");
  EXPECT_EQ(Count(svg, "<rect"), 1u);
}

LineChart ExampleLineChart() {
  LineChart chart;
  chart.title = "Point mobility at the crown";
  chart.y_label = "Mobility (dB re 1 m/(s·N))";
  LineSeries s{"crown, radial", {}, {}, ""};
  for (int k = 0; k <= 40; ++k) {
    const double f = 20.0 * std::pow(2500.0 / 20.0, k / 40.0);
    s.x.push_back(f);
    s.y.push_back(-60.0 + 12.0 * std::sin(k / 4.0));  // −72 … −48 dB
  }
  s.y[10] = NAN;  // a gap
  chart.series = {s, {"reference", {100.0, 1000.0}, {-55.0, -65.0}, "#1f77b4"}};
  chart.footnote = "modal superposition, zeta = 0.04";
  return chart;
}

TEST(LineChartSvg, IsWellFormedAndDeterministic) {
  const std::string svg = LineChartSvg(ExampleLineChart());
  EXPECT_EQ(svg.rfind("<?xml version=\"1.0\"", 0), 0u);
  EXPECT_EQ(Count(svg, "<svg"), 1u);
  EXPECT_EQ(svg.substr(svg.size() - 7), "</svg>\n");
  EXPECT_EQ(XmlProblem(svg), "");
  EXPECT_EQ(svg, LineChartSvg(ExampleLineChart()));
}

TEST(LineChartSvg, DrawsOnePolylinePerSeriesBrokenAtGaps) {
  const std::string svg = LineChartSvg(ExampleLineChart());
  EXPECT_EQ(Count(svg, "<path class=\"series\""), 2u);
  // The NaN at index 10 starts a second subpath in the first series: 2 + 1 'M' commands.
  const size_t first = svg.find("<path class=\"series\"");
  const std::string d = svg.substr(first, svg.find("</path>", first) - first);
  EXPECT_EQ(Count(d, "M"), 2u) << d;
  EXPECT_EQ(Count(d, "L"), 40u - 2u) << d;  // 40 drawable points, 2 of them start a subpath
  EXPECT_NE(svg.find("stroke=\"#1f77b4\""), std::string::npos);
}

TEST(LineChartSvg, HasOneTwoFiveTicksOnTheLogAxisAndDecibelTicks) {
  const std::string svg = LineChartSvg(ExampleLineChart());
  for (const char* tick : {">20</text>", ">50</text>", ">100</text>", ">200</text>", ">500</text>",
                           ">1000</text>", ">2000</text>"}) {
    EXPECT_NE(svg.find(tick), std::string::npos) << tick;
  }
  EXPECT_EQ(svg.find(">10</text>"), std::string::npos) << "10 Hz is outside 20–2500 Hz";
  EXPECT_EQ(svg.find(">5000</text>"), std::string::npos);
  // −72 … −48 dB over at most 10 intervals: 5 dB steps, −75 … −45.
  for (const char* tick : {">-75</text>", ">-60</text>", ">-45</text>"}) {
    EXPECT_NE(svg.find(tick), std::string::npos) << tick;
  }
  EXPECT_EQ(svg.find(">-80</text>"), std::string::npos);
  // A range of whole decades has ticks at both ends.
  LineChart one;
  one.series = {{"a", {10.0, 1000.0}, {0.0, 1.0}, ""}};
  const std::string s2 = LineChartSvg(one);
  EXPECT_NE(s2.find(">10</text>"), std::string::npos);
  EXPECT_NE(s2.find(">1000</text>"), std::string::npos);
}

TEST(LineChartSvg, LinearAxisHasOneTwoFiveTicksOverTheDataRange) {
  LineChart chart;
  chart.x_scale = AxisScale::kLinear;
  chart.x_label = "time t (ms)";
  chart.series = {{"Fz", {10.8, 13.0, 21.5}, {2900.0, 3300.0, 3050.0}, ""}};
  const std::string svg = LineChartSvg(chart);
  EXPECT_EQ(XmlProblem(svg), "");
  // 10.8 … 21.5 ms over at most 10 intervals: a step of 2, ticks 12 … 20 inside the range.
  for (const char* tick : {">12</text>", ">14</text>", ">20</text>"}) {
    EXPECT_NE(svg.find(tick), std::string::npos) << tick;
  }
  EXPECT_EQ(svg.find(">10</text>"), std::string::npos);
  EXPECT_EQ(svg.find(">22</text>"), std::string::npos);
  // 2900 … 3300 N: a step of 50, from 2900 to 3300.
  for (const char* tick : {">2900</text>", ">2950</text>", ">3300</text>"}) {
    EXPECT_NE(svg.find(tick), std::string::npos) << tick;
  }
  // A negative x is drawable on a linear axis (it is a gap on a log axis).
  chart.series = {{"a", {-1.0, 0.0, 1.0}, {0.0, 1.0, 0.0}, ""}};
  const std::string centred = LineChartSvg(chart);
  EXPECT_NE(centred.find(">-1.0</text>"), std::string::npos);
  const size_t path = centred.find("<path class=\"series\"");
  EXPECT_EQ(Count(centred.substr(path, centred.find("</path>", path) - path), "L"), 2u);
}

TEST(LineChartSvg, MinYStepAllowsFractionalTicksWithTheirDecimals) {
  LineChart chart;
  chart.x_scale = AxisScale::kLinear;
  chart.series = {{"Fy", {0.0, 1.0, 2.0}, {-0.3, 0.2, 0.1}, ""}};
  EXPECT_NE(LineChartSvg(chart).find(">-1</text>"), std::string::npos) << "default: 1 unit";
  chart.min_y_step = 0.01;
  const std::string svg = LineChartSvg(chart);
  for (const char* tick : {">-0.30</text>", ">-0.25</text>", ">0.00</text>", ">0.20</text>"}) {
    EXPECT_NE(svg.find(tick), std::string::npos) << tick;
  }
  EXPECT_EQ(svg.find(">-0.00</text>"), std::string::npos);
  chart.min_y_step = 0.0;
  EXPECT_THROW(LineChartSvg(chart), std::invalid_argument);
  chart.min_y_step = NAN;
  EXPECT_THROW(LineChartSvg(chart), std::invalid_argument);
}

TEST(LineChartSvg, LogLogChartHasDecadeTicksGapsAtNonPositiveValuesAndMarkers) {
  // A convergence study: errors 4e-2 … 3e-4 against 4 … 32 cells, one point ≤ 0 (not drawable).
  LineChart chart;
  chart.log_y = true;
  chart.markers = true;
  chart.x_label = "quads per side";
  chart.series = {{"error", {4.0, 8.0, 16.0, 32.0, 64.0}, {4e-2, 1e-2, 2.5e-3, 3e-4, 0.0}, ""}};
  const std::string svg = LineChartSvg(chart);
  EXPECT_EQ(XmlProblem(svg), "");
  // Whole decades around 3e-4 … 4e-2: 1e-4 … 0.1, four decades, so 1 × 10ᵏ ticks only.
  for (const char* tick : {">0.0001</text>", ">0.001</text>", ">0.01</text>", ">0.1</text>"}) {
    EXPECT_NE(svg.find(tick), std::string::npos) << tick;
  }
  EXPECT_EQ(svg.find(">0.002</text>"), std::string::npos);
  EXPECT_EQ(svg.find(">1</text>"), std::string::npos);
  // The x axis spans the drawable points only (64 has y = 0): 4 … 32.
  EXPECT_EQ(svg.find(">50</text>"), std::string::npos);
  EXPECT_EQ(Count(svg, "<circle class=\"marker\""), 4u);
  const size_t first = svg.find("<path class=\"series\"");
  const std::string d = svg.substr(first, svg.find("</path>", first) - first);
  EXPECT_EQ(Count(d, "M"), 1u) << d;
  EXPECT_EQ(Count(d, "L"), 3u) << d;
  // Equal ratios map to equal heights: 4e-2 → 1e-2 → 2.5e-3 (a factor 4 each) are evenly spaced.
  const auto y_of = [&](size_t k) {
    size_t at = 0;
    for (size_t i = 0; i <= k; ++i) at = svg.find("<circle class=\"marker\"", at + 1);
    const size_t cy = svg.find("cy=\"", at) + 4;
    return std::stod(svg.substr(cy, svg.find('"', cy) - cy));
  };
  EXPECT_NEAR(y_of(1) - y_of(0), y_of(2) - y_of(1), 0.02);
  // Over at most two decades the 2 and 5 ticks appear too.
  LineChart narrow = chart;
  narrow.series = {{"e", {1.0, 2.0}, {0.02, 0.005}, ""}};
  const std::string s2 = LineChartSvg(narrow);
  for (const char* tick : {">0.001</text>", ">0.002</text>", ">0.005</text>", ">0.01</text>",
                           ">0.02</text>", ">0.05</text>", ">0.1</text>"}) {
    EXPECT_NE(s2.find(tick), std::string::npos) << tick;
  }
}

TEST(LineChartSvg, ShowsAndEscapesTitleLabelsLegendAndFootnote) {
  LineChart chart = ExampleLineChart();
  chart.series[1].name = "a<b & c";
  const std::string svg = LineChartSvg(chart);
  for (const char* piece :
       {">Point mobility at the crown</text>", ">Mobility (dB re 1 m/(s·N))</text>",
        ">Frequency (Hz)</text>", ">crown, radial</text>", ">a&lt;b &amp; c</text>",
        ">modal superposition, zeta = 0.04</text>"}) {
    EXPECT_NE(svg.find(piece), std::string::npos) << piece;
  }
  EXPECT_EQ(XmlProblem(svg), "");
}

TEST(LineChartSvg, EmptyChartIsStillValid) {
  const std::string svg = LineChartSvg(LineChart{});
  EXPECT_EQ(XmlProblem(svg), "");
  EXPECT_EQ(Count(svg, "<path class=\"series\""), 0u);
  EXPECT_NE(svg.find(">100</text>"), std::string::npos);
}

}  // namespace
}  // namespace tpn::io
