// The velocities of steady rolling (contact/rolling.hpp, SteadyRollingVelocitiesOf) against the
// analytic ones of a deformation that stands still in space, with their observed order.
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>
#include <vector>

#include <gtest/gtest.h>
#include <Eigen/Geometry>

#include "contact/rolling.hpp"
#include "structure/shell_model.hpp"
#include "tire/mesh.hpp"

namespace tpn::contact {
namespace {

constexpr double kOmega = 58.0;  // rad/s, about +y
constexpr double kA = 0.01;      // m: an ovalisation a cos 2φ along e_r
constexpr double kB = 0.004;     // m: a shift b sin φ along x
constexpr double kC = 0.2;       // rad: a tilt about x of c sin φ

Eigen::Vector3d Radial(double phi) {
  return {std::sin(phi), 0.0, std::cos(phi)};
}
Eigen::Vector3d Tangential(double phi) {
  return {std::cos(phi), 0.0, -std::sin(phi)};
}  // ∂e_r/∂φ
Eigen::Vector3d W(double phi) {
  return kA * std::cos(2 * phi) * Radial(phi) + kB * std::sin(phi) * Eigen::Vector3d::UnitX();
}
Eigen::Matrix3d Q(double phi) {
  return Eigen::AngleAxisd(kC * std::sin(phi), Eigen::Vector3d::UnitX()).toRotationMatrix();
}

// A ring of `stations` × 3 nodes at radii 0.28–0.32 m about the y axis (φ = atan2(x, z)),
// deformed by W and Q; the largest error of the velocities and angular velocities against
// Reference: v = ω ∂W/∂φ − ω e_y × W and ω_add = ω (Q e_y − e_y) + ω c cos φ e_x
// (the file comment of SteadyRollingVelocitiesOf, differentiated by hand).
std::pair<double, double> Errors(int stations) {
  tire::ShellMesh mesh;
  mesh.circumferential_divisions = stations;
  mesh.meridional_nodes = 3;
  structure::ShellState state = structure::ShellState::AtRest(stations * 3);
  std::vector<double> phis;
  for (int j = 0; j < stations; ++j) {
    const double phi = 2.0 * M_PI * j / stations;
    for (int i = 0; i < 3; ++i) {
      mesh.nodes_m.push_back((0.28 + 0.02 * i) * Radial(phi) + Eigen::Vector3d(0, 0.05 * i, 0));
      const int n = mesh.NodeId(j, i);
      state.displacement_m[n] = W(phi);
      state.rotation[n] = Q(phi);
    }
    phis.push_back(phi);
  }
  const SteadyRollingVelocities v = SteadyRollingVelocitiesOf(mesh, state, kOmega);
  double ev = 0.0, ew = 0.0;
  for (int j = 0; j < stations; ++j) {
    const double phi = phis[j];
    const Eigen::Vector3d dw =
        kA * (-2 * std::sin(2 * phi) * Radial(phi) + std::cos(2 * phi) * Tangential(phi)) +
        kB * std::cos(phi) * Eigen::Vector3d::UnitX();
    const Eigen::Vector3d velocity = kOmega * dw - kOmega * Eigen::Vector3d::UnitY().cross(W(phi));
    const Eigen::Vector3d spin =
        kOmega * (Q(phi) * Eigen::Vector3d::UnitY() - Eigen::Vector3d::UnitY()) +
        kOmega * kC * std::cos(phi) * Eigen::Vector3d::UnitX();
    for (int i = 0; i < 3; ++i) {
      const int n = mesh.NodeId(j, i);
      ev = std::max(ev, (v.velocity_m_s[n] - velocity).norm());
      ew = std::max(ew, (v.angular_velocity_rad_s[n] - spin).norm());
    }
  }
  return {ev, ew};
}

TEST(SteadyRolling, VelocitiesConvergeAtSecondOrderToTheStandingDeformations) {
  const auto [v40, w40] = Errors(40);
  const auto [v80, w80] = Errors(80);
  const auto [v160, w160] = Errors(160);
  // Central differences over the stations: observed order log2(e40/e80) ≈ 2 (≥ 1.9).
  EXPECT_GT(std::log2(v80 / v160), 1.9);
  EXPECT_GT(std::log2(v40 / v80), 1.9);
  EXPECT_GT(std::log2(w80 / w160), 1.9);
  // At the standard 80 stations: within 1 % of the largest velocity, ω · 2a ≈ 1.2 m/s (the
  // central difference's Δφ²/6 · ∂³W/∂φ³; 0.7 % seen).
  EXPECT_LT(v80, 0.01 * kOmega * 2 * kA);
  EXPECT_LT(w80, 0.01 * kOmega * kC);
}

TEST(SteadyRolling, RigidStateAddsNothingAndBadSizesThrow) {
  tire::ShellMesh mesh;
  mesh.circumferential_divisions = 8;
  mesh.meridional_nodes = 1;
  for (int j = 0; j < 8; ++j) mesh.nodes_m.push_back(0.3 * Radial(2 * M_PI * j / 8));
  const SteadyRollingVelocities v =
      SteadyRollingVelocitiesOf(mesh, structure::ShellState::AtRest(8), kOmega);
  for (int n = 0; n < 8; ++n) {
    // Reference: at rest (w = 0, Q = I) the rigid spin is already steady rolling.
    EXPECT_EQ(v.velocity_m_s[n].norm(), 0.0);
    EXPECT_EQ(v.angular_velocity_rad_s[n].norm(), 0.0);
  }
  EXPECT_THROW(SteadyRollingVelocitiesOf(mesh, structure::ShellState::AtRest(4), kOmega),
               std::invalid_argument);
}

}  // namespace
}  // namespace tpn::contact
