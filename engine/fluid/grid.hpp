// The air's grid: a tensor product of three stretched axes (cell faces per axis), cell-centred
// unknowns, kGhost layers of ghost cells on every side for the nine-point derivative and filter
// stencils.
//
// Why a stretched Cartesian grid instead of the thesis's ALE tetrahedra (§4.5): the tire moves
// through the grid as an immersed boundary, so no cell is ever compressed by the tread entering
// the contact wedge (the failure of Figs 4.7–4.9 that forced the thesis to restart); stencils are
// uniform in index space, so the kernels vectorise; and the fourth-order differences act on the
// computational coordinate ξ with the metric dξ/dx of each axis (x(ξ) smooth when neighbouring
// cells differ by ≤ 20 %). The price: refinement is per axis (a fine slab crosses the whole
// grid), which costs cells compared with an octree; the adaptation (engine/remesh) chooses the
// slabs from the Eq 4.21 criterion.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace tpn::io {
class ArchiveWriter;
class ArchiveReader;
}  // namespace tpn::io

namespace tpn::fluid {

inline constexpr int kGhost = 4;  // the half-width of the nine-point stencils

// One axis: n cells between n + 1 strictly increasing faces. Padded arrays cover cells
// −kGhost … n + kGhost − 1; ghost centres are mirrored across the end faces, or wrapped for a
// periodic axis.
struct Axis {
  std::vector<double> faces_m;
  bool periodic = false;

  // Derived by MakeAxis, padded (index i + kGhost for cell i):
  std::vector<double> centres_m;
  std::vector<double> widths_m;
  std::vector<double> inverse_metric;  // dξ/dx at the centre, x_ξ by the fourth-order stencil
  std::vector<double> inverse_central_width;  // 1/(x_{i+1} − x_{i−1}) for the second-order stencil

  [[nodiscard]] int Cells() const { return static_cast<int>(faces_m.size()) - 1; }
  [[nodiscard]] double Lower_m() const { return faces_m.front(); }
  [[nodiscard]] double Upper_m() const { return faces_m.back(); }
  [[nodiscard]] double Centre_m(int i) const {
    return centres_m[static_cast<std::size_t>(i + kGhost)];
  }
  [[nodiscard]] double Width_m(int i) const {
    return widths_m[static_cast<std::size_t>(i + kGhost)];
  }
  // The cell that contains x (clamped to 0 … n − 1) and the cell whose centre is the last one
  // ≤ x (−kGhost … n + kGhost − 2), for interpolation.
  [[nodiscard]] int CellOf(double x_m) const;
  [[nodiscard]] int CentreBelow(double x_m) const;
};

// Throws core::InputError if the faces are fewer than 2 or not strictly increasing, or a
// periodic axis has fewer than kGhost cells.
Axis MakeAxis(std::vector<double> faces_m, bool periodic = false);
Axis UniformAxis(double lower_m, double upper_m, int cells, bool periodic = false);

// An axis with cells of size h over [inner_lower, inner_upper] (h shrunk so the interval holds a
// whole number of cells) and, outside it, layers of the given thicknesses whose cells grow by
// `growth` per cell (the last cell truncated to end on the layer's outer face; 0 thickness = no
// layer). The coarse outer cells carry the sponge: long waves keep their resolution, short ones
// are damped by the filter as they leave, and the layer can be thick compared with the longest
// wavelength at a small cost in cells.
Axis GradedAxis(double inner_lower_m, double inner_upper_m, double h_m, double lower_layer_m,
                double upper_layer_m, double growth = 1.1);

struct Grid {
  std::array<Axis, 3> axes;

  [[nodiscard]] int Cells(int axis) const { return axes[static_cast<std::size_t>(axis)].Cells(); }
  [[nodiscard]] std::int64_t CellCount() const;
  // Padded sizes and strides: point (i, j, k), each from −kGhost, is at
  // (i + g) + stride[1]·(j + g) + stride[2]·(k + g).
  [[nodiscard]] int Padded(int axis) const { return Cells(axis) + 2 * kGhost; }
  // Inline: Index() is called per point in the solver's boundary and immersed-body loops.
  [[nodiscard]] std::array<std::ptrdiff_t, 3> Strides() const {
    const std::ptrdiff_t sx = Padded(0);
    return {1, sx, sx * Padded(1)};
  }
  [[nodiscard]] std::size_t PaddedSize() const;
  [[nodiscard]] std::size_t Index(int i, int j, int k) const {
    const auto s = Strides();
    return static_cast<std::size_t>((i + kGhost) + s[1] * (j + kGhost) + s[2] * (k + kGhost));
  }
  [[nodiscard]] double Volume_m3(int i, int j, int k) const {
    return axes[0].Width_m(i) * axes[1].Width_m(j) * axes[2].Width_m(k);
  }
  [[nodiscard]] double MinSpacing_m() const;
  [[nodiscard]] double MaxSpacing_m() const;
};

Grid MakeGrid(Axis x, Axis y, Axis z);

// Checkpoints (solver_archive.cpp): each axis's faces and periodicity; the derived arrays are
// rebuilt by MakeAxis, bit for bit. LoadGrid throws core::InputError (naming the archive and the
// key) for faces MakeAxis refuses.
void SaveGrid(const Grid& grid, io::ArchiveWriter& out);
Grid LoadGrid(io::ArchiveReader& in);

// The eight cell centres around x (clamped to the padded grid) and their trilinear weights,
// x fastest: the interpolation of the solver's velocity and of the immersed body's image points.
struct TrilinearStencil {
  std::array<std::array<int, 3>, 8> cell;  // (i, j, k), each from −kGhost
  std::array<double, 8> weight;
};
TrilinearStencil TrilinearAt(const Grid& grid, const std::array<double, 3>& x_m);

}  // namespace tpn::fluid
