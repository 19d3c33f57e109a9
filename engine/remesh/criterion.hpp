// Adaptation of the air's tensor-product stretched Cartesian grid (thesis §4.5, Eq 4.21–4.25).
//
// The grid. The air model (engine/fluid) uses a tensor-product grid: each axis is a strictly
// increasing list of cell faces, n + 1 values for n cells, and cell (i, j, k) is stored at the flat
// index i + nx (j + ny k) (interior cells only). This module works on that plain data and does not
// depend on engine/fluid.
//
// The criterion (Eq 4.21). Each cell e of the current grid has an indicator ‖F_e‖ (a pressure or
// velocity gradient magnitude, see ComputeIndicator) and gets the preferred size
//   h_e = c / max{ min{‖F_e‖, c/h_min}, c/h_max },
// i.e. c/‖F_e‖ clamped to [h_min, h_max]; ‖F_e‖ = 0 gives h_max. The constant (Eq 4.22) is
//   c = λ_r (1/N_e) Σ_e h_e ‖F_e‖.
// The thesis searches on h_ep, "the main parameter to determine the adaptive meshes". tpn defines
// h_ep as the preferred size of a cell whose indicator equals the mean indicator:
//   c = h_ep · mean(‖F‖),   i.e. λ_r = h_ep · mean(‖F‖) / mean(h ‖F‖)   in Eq 4.22.
// A scale of the indicator then cancels (c scales with it), so indicators in any unit work.
//
// From cell sizes to axes. A tensor-product grid cannot refine locally: refining one cell refines
// its whole slab along each axis. AdaptAxes therefore sets, per axis, the target spacing of old
// slab s to the minimum preferred size over all cells of that slab (so every cell gets at most its
// preferred size along every axis), clamps it to [h_min, h_max] and the SpacingCaps, limits its
// growth, and marches faces through the box (AdaptAxes below). The cost is that cells away from a
// refined region are refined too along the axes that cross it; the cell count grows accordingly.
//
// The search (Eq 4.25). The cell count N(h_ep) of the adapted grid decreases with h_ep. The thesis
// updates h_ep by the secant ("Newton") step of Eq 4.25 until N lies in 200 000 ± 10 %.
// SearchCellCount does the same in the variables (log h_ep, log N) — N is close to a power of h_ep,
// so the secant converges in a few steps — safeguarded by a bracket and bisection.
//
// Threads. The loops over cells run with oneTBB. Results are bit-identical for any thread count:
// the only reductions over cells are minima and maxima (exact in any order) and sums over fixed
// chunks added in a fixed order.
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace tpn::remesh {

// A tensor-product grid: faces_m[a] holds the n_a + 1 strictly increasing face coordinates (m) of
// axis a (0 = x, 1 = y, 2 = z).
struct TensorGrid {
  std::array<std::vector<double>, 3> faces_m;

  // Number of cells along `axis` (0 if the axis has fewer than two faces).
  [[nodiscard]] int Cells(int axis) const;
  // nx · ny · nz.
  [[nodiscard]] std::int64_t CellCount() const;
  // Box extent along `axis`, last face minus first (m).
  [[nodiscard]] double Length(int axis) const;
};

// Cell widths faces[i+1] − faces[i] and midpoints (faces[i] + faces[i+1])/2 of one axis.
std::vector<double> CellWidths(std::span<const double> faces_m);
std::vector<double> CellCentres(std::span<const double> faces_m);

// Flat index i + nx (j + ny k) of cell (i, j, k).
std::int64_t FlatIndex(const TensorGrid& grid, int i, int j, int k);

// A uniform grid of cells[a] cells on [lo_m[a], hi_m[a]].
TensorGrid UniformGrid(std::array<double, 3> lo_m, std::array<double, 3> hi_m,
                       std::array<int, 3> cells);

// Throws core::InputError unless every axis has at least one cell and finite, strictly increasing
// faces. `name` ("old_grid", "from") names the grid in the message.
void CheckGrid(const TensorGrid& grid, std::string_view name);

// h_e of Eq 4.22 per cell: the cube root of the cell volume (m), the size of the cube of the same
// volume (cells of a stretched grid are boxes, not cubes).
std::vector<double> CellSizes(const TensorGrid& grid);

// ---- Criterion (Eq 4.21–4.22) -----------------------------------------------------------------

// Eq 4.22: c = λ_r (1/N_e) Σ_e h_e ‖F_e‖. indicator and size_m have one value per cell.
double CriterionConstant(std::span<const double> indicator, std::span<const double> size_m,
                         double lambda_r);

// Eq 4.21 for one cell: c / max{min{‖F‖, c/h_min}, c/h_max} ∈ [h_min, h_max] (m).
double PreferredSize(double indicator, double c, double h_min_m, double h_max_m);

// Eq 4.21 per cell.
std::vector<double> PreferredSizes(std::span<const double> indicator, double c, double h_min_m,
                                   double h_max_m);

// The mapping of h_ep to Eq 4.21's constant: c = h_ep · mean(‖F‖) (file comment).
double ConstantFromHep(std::span<const double> indicator, double h_ep_m);

// ---- Indicators --------------------------------------------------------------------------------

// |∇q| per cell by the three-point derivative on the non-uniform cell centres (exact for
// quadratics), one-sided two-point differences in the cells at the box faces, 0 along an axis with
// one cell. field has one value per cell.
std::vector<double> GradientMagnitude(const TensorGrid& grid, std::span<const double> field);

// Which flow quantity drives the criterion (Eq 4.21's F_e: "pressure gradient, velocity gradient,
// etc.").
enum class Indicator {
  kPressureGradient,  // |∇p|
  kVelocityGradient,  // |∇u| + |∇v| + |∇w|
  kBoth,              // |∇p| / mean|∇p| + Σ|∇u_c| / mean Σ|∇u_c|
};

// The fields ComputeIndicator reads, one value per cell; the unused ones may be empty.
struct FlowFields {
  std::span<const double> pressure_Pa;
  std::array<std::span<const double>, 3> velocity_m_s;
};

// ‖F_e‖ per cell for the chosen indicator. kBoth normalises each part by its mean before adding:
// the parts have different units (Pa/m and 1/s), so without the normalisation the choice of units
// would decide which one drives the mesh; normalised, each contributes with mean 1 (a part with
// zero mean, a uniform field, is left out).
std::vector<double> ComputeIndicator(const TensorGrid& grid, Indicator indicator,
                                     const FlowFields& fields);

// ---- Axis spacing ------------------------------------------------------------------------------

// An interval [lo_m, hi_m] of one axis where the spacing must not exceed h_max_m — the λ/10 rule
// for the interior region Ω_i: h ≤ c_sound / (10 f_max). A cap takes precedence over h_min.
struct SpacingCap {
  int axis = 0;     // 0, 1 or 2
  double lo_m = 0;  // lo_m ≤ hi_m
  double hi_m = 0;
  double h_max_m = 0;  // > 0
};

struct AxisRefinementOptions {
  // Smallest spacing (Eq 4.21's h_min, m). > 0. 2 mm resolves the 6 mm tread grooves with three
  // cells.
  double h_min_m = 0.002;
  // Largest spacing (Eq 4.21's h_max, m). ≥ h_min. 50 mm is λ/10 at 686 Hz.
  double h_max_m = 0.05;
  // Largest ratio of adjacent cell widths along an axis. > 1. 1.2 keeps the fourth-order stencils
  // of the fluid solver within a few per cent of their uniform-grid accuracy.
  double max_growth_ratio = 1.2;
  // Number of cells over which the cell-to-cell growth ratio rises from 1 to max_growth_ratio where
  // the spacing starts to grow (out of a plateau such as a capped λ/10 region, or out of a refined
  // region), in both directions along the axis. ≥ 0. An abrupt change from uniform cells to growth
  // r is a kink in x(ξ) that reflects short waves in the fluid solver's high-order differences
  // (a Tam pulse through a sponge: 9 % echo abrupt at r = 1.2, 3.4 % ramped over six cells, as
  // fluid::GradedAxis). The ratio of cell n after a non-growing cell is at most
  // 1 + (r − 1) min(1, n/ramp); in general a growth ratio exceeds the previous one (or 1 if that
  // was below 1) by at most (r − 1)/ramp. 0 = abrupt, the behaviour before the ramp.
  int growth_ramp_cells = 6;
  // Intervals where the spacing is capped further (λ/10 rule).
  std::vector<SpacingCap> caps;

  // False with "field = value: rule" in *why (if non-null).
  bool IsValid(std::string* why) const;
};

// The new grid spanning exactly the box of old_grid, built axis by axis:
//  1. target t_s of old slab s = min over the slab's cells of preferred_size_m (one value per
//     cell of old_grid), clamped to [h_min, h_max];
//  2. a spacing function h(x), piecewise linear through the slab centres (constant beyond the end
//     centres), with extra samples at the cap ends so that it is ≤ h_max_m of every cap over the
//     cap's whole interval;
//  3. growth limiting: h is lowered (forward and backward passes over the samples) to the largest
//     function below it with |dh/dx| ≤ g = 1 − 1/r, r = max_growth_ratio; marching then gives
//     h_{i+1}/h_i ∈ [1 − g, 1 + g] ⊂ [1/r, r];
//  4. faces by marching x_{i+1} = x_i + h(x_i) from the box start; the count is rounded to the
//     nearest (rounded up instead when rounding down would stretch cells past h_max or a cap)
//     and the faces are scaled about the box start so the last one lands exactly on the box end.
// With growth_ramp_cells > 0 step 4 also caps each width by the ramped growth over its
// predecessor, and by a look-ahead (a mirrored march from the box end with the ramp on growth
// towards the box start) so that the cells also shrink gradually into a refined region; a final
// pass over the widths enforces both ramps exactly. The ramp only lowers widths (the caps and
// h_max stay respected), never below the smallest of h (h_min, or a cap below it); the march
// continues until the lowered widths reach the box end.
// The uniform scale keeps the growth ratios; it changes every width by the same factor, within
// h/L of 1, so widths lie in [h_min (1 − h_max/L), h_max] and under the caps. Deterministic.
TensorGrid AdaptAxes(const TensorGrid& old_grid, std::span<const double> preferred_size_m,
                     const AxisRefinementOptions& options);

// ---- Cell-count search (Eq 4.25) ---------------------------------------------------------------

struct CellCountSearchOptions {
  // N_target of Eq 4.25 (the thesis: 200 000). > 0.
  std::int64_t target_cells = 200000;
  // Accepted relative deviation |N − N_target| ≤ tolerance · N_target (thesis: 180 000–220 000).
  // (0, 1).
  double tolerance = 0.10;
  // Grids built (evaluations of N(h_ep)), the two initial guesses included; the two limit grids
  // checked first are not counted. ≥ 2.
  int max_iterations = 20;

  bool IsValid(std::string* why) const;
};

struct CellCountSearchResult {
  TensorGrid grid;     // the accepted grid, or the closest one to the target if not converged
  double h_ep_m = 0;   // h_ep of `grid` (infinite if `grid` is the all-h_max limit, 0 if the
                       // all-h_min limit)
  int iterations = 0;  // grids built
  std::vector<std::pair<double, std::int64_t>> history;  // (h_ep_m, N) per grid built, in order
  bool converged = false;
  std::string message;  // why not converged and what to change; empty when converged
};

// Finds h_ep with |N(h_ep) − N_target| ≤ tolerance · N_target, N(h_ep) the cell count of
// AdaptAxes(old_grid, PreferredSizes(indicator, h_ep·mean‖F‖, h_min, h_max), refinement).
//
// First the two limits are checked: h_ep → ∞ (every slab at h_max or its cap) gives the fewest
// cells N_min, h_ep → 0 (every slab with a nonzero indicator at h_min) the most, N_max; a target
// outside [N_min, N_max] (beyond the tolerance) returns converged = false with that limit's grid
// and a message naming h_max / the cap or h_min and the target.
// Initial guesses: h_ep⁰ = (V/N_target)^{1/3}, the spacing of a uniform grid of N_target cells in
// the box V, clamped to [h_min, h_max]; h_ep¹ = h_ep⁰ (N⁰/N_target)^{1/3}, the correction if N ∝
// h_ep⁻³. Then Eq 4.25 in (log h_ep, log N). Safeguards: the step is at most a factor 8 in h_ep
// while the target is not yet bracketed; once bracketed, a step outside the bracket, or a flat N
// (equal counts, N is a step function of h_ep), bisects the bracket in log h_ep.
CellCountSearchResult SearchCellCount(const TensorGrid& old_grid, std::span<const double> indicator,
                                      const CellCountSearchOptions& options,
                                      const AxisRefinementOptions& refinement);

}  // namespace tpn::remesh
