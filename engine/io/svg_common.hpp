// Internal to tpn::io: the pieces that the SVG writers (svg_plot.cpp, svg_map.cpp) share so that
// their charts look alike — the document header with its font and white background, footnote line
// splitting, the text-width estimate used for layout and the 1-2-5 ticks of linear axes. Not part
// of the public io API.
#pragma once

#include <fmt/format.h>

#include <cmath>
#include <iterator>
#include <string>
#include <string_view>
#include <vector>

#include "io/xml.hpp"

namespace tpn::io::svg_internal {

inline constexpr double kCharWidth = 0.55;  // em per character, for layout estimates

using Out = std::back_insert_iterator<std::string>;

// `text` cut at each '\n' (a trailing '\n' adds no empty line).
inline std::vector<std::string_view> SplitLines(std::string_view text) {
  std::vector<std::string_view> lines;
  while (!text.empty()) {
    const size_t eol = text.find('\n');
    lines.push_back(text.substr(0, eol));
    text.remove_prefix(eol == std::string_view::npos ? text.size() : eol + 1);
  }
  return lines;
}

// The XML declaration, the opening <svg> (size in whole pixels, sans-serif font), the document
// <title> and the white background <rect>; the caller appends the content and "</svg>\n".
inline std::string SvgHeader(double width, double height, const std::string& title) {
  return fmt::format(
      "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{0:.0f}\" height=\"{1:.0f}\" "
      "viewBox=\"0 0 {0:.0f} {1:.0f}\" font-family=\"Helvetica, Arial, sans-serif\">\n"
      "<title>{2}</title>\n"
      "<rect class=\"background\" x=\"0\" y=\"0\" width=\"{0:.0f}\" height=\"{1:.0f}\" "
      "fill=\"#ffffff\"/>\n",
      width, height, XmlEscape(title));
}

// The smallest 1, 2 or 5 × 10ᵏ that is ≥ at_least (> 0).
inline double NiceStep(double at_least) {
  const double decade = std::pow(10.0, std::floor(std::log10(at_least)));
  for (const double m : {1.0, 2.0, 5.0}) {
    if (m * decade >= at_least * (1.0 - 1e-9)) return m * decade;
  }
  return 10.0 * decade;
}

// Multiples of step within [lo, hi] (a little slack for rounding), as k × step to avoid drift.
// The ranges are kept ≥ 1e-9 of their magnitude, so that k stays well within double's integers.
inline std::vector<double> Ticks(double lo, double hi, double step) {
  std::vector<double> ticks;
  const double slack = 1e-9 * (hi - lo);
  const double first = std::ceil((lo - slack) / step);
  for (int k = 0; k < 1000 && (first + k) * step <= hi + slack; ++k) {
    ticks.push_back(first + k == 0.0 ? 0.0 : (first + k) * step);
  }
  return ticks;
}

// A tick value with as many decimals as its step needs (none for steps ≥ 1), never "-0".
inline std::string TickLabel(double value, double step) {
  const int decimals = step >= 1.0 ? 0 : static_cast<int>(std::ceil(-std::log10(step) - 1e-9));
  const double v = std::abs(value) < 1e-6 * step ? 0.0 : value;
  return fmt::format("{:.{}f}", v, decimals);
}

}  // namespace tpn::io::svg_internal
