// Internal to tpn::io: the pieces that the SVG writers (svg_plot.cpp, svg_map.cpp) share so that
// their charts look alike — the document header with its font and white background, footnote line
// splitting and the text-width estimate used for layout. Not part of the public io API.
#pragma once

#include <fmt/format.h>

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

}  // namespace tpn::io::svg_internal
