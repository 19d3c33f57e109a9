// VTK XML output that ParaView opens: an UnstructuredGrid (.vtu) of quads and triangles with cell
// and point data, and a .pvd collection that makes a series of .vtu files a time series.
//
// ASCII encoding: the files stay diffable and need no base64/zlib; the meshes tpn writes (≤ 16 000
// shell nodes per frame) make this cheap. Numbers are printed in the shortest form that reads back
// to the same double (fmt's "{}"), so equal inputs give byte-identical files.
// Plain arrays instead of Eigen types keep tpn::io independent of the math library.
#pragma once

#include <array>
#include <filesystem>
#include <string>
#include <vector>

namespace tpn::io {

// VTK's cell type ids (vtkCellType.h).
inline constexpr int kVtkTriangle = 5;
inline constexpr int kVtkQuad = 9;

struct VtuIntArray {
  std::string name;
  std::vector<int> values;
};
struct VtuScalarArray {
  std::string name;
  std::vector<double> values;
};
struct VtuVectorArray {
  std::string name;
  std::vector<std::array<double, 3>> values;
};

struct VtuGrid {
  std::vector<std::array<double, 3>> points;
  // Cells in file order: every quad, then every triangle (cell data follows the same order).
  std::vector<std::array<int, 4>> quads;
  std::vector<std::array<int, 3>> triangles;
  std::vector<VtuIntArray> cell_ints;  // one value per cell, e.g. "group"
  std::vector<VtuScalarArray> cell_scalars;
  std::vector<VtuScalarArray> point_scalars;  // one value per point
  std::vector<VtuVectorArray> point_vectors;  // e.g. "displacement_m"

  [[nodiscard]] std::size_t CellCount() const { return quads.size() + triangles.size(); }
  // Empty when consistent, else what is wrong (array name, its length, the expected length, or
  // the first connectivity id out of range).
  [[nodiscard]] std::string Problem() const;
};

// The grid as a VTK XML UnstructuredGrid (version 1.0, ASCII, Int32 connectivity, Float64 points).
// Pre-condition: grid.Problem() is empty (checked by assert; WriteVtu throws instead).
std::string FormatVtu(const VtuGrid& grid);

// FormatVtu written with WriteFileAtomically. Throws core::InputError naming the path when the
// grid is inconsistent or the file cannot be written.
void WriteVtu(const std::filesystem::path& path, const VtuGrid& grid);

// A RectilinearGrid (.vtr): the points are the tensor product of three coordinate lists (here
// the air's cell centres), with data per point, x fastest. ParaView shows it as a block.
struct VtrGrid {
  std::array<std::vector<double>, 3> coordinates;
  std::vector<VtuIntArray> point_ints;
  std::vector<VtuScalarArray> point_scalars;
  std::vector<VtuVectorArray> point_vectors;

  [[nodiscard]] std::size_t PointCount() const {
    return coordinates[0].size() * coordinates[1].size() * coordinates[2].size();
  }
  [[nodiscard]] std::string Problem() const;
};
std::string FormatVtr(const VtrGrid& grid);
void WriteVtr(const std::filesystem::path& path, const VtrGrid& grid);

struct PvdEntry {
  double time_s = 0.0;
  std::filesystem::path file;  // as written into the collection (relative to the .pvd's folder)
};

// A ParaView collection: one <DataSet timestep=… file=…/> per entry, in the order given.
std::string FormatPvd(const std::vector<PvdEntry>& entries);
void WritePvd(const std::filesystem::path& path, const std::vector<PvdEntry>& entries);

}  // namespace tpn::io
