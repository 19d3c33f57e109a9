// remesh/criterion.hpp: Eq 4.21–4.22, the axis spacing of AdaptAxes, the secant search of
// Eq 4.25, the gradient indicators and the validation messages.
#include "remesh/criterion.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <vector>

#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include "core/error.hpp"

namespace tpn::remesh {
namespace {

// Largest ratio of adjacent widths on one axis (either way round).
double MaxGrowth(const std::vector<double>& faces) {
  const std::vector<double> w = CellWidths(faces);
  double r = 1;
  for (std::size_t i = 1; i < w.size(); ++i) r = std::max({r, w[i] / w[i - 1], w[i - 1] / w[i]});
  return r;
}

// Indicator of a Gaussian bump at `centre` (width sigma) on top of a small background.
std::vector<double> BumpIndicator(const TensorGrid& g, std::array<double, 3> centre, double sigma) {
  const auto xc = CellCentres(g.faces_m[0]), yc = CellCentres(g.faces_m[1]),
             zc = CellCentres(g.faces_m[2]);
  std::vector<double> f(static_cast<std::size_t>(g.CellCount()));
  for (int k = 0; k < g.Cells(2); ++k)
    for (int j = 0; j < g.Cells(1); ++j)
      for (int i = 0; i < g.Cells(0); ++i) {
        const double r2 = std::pow(xc[i] - centre[0], 2) + std::pow(yc[j] - centre[1], 2) +
                          std::pow(zc[k] - centre[2], 2);
        f[FlatIndex(g, i, j, k)] = 0.05 + std::exp(-r2 / (2 * sigma * sigma));
      }
  return f;
}

TEST(Criterion, PreferredSizeFollowsEq421) {
  const double c = 0.01, h_min = 0.002, h_max = 0.05;
  // ‖F‖ = 0: max{min{0, c/h_min}, c/h_max} = c/h_max, so h = h_max (Eq 4.21); tolerance 1 ulp.
  EXPECT_DOUBLE_EQ(PreferredSize(0.0, c, h_min, h_max), h_max);
  // ‖F‖ ≫ c/h_min: h = h_min (Eq 4.21); tolerance 1 ulp.
  EXPECT_DOUBLE_EQ(PreferredSize(1e9, c, h_min, h_max), h_min);
  // c/h_max < ‖F‖ < c/h_min: h = c/‖F‖ exactly (the same division, Eq 4.21).
  EXPECT_EQ(PreferredSize(1.0, c, h_min, h_max), c / 1.0);
  EXPECT_EQ(PreferredSize(2.5, c, h_min, h_max), c / 2.5);
  const std::vector<double> f{0.0, 2.5, 1e9};
  const std::vector<double> h = PreferredSizes(f, c, h_min, h_max);
  // Per-cell version equals the scalar one bit for bit.
  EXPECT_EQ(h[0], PreferredSize(0.0, c, h_min, h_max));
  EXPECT_EQ(h[1], PreferredSize(2.5, c, h_min, h_max));
  EXPECT_EQ(h[2], PreferredSize(1e9, c, h_min, h_max));
}

TEST(Criterion, ConstantOfEq422OnThreeCells) {
  // Hand computation: λ_r (1/3)(0.1·2 + 0.2·3 + 0.4·0.5) = 1.5 · (0.2 + 0.6 + 0.2)/3 = 0.5.
  const std::vector<double> f{2.0, 3.0, 0.5}, h{0.1, 0.2, 0.4};
  EXPECT_NEAR(CriterionConstant(f, h, 1.5), 0.5, 1e-15);  // round-off of 3 products and a sum
  // h_ep mapping: c = h_ep · mean‖F‖ = 0.3 · (5.5/3) = 0.55 (file comment of criterion.hpp).
  EXPECT_NEAR(ConstantFromHep(f, 0.3), 0.55, 1e-15);
}

TEST(AdaptAxes, GaussianBumpGivesSmallestCellsAtTheBumpWithinBounds) {
  const TensorGrid old_grid = UniformGrid({0, 0, 0}, {1.0, 0.6, 0.4}, {30, 20, 12});
  const std::vector<double> f = BumpIndicator(old_grid, {0.5, 0.3, 0.2}, 0.05);
  AxisRefinementOptions options;
  options.h_min_m = 0.004;
  options.h_max_m = 0.06;
  options.caps.push_back({1, 0.0, 0.1, 0.02});  // y ∈ [0, 0.1]: h ≤ 20 mm
  const double c = ConstantFromHep(f, 0.05);
  const TensorGrid g =
      AdaptAxes(old_grid, PreferredSizes(f, c, options.h_min_m, options.h_max_m), options);
  for (int a = 0; a < 3; ++a) {
    const auto& faces = g.faces_m[a];
    // Box ends exact (the last face is set to the box end after the rescale).
    EXPECT_EQ(faces.front(), old_grid.faces_m[a].front());
    EXPECT_EQ(faces.back(), old_grid.faces_m[a].back());
    const std::vector<double> w = CellWidths(faces);
    const auto smallest = std::min_element(w.begin(), w.end()) - w.begin();
    const std::vector<double> centres = CellCentres(faces);
    const double bump = a == 0 ? 0.5 : a == 1 ? 0.3 : 0.2;
    // Smallest cell within two old cells (2·L/n) of the bump centre.
    EXPECT_NEAR(centres[smallest], bump, 2 * old_grid.Length(a) / old_grid.Cells(a))
        << "axis " << a;
    // Widths in [h_min (1 − h_max/L), h_max]: the rescale changes every width by one factor within
    // h/L of 1 (criterion.hpp, AdaptAxes); upper bound to 1e-12 relative round-off.
    for (double wi : w) {
      EXPECT_LE(wi, options.h_max_m * (1 + 1e-12));
      EXPECT_GE(wi, options.h_min_m * (1 - options.h_max_m / old_grid.Length(a)));
    }
    // Growth ratio: ≤ r by construction, kept by the uniform rescale; 1e-9 for round-off.
    EXPECT_LE(MaxGrowth(faces), options.max_growth_ratio * (1 + 1e-9)) << "axis " << a;
  }
  // The cap: every cell overlapping y ∈ [0, 0.1] is at most 20 mm wide (1e-12 round-off).
  for (std::size_t i = 0; i + 1 < g.faces_m[1].size(); ++i)
    if (g.faces_m[1][i] < 0.1) {
      EXPECT_LE(g.faces_m[1][i + 1] - g.faces_m[1][i], 0.02 * (1 + 1e-12));
    }
  // The bump is resolved: Eq 4.21 at the peak gives t = clamp(c/‖F‖_max, h_min, h_max); the cells
  // marched across the peak are within one growth step of it (|dh/dx| ≤ 1 − 1/r).
  const std::vector<double> wx = CellWidths(g.faces_m[0]);
  const double f_max = *std::max_element(f.begin(), f.end());
  const double t_peak = std::clamp(c / f_max, options.h_min_m, options.h_max_m);
  EXPECT_LE(*std::min_element(wx.begin(), wx.end()), t_peak * options.max_growth_ratio);
}

TEST(AdaptAxes, DeterministicAcrossThreadCounts) {
  const TensorGrid old_grid = UniformGrid({0, 0, 0}, {1.0, 0.6, 0.4}, {40, 30, 20});
  const std::vector<double> f = BumpIndicator(old_grid, {0.3, 0.2, 0.1}, 0.08);
  const AxisRefinementOptions options;
  auto run = [&](int threads) {
    const tbb::global_control limit(tbb::global_control::max_allowed_parallelism, threads);
    const double c = ConstantFromHep(f, 0.03);
    return AdaptAxes(old_grid, PreferredSizes(f, c, options.h_min_m, options.h_max_m), options);
  };
  const TensorGrid one = run(1), two = run(2);
  for (int a = 0; a < 3; ++a) EXPECT_EQ(one.faces_m[a], two.faces_m[a]);  // bit-identical
}

TEST(SearchCellCount, ReachesTwoHundredThousandCellsInAFewIterations) {
  const TensorGrid old_grid = UniformGrid({0, 0, 0}, {1.0, 0.6, 0.4}, {40, 40, 40});
  const std::vector<double> f = BumpIndicator(old_grid, {0.4, 0.3, 0.1}, 0.06);
  const CellCountSearchOptions options;  // 200 000 ± 10 %
  const CellCountSearchResult r = SearchCellCount(old_grid, f, options, AxisRefinementOptions{});
  std::printf("secant search: %d grids built\n", r.iterations);
  for (const auto& [h_ep, n] : r.history)
    std::printf("  h_ep = %.6g m  N = %lld\n", h_ep, (long long)n);
  ASSERT_TRUE(r.converged) << r.message;
  // Thesis band: 180 000 ≤ N ≤ 220 000 (§4.5).
  EXPECT_NEAR(static_cast<double>(r.grid.CellCount()), 2e5, 2e4);
  EXPECT_LE(r.iterations, 8);  // "a handful": the log-log secant needs few steps
  ASSERT_EQ(r.history.size(), static_cast<std::size_t>(r.iterations));
  EXPECT_EQ(r.history.back().second, r.grid.CellCount());
  EXPECT_EQ(r.history.back().first, r.h_ep_m);
  EXPECT_TRUE(r.message.empty());
}

TEST(SearchCellCount, TargetAboveTheHMinLimitNamesHMin) {
  const TensorGrid old_grid = UniformGrid({0, 0, 0}, {1.0, 0.6, 0.4}, {20, 20, 20});
  const std::vector<double> f = BumpIndicator(old_grid, {0.4, 0.3, 0.1}, 0.06);
  CellCountSearchOptions options;
  options.target_cells = 1'000'000'000;  // h_min = 2 mm allows at most 500·300·200 = 3·10⁷
  const CellCountSearchResult r = SearchCellCount(old_grid, f, options, AxisRefinementOptions{});
  EXPECT_FALSE(r.converged);
  EXPECT_NE(r.message.find("h_min"), std::string::npos) << r.message;
  EXPECT_NE(r.message.find("target_cells"), std::string::npos) << r.message;
  EXPECT_GT(r.grid.CellCount(), 0);  // the closest grid (the all-h_min limit) is returned
}

TEST(SearchCellCount, CapForcingTooManyCellsNamesTheCap) {
  const TensorGrid old_grid = UniformGrid({0, 0, 0}, {1.0, 0.6, 0.4}, {20, 20, 20});
  const std::vector<double> f = BumpIndicator(old_grid, {0.4, 0.3, 0.1}, 0.06);
  CellCountSearchOptions options;
  // Without caps h_max = 50 mm gives 20·12·8 = 1920 cells at the fewest, below 50 000; a 1 mm cap
  // over the whole x axis forces 1000·12·8 = 96 000.
  options.target_cells = 50000;
  AxisRefinementOptions refinement;
  refinement.caps.push_back({0, 0.0, 1.0, 0.001});
  const CellCountSearchResult r = SearchCellCount(old_grid, f, options, refinement);
  EXPECT_FALSE(r.converged);
  EXPECT_NE(r.message.find("caps[0]"), std::string::npos) << r.message;
  // Without the cap the same target fails on h_max instead.
  options.target_cells = 10;  // below the 1920 cells of the all-h_max grid
  const CellCountSearchResult s = SearchCellCount(old_grid, f, options, AxisRefinementOptions{});
  EXPECT_FALSE(s.converged);
  EXPECT_NE(s.message.find("h_max"), std::string::npos) << s.message;
}

TEST(Indicator, GradientOfALinearFieldIsExactOnAStretchedGrid) {
  TensorGrid g;
  g.faces_m[0] = {0, 0.1, 0.15, 0.3, 0.32, 0.5};
  g.faces_m[1] = {0, 0.2, 0.25, 0.6};
  g.faces_m[2] = {0, 0.1, 0.4};
  const auto xc = CellCentres(g.faces_m[0]), yc = CellCentres(g.faces_m[1]),
             zc = CellCentres(g.faces_m[2]);
  std::vector<double> q(static_cast<std::size_t>(g.CellCount()));
  for (int k = 0; k < 2; ++k)
    for (int j = 0; j < 3; ++j)
      for (int i = 0; i < 5; ++i) q[FlatIndex(g, i, j, k)] = 3 * xc[i] - 4 * yc[j] + 12 * zc[k];
  const std::vector<double> m = GradientMagnitude(g, q);
  // |(3, −4, 12)| = 13 everywhere: the stencils are exact for linear data (round-off 1e-12).
  for (double v : m) EXPECT_NEAR(v, 13.0, 1e-12);
  // kBoth of p and a zero velocity is |∇p| / mean|∇p| = 1 (the velocity part, zero mean, drops).
  const std::vector<double> zero(q.size(), 0.0);
  const std::vector<double> both =
      ComputeIndicator(g, Indicator::kBoth, FlowFields{q, {zero, zero, zero}});
  for (double v : both) EXPECT_NEAR(v, 1.0, 1e-12);
}

TEST(Validation, BadOptionsAndInputsNameTheField) {
  const TensorGrid grid = UniformGrid({0, 0, 0}, {1, 1, 1}, {4, 4, 4});
  const std::vector<double> h(64, 0.1);
  auto message = [&](const AxisRefinementOptions& o, std::span<const double> sizes) {
    try {
      AdaptAxes(grid, sizes, o);
    } catch (const core::InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  AxisRefinementOptions o;
  o.h_min_m = 0;
  EXPECT_NE(message(o, h).find("h_min_m"), std::string::npos);
  o = {};
  o.h_max_m = 0.001;
  EXPECT_NE(message(o, h).find("h_max_m"), std::string::npos);
  o = {};
  o.max_growth_ratio = 1.0;
  EXPECT_NE(message(o, h).find("max_growth_ratio"), std::string::npos);
  EXPECT_NE(message({}, std::vector<double>(10, 0.1)).find("preferred_size_m"), std::string::npos);
  CellCountSearchOptions s;
  s.target_cells = 0;
  std::string why;
  EXPECT_FALSE(s.IsValid(&why));
  EXPECT_NE(why.find("target_cells"), std::string::npos) << why;
  TensorGrid bad = grid;
  bad.faces_m[2] = {0, 0.5, 0.5, 1};
  try {
    CheckGrid(bad, "old_grid");
    ADD_FAILURE() << "repeated face accepted";
  } catch (const core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("old_grid.faces_m[2][2]"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace tpn::remesh
