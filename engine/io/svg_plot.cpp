// Layout in pixels, fixed proportions: the plot area grows with the number of bars so they stay
// readable, the margins grow with the longest label and legend entry. Text widths are estimated
// (0.55 em per character), which is close enough for sans-serif digits and short names.
#include "io/svg_plot.hpp"
#include "io/svg_common.hpp"
#include "io/xml.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <iterator>
#include <stdexcept>
#include <string_view>
#include <utility>

namespace tpn::io {
namespace {

constexpr std::array<std::string_view, 10> kPalette = {"#4e79a7", "#f28e2b", "#e15759", "#76b7b2",
                                                       "#59a14f", "#edc948", "#b07aa1", "#ff9da7",
                                                       "#9c755f", "#bab0ac"};
constexpr double kTickStep_dB = 10.0;
using svg_internal::kCharWidth;
using svg_internal::NiceStep;
using svg_internal::Out;
using svg_internal::SplitLines;
using svg_internal::SvgHeader;
using svg_internal::TickLabel;
using svg_internal::Ticks;

struct Layout {
  double width = 0, height = 0;
  double left = 0, top = 0, plot_width = 0, plot_height = 0;
  double lo_dB = 0, hi_dB = 0;
  size_t bands = 0;

  double Bottom() const { return top + plot_height; }
  double Right() const { return left + plot_width; }
  double Y(double level_dB) const {
    return top + plot_height * (hi_dB - level_dB) / (hi_dB - lo_dB);
  }
  double GroupWidth() const { return plot_width / static_cast<double>(std::max<size_t>(bands, 1)); }
};

Layout MakeLayout(const BandChart& chart) {
  Layout l;
  l.bands = chart.band_labels.size();
  double lo = INFINITY, hi = -INFINITY;
  for (const BarSeries& s : chart.series) {
    for (size_t b = 0; b < std::min(l.bands, s.values_dB.size()); ++b) {
      if (!std::isfinite(s.values_dB[b])) continue;
      lo = std::min(lo, s.values_dB[b]);
      hi = std::max(hi, s.values_dB[b]);
    }
  }
  if (lo > hi) lo = hi = 0.0;  // nothing to draw: an empty 0..10 dB axis
  l.lo_dB = kTickStep_dB * std::floor((lo - 1.0) / kTickStep_dB);
  l.hi_dB = std::max(kTickStep_dB * std::ceil(hi / kTickStep_dB), l.lo_dB + kTickStep_dB);

  size_t label_chars = 0, legend_chars = 0;
  for (const std::string& s : chart.band_labels) label_chars = std::max(label_chars, s.size());
  for (const BarSeries& s : chart.series) legend_chars = std::max(legend_chars, s.name.size());
  for (const BandMark& m : chart.marks) legend_chars = std::max(legend_chars, m.name.size());
  const size_t per_band = std::max<size_t>(chart.series.size(), 1);
  const double group = std::max(24.0, 8.0 + 10.0 * static_cast<double>(per_band));
  const double legend_width = chart.series.empty() && chart.marks.empty()
                                  ? 0.0
                                  : 40.0 + 12.0 * kCharWidth * static_cast<double>(legend_chars);
  const double label_drop = 16.0 + 11.0 * kCharWidth * label_chars * std::sqrt(0.5);
  const double footnote_height = 16.0 * SplitLines(chart.footnote).size();

  l.left = 72.0;
  l.top = chart.title.empty() ? 24.0 : 56.0;
  l.plot_width = std::max(560.0, group * static_cast<double>(l.bands));
  l.plot_height = 360.0;
  l.width = std::ceil(l.left + l.plot_width + 24.0 + legend_width + 16.0);
  l.height = std::ceil(l.Bottom() + label_drop + 28.0 + footnote_height + 12.0);
  return l;
}

void AppendAxes(const BandChart& chart, const Layout& l, Out out) {
  fmt::format_to(out, "<g class=\"grid\" stroke=\"#e3e3e3\" stroke-width=\"1\">\n");
  for (double v = l.lo_dB + kTickStep_dB; v <= l.hi_dB + 1e-9; v += kTickStep_dB) {
    fmt::format_to(out, "<line x1=\"{:.1f}\" y1=\"{:.1f}\" x2=\"{:.1f}\" y2=\"{:.1f}\"/>\n", l.left,
                   l.Y(v), l.Right(), l.Y(v));
  }
  fmt::format_to(
      out, "</g>\n<g class=\"y-ticks\" font-size=\"12\" fill=\"#444\" text-anchor=\"end\">\n");
  for (double v = l.lo_dB; v <= l.hi_dB + 1e-9; v += kTickStep_dB) {
    fmt::format_to(out, "<text x=\"{:.1f}\" y=\"{:.1f}\" dy=\"0.35em\">{:.0f}</text>\n",
                   l.left - 8.0, l.Y(v), v);
  }
  fmt::format_to(out, "</g>\n");
  fmt::format_to(out,
                 "<text transform=\"translate(20,{:.1f}) rotate(-90)\" text-anchor=\"middle\" "
                 "font-size=\"13\" fill=\"#222\">{}</text>\n",
                 l.top + 0.5 * l.plot_height, XmlEscape(chart.y_label));
  const double group = l.GroupWidth();
  fmt::format_to(out,
                 "<g class=\"x-labels\" font-size=\"11\" fill=\"#444\" text-anchor=\"end\">\n");
  for (size_t b = 0; b < l.bands; ++b) {
    fmt::format_to(out, "<text transform=\"translate({:.1f},{:.1f}) rotate(-45)\">{}</text>\n",
                   l.left + (static_cast<double>(b) + 0.5) * group + 4.0, l.Bottom() + 12.0,
                   XmlEscape(chart.band_labels[b]));
  }
  fmt::format_to(out, "</g>\n");
}

// Each mark: one path of full-height columns behind the bars, and its tags above the plot.
void AppendMarks(const BandChart& chart, const Layout& l, Out out) {
  if (chart.marks.empty()) return;
  const double group = l.GroupWidth();
  fmt::format_to(out, "<g class=\"band-marks\">\n");
  for (const BandMark& mark : chart.marks) {
    std::string d;
    std::string tags;
    for (size_t k = 0; k < mark.bands.size(); ++k) {
      const size_t b = mark.bands[k];
      if (b >= l.bands) continue;
      const double x = l.left + static_cast<double>(b) * group;
      fmt::format_to(std::back_inserter(d), "M{:.1f},{:.1f}h{:.1f}V{:.1f}h{:.1f}Z", x, l.top, group,
                     l.Bottom(), -group);
      if (k < mark.tags.size() && !mark.tags[k].empty()) {
        fmt::format_to(std::back_inserter(tags),
                       "<text x=\"{:.1f}\" y=\"{:.1f}\" text-anchor=\"middle\">{}</text>\n",
                       x + 0.5 * group, l.top - 5.0, XmlEscape(mark.tags[k]));
      }
    }
    if (d.empty()) continue;
    fmt::format_to(out, "<path class=\"band-mark\" fill=\"{}\" d=\"{}\"><title>{}</title></path>\n",
                   XmlEscape(mark.color), d, XmlEscape(mark.name));
    if (!tags.empty())
      fmt::format_to(out, "<g class=\"band-tags\" font-size=\"10\" fill=\"#8a5a00\">\n{}</g>\n",
                     tags);
  }
  fmt::format_to(out, "</g>\n");
}

void AppendBars(const BandChart& chart, const Layout& l, Out out) {
  const double group = l.GroupWidth();
  const double bar = 0.8 * group / static_cast<double>(std::max<size_t>(chart.series.size(), 1));
  const double gap = chart.series.size() > 1 ? std::min(1.0, 0.2 * bar) : 0.0;
  fmt::format_to(out, "<g class=\"bars\">\n");
  for (size_t s = 0; s < chart.series.size(); ++s) {
    const BarSeries& series = chart.series[s];
    const std::string color =
        series.color.empty() ? std::string(kPalette[s % kPalette.size()]) : series.color;
    fmt::format_to(out, "<g fill=\"{}\">\n", XmlEscape(color));
    for (size_t b = 0; b < std::min(l.bands, series.values_dB.size()); ++b) {
      const double v = series.values_dB[b];
      if (!std::isfinite(v)) continue;
      const double x =
          l.left + static_cast<double>(b) * group + 0.1 * group + static_cast<double>(s) * bar;
      fmt::format_to(out,
                     "<rect x=\"{:.1f}\" y=\"{:.1f}\" width=\"{:.1f}\" height=\"{:.1f}\">"
                     "<title>{} | {}: {:.1f} dB</title></rect>\n",
                     x, l.Y(v), bar - gap, l.Bottom() - l.Y(v), XmlEscape(series.name),
                     XmlEscape(chart.band_labels[b]), v);
    }
    fmt::format_to(out, "</g>\n");
  }
  fmt::format_to(out, "</g>\n");
  // Axis lines over the bars so that bar bottoms look clean.
  fmt::format_to(out,
                 "<path d=\"M{:.1f},{:.1f}V{:.1f}H{:.1f}\" fill=\"none\" stroke=\"#333\" "
                 "stroke-width=\"1\"/>\n",
                 l.left, l.top, l.Bottom(), l.Right());
}

void AppendLegendAndText(const BandChart& chart, const Layout& l, Out out) {
  const double x0 = l.Right() + 24.0;
  fmt::format_to(out, "<g class=\"legend\" font-size=\"12\" fill=\"#222\">\n");
  for (size_t s = 0; s < chart.series.size(); ++s) {
    const BarSeries& series = chart.series[s];
    const std::string color =
        series.color.empty() ? std::string(kPalette[s % kPalette.size()]) : series.color;
    const double y = l.top + 8.0 + 22.0 * static_cast<double>(s);
    fmt::format_to(out, "<path d=\"M{:.1f},{:.1f}h14v14h-14z\" fill=\"{}\"/>\n", x0, y,
                   XmlEscape(color));
    fmt::format_to(out, "<text x=\"{:.1f}\" y=\"{:.1f}\" dy=\"0.35em\">{}</text>\n", x0 + 20.0,
                   y + 7.0, XmlEscape(series.name));
  }
  for (size_t m = 0; m < chart.marks.size(); ++m) {
    const double y = l.top + 8.0 + 22.0 * static_cast<double>(chart.series.size() + m);
    fmt::format_to(out, "<path d=\"M{:.1f},{:.1f}h14v14h-14z\" fill=\"{}\" stroke=\"#c9a36b\"/>\n",
                   x0, y, XmlEscape(chart.marks[m].color));
    fmt::format_to(out, "<text x=\"{:.1f}\" y=\"{:.1f}\" dy=\"0.35em\">{}</text>\n", x0 + 20.0,
                   y + 7.0, XmlEscape(chart.marks[m].name));
  }
  fmt::format_to(out, "</g>\n");
  if (!chart.title.empty()) {
    fmt::format_to(out,
                   "<text x=\"{:.1f}\" y=\"32\" text-anchor=\"middle\" font-size=\"18\" "
                   "font-weight=\"bold\" fill=\"#222\">{}</text>\n",
                   l.left + 0.5 * l.plot_width, XmlEscape(chart.title));
  }
  const std::vector<std::string_view> notes = SplitLines(chart.footnote);
  const double x_label_y = l.height - 12.0 - 16.0 * static_cast<double>(notes.size()) - 8.0;
  fmt::format_to(out,
                 "<text x=\"{:.1f}\" y=\"{:.1f}\" text-anchor=\"middle\" font-size=\"13\" "
                 "fill=\"#222\">{}</text>\n",
                 l.left + 0.5 * l.plot_width, x_label_y, XmlEscape(chart.x_label));
  for (size_t i = 0; i < notes.size(); ++i) {
    fmt::format_to(out, "<text x=\"12\" y=\"{:.1f}\" font-size=\"11\" fill=\"#666\">{}</text>\n",
                   x_label_y + 22.0 + 16.0 * static_cast<double>(i), XmlEscape(notes[i]));
  }
}

// ---- LineChartSvg ------------------------------------------------------------------------------

struct LineLayout {
  double width = 0, height = 0;
  double left = 0, top = 0, plot_width = 0, plot_height = 0;
  bool log_x = true;
  double x_lo = 0, x_hi = 0;  // the x range, as log10 of it on a logarithmic axis
  // The y range with its tick step, or (log_y) log10 of whole decades.
  bool log_y = false;
  double y_lo = 0, y_hi = 0, y_step = 10;

  double Bottom() const { return top + plot_height; }
  double Right() const { return left + plot_width; }
  double X(double x) const {
    return left + plot_width * ((log_x ? std::log10(x) : x) - x_lo) / (x_hi - x_lo);
  }
  double Y(double v) const {
    const double w = log_y ? std::log10(v) : v;
    return top + plot_height * (y_hi - w) / (y_hi - y_lo);
  }
};

bool Drawable(const LineChart& chart, const LineSeries& s, size_t k) {
  return std::isfinite(s.x[k]) && std::isfinite(s.y[k]) &&
         (chart.x_scale == AxisScale::kLinear || s.x[k] > 0.0) && (!chart.log_y || s.y[k] > 0.0);
}

size_t PointCount(const LineSeries& s) {
  return std::min(s.x.size(), s.y.size());
}

LineLayout MakeLineLayout(const LineChart& chart) {
  LineLayout l;
  l.log_x = chart.x_scale == AxisScale::kLogarithmic;
  l.log_y = chart.log_y;
  double x_lo = INFINITY, x_hi = -INFINITY, lo = INFINITY, hi = -INFINITY;
  for (const LineSeries& s : chart.series) {
    for (size_t k = 0; k < PointCount(s); ++k) {
      if (!Drawable(chart, s, k)) continue;
      const double y = l.log_y ? std::log10(s.y[k]) : s.y[k];
      x_lo = std::min(x_lo, s.x[k]);
      x_hi = std::max(x_hi, s.x[k]);
      lo = std::min(lo, y);
      hi = std::max(hi, y);
    }
  }
  if (x_lo > x_hi) {  // nothing to draw
    x_lo = 10.0;
    x_hi = 1000.0;
    lo = 0.0;
    hi = l.log_y ? 1.0 : 10.0;
  }
  l.x_lo = l.log_x ? std::log10(x_lo) : x_lo;
  l.x_hi = l.log_x ? std::log10(x_hi) : x_hi;
  if (l.x_hi <= l.x_lo) {  // a single x: half a decade (or half a unit) either side
    l.x_lo -= 0.5;
    l.x_hi += 0.5;
  }
  if (l.log_y) {  // whole decades, at least one
    l.y_step = 1.0;
    l.y_lo = std::floor(lo);
    l.y_hi = std::max(std::ceil(hi), l.y_lo + 1.0);
  } else {
    // The smallest 1-2-5 step from min_y_step up that needs at most 10 intervals.
    l.y_step = NiceStep(chart.min_y_step);
    while (std::ceil(hi / l.y_step) - std::floor(lo / l.y_step) > 10.0)
      l.y_step = NiceStep(l.y_step * 1.5);
    l.y_lo = l.y_step * std::floor(lo / l.y_step);
    l.y_hi = std::max(l.y_step * std::ceil(hi / l.y_step), l.y_lo + l.y_step);
  }

  size_t legend_chars = 0;
  for (const LineSeries& s : chart.series) legend_chars = std::max(legend_chars, s.name.size());
  const double legend_width = chart.series.empty() ? 0.0 : 44.0 + 12.0 * kCharWidth * legend_chars;
  l.left = 72.0;
  l.top = chart.title.empty() ? 24.0 : 56.0;
  l.plot_width = 640.0;
  l.plot_height = 360.0;
  l.width = std::ceil(l.left + l.plot_width + 24.0 + legend_width + 16.0);
  l.height = std::ceil(l.Bottom() + 24.0 + 28.0 + 16.0 * SplitLines(chart.footnote).size() + 12.0);
  return l;
}

// The y axis' ticks as values: every step of the linear range, or (log_y) 1 × 10ᵏ per decade
// and 2, 5 × 10ᵏ as well over at most two decades.
std::vector<double> YTicks(const LineLayout& l) {
  if (!l.log_y) return Ticks(l.y_lo, l.y_hi, l.y_step);
  std::vector<double> ticks;
  const bool fine = l.y_hi - l.y_lo <= 2.0;
  for (int e = static_cast<int>(l.y_lo); e <= static_cast<int>(l.y_hi); ++e) {
    for (const double m : {1.0, 2.0, 5.0}) {
      if (m > 1.0 && (!fine || e == static_cast<int>(l.y_hi))) continue;
      ticks.push_back(m * std::pow(10.0, e));
    }
  }
  return ticks;
}

// The x ticks with their labels: 1-2-5 × 10ᵏ within the range of a log axis (a little slack for
// rounding at the ends), multiples of a 1-2-5 step on a linear one.
std::vector<std::pair<double, std::string>> XTicks(const LineLayout& l) {
  std::vector<std::pair<double, std::string>> ticks;
  if (!l.log_x) {
    const double step = NiceStep((l.x_hi - l.x_lo) / 10.0);
    for (const double t : Ticks(l.x_lo, l.x_hi, step)) ticks.emplace_back(t, TickLabel(t, step));
    return ticks;
  }
  const double eps = 1e-9 * (l.x_hi - l.x_lo);
  for (int e = static_cast<int>(std::floor(l.x_lo)); e <= static_cast<int>(std::ceil(l.x_hi));
       ++e) {
    for (const double m : {1.0, 2.0, 5.0}) {
      const double lg = std::log10(m) + e;
      if (lg >= l.x_lo - eps && lg <= l.x_hi + eps) {
        const double t = m * std::pow(10.0, e);
        ticks.emplace_back(t, fmt::format("{:g}", t));
      }
    }
  }
  return ticks;
}

void AppendLineAxes(const LineChart& chart, const LineLayout& l, Out out) {
  const std::vector<std::pair<double, std::string>> ticks = XTicks(l);
  const std::vector<double> y_ticks = YTicks(l);
  fmt::format_to(out, "<g class=\"grid\" stroke-width=\"1\">\n");
  for (const auto& [t, label] : ticks) {
    const bool decade = l.log_x && std::abs(std::log10(t) - std::round(std::log10(t))) < 1e-9;
    fmt::format_to(out,
                   "<line x1=\"{0:.1f}\" y1=\"{1:.1f}\" x2=\"{0:.1f}\" y2=\"{2:.1f}\" "
                   "stroke=\"{3}\"/>\n",
                   l.X(t), l.top, l.Bottom(), decade ? "#c8c8c8" : "#ececec");
  }
  for (size_t k = 1; k < y_ticks.size(); ++k) {
    fmt::format_to(out,
                   "<line x1=\"{:.1f}\" y1=\"{:.1f}\" x2=\"{:.1f}\" y2=\"{:.1f}\" "
                   "stroke=\"#e3e3e3\"/>\n",
                   l.left, l.Y(y_ticks[k]), l.Right(), l.Y(y_ticks[k]));
  }
  fmt::format_to(
      out, "</g>\n<g class=\"y-ticks\" font-size=\"12\" fill=\"#444\" text-anchor=\"end\">\n");
  for (const double v : y_ticks) {
    fmt::format_to(out, "<text x=\"{:.1f}\" y=\"{:.1f}\" dy=\"0.35em\">{}</text>\n", l.left - 8.0,
                   l.Y(v), l.log_y ? fmt::format("{:g}", v) : TickLabel(v, l.y_step));
  }
  fmt::format_to(
      out, "</g>\n<g class=\"x-ticks\" font-size=\"12\" fill=\"#444\" text-anchor=\"middle\">\n");
  for (const auto& [t, label] : ticks) {
    fmt::format_to(out, "<text x=\"{:.1f}\" y=\"{:.1f}\">{}</text>\n", l.X(t), l.Bottom() + 18.0,
                   label);
  }
  fmt::format_to(out, "</g>\n");
  fmt::format_to(out,
                 "<text transform=\"translate(20,{:.1f}) rotate(-90)\" text-anchor=\"middle\" "
                 "font-size=\"13\" fill=\"#222\">{}</text>\n",
                 l.top + 0.5 * l.plot_height, XmlEscape(chart.y_label));
  fmt::format_to(out,
                 "<path d=\"M{:.1f},{:.1f}V{:.1f}H{:.1f}\" fill=\"none\" stroke=\"#333\" "
                 "stroke-width=\"1\"/>\n",
                 l.left, l.top, l.Bottom(), l.Right());
}

std::string LineColor(const LineSeries& s, size_t index) {
  return s.color.empty() ? std::string(kPalette[index % kPalette.size()]) : s.color;
}

void AppendLines(const LineChart& chart, const LineLayout& l, Out out) {
  fmt::format_to(out,
                 "<g class=\"lines\" fill=\"none\" stroke-width=\"1.5\" "
                 "stroke-linejoin=\"round\">\n");
  for (size_t s = 0; s < chart.series.size(); ++s) {
    const LineSeries& series = chart.series[s];
    std::string d;
    bool pen_down = false;
    for (size_t k = 0; k < PointCount(series); ++k) {
      if (!Drawable(chart, series, k)) {
        pen_down = false;
        continue;
      }
      fmt::format_to(std::back_inserter(d), "{}{:.2f},{:.2f}", pen_down ? "L" : "M",
                     l.X(series.x[k]), l.Y(series.y[k]));
      pen_down = true;
    }
    if (d.empty()) continue;
    fmt::format_to(out, "<path class=\"series\" stroke=\"{}\" d=\"{}\"><title>{}</title></path>\n",
                   XmlEscape(LineColor(series, s)), d, XmlEscape(series.name));
    if (!chart.markers) continue;
    for (size_t k = 0; k < PointCount(series); ++k) {
      if (!Drawable(chart, series, k)) continue;
      fmt::format_to(out,
                     "<circle class=\"marker\" cx=\"{:.2f}\" cy=\"{:.2f}\" r=\"3.5\" fill=\"{}\" "
                     "stroke=\"none\"><title>{:g}, {:g}</title></circle>\n",
                     l.X(series.x[k]), l.Y(series.y[k]), XmlEscape(LineColor(series, s)),
                     series.x[k], series.y[k]);
    }
  }
  fmt::format_to(out, "</g>\n");
}

void AppendLineLegendAndText(const LineChart& chart, const LineLayout& l, Out out) {
  const double x0 = l.Right() + 24.0;
  fmt::format_to(out, "<g class=\"legend\" font-size=\"12\" fill=\"#222\">\n");
  for (size_t s = 0; s < chart.series.size(); ++s) {
    const double y = l.top + 15.0 + 22.0 * static_cast<double>(s);
    fmt::format_to(out, "<path d=\"M{:.1f},{:.1f}h20\" stroke=\"{}\" stroke-width=\"2\"/>\n", x0, y,
                   XmlEscape(LineColor(chart.series[s], s)));
    fmt::format_to(out, "<text x=\"{:.1f}\" y=\"{:.1f}\" dy=\"0.35em\">{}</text>\n", x0 + 26.0, y,
                   XmlEscape(chart.series[s].name));
  }
  fmt::format_to(out, "</g>\n");
  if (!chart.title.empty()) {
    fmt::format_to(out,
                   "<text x=\"{:.1f}\" y=\"32\" text-anchor=\"middle\" font-size=\"18\" "
                   "font-weight=\"bold\" fill=\"#222\">{}</text>\n",
                   l.left + 0.5 * l.plot_width, XmlEscape(chart.title));
  }
  const double x_label_y = l.Bottom() + 46.0;
  fmt::format_to(out,
                 "<text x=\"{:.1f}\" y=\"{:.1f}\" text-anchor=\"middle\" font-size=\"13\" "
                 "fill=\"#222\">{}</text>\n",
                 l.left + 0.5 * l.plot_width, x_label_y, XmlEscape(chart.x_label));
  const std::vector<std::string_view> notes = SplitLines(chart.footnote);
  for (size_t i = 0; i < notes.size(); ++i) {
    fmt::format_to(out, "<text x=\"12\" y=\"{:.1f}\" font-size=\"11\" fill=\"#666\">{}</text>\n",
                   x_label_y + 22.0 + 16.0 * static_cast<double>(i), XmlEscape(notes[i]));
  }
}

}  // namespace

std::string BandChartSvg(const BandChart& chart) {
  const Layout l = MakeLayout(chart);
  std::string svg;
  const Out out(svg);
  fmt::format_to(out,
                 "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
                 "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{0:.0f}\" height=\"{1:.0f}\" "
                 "viewBox=\"0 0 {0:.0f} {1:.0f}\" font-family=\"Helvetica, Arial, sans-serif\">\n"
                 "<title>{2}</title>\n"
                 "<rect class=\"background\" x=\"0\" y=\"0\" width=\"{0:.0f}\" height=\"{1:.0f}\" "
                 "fill=\"#ffffff\"/>\n",
                 l.width, l.height, XmlEscape(chart.title));
  AppendMarks(chart, l, out);  // first, so that the gridlines stay visible over the shading
  AppendAxes(chart, l, out);
  AppendBars(chart, l, out);
  AppendLegendAndText(chart, l, out);
  svg += "</svg>\n";
  return svg;
}

std::string LineChartSvg(const LineChart& chart) {
  if (!(std::isfinite(chart.min_y_step) && chart.min_y_step > 0.0)) {
    throw std::invalid_argument(
        fmt::format("LineChartSvg: min_y_step = {} must be positive and finite", chart.min_y_step));
  }
  const LineLayout l = MakeLineLayout(chart);
  std::string svg = SvgHeader(l.width, l.height, chart.title);
  const Out out(svg);
  AppendLineAxes(chart, l, out);
  AppendLines(chart, l, out);
  AppendLineLegendAndText(chart, l, out);
  svg += "</svg>\n";
  return svg;
}

}  // namespace tpn::io
