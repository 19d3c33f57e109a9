// VTK XML output (engine/io/vtk): a .vtu UnstructuredGrid and a .pvd collection, parsed back for
// well-formedness and counts.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "io/vtk.hpp"
#include "io_test_support.hpp"

namespace tpn::io {
namespace {

using VtkFiles = testing::ScratchDir;

// Checks that every tag closes in order (declarations, comments and self-closing tags aside) and
// that quoted attribute values are balanced. Returns the first problem, or "".
std::string XmlProblem(const std::string& xml) {
  std::vector<std::string> open;
  std::size_t pos = 0;
  while ((pos = xml.find('<', pos)) != std::string::npos) {
    const std::size_t end = xml.find('>', pos);
    if (end == std::string::npos) return "unterminated tag";
    const std::string tag = xml.substr(pos + 1, end - pos - 1);
    pos = end + 1;
    if (std::count(tag.begin(), tag.end(), '"') % 2 != 0)
      return "unbalanced quotes in <" + tag + ">";
    if (tag.empty() || tag[0] == '?' || tag[0] == '!') continue;
    const std::string name =
        tag.substr(tag[0] == '/' ? 1 : 0, tag.find_first_of(" /", 1) - (tag[0] == '/' ? 1 : 0));
    if (tag.back() == '/') continue;
    if (tag[0] == '/') {
      if (open.empty() || open.back() != name) return "</" + name + "> closes nothing open";
      open.pop_back();
    } else {
      open.push_back(name);
    }
  }
  return open.empty() ? "" : "<" + open.back() + "> never closed";
}

// The whitespace-separated values of the DataArray named `name`.
std::vector<std::string> ArrayValues(const std::string& xml, const std::string& name) {
  const std::size_t at = xml.find("Name=\"" + name + "\"");
  if (at == std::string::npos) return {};
  const std::size_t begin = xml.find('>', at) + 1;
  const std::size_t end = xml.find("</DataArray>", begin);
  std::istringstream in(xml.substr(begin, end - begin));
  std::vector<std::string> values;
  for (std::string v; in >> v;) values.push_back(v);
  return values;
}

std::string Attribute(const std::string& xml, const std::string& name) {
  const std::size_t at = xml.find(name + "=\"");
  if (at == std::string::npos) return {};
  const std::size_t begin = at + name.size() + 2;
  return xml.substr(begin, xml.find('"', begin) - begin);
}

// Two quads and a triangle on 7 points, with a group per cell and point data.
VtuGrid SmallGrid() {
  VtuGrid g;
  g.points = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {0, 1, 0}, {1, 1, 0}, {2, 1, 0}, {1, 2, 0.5}};
  g.quads = {{0, 1, 4, 3}, {1, 2, 5, 4}};
  g.triangles = {{3, 4, 6}};
  g.cell_ints = {{"group", {0, 1, 2}}};
  g.point_scalars = {{"pressure_Pa", {0, 1, 2, 3, 4, 5, 6.25}}};
  g.point_vectors = {{"displacement_m", std::vector<std::array<double, 3>>(7, {0.1, -0.2, 1e-7})}};
  return g;
}

TEST(Vtu, IsWellFormedXmlWithTheRightCounts) {
  const std::string xml = FormatVtu(SmallGrid());
  EXPECT_EQ(XmlProblem(xml), "") << xml;
  EXPECT_EQ(Attribute(xml, "NumberOfPoints"), "7");
  EXPECT_EQ(Attribute(xml, "NumberOfCells"), "3");
  EXPECT_EQ(ArrayValues(xml, "connectivity").size(), 11u);  // 4 + 4 + 3 corner ids
  EXPECT_EQ(ArrayValues(xml, "offsets"), (std::vector<std::string>{"4", "8", "11"}));
  // VTK_QUAD = 9, VTK_TRIANGLE = 5.
  EXPECT_EQ(ArrayValues(xml, "types"), (std::vector<std::string>{"9", "9", "5"}));
  EXPECT_EQ(ArrayValues(xml, "group"), (std::vector<std::string>{"0", "1", "2"}));
  EXPECT_EQ(ArrayValues(xml, "pressure_Pa").size(), 7u);
  EXPECT_EQ(ArrayValues(xml, "displacement_m").size(), 21u);
  EXPECT_EQ(ArrayValues(xml, "pressure_Pa").back(), "6.25");  // shortest round-trip form
  EXPECT_EQ(ArrayValues(xml, "displacement_m")[2], "1e-07");
  EXPECT_NE(xml.find("<CellData>"), std::string::npos);
  EXPECT_NE(xml.find("<PointData>"), std::string::npos);
}

TEST_F(VtkFiles, WrittenFileIsTheFormattedTextAndDeterministic) {
  const VtuGrid grid = SmallGrid();
  WriteVtu(Path("mesh.vtu"), grid);
  EXPECT_EQ(testing::ReadText(Path("mesh.vtu")), FormatVtu(grid));
  EXPECT_EQ(FormatVtu(grid), FormatVtu(SmallGrid()));
}

TEST_F(VtkFiles, InconsistentGridIsRefusedNamingTheArray) {
  VtuGrid grid = SmallGrid();
  grid.cell_ints[0].values.pop_back();
  testing::ExpectInputError([&] { WriteVtu(Path("bad.vtu"), grid); },
                            {"bad.vtu", "array 'group' has 2 values, expected 3"});
  EXPECT_FALSE(std::filesystem::exists(Path("bad.vtu")));
  grid = SmallGrid();
  grid.triangles[0][2] = 7;
  EXPECT_NE(grid.Problem().find("triangle corner id 7"), std::string::npos) << grid.Problem();
}

TEST(Vtu, NamesAreEscapedAndEmptySectionsLeftOut) {
  VtuGrid g;
  g.points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  g.triangles = {{0, 1, 2}};
  g.cell_ints = {{"a<b & \"c\"", {3}}};
  const std::string xml = FormatVtu(g);
  EXPECT_EQ(XmlProblem(xml), "") << xml;
  EXPECT_NE(xml.find("Name=\"a&lt;b &amp; &quot;c&quot;\""), std::string::npos) << xml;
  EXPECT_EQ(xml.find("<PointData>"), std::string::npos);
}

TEST_F(VtkFiles, PvdListsEveryFileWithItsTimeInOrder) {
  const std::vector<PvdEntry> entries = {{0.0, "frames/step_0000.vtu"},
                                         {2e-5, "frames/step_0001.vtu"},
                                         {4e-5, "frames/step_0002.vtu"}};
  WritePvd(Path("run.pvd"), entries);
  const std::string xml = testing::ReadText(Path("run.pvd"));
  EXPECT_EQ(XmlProblem(xml), "") << xml;
  EXPECT_NE(xml.find("type=\"Collection\""), std::string::npos);
  std::size_t count = 0, pos = 0, last = 0;
  while ((pos = xml.find("<DataSet", pos)) != std::string::npos) {
    ++count;
    last = pos++;
  }
  EXPECT_EQ(count, 3u);
  EXPECT_LT(xml.find("step_0000.vtu"), xml.find("step_0001.vtu"));
  EXPECT_NE(
      xml.find("timestep=\"4e-05\" group=\"\" part=\"0\" file=\"frames/step_0002.vtu\"", last),
      std::string::npos)
      << xml;
  EXPECT_EQ(xml, FormatPvd(entries));
}

}  // namespace
}  // namespace tpn::io

namespace tpn::io {
namespace {

TEST(Vtr, RectilinearGridCarriesCoordinatesExtentAndPointArrays) {
  VtrGrid g;
  g.coordinates = {{{0.0, 0.5}, {0.0, 1.0, 2.0}, {0.25}}};
  g.point_scalars.push_back({"pressure_Pa", {1, 2, 3, 4, 5, 6}});
  g.point_ints.push_back({"cell_kind", {0, 0, 1, 2, 0, 0}});
  g.point_vectors.push_back({"velocity_m_s", std::vector<std::array<double, 3>>(6, {1, 0, 0})});
  ASSERT_TRUE(g.Problem().empty()) << g.Problem();
  const std::string text = FormatVtr(g);
  EXPECT_NE(text.find("<RectilinearGrid WholeExtent=\"0 1 0 2 0 0\">"), std::string::npos) << text;
  EXPECT_NE(text.find("Name=\"x\""), std::string::npos);
  EXPECT_NE(text.find("Name=\"cell_kind\""), std::string::npos);
  EXPECT_NE(text.find("NumberOfComponents=\"3\""), std::string::npos);
  g.point_scalars[0].values.pop_back();  // 5 values for 6 points
  EXPECT_NE(g.Problem().find("pressure_Pa"), std::string::npos);
}

}  // namespace
}  // namespace tpn::io
