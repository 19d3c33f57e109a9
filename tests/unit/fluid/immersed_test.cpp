// The immersed body: classification of a sphere, closedness check, ghost values, traction.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/error.hpp"
#include "fluid/immersed.hpp"
#include "fluid/verification.hpp"

namespace tpn::fluid {
namespace {

Solver BoxSolver(int n) {
  SolverOptions o;
  o.viscous = false;
  const Axis a = UniformAxis(-0.1, 0.1, n);
  return Solver(MakeGrid(a, a, a), o);
}

TEST(ImmersedBody, SphereVolumeFromCellCount) {
  // Solid cells × cell volume vs 4/3 π a³: the parity classification of a closed surface.
  // Tolerance 3 % at a = 12 cells (surface cells are either in or out).
  Solver s = BoxSolver(50);
  ImmersedBody body(s, Icosphere(Eigen::Vector3d(0.003, -0.002, 0.001), 0.05, 4));
  const double h = 0.2 / 50;
  const double volume = static_cast<double>(body.statistics().solid_cells) * h * h * h;
  EXPECT_NEAR(volume / (4.0 / 3.0 * std::numbers::pi * std::pow(0.05, 3)), 1.0, 0.03);
  EXPECT_GT(body.statistics().ghost_cells, 0);
  EXPECT_EQ(body.statistics().isolated_ghosts, 0);
}

TEST(ImmersedBody, OpenSurfaceIsRejected) {
  Solver s = BoxSolver(20);
  BodySurface sphere = Icosphere(Eigen::Vector3d::Zero(), 0.05, 2);
  sphere.triangles.pop_back();
  EXPECT_THROW(ImmersedBody(s, sphere), core::InputError);
}

TEST(ImmersedBody, GhostsMirrorVelocityAboutTheWall) {
  // A body at rest in a uniform flow U: the ghost gets 2·0 − U_image = −U (no slip at the wall);
  // the pressure is copied from the image (∂p/∂n = 0 at rest).
  Solver s = BoxSolver(30);
  s.SetUniform(7.0, Eigen::Vector3d(3.0, 0.0, 0.0));
  ImmersedBody body(s, Icosphere(Eigen::Vector3d::Zero(), 0.05, 3));
  int checked = 0;
  for (std::size_t p = 0; p < s.cell_kinds().size(); ++p) {
    if (s.cell_kinds()[p] != CellKind::kGhost) continue;
    EXPECT_NEAR(s.Velocity_m_s(p)[0], -3.0, 1e-9);
    EXPECT_NEAR(s.Pressure_Pa(p), 7.0, 1e-6);
    ++checked;
  }
  EXPECT_GT(checked, 100);
}

TEST(ImmersedBody, UniformPressureGivesNoNetForce) {
  // A closed surface under uniform pressure p: traction −p n on every triangle, Σ −p n A = 0.
  Solver s = BoxSolver(30);
  s.SetUniform(100.0, Eigen::Vector3d::Zero());
  ImmersedBody body(s, Icosphere(Eigen::Vector3d::Zero(), 0.05, 3));
  const auto traction = body.Traction_Pa();
  for (const auto& t : traction) EXPECT_NEAR(t.norm(), 100.0, 1e-6);
  EXPECT_LT(body.Force_N().norm(), 1e-9);
}

TEST(ImmersedBody, RebuildsOnlyWhenTheSurfaceHasMoved) {
  Solver s = BoxSolver(20);
  BodySurface sphere = Icosphere(Eigen::Vector3d::Zero(), 0.05, 2);
  ImmersedBody body(s, sphere);
  EXPECT_EQ(body.statistics().builds, 1);
  sphere.velocities_m_s.assign(sphere.vertices_m.size(), Eigen::Vector3d(1, 0, 0));
  body.Update(sphere);  // velocities only
  EXPECT_EQ(body.statistics().builds, 1);
  for (auto& v : sphere.vertices_m) v.x() += 0.002;  // 0.2 cells
  body.Update(sphere);
  EXPECT_EQ(body.statistics().builds, 2);
}

}  // namespace
}  // namespace tpn::fluid
