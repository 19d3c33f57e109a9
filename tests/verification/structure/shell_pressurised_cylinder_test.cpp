// Pressurised thin cylinder (issue 3, "a pressurised thin cylinder's hoop stress and radial growth
// vs p·R/t within 1 %"). Thin-walled membrane theory (Timoshenko & Woinowsky-Krieger, Theory of
// Plates and Shells, 2nd ed., ch. 15; Roark's Formulas for Stress and Strain, 7th ed., Table 13.1,
// case 1):
//   N_θθ = p R (hoop stress σ_θ = p R / t), and
//   open ends, free axially:      N_xx = 0,      Δr = p R² / (E t)
//   closed ends, end load p π R²: N_xx = p R/2,  Δr = p R² / (E t) · (1 − ν/2).
// R = 1 m, t = 10 mm (R/t = 100), L = 2 m, E = 200 GPa, ν = 0.3, p = 100 kPa
// (structure::SolvePressurisedCylinder, verification.hpp). Both states are uniform, so nothing in
// the model restrains them and there is no edge bending: one eighth is modelled with symmetry
// conditions, the end free (open) or loaded by N_xx = pR/2 (closed). Pressure by
// structure::PressureLoad, N by structure::ElementMembraneResultants.
// The faceted polygon carries the hoop force with N_θθ = pR·cos(Δφ/2) at nθ facets per quarter
// (equilibrium of a vertex), so the error falls as Δφ²/8 — the convergence tables show it.
#include <gtest/gtest.h>

#include "shell_benchmark_meshes.hpp"
#include "structure/verification.hpp"

namespace tpn::structure {
namespace {

void CheckCylinder(bool closed_ends) {
  const PressurisedCylinder c;
  const double hoop = c.pressure_Pa * c.radius_m;
  const double growth = c.pressure_Pa * c.radius_m * c.radius_m / (c.E_Pa * c.thickness_m) *
                        (closed_ends ? 1 - 0.5 * c.nu : 1.0);
  const std::string ends = closed_ends ? "closed ends" : "open ends";
  std::vector<shell_test::ConvergenceRow> hoop_rows, growth_rows;
  for (int n : {4, 8, 16, 32}) {
    const PressurisedCylinderResult r = SolvePressurisedCylinder(c, n, closed_ends);
    EXPECT_LT(r.relative_residual, 1e-8);
    hoop_rows.push_back({fmt::format("4x{}", n), r.hoop_N_m});
    growth_rows.push_back({fmt::format("4x{}", n), r.radial_growth_m});
    EXPECT_NEAR(r.axial_N_m, closed_ends ? 0.5 * hoop : 0.0, 0.01 * hoop);
  }
  shell_test::CheckConvergence(fmt::format("Pressurised cylinder ({}), hoop N_θθ [N/m]", ends),
                               hoop, hoop_rows, 0.01);
  shell_test::CheckConvergence(fmt::format("Pressurised cylinder ({}), radial growth [m]", ends),
                               growth, growth_rows, 0.01);
}

TEST(ShellPressurisedCylinder, OpenEndsHoopResultantAndRadialGrowthConverge) {
  CheckCylinder(false);
}

TEST(ShellPressurisedCylinder, ClosedEndsHoopResultantAndRadialGrowthConverge) {
  CheckCylinder(true);
}

}  // namespace
}  // namespace tpn::structure
