// ScalarMapSvg: a well-formed standalone SVG with the title, axis labels and colour bar; one
// polygon per cell (cell values) or n² per cell (point values), coloured by the interpolated
// value; viridis' end colours at the range ends; hide_below_min; equal aspect ratio; nice ticks;
// byte-identical output; bounded size; std::invalid_argument for each kind of bad input; ids
// prefixed for pages that inline several maps.
// The XML reader at the top also serves the queries (elements by parent class, attributes); it is
// local because svg_plot_test.cpp keeps its tag-balance check in an anonymous namespace — the two
// could move into io_test_support.hpp together.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <map>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "io/svg_map.hpp"

namespace tpn::io {
namespace {

// ---- A small XML reader for the generated SVG -------------------------------------------------

struct Element {
  std::string name;
  std::map<std::string, std::string> attributes;
  int parent = -1;   // index into the element list, -1 for the root
  std::string text;  // character data directly inside

  std::string Attr(const std::string& key) const {
    const auto it = attributes.find(key);
    return it == attributes.end() ? std::string() : it->second;
  }
};

// Reads an XML declaration and one root element with nested elements, attributes in double
// quotes and character data; entity references must be one of the five predefined ones. Throws
// std::runtime_error saying what is wrong (all the writer can emit; no comments or CDATA).
class XmlReader {
 public:
  explicit XmlReader(const std::string& xml) : s_(xml) {
    if (s_.compare(0, 5, "<?xml") == 0) {
      const size_t end = s_.find("?>");
      if (end == std::string::npos) Fail("unterminated XML declaration");
      i_ = end + 2;
    }
    SkipSpace();
    ReadElement(-1);
    SkipSpace();
    if (i_ != s_.size()) Fail("content after the root element");
  }
  const std::vector<Element>& Elements() const { return elements_; }

 private:
  [[noreturn]] void Fail(const std::string& why) const {
    throw std::runtime_error(why + " at offset " + std::to_string(i_));
  }
  void SkipSpace() {
    while (i_ < s_.size() && std::isspace(static_cast<unsigned char>(s_[i_]))) ++i_;
  }
  std::string Name() {
    const size_t start = i_;
    while (i_ < s_.size() && (std::isalnum(static_cast<unsigned char>(s_[i_])) ||
                              std::string_view("_:.-").find(s_[i_]) != std::string_view::npos)) {
      ++i_;
    }
    if (i_ == start || std::isdigit(static_cast<unsigned char>(s_[start]))) Fail("bad name");
    return s_.substr(start, i_ - start);
  }
  void CheckCharacterData(std::string_view text) const {
    for (size_t at = text.find('&'); at != std::string_view::npos; at = text.find('&', at + 1)) {
      bool known = false;
      for (const std::string_view entity : {"&amp;", "&lt;", "&gt;", "&quot;", "&apos;"}) {
        known = known || text.substr(at, entity.size()) == entity;
      }
      if (!known) Fail("unknown entity or bare '&' in \"" + std::string(text) + "\"");
    }
    if (text.find('<') != std::string_view::npos) Fail("'<' in character data");
  }
  void ReadElement(int parent) {
    if (i_ >= s_.size() || s_[i_] != '<') Fail("expected '<'");
    ++i_;
    const int index = static_cast<int>(elements_.size());
    elements_.push_back({Name(), {}, parent, {}});
    for (;;) {
      SkipSpace();
      if (s_.compare(i_, 2, "/>") == 0) {
        i_ += 2;
        return;
      }
      if (i_ < s_.size() && s_[i_] == '>') break;
      const std::string key = Name();
      if (s_.compare(i_, 2, "=\"") != 0) Fail("attribute " + key + " without =\"");
      const size_t end = s_.find('"', i_ + 2);
      if (end == std::string::npos) Fail("unterminated attribute " + key);
      const std::string value = s_.substr(i_ + 2, end - i_ - 2);
      CheckCharacterData(value);
      if (!elements_[static_cast<size_t>(index)].attributes.emplace(key, value).second) {
        Fail("duplicate attribute " + key);
      }
      i_ = end + 1;
    }
    ++i_;  // '>'
    for (;;) {
      if (i_ >= s_.size()) Fail("unclosed <" + elements_[static_cast<size_t>(index)].name + ">");
      if (s_.compare(i_, 2, "</") == 0) {
        i_ += 2;
        if (Name() != elements_[static_cast<size_t>(index)].name) Fail("mismatched end tag");
        SkipSpace();
        if (i_ >= s_.size() || s_[i_] != '>') Fail("expected '>'");
        ++i_;
        return;
      }
      if (s_[i_] == '<') {
        ReadElement(index);
        continue;
      }
      const size_t end = std::min(s_.find('<', i_), s_.size());
      const std::string text = s_.substr(i_, end - i_);
      CheckCharacterData(text);
      elements_[static_cast<size_t>(index)].text += text;
      i_ = end;
    }
  }

  const std::string& s_;
  size_t i_ = 0;
  std::vector<Element> elements_;
};

std::string XmlProblem(const std::string& xml) {
  try {
    XmlReader reader(xml);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return {};
}

// Elements named `name` whose parent has class `parent_class` (any parent if empty).
std::vector<Element> Find(const std::string& svg, const std::string& name,
                          const std::string& parent_class = "") {
  const XmlReader reader(svg);
  const std::vector<Element>& all = reader.Elements();
  std::vector<Element> found;
  for (const Element& e : all) {
    if (e.name != name) continue;
    if (!parent_class.empty() &&
        (e.parent < 0 || all[static_cast<size_t>(e.parent)].Attr("class") != parent_class)) {
      continue;
    }
    found.push_back(e);
  }
  return found;
}

using Polygon = std::vector<std::array<double, 2>>;

// The polygons of a path written as "Mx,y x,y …Z" subpaths.
std::vector<Polygon> Polygons(const std::string& d) {
  std::vector<Polygon> polygons;
  size_t at = 0;
  while ((at = d.find('M', at)) != std::string::npos) {
    const size_t end = d.find('Z', at);
    Polygon polygon;
    std::string_view rest(d.data() + at + 1, end - at - 1);
    while (!rest.empty()) {
      const size_t space = rest.find(' ');
      const std::string pair(rest.substr(0, space));
      const size_t comma = pair.find(',');
      polygon.push_back({std::stod(pair.substr(0, comma)), std::stod(pair.substr(comma + 1))});
      rest.remove_prefix(space == std::string_view::npos ? rest.size() : space + 1);
    }
    polygons.push_back(polygon);
    at = end;
  }
  return polygons;
}

// All filled polygons of the map with their colour.
std::vector<std::pair<std::string, Polygon>> MapPolygons(const std::string& svg) {
  std::vector<std::pair<std::string, Polygon>> out;
  for (const Element& path : Find(svg, "path", "map")) {
    EXPECT_EQ(path.Attr("fill"), path.Attr("stroke")) << "seams are closed in the fill colour";
    for (Polygon& p : Polygons(path.Attr("d"))) out.emplace_back(path.Attr("fill"), std::move(p));
  }
  return out;
}

std::map<std::string, size_t> ColourCounts(const std::string& svg) {
  std::map<std::string, size_t> counts;
  for (const auto& [colour, polygon] : MapPolygons(svg)) ++counts[colour];
  return counts;
}

struct Extent {
  double x0 = INFINITY, x1 = -INFINITY, y0 = INFINITY, y1 = -INFINITY;
  double Width() const { return x1 - x0; }
  double Height() const { return y1 - y0; }
};

Extent PixelExtent(const std::vector<std::pair<std::string, Polygon>>& polygons) {
  Extent e;
  for (const auto& [colour, polygon] : polygons) {
    for (const auto& p : polygon) {
      e.x0 = std::min(e.x0, p[0]), e.x1 = std::max(e.x1, p[0]);
      e.y0 = std::min(e.y0, p[1]), e.y1 = std::max(e.y1, p[1]);
    }
  }
  return e;
}

// ---- Example maps -----------------------------------------------------------------------------

constexpr const char* kMinColour = "#440154";  // viridis, first and last of matplotlib's table
constexpr const char* kMaxColour = "#fde725";

// A structured grid of nx × ny quads over [0, width] × [0, height], point ids row by row.
ScalarMap Grid(int nx, int ny, double width, double height) {
  ScalarMap map;
  for (int j = 0; j <= ny; ++j) {
    for (int i = 0; i <= nx; ++i) map.points.push_back({width * i / nx, height * j / ny});
  }
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i < nx; ++i) {
      const int a = j * (nx + 1) + i;
      map.quads.push_back({a, a + 1, a + nx + 2, a + nx + 1});
    }
  }
  return map;
}

// Two quads and a triangle with one value per cell: 0, 5 and 10 kPa.
ScalarMap ThreeCells() {
  ScalarMap map;
  map.title = "Footprint, 2920 N: vertical contact stress";
  map.value_label = "vertical stress (kPa)";
  map.points = {{0, 0}, {10, 0}, {20, 0}, {0, 10}, {10, 10}, {20, 10}, {30, 5}};
  map.quads = {{0, 1, 4, 3}, {1, 2, 5, 4}};
  map.triangles = {{2, 6, 5}};
  map.cell_values = {0.0, 5.0, 10.0};
  return map;
}

// An elliptic contact-stress field over a grid of (nx + 1) × (ny + 1) points, zero outside the
// ellipse, with the ellipse as outline.
ScalarMap Footprint(int nx, int ny) {
  ScalarMap map = Grid(nx, ny, 200.0, 130.0);
  map.title = "Footprint, 2920 N: vertical contact stress";
  map.value_label = "vertical stress (kPa)";
  map.footnote = "Mesh 80 × 51, Q4 interpolation\nblank: below 1 kPa";
  for (const auto& p : map.points) {
    const double r = std::pow((p[0] - 100.0) / 80.0, 2) + std::pow((p[1] - 65.0) / 50.0, 2);
    map.point_values.push_back(std::max(0.0, 350.0 * (1.0 - r)));
  }
  std::vector<std::array<double, 2>> edge;
  for (int k = 0; k < 72; ++k) {
    const double a = 2.0 * M_PI * k / 72;
    edge.push_back({100.0 + 80.0 * std::cos(a), 65.0 + 50.0 * std::sin(a)});
  }
  map.outlines = {edge};
  return map;
}

// ---- Tests ------------------------------------------------------------------------------------

TEST(ScalarMapSvg, IsWellFormedStandaloneSvg) {
  const std::string svg = ScalarMapSvg(ThreeCells());
  EXPECT_EQ(svg.rfind("<?xml version=\"1.0\"", 0), 0u);
  EXPECT_NE(svg.find("<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"640\""), std::string::npos);
  EXPECT_EQ(svg.substr(svg.size() - 7), "</svg>\n");
  EXPECT_EQ(XmlProblem(svg), "");
  EXPECT_EQ(XmlReader(svg).Elements().front().name, "svg");
  EXPECT_EQ(XmlProblem(ScalarMapSvg(Footprint(20, 12))), "");
}

TEST(ScalarMapSvg, XmlReaderRejectsMalformedText) {  // the check above can fail
  EXPECT_NE(XmlProblem("<svg><g></svg>"), "");
  EXPECT_NE(XmlProblem("<svg><text>a & b</text></svg>"), "");
  EXPECT_NE(XmlProblem("<svg x=\"1\" x=\"2\"/>"), "");
  EXPECT_NE(XmlProblem("<svg/><svg/>"), "");
  EXPECT_EQ(XmlProblem("<svg a=\"&lt;\"><g/>t &amp; u</svg>"), "");
}

TEST(ScalarMapSvg, ContainsEscapedTitleAxisLabelsColourBarLabelAndFootnote) {
  ScalarMap map = ThreeCells();
  map.title = "Stress <σ_zz> & friends";
  map.x_label = "x (mm), rolling";
  map.y_label = "y (mm), lateral";
  map.value_label = "\"vertical\" stress (kPa)";
  map.footnote = "line one\nline two";
  const std::string svg = ScalarMapSvg(map);
  EXPECT_EQ(XmlProblem(svg), "");
  EXPECT_NE(svg.find("Stress &lt;σ_zz&gt; &amp; friends"), std::string::npos);
  std::map<std::string, std::string> texts;  // class → text
  std::vector<std::string> all;
  for (const Element& t : Find(svg, "text")) {
    texts[t.Attr("class")] = t.text;
    all.push_back(t.text);
  }
  EXPECT_EQ(texts["title"], "Stress &lt;σ_zz&gt; &amp; friends");
  EXPECT_EQ(texts["x-label"], "x (mm), rolling");
  EXPECT_EQ(texts["y-label"], "y (mm), lateral");
  EXPECT_EQ(texts["value-label"], "&quot;vertical&quot; stress (kPa)");
  EXPECT_EQ(std::count(all.begin(), all.end(), "line one"), 1);
  EXPECT_EQ(std::count(all.begin(), all.end(), "line two"), 1);
  EXPECT_EQ(Find(svg, "title").front().text, "Stress &lt;σ_zz&gt; &amp; friends");
}

TEST(ScalarMapSvg, CellValuesDrawOneFlatPolygonPerCell) {
  const auto polygons = MapPolygons(ScalarMapSvg(ThreeCells()));
  ASSERT_EQ(polygons.size(), 3u);
  size_t quads = 0, triangles = 0;
  for (const auto& [colour, polygon] : polygons) {
    quads += polygon.size() == 4;
    triangles += polygon.size() == 3;
  }
  EXPECT_EQ(quads, 2u);
  EXPECT_EQ(triangles, 1u);
}

TEST(ScalarMapSvg, RangeEndsTakeViridisEndColoursAndOutsideValuesClamp) {
  const std::map<std::string, size_t> counts = ColourCounts(ScalarMapSvg(ThreeCells()));
  EXPECT_EQ(counts, (std::map<std::string, size_t>{
                        {kMinColour, 1}, {"#21918c", 1}, {kMaxColour, 1}}));  // 0, 5, 10 kPa

  ScalarMap map = ThreeCells();
  map.value_min = 2.0;  // 0 is below: clamped to the first colour
  map.value_max = 4.0;  // 5 and 10 are above: the last colour
  EXPECT_EQ(ColourCounts(ScalarMapSvg(map)),
            (std::map<std::string, size_t>{{kMinColour, 1}, {kMaxColour, 2}}));
}

TEST(ScalarMapSvg, PointValuesSplitEachCellIntoSubdivisionsSquared) {
  ScalarMap map = ThreeCells();
  map.cell_values.clear();
  map.point_values = {0, 1, 2, 3, 4, 5, 6};
  for (const int n : {1, 3, 5}) {
    map.subdivisions = n;
    const auto polygons = MapPolygons(ScalarMapSvg(map));
    EXPECT_EQ(polygons.size(), static_cast<size_t>(3 * n * n)) << "n = " << n;
    for (const auto& [colour, polygon] : polygons) {
      EXPECT_TRUE(polygon.size() == 4 || polygon.size() == 3);
    }
  }
}

TEST(ScalarMapSvg, SubCellsTakeTheInterpolatedValueAtTheirCentre) {
  ScalarMap quad;  // values 0 on the left edge, 10 on the right: linear in ξ
  quad.points = {{0, 0}, {10, 0}, {10, 10}, {0, 10}};
  quad.quads = {{0, 1, 2, 3}};
  quad.point_values = {0.0, 10.0, 10.0, 0.0};
  quad.subdivisions = 2;  // centres at 2.5 and 7.5 → entries 64 and 192
  EXPECT_EQ(ColourCounts(ScalarMapSvg(quad)),
            (std::map<std::string, size_t>{{"#3b528b", 2}, {"#5ec962", 2}}));

  ScalarMap triangle;  // one sub-triangle: the centroid value (0 + 0 + 10) / 3 → entry 85
  triangle.points = {{0, 0}, {10, 0}, {0, 10}};
  triangle.triangles = {{0, 1, 2}};
  triangle.point_values = {0.0, 0.0, 10.0};
  triangle.subdivisions = 1;
  EXPECT_EQ(ColourCounts(ScalarMapSvg(triangle)), (std::map<std::string, size_t>{{"#31688e", 1}}));
}

TEST(ScalarMapSvg, AutomaticSubdivisionGivesSubCellsOfAFewPixels) {
  ScalarMap map = Footprint(5, 4);  // a coarse mesh: large cells get split
  const auto polygons = MapPolygons(ScalarMapSvg(map));
  EXPECT_GT(polygons.size(), 20u * 16u);
  for (const auto& [colour, polygon] : polygons) {
    const Extent e = PixelExtent({{colour, polygon}});
    EXPECT_LE(std::max(e.Width(), e.Height()), 9.5);
    EXPECT_GE(std::max(e.Width(), e.Height()), 3.5);
  }
}

TEST(ScalarMapSvg, HideBelowMinBlanksCellsUnderTheRange) {
  ScalarMap map = ThreeCells();
  map.value_min = 5.0;  // 0 is below, 5 (equal) is drawn
  map.hide_below_min = true;
  EXPECT_EQ(ColourCounts(ScalarMapSvg(map)),
            (std::map<std::string, size_t>{{kMinColour, 1}, {kMaxColour, 1}}));
  map.hide_below_min = false;
  EXPECT_EQ(MapPolygons(ScalarMapSvg(map)).size(), 3u);

  // Point values: the left quad is all zero, the right one rises 0 → 10 across; with 4 × 4
  // sub-cells the right quad's first column (centre value 1.25) is below 3, the rest is drawn.
  ScalarMap field = Grid(2, 1, 20.0, 10.0);
  field.point_values = {0.0, 0.0, 10.0, 0.0, 0.0, 10.0};
  field.subdivisions = 4;
  field.value_min = 3.0;
  field.hide_below_min = true;
  const auto polygons = MapPolygons(ScalarMapSvg(field));
  EXPECT_EQ(polygons.size(), 12u);
  field.hide_below_min = false;
  EXPECT_EQ(MapPolygons(ScalarMapSvg(field)).size(), 32u);
}

TEST(ScalarMapSvg, NonFiniteValuesDrawNothing) {
  ScalarMap map = ThreeCells();
  map.cell_values[1] = NAN;
  EXPECT_EQ(ColourCounts(ScalarMapSvg(map)),
            (std::map<std::string, size_t>{{kMinColour, 1}, {kMaxColour, 1}}));
}

TEST(ScalarMapSvg, KeepsEqualAspectRatio) {
  for (const auto& [width, height] : std::vector<std::array<double, 2>>{
           {200.0, 100.0}, {100.0, 300.0}, {500.0, 20.0}, {1.0, 1.0}}) {
    ScalarMap map = Grid(4, 2, width, height);
    map.cell_values.assign(map.quads.size(), 1.0);
    const Extent e = PixelExtent(MapPolygons(ScalarMapSvg(map)));
    EXPECT_NEAR(e.Width(), e.Height() * width / height, 1.0) << width << " × " << height;
    EXPECT_GE(e.Width(), 100.0) << "the map uses the canvas";
    EXPECT_LE(e.x1, 640.0);
  }
}

TEST(ScalarMapSvg, AxesShareANiceTickStepWithGridLines) {
  const std::string svg = ScalarMapSvg(Footprint(10, 6));
  for (const std::string axis : {"x-ticks", "y-ticks"}) {
    std::vector<double> ticks;
    for (const Element& t : Find(svg, "text", axis)) ticks.push_back(std::stod(t.text));
    ASSERT_GE(ticks.size(), 3u) << axis;
    std::sort(ticks.begin(), ticks.end());
    const double step = ticks[1] - ticks[0];
    EXPECT_DOUBLE_EQ(step, 20.0) << axis << ": 200 mm over ~400 px at ≥ 40 px per tick";
    for (size_t k = 1; k < ticks.size(); ++k) EXPECT_DOUBLE_EQ(ticks[k] - ticks[k - 1], step);
  }
  EXPECT_EQ(Find(svg, "line", "grid").size(),
            Find(svg, "text", "x-ticks").size() + Find(svg, "text", "y-ticks").size());
}

TEST(ScalarMapSvg, ColourBarShowsViridisWithTicksOverTheRange) {
  const std::string svg = ScalarMapSvg(Footprint(10, 6));  // 0 … 350 kPa
  const std::vector<Element> stops = Find(svg, "stop");
  ASSERT_EQ(stops.size(), 33u);
  EXPECT_EQ(stops.front().Attr("offset"), "0.0000");
  EXPECT_EQ(stops.front().Attr("stop-color"), kMinColour);
  EXPECT_EQ(stops.back().Attr("offset"), "1.0000");
  EXPECT_EQ(stops.back().Attr("stop-color"), kMaxColour);
  const std::vector<Element> bar = Find(svg, "rect", "colorbar");
  ASSERT_EQ(bar.size(), 1u);
  EXPECT_EQ(bar.front().Attr("fill"), "url(#tpn-viridis)");
  std::vector<std::string> labels;
  for (const Element& t : Find(svg, "text", "colorbar")) {
    if (t.Attr("class").empty()) labels.push_back(t.text);
  }
  EXPECT_EQ(labels, (std::vector<std::string>{"0", "100", "200", "300"}));
}

TEST(ScalarMapSvg, OutlinesAreDrawnInBlackOnTop) {
  ScalarMap map = Footprint(10, 6);
  map.outlines.push_back({{10.0, 10.0}, {30.0, 10.0}, {30.0, 20.0}});
  const std::string svg = ScalarMapSvg(map);
  const std::vector<Element> outlines = Find(svg, "path", "outlines");
  ASSERT_EQ(outlines.size(), 2u);
  EXPECT_EQ(Polygons(outlines[0].Attr("d")).front().size(), 72u);
  EXPECT_EQ(Polygons(outlines[1].Attr("d")).front().size(), 3u);
  EXPECT_GT(svg.find("class=\"outlines\" fill=\"none\" stroke=\"#000000\""),
            svg.find("class=\"map\""));
}

TEST(ScalarMapSvg, EqualMapsGiveByteIdenticalText) {
  const ScalarMap map = Footprint(20, 12);
  const ScalarMap copy = map;
  EXPECT_EQ(ScalarMapSvg(map), ScalarMapSvg(copy));
  EXPECT_EQ(ScalarMapSvg(ThreeCells()), ScalarMapSvg(ThreeCells()));
}

TEST(ScalarMapSvg, FineFootprintMeshStaysWellUnderOneMegabyte) {
  ScalarMap map = Footprint(79, 50);  // 80 × 51 points
  const size_t drawn_everywhere = ScalarMapSvg(map).size();
  map.value_min = 1.0;
  map.hide_below_min = true;
  const std::string svg = ScalarMapSvg(map);
  EXPECT_LT(drawn_everywhere, 500'000u);
  EXPECT_LT(svg.size(), drawn_everywhere);
  EXPECT_EQ(XmlProblem(svg), "");
  EXPECT_GE(MapPolygons(svg).size(), 79u * 50u / 2u);  // the patch covers most of the mesh
}

TEST(ScalarMapSvg, DegenerateDomainsAndRangesStillGiveAWellFormedMap) {
  ScalarMap point;  // one point, one collapsed quad, a constant value
  point.points = {{5.0, 5.0}};
  point.quads = {{0, 0, 0, 0}};
  point.cell_values = {2.0};
  EXPECT_EQ(XmlProblem(ScalarMapSvg(point)), "");
  EXPECT_EQ(ColourCounts(ScalarMapSvg(point)), (std::map<std::string, size_t>{{kMinColour, 1}}));

  ScalarMap line = Grid(4, 1, 100.0, 0.0);  // zero height
  line.point_values.assign(line.points.size(), 0.0);
  EXPECT_EQ(XmlProblem(ScalarMapSvg(line)), "");

  ScalarMap far = Grid(2, 2, 1e-3, 1e-3);  // tiny cells far from the origin, a tiny value range
  for (auto& p : far.points) p = {p[0] + 1e12, p[1] - 1e12};
  for (size_t i = 0; i < far.points.size(); ++i) far.point_values.push_back(1e9 + 1e-9 * i);
  const std::string svg = ScalarMapSvg(far);
  EXPECT_EQ(XmlProblem(svg), "");
  EXPECT_LT(svg.size(), 100'000u);

  ScalarMap blank = ThreeCells();  // no finite value: nothing drawn, range 0 … 1
  blank.cell_values.assign(3, NAN);
  EXPECT_TRUE(MapPolygons(ScalarMapSvg(blank)).empty());
}

// ---- Invalid input ----------------------------------------------------------------------------

void ExpectInvalid(const std::function<void(ScalarMap&)>& spoil, const std::string& piece) {
  ScalarMap map = ThreeCells();
  spoil(map);
  try {
    ScalarMapSvg(map);
    ADD_FAILURE() << "expected std::invalid_argument containing \"" << piece << "\"";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(piece), std::string::npos) << e.what();
  }
}

TEST(ScalarMapSvg, InvalidInputThrowsInvalidArgumentNamingTheField) {
  ExpectInvalid([](ScalarMap& m) { m.quads[1][2] = 7; },
                "quads[1][2] = 7 is out of range (there are 7 points)");
  ExpectInvalid([](ScalarMap& m) { m.triangles[0][0] = -1; }, "triangles[0][0] = -1");
  ExpectInvalid([](ScalarMap& m) { m.point_values.assign(7, 1.0); },
                "exactly one of point_values (7 values) and cell_values (3 values)");
  ExpectInvalid([](ScalarMap& m) { m.cell_values.clear(); }, "exactly one of point_values");
  ExpectInvalid(
      [](ScalarMap& m) {
        m.cell_values.clear();
        m.point_values.assign(6, 1.0);
      },
      "point_values has 6 values for 7 points");
  ExpectInvalid([](ScalarMap& m) { m.cell_values.push_back(1.0); },
                "cell_values has 4 values for 3 cells (2 quads + 1 triangles)");
  ExpectInvalid([](ScalarMap& m) { m.points[4][1] = NAN; }, "points[4] = (10, nan) is not finite");
  ExpectInvalid([](ScalarMap& m) { m.points[0][0] = INFINITY; }, "points[0] = (inf, 0)");
  ExpectInvalid(
      [](ScalarMap& m) {
        m.outlines = {{{0.0, 0.0}, {1.0, NAN}}};
      },
      "outlines[0][1] = (1, nan) is not finite");
  ExpectInvalid(
      [](ScalarMap& m) {
        m.outlines = {{{0.0, 0.0}}};
      },
      "outlines[0] has 1 point(s), needs at least 2");
  ExpectInvalid(
      [](ScalarMap& m) {
        m.value_min = 3.0;
        m.value_max = 2.0;
      },
      "value_min = 3 is greater than value_max = 2");
  ExpectInvalid([](ScalarMap& m) { m.value_max = INFINITY; }, "must be finite or NaN");
  ExpectInvalid([](ScalarMap& m) { m.subdivisions = -1; }, "subdivisions = -1 is outside");
  ExpectInvalid([](ScalarMap& m) { m.id_prefix = "1map"; }, "id_prefix = '1map' is not a letter");
  ExpectInvalid([](ScalarMap& m) { m.id_prefix = "a b"; }, "id_prefix = 'a b'");
  ExpectInvalid([](ScalarMap& m) { m.id_prefix.clear(); }, "id_prefix = ''");
}

// Two maps inlined in one HTML page (the run report) must not share an element id.
TEST(ScalarMapSvg, IdPrefixNamesTheColourBarGradient) {
  ScalarMap map = Footprint(10, 6);
  map.id_prefix = "spl-2";
  const std::string svg = ScalarMapSvg(map);
  EXPECT_EQ(Find(svg, "rect", "colorbar").front().Attr("fill"), "url(#spl-2-viridis)");
  EXPECT_NE(svg.find("<linearGradient id=\"spl-2-viridis\""), std::string::npos);
  EXPECT_EQ(svg.find("tpn-viridis"), std::string::npos);
}

}  // namespace
}  // namespace tpn::io
