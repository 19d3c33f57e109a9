#include "io/vtk.hpp"
#include "io/xml.hpp"

#include <fmt/format.h>

#include <cassert>
#include <iterator>

#include "core/error.hpp"
#include "io/atomic_file.hpp"

namespace tpn::io {
namespace {

void OpenArray(std::string& out, std::string_view type, std::string_view name, int components) {
  fmt::format_to(std::back_inserter(out), "        <DataArray type=\"{}\"", type);
  if (!name.empty()) fmt::format_to(std::back_inserter(out), " Name=\"{}\"", XmlEscape(name));
  if (components > 1)
    fmt::format_to(std::back_inserter(out), " NumberOfComponents=\"{}\"", components);
  out += " format=\"ascii\">\n";
}

void CloseArray(std::string& out) {
  out += "\n        </DataArray>\n";
}

// Values separated by spaces, a line break every `per_line` values.
template <typename Range>
void WriteValues(std::string& out, const Range& values, std::size_t per_line) {
  std::size_t k = 0;
  out += "          ";
  for (const auto& v : values) {
    if (k > 0) out += (k % per_line == 0) ? "\n          " : " ";
    fmt::format_to(std::back_inserter(out), "{}", v);
    ++k;
  }
}

template <std::size_t N>
std::vector<double> Flatten(const std::vector<std::array<double, N>>& values) {
  std::vector<double> flat;
  flat.reserve(N * values.size());
  for (const auto& v : values) flat.insert(flat.end(), v.begin(), v.end());
  return flat;
}

// A <PointData> block of Int32, Float64 and 3-component Float64 arrays, in that order.
void WritePointData(std::string& out, const std::vector<VtuIntArray>& ints,
                    const std::vector<VtuScalarArray>& scalars,
                    const std::vector<VtuVectorArray>& vectors) {
  out += "      <PointData>\n";
  for (const auto& a : ints) {
    OpenArray(out, "Int32", a.name, 1);
    WriteValues(out, a.values, 12);
    CloseArray(out);
  }
  for (const auto& a : scalars) {
    OpenArray(out, "Float64", a.name, 1);
    WriteValues(out, a.values, 6);
    CloseArray(out);
  }
  for (const auto& a : vectors) {
    OpenArray(out, "Float64", a.name, 3);
    WriteValues(out, Flatten(a.values), 3);
    CloseArray(out);
  }
  out += "      </PointData>\n";
}

[[noreturn]] void FailWrite(const std::filesystem::path& path, const std::string& problem) {
  core::InputErrorInfo info;
  info.file = path.string();
  info.problem = problem;
  info.accepted = "a consistent grid (one value per cell or point, ids below the point count)";
  throw core::InputError(std::move(info));
}

}  // namespace

std::string VtuGrid::Problem() const {
  const std::size_t n_points = points.size();
  for (const auto& q : quads)
    for (const int id : q)
      if (id < 0 || static_cast<std::size_t>(id) >= n_points)
        return fmt::format("quad corner id {} outside 0..{}", id, n_points);
  for (const auto& t : triangles)
    for (const int id : t)
      if (id < 0 || static_cast<std::size_t>(id) >= n_points)
        return fmt::format("triangle corner id {} outside 0..{}", id, n_points);
  auto length = [](const std::string& name, std::size_t got, std::size_t want) {
    return got == want ? std::string()
                       : fmt::format("array '{}' has {} values, expected {}", name, got, want);
  };
  std::string why;
  for (const auto& a : cell_ints)
    if (!(why = length(a.name, a.values.size(), CellCount())).empty()) return why;
  for (const auto& a : cell_scalars)
    if (!(why = length(a.name, a.values.size(), CellCount())).empty()) return why;
  for (const auto& a : point_scalars)
    if (!(why = length(a.name, a.values.size(), n_points)).empty()) return why;
  for (const auto& a : point_vectors)
    if (!(why = length(a.name, a.values.size(), n_points)).empty()) return why;
  return {};
}

std::string FormatVtu(const VtuGrid& grid) {
  assert(grid.Problem().empty());
  std::string out;
  out += "<?xml version=\"1.0\"?>\n";
  out +=
      "<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\" "
      "header_type=\"UInt64\">\n";
  out += "  <UnstructuredGrid>\n";
  fmt::format_to(std::back_inserter(out),
                 "    <Piece NumberOfPoints=\"{}\" NumberOfCells=\"{}\">\n", grid.points.size(),
                 grid.CellCount());

  out += "      <Points>\n";
  OpenArray(out, "Float64", "", 3);
  WriteValues(out, Flatten(grid.points), 3);
  CloseArray(out);
  out += "      </Points>\n";

  out += "      <Cells>\n";
  std::vector<int> connectivity, offsets, types;
  connectivity.reserve(4 * grid.quads.size() + 3 * grid.triangles.size());
  for (const auto& q : grid.quads) {
    connectivity.insert(connectivity.end(), q.begin(), q.end());
    offsets.push_back(static_cast<int>(connectivity.size()));
    types.push_back(kVtkQuad);
  }
  for (const auto& t : grid.triangles) {
    connectivity.insert(connectivity.end(), t.begin(), t.end());
    offsets.push_back(static_cast<int>(connectivity.size()));
    types.push_back(kVtkTriangle);
  }
  OpenArray(out, "Int32", "connectivity", 1);
  WriteValues(out, connectivity, 12);
  CloseArray(out);
  OpenArray(out, "Int32", "offsets", 1);
  WriteValues(out, offsets, 12);
  CloseArray(out);
  OpenArray(out, "UInt8", "types", 1);
  WriteValues(out, types, 24);
  CloseArray(out);
  out += "      </Cells>\n";

  if (!grid.cell_ints.empty() || !grid.cell_scalars.empty()) {
    out += "      <CellData>\n";
    for (const auto& a : grid.cell_ints) {
      OpenArray(out, "Int32", a.name, 1);
      WriteValues(out, a.values, 12);
      CloseArray(out);
    }
    for (const auto& a : grid.cell_scalars) {
      OpenArray(out, "Float64", a.name, 1);
      WriteValues(out, a.values, 6);
      CloseArray(out);
    }
    out += "      </CellData>\n";
  }
  if (!grid.point_scalars.empty() || !grid.point_vectors.empty()) {
    WritePointData(out, {}, grid.point_scalars, grid.point_vectors);
  }
  out += "    </Piece>\n  </UnstructuredGrid>\n</VTKFile>\n";
  return out;
}

void WriteVtu(const std::filesystem::path& path, const VtuGrid& grid) {
  if (const std::string why = grid.Problem(); !why.empty()) FailWrite(path, why);
  WriteFileAtomically(path, FormatVtu(grid));
}

std::string VtrGrid::Problem() const {
  for (int a = 0; a < 3; ++a)
    if (coordinates[static_cast<std::size_t>(a)].empty())
      return fmt::format("coordinate list {} is empty", "xyz"[a]);
  const std::size_t n = PointCount();
  for (const auto& a : point_ints)
    if (a.values.size() != n)
      return fmt::format("array {}: {} values, {} points", a.name, a.values.size(), n);
  for (const auto& a : point_scalars)
    if (a.values.size() != n)
      return fmt::format("array {}: {} values, {} points", a.name, a.values.size(), n);
  for (const auto& a : point_vectors)
    if (a.values.size() != n)
      return fmt::format("array {}: {} values, {} points", a.name, a.values.size(), n);
  return {};
}

std::string FormatVtr(const VtrGrid& grid) {
  assert(grid.Problem().empty());
  const auto nx = grid.coordinates[0].size(), ny = grid.coordinates[1].size(),
             nz = grid.coordinates[2].size();
  std::string out;
  out += "<?xml version=\"1.0\"?>\n";
  out +=
      "<VTKFile type=\"RectilinearGrid\" version=\"1.0\" byte_order=\"LittleEndian\" "
      "header_type=\"UInt64\">\n";
  fmt::format_to(std::back_inserter(out), "  <RectilinearGrid WholeExtent=\"0 {} 0 {} 0 {}\">\n",
                 nx - 1, ny - 1, nz - 1);
  fmt::format_to(std::back_inserter(out), "    <Piece Extent=\"0 {} 0 {} 0 {}\">\n", nx - 1, ny - 1,
                 nz - 1);
  out += "      <Coordinates>\n";
  for (int a = 0; a < 3; ++a) {
    OpenArray(out, "Float64", std::string(1, "xyz"[a]), 1);
    WriteValues(out, grid.coordinates[static_cast<std::size_t>(a)], 1);
    CloseArray(out);
  }
  out += "      </Coordinates>\n";
  WritePointData(out, grid.point_ints, grid.point_scalars, grid.point_vectors);
  out += "    </Piece>\n  </RectilinearGrid>\n</VTKFile>\n";
  return out;
}

void WriteVtr(const std::filesystem::path& path, const VtrGrid& grid) {
  if (const std::string why = grid.Problem(); !why.empty()) FailWrite(path, why);
  WriteFileAtomically(path, FormatVtr(grid));
}

std::string FormatPvd(const std::vector<PvdEntry>& entries) {
  std::string out;
  out += "<?xml version=\"1.0\"?>\n";
  out += "<VTKFile type=\"Collection\" version=\"1.0\" byte_order=\"LittleEndian\">\n";
  out += "  <Collection>\n";
  for (const PvdEntry& e : entries)
    fmt::format_to(std::back_inserter(out),
                   "    <DataSet timestep=\"{}\" group=\"\" part=\"0\" file=\"{}\"/>\n", e.time_s,
                   XmlEscape(e.file.generic_string()));
  out += "  </Collection>\n</VTKFile>\n";
  return out;
}

void WritePvd(const std::filesystem::path& path, const std::vector<PvdEntry>& entries) {
  WriteFileAtomically(path, FormatPvd(entries));
}

}  // namespace tpn::io
