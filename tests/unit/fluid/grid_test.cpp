// The stretched axis: centres, widths, ghost mirroring and wrapping, the metric dξ/dx.
#include <gtest/gtest.h>

#include <cmath>

#include "core/error.hpp"
#include "fluid/grid.hpp"

namespace tpn::fluid {
namespace {

TEST(Axis, UniformAxisHasExactCentresAndUnitMetric) {
  const Axis a = UniformAxis(0.0, 1.0, 10);
  EXPECT_DOUBLE_EQ(a.Centre_m(0), 0.05);    // (0 + 0.1)/2
  EXPECT_DOUBLE_EQ(a.Centre_m(-1), -0.05);  // mirrored across the face at 0
  EXPECT_DOUBLE_EQ(a.Centre_m(10), 1.05);   // mirrored across the face at 1
  for (int i = -1; i <= 10; ++i)
    EXPECT_NEAR(a.inverse_metric[static_cast<std::size_t>(i + kGhost)], 10.0, 1e-9);  // 1/h
}

TEST(Axis, PeriodicGhostsWrap) {
  const Axis a = UniformAxis(0.0, 2.0, 8, true);
  EXPECT_DOUBLE_EQ(a.Centre_m(-1), a.Centre_m(7) - 2.0);
  EXPECT_DOUBLE_EQ(a.Centre_m(9), a.Centre_m(1) + 2.0);
}

TEST(Axis, MetricOfASmoothStretchingIsFourthOrder) {
  // x(ξ) = e^{ξ}: x_ξ = e^{ξ} exactly; the five-point stencil's error is O(Δξ⁴), so halving Δξ
  // divides it by ~16 (accept ≥ 12).
  auto error = [](int n) {
    std::vector<double> faces;
    for (int i = 0; i <= n; ++i) faces.push_back(std::exp(static_cast<double>(i) / n));
    const Axis a = MakeAxis(faces);
    double e = 0;
    for (int i = 2; i < n - 2; ++i) {
      // Centres are face midpoints, x_c = (e^{ξ_i} + e^{ξ_{i+1}})/2 = e^{ξ_{i+½}}·cosh(Δξ/2): a
      // constant factor, so x_ξ at a centre is x_c exactly, in units of Δξ.
      const double exact = a.Centre_m(i) / n;
      e = std::max(
          e,
          std::abs(1.0 / a.inverse_metric[static_cast<std::size_t>(i + kGhost)] - exact) / exact);
    }
    return e;
  };
  EXPECT_GT(error(20) / error(40), 12.0);
}

TEST(Axis, GradedAxisKeepsTheInteriorUniformAndGrowsOutside) {
  const Axis a = GradedAxis(-0.3, 0.3, 0.01, 0.2, 0.1, 1.1);
  EXPECT_DOUBLE_EQ(a.Lower_m(), -0.5);
  EXPECT_DOUBLE_EQ(a.Upper_m(), 0.4);
  int interior = 0;
  for (int i = 0; i < a.Cells(); ++i) {
    const double x = a.Centre_m(i);
    if (x > -0.3 && x < 0.3) {
      EXPECT_NEAR(a.Width_m(i), 0.01, 1e-12);
      ++interior;
    }
    if (i + 1 < a.Cells()) {  // neighbours differ by the growth, the outermost by ≤ 1.5·growth
      const double r = a.Width_m(i + 1) / a.Width_m(i);
      EXPECT_LT(std::max(r, 1 / r), 1.65 + 1e-9);
    }
  }
  EXPECT_EQ(interior, 60);
}

TEST(Axis, RejectsFacesOutOfOrder) {
  EXPECT_THROW(MakeAxis({0.0, 0.2, 0.1}), core::InputError);
  EXPECT_THROW(MakeAxis({0.0}), core::InputError);
}

TEST(Grid, IndexingAndCellOf) {
  const Grid g = MakeGrid(UniformAxis(0, 1, 4), UniformAxis(0, 1, 5), UniformAxis(0, 1, 6));
  EXPECT_EQ(g.CellCount(), 120);
  EXPECT_EQ(g.PaddedSize(),
            static_cast<std::size_t>((4 + 2 * kGhost) * (5 + 2 * kGhost) * (6 + 2 * kGhost)));
  EXPECT_EQ(g.Index(1, 0, 0) - g.Index(0, 0, 0), 1u);
  EXPECT_EQ(g.Index(0, 1, 0) - g.Index(0, 0, 0), static_cast<std::size_t>(4 + 2 * kGhost));
  EXPECT_EQ(g.axes[0].CellOf(0.3), 1);
  EXPECT_EQ(g.axes[0].CellOf(-5.0), 0);
  EXPECT_EQ(g.axes[0].CentreBelow(0.2), 0);  // centres 0.125, 0.375, …
}

}  // namespace
}  // namespace tpn::fluid
