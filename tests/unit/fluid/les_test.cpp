// The Smagorinsky model (Eq 4.13) and its near-wall limit.
#include <gtest/gtest.h>

#include <cmath>

#include "fluid/les.hpp"

namespace tpn::fluid {
namespace {

TEST(Smagorinsky, VanishesForUniformFlowAndRigidRotation) {
  // Issue 5: the sub-grid term is zero for a rigid rotation and a uniform flow (exactly).
  EXPECT_EQ(SmagorinskyViscosity(1.2, 0.1, 0.01, 1e9, Eigen::Matrix3d::Zero()), 0.0);
  Eigen::Matrix3d rotation;  // U = ω × x, ω = (1, −2, 3) rad/s: ∇U antisymmetric
  rotation << 0, -3, -2, 3, 0, -1, 2, 1, 0;
  EXPECT_EQ(SmagorinskyViscosity(1.2, 0.1, 0.01, 1e9, 1000.0 * rotation), 0.0);
}

TEST(Smagorinsky, SimpleShearValue) {
  // u = γ y: e_xy = e_yx = γ/2, √(e:e) = γ/√2, μ_t = √2 ρ (CΔ)² γ/√2 = ρ (CΔ)² γ.
  Eigen::Matrix3d g = Eigen::Matrix3d::Zero();
  g(0, 1) = 100.0;
  EXPECT_NEAR(SmagorinskyViscosity(1.205, 0.1, 0.01, 1e9, g), 1.205 * 1e-6 * 100.0, 1e-15);
}

TEST(Smagorinsky, NearWallLimitUsesVonKarmanLength) {
  // l = min(CΔ, κ d): at d = 1 mm, κd = 0.41 mm < CΔ = 1 mm.
  EXPECT_NEAR(MixingLengthSquared(0.1, 0.01, 0.001), std::pow(0.41e-3, 2), 1e-18);
  EXPECT_NEAR(MixingLengthSquared(0.1, 0.01, 1.0), 1e-6, 1e-18);
}

}  // namespace
}  // namespace tpn::fluid
