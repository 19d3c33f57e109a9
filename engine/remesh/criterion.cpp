#include "remesh/criterion.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include <fmt/format.h>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "core/error.hpp"
#include "remesh/detail.hpp"

namespace tpn::remesh {
namespace {

// Cells per axis beyond which AdaptAxes refuses to march (10⁷ faces = 80 MB per axis): a bound on
// h_min or a cap this small is a units mistake, not a grid.
constexpr double kMaxCellsPerAxis = 1e7;

using detail::CheckSize;
using detail::DeterministicSum;

std::optional<core::InputErrorInfo> CheckRefinement(const AxisRefinementOptions& o) {
  if (!(std::isfinite(o.h_min_m) && o.h_min_m > 0))
    return core::ValueError("h_min_m", o.h_min_m, "h_min must be positive and finite",
                            "> 0 (m), e.g. 0.002");
  if (!(std::isfinite(o.h_max_m) && o.h_max_m >= o.h_min_m))
    return core::ValueError("h_max_m", o.h_max_m, "h_max must be finite and >= h_min",
                            fmt::format(">= h_min = {:g} (m)", o.h_min_m));
  if (!(std::isfinite(o.max_growth_ratio) && o.max_growth_ratio > 1))
    return core::ValueError("max_growth_ratio", o.max_growth_ratio,
                            "the growth ratio must be finite and > 1", "> 1, e.g. 1.2");
  if (o.growth_ramp_cells < 0)
    return core::ValueError("growth_ramp_cells", o.growth_ramp_cells,
                            "the ramp length must be >= 0", ">= 0 cells, e.g. 6 (0 = abrupt)");
  for (std::size_t n = 0; n < o.caps.size(); ++n) {
    const SpacingCap& cap = o.caps[n];
    const std::string key = fmt::format("caps[{}]", n);
    if (cap.axis < 0 || cap.axis > 2)
      return core::ValueError(key + ".axis", cap.axis, "no such axis", "0, 1 or 2");
    if (!(std::isfinite(cap.lo_m) && std::isfinite(cap.hi_m) && cap.lo_m <= cap.hi_m))
      return core::ValueError(key + ".hi_m", cap.hi_m, "the cap interval must be finite, lo <= hi",
                              fmt::format(">= lo_m = {:g} (m)", cap.lo_m));
    if (!(std::isfinite(cap.h_max_m) && cap.h_max_m > 0))
      return core::ValueError(key + ".h_max_m", cap.h_max_m, "the capped spacing must be > 0",
                              "> 0 (m), e.g. c_sound / (10 f_max)");
  }
  return std::nullopt;
}

std::optional<core::InputErrorInfo> CheckSearch(const CellCountSearchOptions& o) {
  if (o.target_cells <= 0)
    return core::ValueError("target_cells", static_cast<double>(o.target_cells),
                            "the target cell count must be positive", ">= 1, e.g. 200000");
  if (!(o.tolerance > 0 && o.tolerance < 1))
    return core::ValueError("tolerance", o.tolerance, "tolerance must lie in (0, 1)",
                            "0 < tolerance < 1, e.g. 0.1 (the thesis's 180 000 to 220 000)");
  if (o.max_iterations < 2)
    return core::ValueError("max_iterations", o.max_iterations,
                            "the secant needs at least two grids", ">= 2, e.g. 20");
  return std::nullopt;
}

bool Report(const std::optional<core::InputErrorInfo>& failure, std::string* why) {
  if (!failure) return true;
  if (why != nullptr)
    *why = fmt::format("{} = {}: {}", failure->key, failure->value, failure->problem);
  return false;
}

// Per-slab reduction along `axis` (min or max of the cells of each slab). Exact in any order.
template <typename Op>
std::vector<double> SlabReduce(const TensorGrid& grid, std::span<const double> values, int axis,
                               double init, Op op) {
  const std::array<int, 3> n{grid.Cells(0), grid.Cells(1), grid.Cells(2)};
  const int b = axis == 0 ? 1 : 0;  // the two other axes
  const int c = axis == 2 ? 1 : 2;
  std::vector<double> out(n[axis], init);
  tbb::parallel_for(0, n[axis], [&](int s) {
    double acc = init;
    std::array<int, 3> ijk{};
    ijk[axis] = s;
    for (int q = 0; q < n[c]; ++q) {
      ijk[c] = q;
      for (int p = 0; p < n[b]; ++p) {
        ijk[b] = p;
        acc = op(acc, values[FlatIndex(grid, ijk[0], ijk[1], ijk[2])]);
      }
    }
    out[s] = acc;
  });
  return out;
}

// Piecewise-linear spacing function through (x[k], h[k]), constant beyond the ends.
struct Spacing {
  std::vector<double> x, h;
};

// Steps 2–3 of AdaptAxes for one axis: samples at slab centres and cap ends, caps applied, growth
// limited to |dh/dx| ≤ g.
Spacing BuildSpacing(std::span<const double> faces, const std::vector<double>& target,
                     const AxisRefinementOptions& options, int axis) {
  const std::vector<double> centres = CellCentres(faces);
  const double a = faces.front(), b = faces.back();
  Spacing base;
  base.x.push_back(a);
  base.h.push_back(target.front());
  for (std::size_t s = 0; s < centres.size(); ++s) {
    base.x.push_back(centres[s]);
    base.h.push_back(target[s]);
  }
  base.x.push_back(b);
  base.h.push_back(target.back());
  auto interp = [&](double x) {
    const auto it = std::upper_bound(base.x.begin(), base.x.end(), x);
    if (it == base.x.begin()) return base.h.front();
    if (it == base.x.end()) return base.h.back();
    const std::size_t k = static_cast<std::size_t>(it - base.x.begin());
    const double t = (x - base.x[k - 1]) / (base.x[k] - base.x[k - 1]);
    return base.h[k - 1] + t * (base.h[k] - base.h[k - 1]);
  };
  // A cap acts on [lo − cap − h_max, hi + h_max]: the margin keeps cells that straddle lo (their
  // start is below lo) and the shift of the final rescale (below one h_max) inside it.
  struct Interval {
    double lo, hi, h;
  };
  std::vector<Interval> caps;
  std::vector<std::pair<double, double>> samples;
  for (std::size_t k = 0; k < base.x.size(); ++k) samples.emplace_back(base.x[k], base.h[k]);
  for (const SpacingCap& cap : options.caps) {
    if (cap.axis != axis) continue;
    const double lo = std::max(a, cap.lo_m - cap.h_max_m - options.h_max_m);
    const double hi = std::min(b, cap.hi_m + options.h_max_m);
    if (lo > hi) continue;
    caps.push_back({lo, hi, cap.h_max_m});
    samples.emplace_back(lo, interp(lo));
    samples.emplace_back(hi, interp(hi));
  }
  std::sort(samples.begin(), samples.end());
  Spacing out;
  for (const auto& [x, h] : samples) {
    double hx = h;
    for (const Interval& c : caps)
      if (x >= c.lo && x <= c.hi) hx = std::min(hx, c.h);
    if (!out.x.empty() && x == out.x.back()) {
      out.h.back() = std::min(out.h.back(), hx);
    } else {
      out.x.push_back(x);
      out.h.push_back(hx);
    }
  }
  // Lower envelope with slope ≤ g: two passes give it exactly in 1-D.
  const double g = 1.0 - 1.0 / options.max_growth_ratio;
  for (std::size_t k = 1; k < out.x.size(); ++k)
    out.h[k] = std::min(out.h[k], out.h[k - 1] + g * (out.x[k] - out.x[k - 1]));
  for (std::size_t k = out.x.size() - 1; k-- > 0;)
    out.h[k] = std::min(out.h[k], out.h[k + 1] + g * (out.x[k + 1] - out.x[k]));
  return out;
}

// True if no cell is wider than h_max (rel. 1e-12) and no cell overlapping a cap is wider than it.
bool RespectsUpperBounds(const std::vector<double>& faces, const AxisRefinementOptions& options,
                         int axis) {
  for (std::size_t i = 0; i + 1 < faces.size(); ++i) {
    const double w = faces[i + 1] - faces[i];
    if (w > options.h_max_m * (1 + 1e-12)) return false;
    for (const SpacingCap& cap : options.caps)
      if (cap.axis == axis && faces[i + 1] > cap.lo_m && faces[i] < cap.hi_m &&
          w > cap.h_max_m * (1 + 1e-12))
        return false;
  }
  return true;
}

// Throws unless marching h over [a, b] stays below kMaxCellsPerAxis cells (the ramped march too:
// its widths are never below the smallest of h).
void CheckCellBound(const Spacing& h, double a, double b, int axis) {
  const double h_low = *std::min_element(h.h.begin(), h.h.end());
  if ((b - a) / h_low > kMaxCellsPerAxis) {
    core::InputErrorInfo info = core::ValueError(
        "h_min_m", h_low,
        fmt::format("axis {} would need more than {:g} cells", axis, kMaxCellsPerAxis),
        fmt::format(">= {:g} (m) for this box", (b - a) / kMaxCellsPerAxis));
    throw core::InputError(info);
  }
}

// Step 4 of AdaptAxes: march x_{i+1} = x_i + h(x_i), round the count, rescale onto [a, b].
std::vector<double> MarchFaces(std::span<const double> old_faces, const Spacing& h,
                               const AxisRefinementOptions& options, int axis) {
  const double a = old_faces.front(), b = old_faces.back();
  CheckCellBound(h, a, b, axis);
  std::size_t k = 0;
  auto spacing = [&](double x) {
    while (k + 1 < h.x.size() && h.x[k + 1] <= x) ++k;
    if (k + 1 >= h.x.size() || x < h.x[k]) return x < h.x.front() ? h.h.front() : h.h.back();
    const double t = (x - h.x[k]) / (h.x[k + 1] - h.x[k]);
    return h.h[k] + t * (h.h[k + 1] - h.h[k]);
  };
  std::vector<double> x{a};
  double step = 0;
  for (;;) {
    step = spacing(x.back());
    if (x.back() + step >= b) break;
    x.push_back(x.back() + step);
  }
  const double fraction = (b - x.back()) / step;
  auto scaled = [&](std::size_t faces_kept, double end) {
    std::vector<double> f(x.begin(), x.begin() + static_cast<std::ptrdiff_t>(faces_kept));
    f.push_back(end);
    const double scale = (b - a) / (end - a);
    for (double& v : f) v = a + scale * (v - a);
    f.front() = a;
    f.back() = b;
    return f;
  };
  // Round down (drop the partial step, stretch) when less than half a step is left and that keeps
  // the upper bounds; otherwise round up (complete the step, shrink).
  if (fraction < 0.5 && x.size() >= 2) {
    std::vector<double> down = scaled(x.size() - 1, x.back());
    if (RespectsUpperBounds(down, options, axis)) return down;
  }
  return scaled(x.size(), x.back() + step);
}

// Evaluates a Spacing at increasing x with a moving cursor (constant beyond the ends).
class SpacingCursor {
 public:
  explicit SpacingCursor(const Spacing& h) : h_(h) {}
  double operator()(double x) {
    while (k_ + 1 < h_.x.size() && h_.x[k_ + 1] <= x) ++k_;
    if (k_ + 1 >= h_.x.size() || x < h_.x[k_]) return x < h_.x.front() ? h_.h.front() : h_.h.back();
    const double t = (x - h_.x[k_]) / (h_.x[k_ + 1] - h_.x[k_]);
    return h_.h[k_] + t * (h_.h[k_ + 1] - h_.h[k_]);
  }

 private:
  const Spacing& h_;
  std::size_t k_ = 0;
};

// Faces a + Σ widths scaled about a so that the last one lands exactly on b.
std::vector<double> ScaledFaces(const std::vector<double>& widths, double a, double b) {
  std::vector<double> f{a};
  for (double w : widths) f.push_back(f.back() + w);
  const double scale = (b - a) / (f.back() - a);
  for (double& v : f) v = a + scale * (v - a);
  f.front() = a;
  f.back() = b;
  return f;
}

// The ramped growth limit (AxisRefinementOptions::growth_ramp_cells): the largest ratio of a
// cell's width to its predecessor's, given the predecessor's own ratio q (1 for the first cell).
// Out of non-growth (q ≤ 1) it is 1 + δ, then rises by δ = (r − 1)/ramp per cell up to r: the
// ratios of cell n after a plateau are 1 + (r − 1) min(1, n/ramp), as fluid::GradedAxis.
double RampLimit(double q, double r, int ramp) {
  return std::min(r, std::max(q, 1.0) + (r - 1.0) / ramp);
}

// Lowers widths until every growth ratio obeys RampLimit reading forward and reading backward.
// A forward pass (each width capped by its already final predecessor) then a backward pass
// suffice: a backward lowering makes its cell wider than its successor (the cap is ≥ 1), so it
// only lowers forward ratios that are already below 1, and the forward limit of the successor
// (max(q, 1) + δ with the lowered q < 1 replaced by 1) is not tightened — likewise the other way.
void RampWidths(std::vector<double>& w, double r, int ramp) {
  double q = 1;
  for (std::size_t i = 1; i < w.size(); ++i) {
    w[i] = std::min(w[i], w[i - 1] * RampLimit(q, r, ramp));
    q = w[i] / w[i - 1];
  }
  q = 1;
  for (std::size_t i = w.size() - 1; i-- > 0;) {
    w[i] = std::min(w[i], w[i + 1] * RampLimit(q, r, ramp));
    q = w[i] / w[i + 1];
  }
}

double SumInOrder(const std::vector<double>& w) {
  double s = 0;
  for (double v : w) s += v;
  return s;
}

// Step 4 with the growth ramp (growth_ramp_cells > 0). The forward march caps each width by
// h(x), by the ramped growth over its predecessor, and by B(x): the widths of a mirrored march
// from the box end with the ramp on growth towards the box start (the look-ahead that makes the
// cells shrink gradually into a refined region or a plateau). B is sampled at the left faces of
// its cells, as the forward march samples h, so where B binds the forward cells follow the
// mirrored ones. RampWidths then enforces both ramps exactly on the index sequence (it lowers only
// the few cells where the forward cells fall out of phase with B's). The march continues until
// the ramped widths reach the box end; the count is rounded as in MarchFaces.
std::vector<double> MarchFacesRamped(std::span<const double> old_faces, const Spacing& h,
                                     const AxisRefinementOptions& options, int axis) {
  const double a = old_faces.front(), b = old_faces.back(), length = b - a;
  CheckCellBound(h, a, b, axis);
  const double r = options.max_growth_ratio;
  const int ramp = options.growth_ramp_cells;
  // The mirrored march from b: cell j ends at y_j and has width v_j = min(h(y_j), ramped v_{j−1}).
  Spacing back;
  {
    std::vector<double> y{b}, v;
    double p = 1;
    // h at decreasing y: a cursor moving backwards.
    std::size_t k = h.x.size() - 1;
    auto at = [&](double x) {
      while (k > 0 && h.x[k] > x) --k;
      if (x <= h.x.front()) return h.h.front();
      if (k + 1 >= h.x.size()) return h.h.back();
      const double t = (x - h.x[k]) / (h.x[k + 1] - h.x[k]);
      return h.h[k] + t * (h.h[k + 1] - h.h[k]);
    };
    while (y.back() > a) {
      double w = at(y.back());
      if (!v.empty()) {
        w = std::min(w, v.back() * RampLimit(p, r, ramp));
        p = w / v.back();
      }
      v.push_back(w);
      y.push_back(y.back() - w);
    }
    // Nodes (left face of cell j, v_j) in increasing x.
    for (std::size_t j = v.size(); j-- > 0;) {
      back.x.push_back(y[j + 1]);
      back.h.push_back(v[j]);
    }
  }
  SpacingCursor spacing(h), look_ahead(back);
  std::vector<double> w;
  double x = a, q = 1;
  std::vector<double> up;
  for (;;) {
    double step = std::min(spacing(x), look_ahead(x));
    if (!w.empty()) {
      step = std::min(step, w.back() * RampLimit(q, r, ramp));
      q = step / w.back();
    }
    w.push_back(step);
    x += step;
    if (x >= b) {
      up = w;
      RampWidths(up, r, ramp);
      if (SumInOrder(up) >= length) break;
    }
  }
  // Round down (drop the last cell, stretch) when that leaves the smaller gap to the box end and
  // keeps the upper bounds; otherwise round up (shrink).
  if (w.size() >= 2) {
    std::vector<double> down(w.begin(), w.end() - 1);
    RampWidths(down, r, ramp);
    if (length - SumInOrder(down) < SumInOrder(up) - length) {
      std::vector<double> faces = ScaledFaces(down, a, b);
      if (RespectsUpperBounds(faces, options, axis)) return faces;
    }
  }
  return ScaledFaces(up, a, b);
}

std::vector<double> AxisFaces(std::span<const double> old_faces, const std::vector<double>& target,
                              const AxisRefinementOptions& options, int axis) {
  const Spacing h = BuildSpacing(old_faces, target, options, axis);
  if (options.growth_ramp_cells > 0) return MarchFacesRamped(old_faces, h, options, axis);
  return MarchFaces(old_faces, h, options, axis);
}

}  // namespace

// ---- TensorGrid --------------------------------------------------------------------------------

int TensorGrid::Cells(int axis) const {
  const auto n = faces_m[axis].size();
  return n < 2 ? 0 : static_cast<int>(n - 1);
}

std::int64_t TensorGrid::CellCount() const {
  return static_cast<std::int64_t>(Cells(0)) * Cells(1) * Cells(2);
}

double TensorGrid::Length(int axis) const {
  return faces_m[axis].empty() ? 0.0 : faces_m[axis].back() - faces_m[axis].front();
}

std::vector<double> CellWidths(std::span<const double> faces_m) {
  std::vector<double> w(faces_m.size() < 2 ? 0 : faces_m.size() - 1);
  for (std::size_t i = 0; i < w.size(); ++i) w[i] = faces_m[i + 1] - faces_m[i];
  return w;
}

std::vector<double> CellCentres(std::span<const double> faces_m) {
  std::vector<double> c(faces_m.size() < 2 ? 0 : faces_m.size() - 1);
  for (std::size_t i = 0; i < c.size(); ++i) c[i] = 0.5 * (faces_m[i] + faces_m[i + 1]);
  return c;
}

std::int64_t FlatIndex(const TensorGrid& grid, int i, int j, int k) {
  const std::int64_t nx = grid.Cells(0), ny = grid.Cells(1);
  return i + nx * (j + ny * static_cast<std::int64_t>(k));
}

TensorGrid UniformGrid(std::array<double, 3> lo_m, std::array<double, 3> hi_m,
                       std::array<int, 3> cells) {
  TensorGrid g;
  for (int a = 0; a < 3; ++a) {
    g.faces_m[a].resize(static_cast<std::size_t>(std::max(cells[a], 0)) + 1);
    for (int i = 0; i <= cells[a]; ++i)
      g.faces_m[a][i] = lo_m[a] + (hi_m[a] - lo_m[a]) * i / cells[a];
    g.faces_m[a].back() = hi_m[a];
  }
  return g;
}

void CheckGrid(const TensorGrid& grid, std::string_view name) {
  for (int a = 0; a < 3; ++a) {
    const auto& f = grid.faces_m[a];
    const std::string key = fmt::format("{}.faces_m[{}]", name, a);
    if (f.size() < 2)
      throw core::InputError(core::ValueError(key, fmt::format("{} faces", f.size()),
                                              "an axis needs at least two faces (one cell)",
                                              "n + 1 >= 2 strictly increasing faces (m)"));
    for (std::size_t i = 0; i < f.size(); ++i) {
      if (!std::isfinite(f[i]) || (i > 0 && !(f[i] > f[i - 1])))
        throw core::InputError(core::ValueError(
            fmt::format("{}[{}]", key, i), f[i], "faces must be finite and strictly increasing",
            i > 0 ? fmt::format("> {:g} (the previous face, m)", f[i - 1]) : "a finite value (m)"));
    }
  }
}

std::vector<double> CellSizes(const TensorGrid& grid) {
  const std::array<std::vector<double>, 3> w{
      CellWidths(grid.faces_m[0]), CellWidths(grid.faces_m[1]), CellWidths(grid.faces_m[2])};
  std::vector<double> size(static_cast<std::size_t>(grid.CellCount()));
  const int nx = grid.Cells(0), ny = grid.Cells(1), nz = grid.Cells(2);
  tbb::parallel_for(0, nz, [&](int k) {
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i)
        size[FlatIndex(grid, i, j, k)] = std::cbrt(w[0][i] * w[1][j] * w[2][k]);
  });
  return size;
}

// ---- Criterion ---------------------------------------------------------------------------------

double CriterionConstant(std::span<const double> indicator, std::span<const double> size_m,
                         double lambda_r) {
  CheckSize("size_m", size_m.size(), indicator.size());
  if (indicator.empty())
    throw core::InputError(core::ValueError("indicator", "0 values", "no cells", ">= 1 value"));
  std::vector<double> product(indicator.size());
  tbb::parallel_for(std::size_t{0}, indicator.size(),
                    [&](std::size_t e) { product[e] = size_m[e] * indicator[e]; });
  return lambda_r * DeterministicSum(product) / static_cast<double>(indicator.size());  // Eq 4.22
}

double PreferredSize(double indicator, double c, double h_min_m, double h_max_m) {
  return c / std::max(std::min(indicator, c / h_min_m), c / h_max_m);  // Eq 4.21
}

std::vector<double> PreferredSizes(std::span<const double> indicator, double c, double h_min_m,
                                   double h_max_m) {
  std::vector<double> h(indicator.size());
  tbb::parallel_for(std::size_t{0}, indicator.size(), [&](std::size_t e) {
    h[e] = PreferredSize(indicator[e], c, h_min_m, h_max_m);
  });
  return h;
}

double ConstantFromHep(std::span<const double> indicator, double h_ep_m) {
  if (indicator.empty()) return 0.0;
  return h_ep_m * DeterministicSum(indicator) / static_cast<double>(indicator.size());
}

// ---- Axis spacing ------------------------------------------------------------------------------

bool AxisRefinementOptions::IsValid(std::string* why) const {
  return Report(CheckRefinement(*this), why);
}

bool CellCountSearchOptions::IsValid(std::string* why) const {
  return Report(CheckSearch(*this), why);
}

TensorGrid AdaptAxes(const TensorGrid& old_grid, std::span<const double> preferred_size_m,
                     const AxisRefinementOptions& options) {
  CheckGrid(old_grid, "old_grid");
  if (auto failure = CheckRefinement(options)) throw core::InputError(*failure);
  CheckSize("preferred_size_m", preferred_size_m.size(),
            static_cast<std::size_t>(old_grid.CellCount()));
  TensorGrid grid;
  for (int a = 0; a < 3; ++a) {
    std::vector<double> target =
        SlabReduce(old_grid, preferred_size_m, a, std::numeric_limits<double>::infinity(),
                   [](double x, double y) { return std::min(x, y); });
    for (double& t : target) t = std::clamp(t, options.h_min_m, options.h_max_m);
    grid.faces_m[a] = AxisFaces(old_grid.faces_m[a], target, options, a);
  }
  return grid;
}

// ---- Cell-count search -------------------------------------------------------------------------

CellCountSearchResult SearchCellCount(const TensorGrid& old_grid, std::span<const double> indicator,
                                      const CellCountSearchOptions& options,
                                      const AxisRefinementOptions& refinement) {
  CheckGrid(old_grid, "old_grid");
  if (auto failure = CheckRefinement(refinement)) throw core::InputError(*failure);
  if (auto failure = CheckSearch(options)) throw core::InputError(*failure);
  CheckSize("indicator", indicator.size(), static_cast<std::size_t>(old_grid.CellCount()));
  for (std::size_t e = 0; e < indicator.size(); ++e)
    if (!(std::isfinite(indicator[e]) && indicator[e] >= 0))
      throw core::InputError(core::ValueError(fmt::format("indicator[{}]", e), indicator[e],
                                              "the indicator must be finite and >= 0",
                                              "a gradient magnitude >= 0"));
  // min over a slab of PreferredSize = PreferredSize of the slab's largest indicator (Eq 4.21 is
  // non-increasing in ‖F‖), bit for bit: the search needs the maxima only, once.
  std::array<std::vector<double>, 3> slab_max;
  for (int a = 0; a < 3; ++a)
    slab_max[a] =
        SlabReduce(old_grid, indicator, a, 0.0, [](double x, double y) { return std::max(x, y); });
  const double mean = DeterministicSum(indicator) / static_cast<double>(indicator.size());
  return detail::RunSecant(
      slab_max, mean, old_grid, options, refinement,
      [](std::span<const double> faces, const std::vector<double>& target,
         const AxisRefinementOptions& o, int axis) { return AxisFaces(faces, target, o, axis); });
}

}  // namespace tpn::remesh
