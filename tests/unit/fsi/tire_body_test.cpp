// The tire's closed body for the air and its rigid rolling motion.
#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <cmath>
#include <numbers>

#include "core/case.hpp"
#include "fluid/immersed.hpp"
#include "fsi/tire_body.hpp"
#include "structure/tire_structure.hpp"

namespace tpn::fsi {
namespace {

core::Case QuickCase() {
  core::Case c = core::LoadCase(std::string(TPN_SOURCE_DIR) + "/data/cases/quick_70kmh.toml");
  return c;
}

// Divergence theorem: V = (1/3) Σ_t (c_t · n_t) A_t for a closed outward surface.
double EnclosedVolume(const fluid::BodySurface& b) {
  double v = 0.0;
  for (const auto& t : b.triangles) {
    const auto& a = b.vertices_m[static_cast<std::size_t>(t[0])];
    const auto& p = b.vertices_m[static_cast<std::size_t>(t[1])];
    const auto& q = b.vertices_m[static_cast<std::size_t>(t[2])];
    v += a.dot(p.cross(q)) / 6.0;
  }
  return v;
}

TEST(TireBody, IsClosedOutwardAndEnclosesTheTireAndWheel) {
  const core::Case c = QuickCase();
  const structure::TireStructure tire = structure::BuildTireStructure(c);
  const auto state = structure::ShellState::AtRest(static_cast<int>(tire.mesh.nodes_m.size()));
  const fluid::BodySurface body = TireBody(tire.mesh, state, 0.32);
  // Closed and consistently oriented: the immersed body's edge check accepts it.
  fluid::SolverOptions o;
  const fluid::Axis a = fluid::UniformAxis(-0.4, 0.4, 20);
  fluid::Solver s(
      fluid::MakeGrid(a, fluid::UniformAxis(-0.2, 0.2, 10), fluid::UniformAxis(0, 0.7, 18)), o);
  EXPECT_NO_THROW(fluid::ImmersedBody(s, body));
  // Outward (positive volume), and between the wheel-disc cylinder π r_bead² w and the outer
  // cylinder π R² w of the tire: the body is the tire plus the wheel it sits on.
  const double V = EnclosedVolume(body);
  double R = 0, ylo = 1, yhi = -1;
  for (const auto& v : body.vertices_m) {
    R = std::max(R, std::hypot(v.x(), v.z() - 0.32));
    ylo = std::min(ylo, v.y());
    yhi = std::max(yhi, v.y());
  }
  EXPECT_GT(V, 0.0);
  EXPECT_LT(V, std::numbers::pi * R * R * (yhi - ylo));
  EXPECT_GT(V, 0.5 * std::numbers::pi * R * R * (yhi - ylo));
}

TEST(TireBody, RigidRollingMovesTheBottomWithTheRoadAndIsTangential) {
  const core::Case c = QuickCase();
  const structure::TireStructure tire = structure::BuildTireStructure(c);
  const auto state = structure::ShellState::AtRest(static_cast<int>(tire.mesh.nodes_m.size()));
  fluid::BodySurface body = TireBody(tire.mesh, state, 0.32);
  const double omega = 19.44 / 0.333;
  SetRigidRolling(body, 0.32, omega);
  const auto normals = VertexNormals(body);
  int lowest = 0;
  for (std::size_t v = 0; v < body.vertices_m.size(); ++v) {
    EXPECT_NEAR(body.velocities_m_s[v].dot(normals[v]), 0.0, 1e-9);  // tangential
    if (body.vertices_m[v].z() < body.vertices_m[static_cast<std::size_t>(lowest)].z())
      lowest = static_cast<int>(v);
  }
  // The lowest tread point moves backwards at ω·(axle height − its z) (the road's −V at r_e).
  const auto& p = body.vertices_m[static_cast<std::size_t>(lowest)];
  EXPECT_NEAR(body.velocities_m_s[static_cast<std::size_t>(lowest)].x(), -omega * (0.32 - p.z()),
              1e-6);
  // Centripetal acceleration ω²r towards the axle.
  EXPECT_NEAR(body.accelerations_m_s2[static_cast<std::size_t>(lowest)].z(),
              omega * omega * (0.32 - p.z()), 1e-6);
}

}  // namespace
}  // namespace tpn::fsi
