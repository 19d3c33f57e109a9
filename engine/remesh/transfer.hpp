// Conservative transfer of cell averages between two tensor-product grids of the same box (the
// step after AdaptAxes, thesis §4.5: the flow continues on the new grid).
//
// Method. Three 1-D passes, x then y then z; each maps the averages along every grid line of the
// current axis onto the new faces of that axis, the other two axes unchanged. In old cell i
// (centre x_i, the midpoint; width h_i) the field is reconstructed as q_i + s_i (x − x_i), and a
// new cell's average is the exact integral of that reconstruction over its overlaps with the old
// cells divided by its width. The slope s_i comes from the neighbouring averages on the non-uniform
// centres (TransferOptions::slope).
//
// Conservation. Each linear reconstruction integrates to q_i h_i over its own cell, and the new
// cells tile the same interval, so every pass keeps Σ q h along each line, and so Σ q V over the
// grid, exactly up to round-off; the composition of the three passes does too. The fluid solver
// transfers its conservative variables (ρ, ρu, ρv, ρw), so mass and momentum are conserved to
// round-off across a remesh.
//
// Accuracy. kCentral is second order for smooth fields (the observed order is checked in
// tests/unit/remesh/transfer_test.cpp) and exact for linear fields; kMonotonizedCentral creates no
// new extrema; kNone is first order and the most diffusive.
//
// Threads. Each pass runs in parallel over its lines (oneTBB); lines are independent, so results
// are bit-identical for any thread count.
#pragma once

#include <span>
#include <vector>

#include "remesh/criterion.hpp"

namespace tpn::remesh {

enum class Slope {
  // s_i = three-point derivative of the averages on the centres x_{i−1}, x_i, x_{i+1} (exact for
  // quadratics); the one-sided two-point slope in the end cells. Unlimited: second order, may
  // over/undershoot at discontinuities.
  kCentral,
  // Monotonized central (van Leer's MC) limiter on the non-uniform grid:
  //   s_i = minmod(s_central, 2 (q_{i+1} − q_i)/h_i, 2 (q_i − q_{i−1})/h_i),
  // which keeps the reconstruction in cell i between q_{i−1} and q_{i+1} (on a uniform grid the
  // bounds are the usual 2Δ/h). Zero slope in the end cells, which have no outer neighbour to
  // bound the extrapolation. No new extrema.
  kMonotonizedCentral,
  // s_i = 0: piecewise constant, first order.
  kNone,
};

struct TransferOptions {
  // Slope of the reconstruction. kCentral for the smooth acoustic fields of tpn (default);
  // kMonotonizedCentral if the fields have fronts (shocks do not occur at tire speeds).
  Slope slope = Slope::kCentral;
};

// Cell averages `values` on `from` (one per cell, flat index i + nx (j + ny k)) to averages `out`
// on `to` (one per cell of `to`). The grids must span the same box: their first and last faces
// agree to 1e-12 of the box length (InputError otherwise).
void TransferCellAverages(const TensorGrid& from, std::span<const double> values,
                          const TensorGrid& to, std::span<double> out,
                          const TransferOptions& options = {});

// The same for several fields at once (e.g. ρ, ρu, ρv, ρw); the overlap tables are built once.
// Returns one vector per field, in order.
std::vector<std::vector<double>> TransferFields(const TensorGrid& from,
                                                const std::vector<std::span<const double>>& fields,
                                                const TensorGrid& to,
                                                const TransferOptions& options = {});

}  // namespace tpn::remesh
