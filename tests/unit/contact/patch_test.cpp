// TracePatch (contact/patch.hpp): the interpolated edge, area and extents of a contact region on a
// tire-like grid (stations periodic with station 0 at x = 0, as the tire's lowest meridian). The
// grids and their gap fields are contact/verification.hpp's, shared with `tpn verify contact`.
#include "contact/patch.hpp"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "contact/verification.hpp"

namespace tpn::contact {
namespace {

TEST(TracePatch, QuadraticDepartureRecoversTheEdgeExactlyOnTheAxes) {
  const EllipticPatch ellipse;  // a = 62 mm, b = 41 mm: edges between nodes on both axes
  const double a = ellipse.semi_length_m, b = ellipse.semi_width_m;
  const PatchGrid g = EllipticPatchGrid(ellipse);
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
  const CylinderCut cut;  // R = 0.3 m, δ = 12 mm, 25 mm stations
  const double half = std::sqrt(2 * cut.radius_m * cut.depth_m);  // 84.85 mm
  const PatchGrid g = CylinderCutGrid(cut);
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
  const PatchGrid g = EllipticPatchGrid({.semi_length_m = 0.07,
                                         .semi_width_m = 0.05,
                                         .stations = 24,
                                         .meridional = 15,
                                         .station_spacing_m = 0.03,
                                         .meridional_spacing_m = 0.01});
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
