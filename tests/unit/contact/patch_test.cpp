// TracePatch (contact/patch.hpp): the interpolated edge, area and extents of a contact region on a
// tire-like grid (stations periodic with station 0 at x = 0, as the tire's lowest meridian).
#include "contact/patch.hpp"

#include <cmath>
#include <functional>
#include <numbers>

#include <gtest/gtest.h>

namespace tpn::contact {
namespace {

// N stations at spacing hx with station 0 at x = 0 and stations N/2 … N−1 at negative x (the
// grid wraps between them, as a tire's circumference does), n meridional nodes centred on y = 0.
PatchGrid TireLikeGrid(int stations, int meridional, double hx, double hy,
                       const std::function<double(double, double)>& gap) {
  PatchGrid g;
  g.stations = stations;
  g.meridional = meridional;
  for (int j = 0; j < stations; ++j) {
    const double x = hx * (j < stations / 2 ? j : j - stations);
    for (int i = 0; i < meridional; ++i) {
      const double y = hy * (i - (meridional - 1) / 2);
      g.position_m.emplace_back(x, y);
      g.gap_m.push_back(gap(x, y));
    }
  }
  return g;
}

// An elliptical patch with semi-axes (a, b) whose gap grows quadratically outside it, as a smooth
// surface leaving the road tangentially: g = c·s², s = √((x/a)² + (y/b)²) − 1.
double EllipseGap(double x, double y, double a, double b) {
  const double s = std::sqrt((x / a) * (x / a) + (y / b) * (y / b)) - 1.0;
  return s <= 0.0 ? -1e-4 : 0.05 * s * s;
}

TEST(TracePatch, QuadraticDepartureRecoversTheEdgeExactlyOnTheAxes) {
  const double a = 0.062, b = 0.041;  // m, edges between nodes on both axes
  const PatchGrid g = TireLikeGrid(80, 41, 0.025, 0.009,
                                   [&](double x, double y) { return EllipseGap(x, y, a, b); });
  const PatchOutline p = TracePatch(g);
  ASSERT_FALSE(p.Empty());
  ASSERT_EQ(p.loops_m.size(), 1u);
  // Reference: the exact extents 2a, 2b. Along the axes the gap is exactly c(|x| − a)²/a², so the
  // √g rule is exact there (round-off only).
  EXPECT_NEAR(p.length_m, 2 * a, 1e-12);
  EXPECT_NEAR(p.width_m, 2 * b, 1e-12);
  // Reference: πab. The outline is a polygon through edge points, each cell's chord cutting
  // the ellipse: within 3 % at 5 nodes along the short semi-axis.
  EXPECT_NEAR(p.area_m2, std::numbers::pi * a * b, 0.03 * std::numbers::pi * a * b);
  // Counting nodes: the 5 stations in contact (x = 0, ±25, ±50 mm) span 100 mm against 124 mm.
  int in_line = 0;
  for (int j = 0; j < g.stations; ++j) in_line += g.gap_m[g.meridional * j + 20] <= 0 ? 1 : 0;
  EXPECT_EQ(in_line, 5);
}

TEST(TracePatch, RigidCylinderCutByThePlaneUsesTheQuadraticThroughThreeNodes) {
  // A rigid cylinder of radius R pressed by δ: g = x²/(2R) − δ, crossing zero at a slope, where
  // the √g rule would put the edge beyond the last node in contact. Exact half-length √(2Rδ).
  const double radius = 0.3, depth = 0.012, hx = 0.025;
  const double half = std::sqrt(2 * radius * depth);  // 84.85 mm
  const PatchGrid g = TireLikeGrid(80, 21, hx, 0.01, [&](double x, double y) {
    return std::abs(y) <= 0.05 ? x * x / (2 * radius) - depth : 1.0;
  });
  const PatchOutline p = TracePatch(g);
  // Reference 2√(2Rδ): the gap is exactly quadratic, so the fit is exact (round-off).
  EXPECT_NEAR(p.length_m, 2 * half, 1e-12);
  // Counting nodes: x = 0, ±25, ±50, ±75 mm in contact, 150 mm against 169.7 mm.
  int in_line = 0;
  for (int j = 0; j < g.stations; ++j) in_line += g.gap_m[g.meridional * j + 10] <= 0 ? 1 : 0;
  EXPECT_EQ(in_line, 7);
}

TEST(TracePatch, PatchAcrossTheStationSeamIsOneLoop) {
  // Centred at x = 0: stations 0, 1, 2 and N−1, N−2 are in contact; the seam between stations
  // N/2 − 1 and N/2 (far from the patch) must not matter, the one at 0 / N − 1 is inside it.
  const PatchGrid g = TireLikeGrid(
      24, 15, 0.03, 0.01, [&](double x, double y) { return EllipseGap(x, y, 0.07, 0.05); });
  const PatchOutline p = TracePatch(g);
  ASSERT_EQ(p.loops_m.size(), 1u);
  EXPECT_NEAR(p.length_m, 0.14, 1e-12);  // exact by the √g rule on the axis (first test)
  EXPECT_NEAR(0.5 * (p.min_m.x() + p.max_m.x()), 0.0, 1e-12);  // symmetric about the seam
}

TEST(TracePatch, NoContactIsEmptyAndSizesAreChecked) {
  const PatchGrid g = TireLikeGrid(12, 5, 0.03, 0.01, [](double, double) { return 1e-3; });
  const PatchOutline p = TracePatch(g);
  EXPECT_TRUE(p.Empty());
  EXPECT_EQ(p.area_m2, 0.0);
  PatchGrid bad = g;
  bad.gap_m.pop_back();
  EXPECT_THROW((void)TracePatch(bad), std::invalid_argument);
}

}  // namespace
}  // namespace tpn::contact
