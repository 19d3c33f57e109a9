// Layout in pixels for a 640 px canvas: the plot on the left at one scale for both axes, the
// colour bar to its right, title above, axis label and footnote below (placement as in
// svg_plot.cpp). Cells are coloured from a 256-entry viridis lookup table and collected into one
// path per colour, which keeps an 80 × 51 footprint mesh at about 100–250 kB.
// Longer than the usual 400 lines: 30 are the colour table, and validation, layout and the two
// interpolating subdividers (Q4 quads, linear triangles) are one piece that nothing else uses.
#include "io/svg_map.hpp"
#include "io/svg_common.hpp"
#include "io/xml.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <iterator>
#include <limits>
#include <stdexcept>
#include <string_view>

namespace tpn::io {
namespace {

using svg_internal::kCharWidth;
using svg_internal::NiceStep;
using svg_internal::Out;
using svg_internal::SplitLines;
using svg_internal::SvgHeader;
using svg_internal::TickLabel;
using svg_internal::Ticks;

// viridis, by Stéfan van der Walt and Nathaniel J. Smith (2015), released under CC0: the 256 RGB
// entries of `_viridis_data` in matplotlib's lib/matplotlib/_cm_listed.py, each channel rounded to
// 8 bits as matplotlib's to_hex does (round(255 c)). Entry 0 is the colour of the minimum.
constexpr std::array<std::uint32_t, 256> kViridis = {
    0x440154, 0x440256, 0x450457, 0x450559, 0x46075a, 0x46085c, 0x460a5d, 0x460b5e, 0x470d60,
    0x470e61, 0x471063, 0x471164, 0x471365, 0x481467, 0x481668, 0x481769, 0x48186a, 0x481a6c,
    0x481b6d, 0x481c6e, 0x481d6f, 0x481f70, 0x482071, 0x482173, 0x482374, 0x482475, 0x482576,
    0x482677, 0x482878, 0x482979, 0x472a7a, 0x472c7a, 0x472d7b, 0x472e7c, 0x472f7d, 0x46307e,
    0x46327e, 0x46337f, 0x463480, 0x453581, 0x453781, 0x453882, 0x443983, 0x443a83, 0x443b84,
    0x433d84, 0x433e85, 0x423f85, 0x424086, 0x424186, 0x414287, 0x414487, 0x404588, 0x404688,
    0x3f4788, 0x3f4889, 0x3e4989, 0x3e4a89, 0x3e4c8a, 0x3d4d8a, 0x3d4e8a, 0x3c4f8a, 0x3c508b,
    0x3b518b, 0x3b528b, 0x3a538b, 0x3a548c, 0x39558c, 0x39568c, 0x38588c, 0x38598c, 0x375a8c,
    0x375b8d, 0x365c8d, 0x365d8d, 0x355e8d, 0x355f8d, 0x34608d, 0x34618d, 0x33628d, 0x33638d,
    0x32648e, 0x32658e, 0x31668e, 0x31678e, 0x31688e, 0x30698e, 0x306a8e, 0x2f6b8e, 0x2f6c8e,
    0x2e6d8e, 0x2e6e8e, 0x2e6f8e, 0x2d708e, 0x2d718e, 0x2c718e, 0x2c728e, 0x2c738e, 0x2b748e,
    0x2b758e, 0x2a768e, 0x2a778e, 0x2a788e, 0x29798e, 0x297a8e, 0x297b8e, 0x287c8e, 0x287d8e,
    0x277e8e, 0x277f8e, 0x27808e, 0x26818e, 0x26828e, 0x26828e, 0x25838e, 0x25848e, 0x25858e,
    0x24868e, 0x24878e, 0x23888e, 0x23898e, 0x238a8d, 0x228b8d, 0x228c8d, 0x228d8d, 0x218e8d,
    0x218f8d, 0x21908d, 0x21918c, 0x20928c, 0x20928c, 0x20938c, 0x1f948c, 0x1f958b, 0x1f968b,
    0x1f978b, 0x1f988b, 0x1f998a, 0x1f9a8a, 0x1e9b8a, 0x1e9c89, 0x1e9d89, 0x1f9e89, 0x1f9f88,
    0x1fa088, 0x1fa188, 0x1fa187, 0x1fa287, 0x20a386, 0x20a486, 0x21a585, 0x21a685, 0x22a785,
    0x22a884, 0x23a983, 0x24aa83, 0x25ab82, 0x25ac82, 0x26ad81, 0x27ad81, 0x28ae80, 0x29af7f,
    0x2ab07f, 0x2cb17e, 0x2db27d, 0x2eb37c, 0x2fb47c, 0x31b57b, 0x32b67a, 0x34b679, 0x35b779,
    0x37b878, 0x38b977, 0x3aba76, 0x3bbb75, 0x3dbc74, 0x3fbc73, 0x40bd72, 0x42be71, 0x44bf70,
    0x46c06f, 0x48c16e, 0x4ac16d, 0x4cc26c, 0x4ec36b, 0x50c46a, 0x52c569, 0x54c568, 0x56c667,
    0x58c765, 0x5ac864, 0x5cc863, 0x5ec962, 0x60ca60, 0x63cb5f, 0x65cb5e, 0x67cc5c, 0x69cd5b,
    0x6ccd5a, 0x6ece58, 0x70cf57, 0x73d056, 0x75d054, 0x77d153, 0x7ad151, 0x7cd250, 0x7fd34e,
    0x81d34d, 0x84d44b, 0x86d549, 0x89d548, 0x8bd646, 0x8ed645, 0x90d743, 0x93d741, 0x95d840,
    0x98d83e, 0x9bd93c, 0x9dd93b, 0xa0da39, 0xa2da37, 0xa5db36, 0xa8db34, 0xaadc32, 0xaddc30,
    0xb0dd2f, 0xb2dd2d, 0xb5de2b, 0xb8de29, 0xbade28, 0xbddf26, 0xc0df25, 0xc2df23, 0xc5e021,
    0xc8e020, 0xcae11f, 0xcde11d, 0xd0e11c, 0xd2e21b, 0xd5e21a, 0xd8e219, 0xdae319, 0xdde318,
    0xdfe318, 0xe2e418, 0xe5e419, 0xe7e419, 0xeae51a, 0xece51b, 0xefe51c, 0xf1e51d, 0xf4e61e,
    0xf6e620, 0xf8e621, 0xfbe723, 0xfde725,
};

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kCanvasWidth = 640.0;
constexpr double kLeft = 72.0;  // room for y tick labels of up to 5 characters and the y label
constexpr double kMinPlotHeight = 160.0, kMaxPlotHeight = 560.0;
constexpr double kMinTickSpacing = 40.0;  // px between axis ticks
constexpr double kSubCellSize = 6.0;      // px, target edge of an automatic sub-cell
constexpr int kMaxAutoSubdivisions = 16;
constexpr int kMaxSubdivisions = 64;
constexpr int kMaxColourBarIntervals = 6;
constexpr double kBarGap = 20.0, kBarWidth = 16.0;

[[noreturn]] void Invalid(const std::string& what) {
  throw std::invalid_argument("ScalarMapSvg: " + what);
}

bool Finite(const std::array<double, 2>& p) {
  return std::isfinite(p[0]) && std::isfinite(p[1]);
}

template <size_t N>
void CheckIds(const std::vector<std::array<int, N>>& cells, const char* field, size_t points) {
  for (size_t c = 0; c < cells.size(); ++c) {
    for (size_t k = 0; k < N; ++k) {
      const int id = cells[c][k];
      if (id < 0 || static_cast<size_t>(id) >= points) {
        Invalid(fmt::format("{}[{}][{}] = {} is out of range (there are {} points)", field, c, k,
                            id, points));
      }
    }
  }
}

void Validate(const ScalarMap& map) {
  for (size_t i = 0; i < map.points.size(); ++i) {
    if (!Finite(map.points[i])) {
      Invalid(fmt::format("points[{}] = ({}, {}) is not finite", i, map.points[i][0],
                          map.points[i][1]));
    }
  }
  CheckIds(map.quads, "quads", map.points.size());
  CheckIds(map.triangles, "triangles", map.points.size());
  const size_t cells = map.quads.size() + map.triangles.size();
  if (map.point_values.empty() == map.cell_values.empty()) {
    Invalid(
        fmt::format("exactly one of point_values ({} values) and cell_values ({} values) must "
                    "be non-empty",
                    map.point_values.size(), map.cell_values.size()));
  }
  if (!map.point_values.empty() && map.point_values.size() != map.points.size()) {
    Invalid(fmt::format("point_values has {} values for {} points", map.point_values.size(),
                        map.points.size()));
  }
  if (!map.cell_values.empty() && map.cell_values.size() != cells) {
    Invalid(fmt::format("cell_values has {} values for {} cells ({} quads + {} triangles)",
                        map.cell_values.size(), cells, map.quads.size(), map.triangles.size()));
  }
  for (size_t o = 0; o < map.outlines.size(); ++o) {
    if (map.outlines[o].size() < 2) {
      Invalid(
          fmt::format("outlines[{}] has {} point(s), needs at least 2", o, map.outlines[o].size()));
    }
    for (size_t i = 0; i < map.outlines[o].size(); ++i) {
      if (!Finite(map.outlines[o][i])) {
        Invalid(fmt::format("outlines[{}][{}] = ({}, {}) is not finite", o, i,
                            map.outlines[o][i][0], map.outlines[o][i][1]));
      }
    }
  }
  if (std::isinf(map.value_min) || std::isinf(map.value_max)) {
    Invalid(fmt::format("value_min = {} and value_max = {} must be finite or NaN (from the data)",
                        map.value_min, map.value_max));
  }
  if (map.value_min > map.value_max) {
    Invalid(
        fmt::format("value_min = {} is greater than value_max = {}", map.value_min, map.value_max));
  }
  if (map.subdivisions < 0 || map.subdivisions > kMaxSubdivisions) {
    Invalid(fmt::format("subdivisions = {} is outside 0…{} (0 = automatic)", map.subdivisions,
                        kMaxSubdivisions));
  }
  const auto name_char = [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_';
  };
  if (map.id_prefix.empty() || !std::isalpha(static_cast<unsigned char>(map.id_prefix.front())) ||
      !std::all_of(map.id_prefix.begin(), map.id_prefix.end(), name_char)) {
    Invalid(fmt::format("id_prefix = '{}' is not a letter followed by letters, digits, '-' or '_'",
                        map.id_prefix));
  }
}

struct MapLayout {
  double height = 0;
  double left = kLeft, top = 0, plot_width = 0, plot_height = 0;
  double x_lo = 0, x_hi = 0, y_lo = 0, y_hi = 0, scale = 1;  // axis ranges, px per unit
  double step = 1;                                           // axis tick step
  double v_lo = 0, v_hi = 1, v_step = 1;                     // colour range and bar ticks
  std::vector<std::string> v_labels;
  double v_labels_width = 0;  // px, the widest colour bar tick label

  double Bottom() const { return top + plot_height; }
  double Right() const { return left + plot_width; }
  double X(double x) const { return left + (x - x_lo) * scale; }
  double Y(double y) const { return top + (y_hi - y) * scale; }
};

const std::vector<double>& Values(const ScalarMap& map) {
  return map.point_values.empty() ? map.cell_values : map.point_values;
}

void SetValueRange(const ScalarMap& map, MapLayout& l) {
  double lo = kInf;
  double hi = -kInf;
  for (const double v : Values(map)) {
    if (!std::isfinite(v)) continue;
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  if (lo > hi) {  // no finite value
    lo = 0.0;
    hi = 1.0;
  }
  l.v_lo = std::isnan(map.value_min) ? lo : map.value_min;
  l.v_hi = std::isnan(map.value_max) ? hi : map.value_max;
  if (!(l.v_hi - l.v_lo > 1e-9 * std::max(std::abs(l.v_lo), std::abs(l.v_hi)))) {
    l.v_hi = l.v_lo + (l.v_lo != 0.0 ? 0.05 * std::abs(l.v_lo) : 1.0);
  }
  l.v_step = NiceStep((l.v_hi - l.v_lo) / kMaxColourBarIntervals);
  for (const double t : Ticks(l.v_lo, l.v_hi, l.v_step)) {
    l.v_labels.push_back(TickLabel(t, l.v_step));
    l.v_labels_width = std::max(l.v_labels_width,
                                12.0 * kCharWidth * static_cast<double>(l.v_labels.back().size()));
  }
}

void SetGeometry(const ScalarMap& map, MapLayout& l) {
  double x0 = kInf;
  double x1 = -kInf;
  double y0 = kInf;
  double y1 = -kInf;
  const auto extend = [&](const std::array<double, 2>& p) {
    x0 = std::min(x0, p[0]), x1 = std::max(x1, p[0]);
    y0 = std::min(y0, p[1]), y1 = std::max(y1, p[1]);
  };
  for (const auto& p : map.points) extend(p);
  for (const auto& outline : map.outlines) {
    for (const auto& p : outline) extend(p);
  }
  if (x0 > x1) x0 = x1 = y0 = y1 = 0.0;  // no points at all
  if (x1 == x0 && y1 == y0) {            // a single point: one unit around it
    x0 -= 0.5, x1 += 0.5, y0 -= 0.5, y1 += 0.5;
  }
  const double magnitude = std::max({std::abs(x0), std::abs(x1), std::abs(y0), std::abs(y1)});
  const double pad = 0.03 * std::max({x1 - x0, y1 - y0, 1e-9 * magnitude});
  l.x_lo = x0 - pad, l.x_hi = x1 + pad, l.y_lo = y0 - pad, l.y_hi = y1 + pad;

  const double bar_block = kBarGap + kBarWidth + 8.0 + l.v_labels_width + 32.0;
  const double available = kCanvasWidth - kLeft - bar_block;
  l.scale = available / (l.x_hi - l.x_lo);
  l.plot_height = (l.y_hi - l.y_lo) * l.scale;
  if (l.plot_height > kMaxPlotHeight) {  // tall domain: narrower plot, centred
    l.scale = kMaxPlotHeight / (l.y_hi - l.y_lo);
    l.left += 0.5 * (available - (l.x_hi - l.x_lo) * l.scale);
  } else if (l.plot_height < kMinPlotHeight) {  // flat domain: longer y range, centred
    const double grow = 0.5 * (kMinPlotHeight / l.scale - (l.y_hi - l.y_lo));
    l.y_lo -= grow, l.y_hi += grow;
  }
  l.plot_width = (l.x_hi - l.x_lo) * l.scale;
  l.plot_height = (l.y_hi - l.y_lo) * l.scale;
  l.step = NiceStep(kMinTickSpacing / l.scale);
  l.top = map.title.empty() ? 24.0 : 56.0;
  l.height =
      std::ceil(l.Bottom() + 64.0 + 16.0 * static_cast<double>(SplitLines(map.footnote).size()));
}

// The colour table entry of v: floor(256 t) with t = (v − lo)/(hi − lo) clamped to [0, 1].
int ColourIndex(double v, const MapLayout& l) {
  const double t = std::clamp((v - l.v_lo) / (l.v_hi - l.v_lo), 0.0, 1.0);
  return std::min(255, static_cast<int>(t * 256.0));
}

std::string Hex(int index) {
  return fmt::format("#{:06x}", kViridis[static_cast<size_t>(index)]);
}

// Polygons gathered per colour; each becomes one subpath of that colour's <path>.
class ColourBins {
 public:
  ColourBins(const ScalarMap& map, const MapLayout& l) : map_(map), l_(l) {}

  std::string Node(double x, double y) const {
    return fmt::format("{:.1f},{:.1f}", l_.X(x), l_.Y(y));
  }
  // Adds the polygon through `nodes` (formatted by Node) in the colour of `value`, unless the
  // value is not finite or is hidden below the range.
  template <typename... Nodes>
  void Add(double value, const Nodes&... nodes) {
    if (!std::isfinite(value) || (map_.hide_below_min && value < l_.v_lo)) return;
    std::string& d = bins_[static_cast<size_t>(ColourIndex(value, l_))];
    char command = 'M';
    ((d += command, d += nodes, command = ' '), ...);
    d += 'Z';
  }
  void Write(Out out) const {
    fmt::format_to(out, "<g class=\"map\" stroke-width=\"0.5\" stroke-linejoin=\"round\">\n");
    for (size_t i = 0; i < bins_.size(); ++i) {
      if (bins_[i].empty()) continue;
      const std::string colour = Hex(static_cast<int>(i));
      fmt::format_to(out, "<path fill=\"{0}\" stroke=\"{0}\" d=\"{1}\"/>\n", colour, bins_[i]);
    }
    fmt::format_to(out, "</g>\n");
  }

 private:
  const ScalarMap& map_;
  const MapLayout& l_;
  std::array<std::string, 256> bins_;
};

double PixelLength(const ScalarMap& map, const MapLayout& l, int a, int b) {
  const auto& p = map.points[static_cast<size_t>(a)];
  const auto& q = map.points[static_cast<size_t>(b)];
  return l.scale * std::hypot(q[0] - p[0], q[1] - p[1]);
}

int Pieces(const ScalarMap& map, double length_px) {
  if (map.subdivisions > 0) return map.subdivisions;
  return std::clamp(static_cast<int>(std::lround(length_px / kSubCellSize)), 1,
                    kMaxAutoSubdivisions);
}

// One quad of point values: sub-quads on the (ξ, η) grid of the bilinear map, ξ along corner
// 0 → 1, η along 0 → 3; each coloured by the bilinear interpolant at its centre.
void AddPointQuad(const ScalarMap& map, const MapLayout& l, const std::array<int, 4>& q,
                  ColourBins& bins) {
  const int nx =
      Pieces(map, std::max(PixelLength(map, l, q[0], q[1]), PixelLength(map, l, q[3], q[2])));
  const int ny =
      Pieces(map, std::max(PixelLength(map, l, q[0], q[3]), PixelLength(map, l, q[1], q[2])));
  std::array<double, 4> xs{};  // corner coordinates and values
  std::array<double, 4> ys{};
  std::array<double, 4> v{};
  for (size_t k = 0; k < 4; ++k) {
    const auto id = static_cast<size_t>(q[k]);
    xs[k] = map.points[id][0];
    ys[k] = map.points[id][1];
    v[k] = map.point_values[id];
  }
  const auto bilinear = [](const std::array<double, 4>& f, double s, double t) {
    return (1 - s) * (1 - t) * f[0] + s * (1 - t) * f[1] + s * t * f[2] + (1 - s) * t * f[3];
  };
  std::vector<std::string> nodes;  // (nx + 1) × (ny + 1), row j = η
  nodes.reserve(static_cast<size_t>(nx + 1) * static_cast<size_t>(ny + 1));
  for (int j = 0; j <= ny; ++j) {
    for (int i = 0; i <= nx; ++i) {
      const double s = static_cast<double>(i) / nx;
      const double t = static_cast<double>(j) / ny;
      nodes.push_back(bins.Node(bilinear(xs, s, t), bilinear(ys, s, t)));
    }
  }
  const auto node = [&](int i, int j) -> const std::string& {
    return nodes[static_cast<size_t>(j) * static_cast<size_t>(nx + 1) + static_cast<size_t>(i)];
  };
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i < nx; ++i) {
      const double value = bilinear(v, (i + 0.5) / nx, (j + 0.5) / ny);
      bins.Add(value, node(i, j), node(i + 1, j), node(i + 1, j + 1), node(i, j + 1));
    }
  }
}

// One triangle of point values: n² sub-triangles on the barycentric grid (n(n+1)/2 upright,
// n(n−1)/2 inverted), each coloured by the linear interpolant at its centroid.
void AddPointTriangle(const ScalarMap& map, const MapLayout& l, const std::array<int, 3>& tri,
                      ColourBins& bins) {
  const int n = Pieces(
      map, std::max({PixelLength(map, l, tri[0], tri[1]), PixelLength(map, l, tri[1], tri[2]),
                     PixelLength(map, l, tri[2], tri[0])}));
  const auto& p0 = map.points[static_cast<size_t>(tri[0])];
  const auto& p1 = map.points[static_cast<size_t>(tri[1])];
  const auto& p2 = map.points[static_cast<size_t>(tri[2])];
  const double v0 = map.point_values[static_cast<size_t>(tri[0])];
  const double v1 = map.point_values[static_cast<size_t>(tri[1])];
  const double v2 = map.point_values[static_cast<size_t>(tri[2])];
  const auto node = [&](int i, int j) {
    const double s = static_cast<double>(i) / n;
    const double t = static_cast<double>(j) / n;
    return bins.Node(p0[0] + s * (p1[0] - p0[0]) + t * (p2[0] - p0[0]),
                     p0[1] + s * (p1[1] - p0[1]) + t * (p2[1] - p0[1]));
  };
  const auto value = [&](double i, double j) {  // at grid coordinates (i, j)
    return v0 + i / n * (v1 - v0) + j / n * (v2 - v0);
  };
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i + j < n; ++i) {
      bins.Add(value(i + 1.0 / 3.0, j + 1.0 / 3.0), node(i, j), node(i + 1, j), node(i, j + 1));
      if (i + j + 1 < n) {
        bins.Add(value(i + 2.0 / 3.0, j + 2.0 / 3.0), node(i + 1, j), node(i + 1, j + 1),
                 node(i, j + 1));
      }
    }
  }
}

void AddCells(const ScalarMap& map, const MapLayout& l, ColourBins& bins) {
  const auto at = [&](int id) { return map.points[static_cast<size_t>(id)]; };
  const auto node = [&](int id) { return bins.Node(at(id)[0], at(id)[1]); };
  if (!map.point_values.empty()) {
    for (const auto& q : map.quads) AddPointQuad(map, l, q, bins);
    for (const auto& t : map.triangles) AddPointTriangle(map, l, t, bins);
    return;
  }
  size_t c = 0;
  for (const auto& q : map.quads) {
    bins.Add(map.cell_values[c++], node(q[0]), node(q[1]), node(q[2]), node(q[3]));
  }
  for (const auto& t : map.triangles) {
    bins.Add(map.cell_values[c++], node(t[0]), node(t[1]), node(t[2]));
  }
}

void AppendAxes(const ScalarMap& map, const MapLayout& l, Out out) {
  const std::vector<double> xs = Ticks(l.x_lo, l.x_hi, l.step);
  const std::vector<double> ys = Ticks(l.y_lo, l.y_hi, l.step);
  fmt::format_to(out, "<g class=\"grid\" stroke=\"#e3e3e3\" stroke-width=\"1\">\n");
  for (const double x : xs) {
    fmt::format_to(out, "<line x1=\"{0:.1f}\" y1=\"{1:.1f}\" x2=\"{0:.1f}\" y2=\"{2:.1f}\"/>\n",
                   l.X(x), l.top, l.Bottom());
  }
  for (const double y : ys) {
    fmt::format_to(out, "<line x1=\"{1:.1f}\" y1=\"{0:.1f}\" x2=\"{2:.1f}\" y2=\"{0:.1f}\"/>\n",
                   l.Y(y), l.left, l.Right());
  }
  fmt::format_to(out,
                 "</g>\n<g class=\"x-ticks\" font-size=\"12\" fill=\"#444\" "
                 "text-anchor=\"middle\">\n");
  for (const double x : xs) {
    fmt::format_to(out, "<text x=\"{:.1f}\" y=\"{:.1f}\">{}</text>\n", l.X(x), l.Bottom() + 18.0,
                   TickLabel(x, l.step));
  }
  fmt::format_to(
      out, "</g>\n<g class=\"y-ticks\" font-size=\"12\" fill=\"#444\" text-anchor=\"end\">\n");
  for (const double y : ys) {
    fmt::format_to(out, "<text x=\"{:.1f}\" y=\"{:.1f}\" dy=\"0.35em\">{}</text>\n", l.left - 8.0,
                   l.Y(y), TickLabel(y, l.step));
  }
  fmt::format_to(out, "</g>\n");
  fmt::format_to(out,
                 "<text class=\"x-label\" x=\"{:.1f}\" y=\"{:.1f}\" text-anchor=\"middle\" "
                 "font-size=\"13\" fill=\"#222\">{}</text>\n",
                 l.left + 0.5 * l.plot_width, l.Bottom() + 46.0, XmlEscape(map.x_label));
  fmt::format_to(out,
                 "<text class=\"y-label\" transform=\"translate({:.1f},{:.1f}) rotate(-90)\" "
                 "text-anchor=\"middle\" font-size=\"13\" fill=\"#222\">{}</text>\n",
                 l.left - 52.0, l.top + 0.5 * l.plot_height, XmlEscape(map.y_label));
}

void AppendFrameAndOutlines(const ScalarMap& map, const MapLayout& l, Out out) {
  fmt::format_to(out,
                 "<g class=\"outlines\" fill=\"none\" stroke=\"#000000\" stroke-width=\"1.5\" "
                 "stroke-linejoin=\"round\">\n");
  for (const auto& outline : map.outlines) {
    std::string d;
    for (const auto& p : outline) {
      fmt::format_to(std::back_inserter(d), "{}{:.1f},{:.1f}", d.empty() ? "M" : " ", l.X(p[0]),
                     l.Y(p[1]));
    }
    fmt::format_to(out, "<path d=\"{}Z\"/>\n", d);
  }
  fmt::format_to(out, "</g>\n");
  fmt::format_to(out,
                 "<rect class=\"frame\" x=\"{:.1f}\" y=\"{:.1f}\" width=\"{:.1f}\" "
                 "height=\"{:.1f}\" fill=\"none\" stroke=\"#333\" stroke-width=\"1\"/>\n",
                 l.left, l.top, l.plot_width, l.plot_height);
}

// A <linearGradient> through every 8th table entry (and the last) fills the bar bottom to top.
void AppendColourBar(const ScalarMap& map, const MapLayout& l, Out out) {
  fmt::format_to(out,
                 "<defs><linearGradient id=\"{}-viridis\" x1=\"0\" y1=\"1\" x2=\"0\" "
                 "y2=\"0\">\n",
                 map.id_prefix);
  for (int i = 0; i <= 256; i += 8) {
    const int index = std::min(i, 255);
    fmt::format_to(out, "<stop offset=\"{:.4f}\" stop-color=\"{}\"/>\n", index / 255.0, Hex(index));
  }
  fmt::format_to(out, "</linearGradient></defs>\n");
  const double x = l.Right() + kBarGap;
  const auto y = [&](double v) {
    return l.Bottom() - l.plot_height * (v - l.v_lo) / (l.v_hi - l.v_lo);
  };
  fmt::format_to(out,
                 "<g class=\"colorbar\" font-size=\"12\" fill=\"#444\">\n"
                 "<rect x=\"{:.1f}\" y=\"{:.1f}\" width=\"{:.1f}\" height=\"{:.1f}\" "
                 "fill=\"url(#{}-viridis)\" stroke=\"#333\" stroke-width=\"1\"/>\n",
                 x, l.top, kBarWidth, l.plot_height, map.id_prefix);
  const std::vector<double> ticks = Ticks(l.v_lo, l.v_hi, l.v_step);
  for (size_t k = 0; k < ticks.size(); ++k) {
    fmt::format_to(out,
                   "<path d=\"M{0:.1f},{1:.1f}h4\" stroke=\"#333\"/>"
                   "<text x=\"{2:.1f}\" y=\"{1:.1f}\" dy=\"0.35em\">{3}</text>\n",
                   x + kBarWidth, y(ticks[k]), x + kBarWidth + 8.0, l.v_labels[k]);
  }
  fmt::format_to(out,
                 "<text class=\"value-label\" transform=\"translate({:.1f},{:.1f}) rotate(-90)\" "
                 "text-anchor=\"middle\" font-size=\"13\" fill=\"#222\">{}</text>\n</g>\n",
                 x + kBarWidth + 8.0 + l.v_labels_width + 16.0, l.top + 0.5 * l.plot_height,
                 XmlEscape(map.value_label));
}

void AppendTitleAndFootnote(const ScalarMap& map, const MapLayout& l, Out out) {
  if (!map.title.empty()) {
    fmt::format_to(out,
                   "<text class=\"title\" x=\"{:.1f}\" y=\"32\" text-anchor=\"middle\" "
                   "font-size=\"18\" font-weight=\"bold\" fill=\"#222\">{}</text>\n",
                   0.5 * kCanvasWidth, XmlEscape(map.title));
  }
  const std::vector<std::string_view> notes = SplitLines(map.footnote);
  for (size_t i = 0; i < notes.size(); ++i) {
    fmt::format_to(out, "<text x=\"12\" y=\"{:.1f}\" font-size=\"11\" fill=\"#666\">{}</text>\n",
                   l.Bottom() + 68.0 + 16.0 * static_cast<double>(i), XmlEscape(notes[i]));
  }
}

}  // namespace

std::string ScalarMapSvg(const ScalarMap& map) {
  Validate(map);
  MapLayout l;
  SetValueRange(map, l);
  SetGeometry(map, l);
  std::string svg = SvgHeader(kCanvasWidth, l.height, map.title);
  const Out out(svg);
  AppendAxes(map, l, out);
  ColourBins bins(map, l);
  AddCells(map, l, bins);
  bins.Write(out);
  AppendFrameAndOutlines(map, l, out);
  AppendColourBar(map, l, out);
  AppendTitleAndFootnote(map, l, out);
  svg += "</svg>\n";
  return svg;
}

}  // namespace tpn::io
