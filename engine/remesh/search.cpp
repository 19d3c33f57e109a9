// The safeguarded secant search of Eq 4.25 (SearchCellCount in criterion.hpp).
#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "remesh/detail.hpp"

namespace tpn::remesh::detail {
namespace {

// Largest step in log h_ep before the target is bracketed: a factor 8 in h_ep, ~500 in N.
const double kMaxLogStep = std::log(8.0);

std::string CapList(const AxisRefinementOptions& r) {
  std::string s;
  for (std::size_t n = 0; n < r.caps.size(); ++n)
    s += fmt::format("{}caps[{}] (axis {}, [{:g}, {:g}] m, h <= {:g} m)", n ? ", " : "", n,
                     r.caps[n].axis, r.caps[n].lo_m, r.caps[n].hi_m, r.caps[n].h_max_m);
  return s;
}

}  // namespace

CellCountSearchResult RunSecant(const std::array<std::vector<double>, 3>& slab_max,
                                double mean_indicator, const TensorGrid& old_grid,
                                const CellCountSearchOptions& options,
                                const AxisRefinementOptions& refinement,
                                const AxisFacesFn& axis_faces) {
  const double h_min = refinement.h_min_m, h_max = refinement.h_max_m;
  // The grid for per-slab target spacings given by `size_of(max indicator of the slab)`.
  auto build = [&](auto size_of, const AxisRefinementOptions& r) {
    TensorGrid g;
    for (int a = 0; a < 3; ++a) {
      std::vector<double> target(slab_max[a].size());
      for (std::size_t s = 0; s < target.size(); ++s)
        target[s] = std::clamp(size_of(slab_max[a][s]), r.h_min_m, r.h_max_m);
      g.faces_m[a] = axis_faces(old_grid.faces_m[a], target, r, a);
    }
    return g;
  };
  const double target = static_cast<double>(options.target_cells);
  const double lower = target * (1 - options.tolerance), upper = target * (1 + options.tolerance);
  auto within = [&](std::int64_t n) {
    return std::abs(static_cast<double>(n) - target) <= options.tolerance * target;
  };

  CellCountSearchResult result;
  // The limits h_ep → ∞ (all slabs at h_max or a cap) and h_ep → 0 (slabs with ‖F‖ > 0 at h_min).
  const auto all_max = [&](double) { return h_max; };
  const auto all_min = [&](double f) { return f > 0 ? h_min : h_max; };
  TensorGrid coarsest = build(all_max, refinement);
  const std::int64_t n_min = coarsest.CellCount();
  if (static_cast<double>(n_min) > upper) {
    AxisRefinementOptions no_caps = refinement;
    no_caps.caps.clear();
    const std::int64_t n_uncapped = build(all_max, no_caps).CellCount();
    result.grid = std::move(coarsest);
    result.h_ep_m = std::numeric_limits<double>::infinity();
    if (!refinement.caps.empty() && static_cast<double>(n_uncapped) <= upper) {
      result.message = fmt::format(
          "target_cells = {} cannot be reached: the spacing caps alone force {} cells (h_ep -> "
          "infinity); relax or shorten {}, or raise target_cells to at least {:.0f}",
          options.target_cells, n_min, CapList(refinement), n_min / (1 + options.tolerance));
    } else {
      result.message = fmt::format(
          "target_cells = {} cannot be reached: even with every cell at h_max = {:g} m the grid "
          "has {} cells (h_ep -> infinity){}; raise h_max or raise target_cells to at least {:.0f}",
          options.target_cells, h_max, n_min,
          n_min > n_uncapped
              ? fmt::format(", {} of them without the caps {}", n_uncapped, CapList(refinement))
              : std::string(),
          n_min / (1 + options.tolerance));
    }
    return result;
  }
  TensorGrid finest = build(all_min, refinement);
  const std::int64_t n_max = finest.CellCount();
  if (static_cast<double>(n_max) < lower) {
    result.grid = std::move(finest);
    result.h_ep_m = 0;
    result.message = fmt::format(
        "target_cells = {} cannot be reached: h_min = {:g} m caps the grid at {} cells (h_ep -> 0, "
        "every slab with a nonzero indicator at h_min); lower h_min or reduce target_cells to at "
        "most {:.0f}",
        options.target_cells, h_min, n_max, n_max / (1 - options.tolerance));
    return result;
  }

  if (!(mean_indicator > 0)) {  // ‖F‖ = 0 everywhere: every h_ep gives the all-h_max grid
    result.grid = std::move(coarsest);
    result.h_ep_m = std::numeric_limits<double>::infinity();
    result.converged = true;
    return result;
  }

  // Secant in (u, y) = (log h_ep, log N), Eq 4.25. lo: largest u with too many cells; hi:
  // smallest u with too few.
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  double best_gap = std::numeric_limits<double>::infinity();
  std::vector<double> us, ys;
  auto evaluate = [&](double u) {
    const double c = std::exp(u) * mean_indicator;
    TensorGrid g = build([&](double f) { return PreferredSize(f, c, h_min, h_max); }, refinement);
    const std::int64_t n = g.CellCount();
    ++result.iterations;
    result.history.emplace_back(std::exp(u), n);
    us.push_back(u);
    ys.push_back(std::log(static_cast<double>(n)));
    const double gap = std::abs(static_cast<double>(n) - target);
    if (gap < best_gap) {
      best_gap = gap;
      result.grid = std::move(g);
      result.h_ep_m = std::exp(u);
    }
    if (static_cast<double>(n) > upper) lo = std::max(lo, u);
    if (static_cast<double>(n) < lower) hi = std::min(hi, u);
    return within(n);
  };

  double volume = 1;
  for (int a = 0; a < 3; ++a) volume *= old_grid.Length(a);
  const double u0 = std::log(std::clamp(std::cbrt(volume / target), h_min, h_max));
  if (evaluate(u0)) {
    result.converged = true;
    return result;
  }
  const double y_target = std::log(target);
  double u = u0 + std::clamp((ys.back() - y_target) / 3, -kMaxLogStep, kMaxLogStep);
  while (true) {
    if (evaluate(u)) {
      result.converged = true;
      return result;
    }
    if (result.iterations >= options.max_iterations) break;
    const bool bracketed = std::isfinite(lo) && std::isfinite(hi);
    if (bracketed && hi - lo < 1e-12) break;  // N jumps across the band
    const std::size_t n = us.size();
    double next = std::numeric_limits<double>::quiet_NaN();
    if (ys[n - 1] != ys[n - 2] && us[n - 1] != us[n - 2])  // Eq 4.25
      next = us[n - 1] + (us[n - 1] - us[n - 2]) / (ys[n - 1] - ys[n - 2]) * (y_target - ys[n - 1]);
    if (bracketed) {
      if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    } else if (std::isfinite(lo)) {  // all grids so far too fine: h_ep must grow
      if (!(next > lo)) next = lo + std::log(2.0);
      next = std::min(next, lo + kMaxLogStep);
    } else {  // all too coarse: h_ep must shrink
      if (!(next < hi)) next = hi - std::log(2.0);
      next = std::max(next, hi - kMaxLogStep);
    }
    u = next;
  }
  const auto [best_h, best_n] = *std::min_element(
      result.history.begin(), result.history.end(), [&](const auto& p, const auto& q) {
        return std::abs(p.second - target) < std::abs(q.second - target);
      });
  if (std::isfinite(lo) && std::isfinite(hi) && hi - lo < 1e-12) {
    result.message = fmt::format(
        "no h_ep gives {} cells within tolerance = {:g}: the count jumps across the band at h_ep = "
        "{:g} m (closest: {} cells); raise tolerance or change target_cells",
        options.target_cells, options.tolerance, std::exp(lo), best_n);
  } else {
    result.message = fmt::format(
        "max_iterations = {} reached before the count came within tolerance = {:g} of "
        "target_cells = {} (closest: {} cells at h_ep = {:g} m); raise max_iterations or tolerance",
        options.max_iterations, options.tolerance, options.target_cells, best_n, best_h);
  }
  return result;
}

}  // namespace tpn::remesh::detail
