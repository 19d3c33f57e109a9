// The coupled air's fixed tire surface carrying the rolling material's motion.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>

#include "core/case.hpp"
#include "core/error.hpp"
#include "fsi/rolling_surface.hpp"
#include "structure/tire_structure.hpp"

namespace tpn::fsi {
namespace {

// The rigid rotation of the unloaded tire by θ about the axle: each node's velocity ω × x and
// acceleration ω × (ω × x) at its rotated position, and the rotation R_y(θ) of every node.
struct RigidSpin {
  structure::ShellState state;
  std::vector<Eigen::Vector3d> v, w, a;
};

RigidSpin Spin(const tire::ShellMesh& mesh, double theta_rad, double omega_rad_s) {
  const auto n = mesh.nodes_m.size();
  RigidSpin s{structure::ShellState::AtRest(static_cast<int>(n)), {}, {}, {}};
  // R with R·(x, z) turning along ω × r ∝ (z, −x) for θ > 0.
  const Eigen::Matrix3d R =
      Eigen::AngleAxisd(theta_rad, Eigen::Vector3d::UnitY()).toRotationMatrix();
  const Eigen::Vector3d omega(0.0, omega_rad_s, 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector3d x = R * mesh.nodes_m[i];
    s.state.displacement_m[i] = x - mesh.nodes_m[i];
    s.state.rotation[i] = R;
    s.v.push_back(omega.cross(x));
    s.w.push_back(omega);
    s.a.push_back(omega.cross(omega.cross(x)));
  }
  return s;
}

TEST(RollingSurface, FixedVerticesCarryTheRigidRotationOfTheMaterialPassingThem) {
  const core::Case c = core::LoadCase(std::string(TPN_SOURCE_DIR) + "/data/cases/quick_70kmh.toml");
  const structure::TireStructure tire = structure::BuildTireStructure(c);
  const tire::ShellMesh& mesh = tire.mesh;
  const double axle_m = 0.35, omega = 58.0;
  const auto rest = structure::ShellState::AtRest(static_cast<int>(mesh.nodes_m.size()));
  RollingSurface surface(mesh, rest, axle_m, 0.0);
  const Eigen::Vector3d axle(0.0, 0.0, axle_m), w(0.0, omega, 0.0);
  const double step = 2.0 * std::numbers::pi / mesh.circumferential_divisions;
  // A whole number of stations: the nodes sit on the vertices, so exact. 2.3 stations: linear
  // interpolation between stations 15° apart, low by at most 1 − cos(7.5°) = 0.86 % of ωr.
  for (const double stations : {3.0, 2.3}) {
    const RigidSpin s = Spin(mesh, stations * step, omega);
    surface.Sample(s.state, s.v, s.w, s.a, stations * step);
    const auto& body = surface.Body();
    double worst = 0.0, worst_acc = 0.0;
    for (std::size_t i = 0; i < mesh.nodes_m.size(); ++i) {
      const Eigen::Vector3d r = body.vertices_m[i] - axle;
      const Eigen::Vector3d exact = w.cross(r);
      worst = std::max(worst, (body.velocities_m_s[i] - exact).norm() / exact.norm());
      // The acceleration is the mid-surface's: the outer face is t/2 further out.
      const Eigen::Vector3d mid = r - 0.5 * mesh.node_thickness_m[i] * mesh.node_normals[i];
      const Eigen::Vector3d exact_a = w.cross(w.cross(mid));
      worst_acc =
          std::max(worst_acc, (body.accelerations_m_s2[i] - exact_a).norm() / exact_a.norm());
    }
    const double tolerance = stations == 3.0 ? 1e-9 : 0.0087;
    EXPECT_LT(worst, tolerance) << stations << " stations";
    EXPECT_LT(worst_acc, tolerance) << stations << " stations";
  }
}

TEST(RollingSurface, NodeLoadsAreTheTransposeOfTheVelocityInterpolation) {
  // For any vertex loads F_v and node velocities v_n (translational, no spin of the director):
  // Σ_v F_v · (interpolated v)_v = Σ_n (NodeLoads F)_n · v_n, and the total load is kept.
  const core::Case c = core::LoadCase(std::string(TPN_SOURCE_DIR) + "/data/cases/quick_70kmh.toml");
  const structure::TireStructure tire = structure::BuildTireStructure(c);
  const tire::ShellMesh& mesh = tire.mesh;
  const auto n = static_cast<int>(tire.model.nodes_m.size());
  const auto rest = structure::ShellState::AtRest(n);
  RollingSurface surface(mesh, rest, 0.35, 0.1);
  std::vector<Eigen::Vector3d> v(static_cast<std::size_t>(n)),
      zero(v.size(), Eigen::Vector3d::Zero());
  for (int i = 0; i < n; ++i)
    v[static_cast<std::size_t>(i)] = Eigen::Vector3d(std::sin(i), std::cos(3.0 * i), 0.5);
  const double hub = 0.1 + 2.37 * 2.0 * std::numbers::pi / mesh.circumferential_divisions;
  surface.Sample(rest, v, zero, zero, hub);
  const auto& body = surface.Body();
  std::vector<Eigen::Vector3d> f(body.vertices_m.size(), Eigen::Vector3d::Zero());
  Eigen::Vector3d total = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < mesh.nodes_m.size(); ++i) {
    f[i] = Eigen::Vector3d(std::cos(2.0 * i), 0.3, std::sin(5.0 * i));
    total += f[i];
  }
  const auto loads = surface.NodeLoads(f, hub, n);
  ASSERT_EQ(loads.size(), static_cast<std::size_t>(n));
  double power_vertices = 0.0, power_nodes = 0.0;
  Eigen::Vector3d total_nodes = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < f.size(); ++i) power_vertices += f[i].dot(body.velocities_m_s[i]);
  for (std::size_t i = 0; i < loads.size(); ++i) {
    power_nodes += loads[i].dot(v[i]);
    total_nodes += loads[i];
  }
  EXPECT_NEAR(power_nodes, power_vertices, 1e-9 * std::abs(power_vertices));
  EXPECT_LT((total_nodes - total).norm(), 1e-9 * total.norm());
}

}  // namespace
}  // namespace tpn::fsi
