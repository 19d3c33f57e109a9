// The calibration's parameters: their order and scale (Table 3.1), the tire they make, and the
// projection that keeps every candidate admissible (Eq 3.3–3.5).
#include "calibrate/stiffness_parameters.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <random>

#include "core/tire_file.hpp"
#include "tire/material.hpp"

namespace tpn::calibrate {
namespace {

core::TireSpec TableThreeOne() {
  return core::LoadTireFile(std::filesystem::path(TPN_SOURCE_DIR) /
                            "data/tires/piarc_smooth_table_3_1.toml");
}

TEST(StiffnessParameters, TheEightConstantsOfSectionThreeFiveScaledByTableThreeOne) {
  const core::TireSpec t = TableThreeOne();
  const auto p = StiffnessParameters(t, {});
  ASSERT_EQ(p.size(), 8u);
  EXPECT_EQ(p[0].Name(), "tread.E_circumferential_MPa");
  EXPECT_EQ(p[3].Name(), "tread.nu");
  EXPECT_EQ(p[6].Name(), "sidewall.G_MPa");
  // Table 3.1: tread E_circ 1.0E+08 N/m², sidewall G 5.4E+07 N/m² (exact: read from the file).
  EXPECT_DOUBLE_EQ(p[0].FileValue(1.0), 100.0);
  EXPECT_DOUBLE_EQ(p[6].FileValue(1.0), 54.0);
  // §3.5: bounds ±90 % of the expected values.
  EXPECT_DOUBLE_EQ(p[2].lower, 0.1);
  EXPECT_DOUBLE_EQ(p[2].upper, 1.9);
  for (double x : ScaledValues(p, t)) EXPECT_DOUBLE_EQ(x, 1.0);

  ParameterChoice all;
  all.thicknesses = all.density = true;
  const auto q = StiffnessParameters(t, all);
  ASSERT_EQ(q.size(), 11u);
  EXPECT_EQ(q[8].Name(), "tread_thickness_mm");
  EXPECT_DOUBLE_EQ(q[9].FileValue(1.0), 10.0);  // Table 3.1: sidewall 10 mm
  EXPECT_EQ(q[10].Name(), "density_kg_m3");
}

TEST(StiffnessParameters, TheProfileAddsTheCrownRadiusAndTheTreadWidthWithinHalfTheirValues) {
  const core::TireSpec t = TableThreeOne();
  ParameterChoice profile;
  profile.profile = true;
  const auto p = StiffnessParameters(t, profile);
  ASSERT_EQ(p.size(), 10u);
  EXPECT_EQ(p[8].Name(), "crown_radius_mm");
  EXPECT_EQ(p[9].Name(), "tread_width_mm");
  // data/tires/piarc_smooth.toml's ASSUMPTIONS, repeated by the Table 3.1 file: 160 and 120 mm.
  EXPECT_DOUBLE_EQ(p[8].FileValue(1.0), 160.0);
  EXPECT_DOUBLE_EQ(p[9].FileValue(1.0), 120.0);
  EXPECT_DOUBLE_EQ(p[9].lower, 0.5);  // ±50 %: at most 180 mm, the section width
  EXPECT_DOUBLE_EQ(p[9].upper, 1.5);
  std::vector<double> x(p.size(), 1.0);
  x[8] = 1.25;
  x[9] = 0.875;
  const core::TireSpec s = WithParameters(t, p, x);
  EXPECT_DOUBLE_EQ(s.geometry.crown_radius_m, 0.2);
  EXPECT_DOUBLE_EQ(s.geometry.tread_width_m, 0.105);
  EXPECT_EQ(s.geometry.outer_radius_m, t.geometry.outer_radius_m);
}

TEST(StiffnessParameters, ACandidateSetsTheTireAndTheShoulderFollowsTheSidewall) {
  const core::TireSpec t = TableThreeOne();
  ParameterChoice all;
  all.thicknesses = true;
  const auto p = StiffnessParameters(t, all);
  std::vector<double> x(p.size(), 1.0);
  x[1] = 1.8;  // tread E_cross ×1.8 → 90 MPa (Table 3.3's value)
  x[4] = 0.5;  // sidewall E_circ ×0.5
  x[9] = 1.2;  // sidewall thickness ×1.2
  const core::TireSpec s = WithParameters(t, p, x);
  EXPECT_DOUBLE_EQ(s.tread.E_cross_Pa, 90e6);
  EXPECT_DOUBLE_EQ(s.sidewall.E_circumferential_Pa, 65e6);
  EXPECT_DOUBLE_EQ(s.shoulder.E_circumferential_Pa, 65e6);
  EXPECT_DOUBLE_EQ(s.geometry.sidewall_thickness_m, 0.012);
  EXPECT_EQ(s.tread.E_circumferential_Pa, t.tread.E_circumferential_Pa);
  const auto back = ScaledValues(p, s);
  for (std::size_t i = 0; i < x.size(); ++i) EXPECT_NEAR(back[i], x[i], 1e-15);
}

TEST(StiffnessParameters, EveryProjectedCandidateWithinTheBoundsIsAdmissible) {
  // Eq 3.4–3.5 (tire::CheckGroupMaterial) for 2000 uniform candidates over the ±90 % box: many
  // violate |ν12| < √(E1/E2) before the projection, none after.
  const core::TireSpec t = TableThreeOne();
  const auto p = StiffnessParameters(t, {});
  std::mt19937 engine(7);
  std::uniform_real_distribution<double> u(0.1, 1.9);
  int violated_before = 0;
  for (int k = 0; k < 2000; ++k) {
    std::vector<double> x(p.size());
    for (double& v : x) v = u(engine);
    const core::TireSpec raw = WithParameters(t, p, x);
    violated_before += tire::CheckGroupMaterial(raw.tread, "tread").has_value() ||
                       tire::CheckGroupMaterial(raw.sidewall, "sidewall").has_value();
    const std::vector<double> y = ProjectAdmissible(p, x);
    const core::TireSpec s = WithParameters(t, p, y);
    ASSERT_FALSE(tire::CheckGroupMaterial(s.tread, "tread").has_value());
    ASSERT_FALSE(tire::CheckGroupMaterial(s.sidewall, "sidewall").has_value());
    for (double g : PoissonConstraints(p, y)) ASSERT_LE(g, 0.98 * 0.98 * (1.0 + 1e-12));
    for (std::size_t i = 0; i < y.size(); ++i) ASSERT_LE(y[i], x[i]);  // only ν moves, down
  }
  EXPECT_GT(violated_before, 50);  // 100 of 2000 with this seed
  // Outside the box: clamped onto it.
  const std::vector<double> y = ProjectAdmissible(p, std::vector<double>(p.size(), 5.0));
  EXPECT_DOUBLE_EQ(y[0], 1.9);
}

TEST(StiffnessParameters, PoissonConstraintGradientMatchesFiniteDifferences) {
  const auto p = StiffnessParameters(TableThreeOne(), {});
  const std::vector<double> x{0.9, 1.3, 0.5, 0.8, 1.1, 0.7, 0.4, 1.2};
  std::vector<std::vector<double>> grad;
  const std::vector<double> g = PoissonConstraints(p, x, &grad);
  ASSERT_EQ(g.size(), 2u);
  for (std::size_t j = 0; j < x.size(); ++j) {
    std::vector<double> xp = x, xm = x;
    xp[j] += 1e-6;
    xm[j] -= 1e-6;
    const auto gp = PoissonConstraints(p, xp), gm = PoissonConstraints(p, xm);
    for (std::size_t c = 0; c < 2; ++c) {
      EXPECT_NEAR(grad[c][j], (gp[c] - gm[c]) / 2e-6, 1e-7) << c << " " << j;
    }
  }
}

}  // namespace
}  // namespace tpn::calibrate
