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
  ASSERT_GT(options.growth_ramp_cells, 0);  // the ramped march (the default) is the one tested
}

// Checks the growth ramp on one axis: reading the widths in `order` (+1 forward, −1 backward),
// every ratio is ≤ r and exceeds max(previous ratio, 1) by at most (r − 1)/ramp (1e-9 round-off).
void ExpectRamped(const std::vector<double>& faces, double r, int ramp, int order) {
  std::vector<double> w = CellWidths(faces);
  if (order < 0) std::reverse(w.begin(), w.end());
  const double step = (r - 1) / ramp;
  double q_prev = 1;
  for (std::size_t i = 1; i < w.size(); ++i) {
    const double q = w[i] / w[i - 1];
    EXPECT_LE(q, r + 1e-9) << "cell " << i << " order " << order;
    EXPECT_LE(q, std::max(q_prev, 1.0) + step + 1e-9) << "cell " << i << " order " << order;
    q_prev = q;
  }
}

// A 1-D problem (one cell along y and z): x ∈ [0, 1], a λ/10-like cap of 10 mm on [0.35, 0.55]
// and h_max = 50 mm elsewhere (no refinement: the all-h_max preferred size).
struct PlateauAxis {
  TensorGrid old_grid = UniformGrid({0, 0, 0}, {1.0, 0.2, 0.2}, {40, 1, 1});
  AxisRefinementOptions options;
  PlateauAxis() {
    options.h_min_m = 0.004;
    options.h_max_m = 0.05;
    options.max_growth_ratio = 1.2;
    options.caps.push_back({0, 0.35, 0.55, 0.01});
  }
  std::vector<double> Faces() const {
    return AdaptAxes(old_grid, std::vector<double>(40, options.h_max_m), options).faces_m[0];
  }
};

TEST(AdaptAxes, GrowthRampsUpOverSixCellsOnBothSidesOfACappedPlateau) {
  PlateauAxis p;
  ASSERT_EQ(p.options.growth_ramp_cells, 6);  // the default
  const std::vector<double> faces = p.Faces();
  const std::vector<double> w = CellWidths(faces);
  const double r = 1.2, step = (r - 1) / 6;
  std::printf("ramped plateau axis, %zu cells; widths (mm) and ratios around the plateau:\n",
              w.size());
  for (std::size_t i = 0; i < w.size(); ++i)
    std::printf("  %2zu x = %.4f  w = %7.3f  %s%.4f\n", i, faces[i], 1e3 * w[i],
                i ? "w/w_prev = " : "", i ? w[i] / w[i - 1] : 0.0);
  EXPECT_EQ(faces.front(), 0.0);
  EXPECT_EQ(faces.back(), 1.0);
  // Both reading directions: into the plateau the cells shrink as gradually as they grow out.
  ExpectRamped(faces, r, 6, +1);
  ExpectRamped(faces, r, 6, -1);
  // Forward ratios never rise by more than (r − 1)/6 from one cell to the next (the brief's
  // statement; it includes the cells entering the plateau, whose ratios rise towards 1).
  for (std::size_t i = 2; i < w.size(); ++i)
    EXPECT_LE(w[i] / w[i - 1] - w[i - 1] / w[i - 2], step + 1e-9) << "cell " << i;
  // Caps and h_max exactly (relative round-off 1e-12), the floor h_min (less the rescale).
  for (std::size_t i = 0; i < w.size(); ++i) {
    EXPECT_LE(w[i], p.options.h_max_m * (1 + 1e-12));
    EXPECT_GE(w[i], p.options.h_min_m * (1 - p.options.h_max_m));
    if (faces[i + 1] > 0.35 && faces[i] < 0.55) {
      EXPECT_LE(w[i], 0.01 * (1 + 1e-12)) << i;
    }
  }
  // The growth does ramp up to r (is not merely capped lower): somewhere the ratio reaches r.
  double q_max = 1;
  for (std::size_t i = 1; i < w.size(); ++i) q_max = std::max(q_max, w[i] / w[i - 1]);
  EXPECT_GT(q_max, r - 1e-9);
  // Without the ramp the same axis jumps from ratio 1 to ~1.17 (the kink the ramp removes).
  p.options.growth_ramp_cells = 0;
  const std::vector<double> abrupt = CellWidths(p.Faces());
  double jump = 0;
  for (std::size_t i = 2; i < abrupt.size(); ++i)
    jump = std::max(jump, abrupt[i] / abrupt[i - 1] - abrupt[i - 1] / abrupt[i - 2]);
  EXPECT_GT(jump, 0.1);
}

TEST(AdaptAxes, RampedAxesRespectCapsAndBoundsOverManyTargets) {
  const TensorGrid old_grid = UniformGrid({0, 0, 0}, {1.0, 0.6, 0.4}, {40, 30, 20});
  AxisRefinementOptions options;
  options.h_min_m = 0.003;
  options.h_max_m = 0.06;
  options.caps.push_back({0, 0.1, 0.3, 0.012});
  options.caps.push_back({1, 0.25, 0.27, 0.008});
  options.caps.push_back({2, 0.0, 0.05, 0.002});  // below h_min: the cap wins
  for (const double centre : {0.2, 0.33, 0.61}) {
    const std::vector<double> f = BumpIndicator(old_grid, {centre, centre / 2, centre / 3}, 0.04);
    for (const double h_ep : {0.005, 0.02, 0.08}) {
      const double c = ConstantFromHep(f, h_ep);
      const TensorGrid g =
          AdaptAxes(old_grid, PreferredSizes(f, c, options.h_min_m, options.h_max_m), options);
      for (int a = 0; a < 3; ++a) {
        const auto& faces = g.faces_m[a];
        EXPECT_EQ(faces.front(), old_grid.faces_m[a].front());
        EXPECT_EQ(faces.back(), old_grid.faces_m[a].back());
        ExpectRamped(faces, options.max_growth_ratio, 6, +1);
        ExpectRamped(faces, options.max_growth_ratio, 6, -1);
        for (std::size_t i = 0; i + 1 < faces.size(); ++i) {
          const double w = faces[i + 1] - faces[i];
          EXPECT_LE(w, options.h_max_m * (1 + 1e-12));
          for (const SpacingCap& cap : options.caps)
            if (cap.axis == a && faces[i + 1] > cap.lo_m && faces[i] < cap.hi_m) {
              EXPECT_LE(w, cap.h_max_m * (1 + 1e-12))
                  << "axis " << a << " cell " << i << " centre " << centre << " h_ep " << h_ep;
            }
          const double floor = a == 2 ? 0.002 : options.h_min_m;
          EXPECT_GE(w, floor * (1 - options.h_max_m / old_grid.Length(a)));
        }
      }
    }
  }
}

TEST(AdaptAxes, NoRampReproducesTheAbruptGrowthFacesExactly) {
  // Regression: the faces of AdaptAxes before the growth ramp existed (growth_ramp_cells = 0),
  // recorded bit for bit (hex floats) on a cap plateau and a bump.
  const std::vector<double> before{0x0p+0,
                                   0x1.10ddf36191838p-5,
                                   0x1.f441938835713p-5,
                                   0x1.58dfa1d4345bap-4,
                                   0x1.a7d4008c49b8dp-4,
                                   0x1.e99fa4d05b867p-4,
                                   0x1.103a01848a838p-3,
                                   0x1.27127e1c2d23dp-3,
                                   0x1.3b8989f6b1a75p-3,
                                   0x1.500095d1362acp-3,
                                   0x1.6477a1abbaae4p-3,
                                   0x1.78eead863f31cp-3,
                                   0x1.8d65b960c3b54p-3,
                                   0x1.a1dcc53b4838bp-3,
                                   0x1.b653d115ccbc3p-3,
                                   0x1.cacadcf0513fbp-3,
                                   0x1.df41e8cad5c33p-3,
                                   0x1.f3b8f4a55a46bp-3,
                                   0x1.0418003fef651p-2,
                                   0x1.0e53862d31a6dp-2,
                                   0x1.188f0c1a73e89p-2,
                                   0x1.22ca9207b62a5p-2,
                                   0x1.2d0617f4f86c1p-2,
                                   0x1.37419de23aaddp-2,
                                   0x1.417d23cf7cef8p-2,
                                   0x1.4bb8a9bcbf314p-2,
                                   0x1.55f42faa0173p-2,
                                   0x1.602fb59743b4cp-2,
                                   0x1.6a6b3b8485f68p-2,
                                   0x1.74a6c171c8384p-2,
                                   0x1.7ee2475f0a7ap-2,
                                   0x1.891dcd4c4cbbcp-2,
                                   0x1.935953398efd7p-2,
                                   0x1.9d94d926d13f3p-2,
                                   0x1.a7d05f141380fp-2,
                                   0x1.b20be50155c2bp-2,
                                   0x1.bc476aee98047p-2,
                                   0x1.c682f0dbda463p-2,
                                   0x1.d0be76c91c87fp-2,
                                   0x1.dbb0a40f1d48ap-2,
                                   0x1.e875d8e0c8d42p-2,
                                   0x1.f75bebd5664c4p-2,
                                   0x1.045ed64eb9ac3p-1,
                                   0x1.0e8286c36bf33p-1,
                                   0x1.1a56d4a0e69b7p-1,
                                   0x1.27b7740e91f8p-1,
                                   0x1.345de7f29553ep-1,
                                   0x1.3ee89ddb42cb1p-1,
                                   0x1.47b18ac7d3591p-1,
                                   0x1.4f03a58cf67a1p-1,
                                   0x1.551d668693c04p-1,
                                   0x1.5a32dcabec256p-1,
                                   0x1.5e6f69cb0b245p-1,
                                   0x1.61f734ba4fa38p-1,
                                   0x1.65473756ca657p-1,
                                   0x1.689739f345276p-1,
                                   0x1.6be73c8fbfe95p-1,
                                   0x1.6f373f2c3aab5p-1,
                                   0x1.72f9b674b078dp-1,
                                   0x1.775c96f3e4935p-1,
                                   0x1.7c7a9cdda15cep-1,
                                   0x1.8272f918fd9d5p-1,
                                   0x1.896a0f5e3e933p-1,
                                   0x1.918a54045fb21p-1,
                                   0x1.9b054ec63100bp-1,
                                   0x1.a614c8a84fdc7p-1,
                                   0x1.b2fc2c301e878p-1,
                                   0x1.c20a204e8fa46p-1,
                                   0x1.d39a67c768f0cp-1,
                                   0x1.e818107f111f3p-1,
                                   0x1p+0};
  const TensorGrid old_grid = UniformGrid({0, 0, 0}, {1.0, 0.2, 0.2}, {40, 1, 1});
  const auto xc = CellCentres(old_grid.faces_m[0]);
  std::vector<double> f(40);
  for (int i = 0; i < 40; ++i)
    f[i] = 0.05 + std::exp(-std::pow(xc[i] - 0.7, 2) / (2 * 0.03 * 0.03));
  AxisRefinementOptions o;
  o.h_min_m = 0.004;
  o.h_max_m = 0.05;
  o.growth_ramp_cells = 0;
  o.caps.push_back({0, 0.2, 0.4, 0.01});
  const double c = ConstantFromHep(f, 0.05);
  const TensorGrid g = AdaptAxes(old_grid, PreferredSizes(f, c, o.h_min_m, o.h_max_m), o);
  EXPECT_EQ(g.faces_m[0], before);  // bit-identical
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
  o = {};
  o.growth_ramp_cells = -1;
  EXPECT_NE(message(o, h).find("growth_ramp_cells"), std::string::npos);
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
