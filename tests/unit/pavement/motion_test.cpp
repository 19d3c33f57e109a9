// Pavement motion in the axle frame (thesis §6.2): the contact-point velocity of every kind, the
// turning field as a rigid rotation about O′, frame round trips, pose against velocity, mirror
// symmetry of left and right turns, the case mapping, and the sign of the cornering cases' slip.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <vector>

#include <Eigen/Dense>

#include "core/case.hpp"
#include "pavement/motion.hpp"

namespace tpn::pavement {
namespace {

constexpr double kDegToRad = 3.14159265358979323846 / 180.0;

std::vector<PavementMotion> AllMotions() {
  std::vector<PavementMotion> motions;
  for (MotionKind kind : {MotionKind::kStraight, MotionKind::kLeftTurn, MotionKind::kRightTurn}) {
    for (double alpha_deg : {0.0, 3.5, -3.5, 12.0}) {
      PavementMotion m;
      m.kind = kind;
      m.speed_m_s = 70.0 / 3.6;   // Table 6.1
      m.turning_radius_m = 65.0;  // the smallest radius of §6.6.2
      m.slip_angle_rad = alpha_deg * kDegToRad;
      m.height_m = -0.29;
      motions.push_back(m);
    }
  }
  return motions;
}

TEST(PavementMotion, GroundAtTheContactPointMovesAtMinusVAlongTheTravelDirection) {
  for (const PavementMotion& m : AllMotions()) {
    const Eigen::Vector3d expected =
        -m.speed_m_s * Eigen::Vector3d(std::cos(m.slip_angle_rad), std::sin(m.slip_angle_rad), 0);
    for (double z : {0.0, m.height_m}) {  // the vertical axis through the contact point
      const Eigen::Vector3d v = VelocityAt(m, Eigen::Vector3d(0, 0, z), 0.3);
      EXPECT_LT((v - expected).norm(), 1e-12 * m.speed_m_s)
          << "kind " << static_cast<int>(m.kind) << ", alpha " << m.slip_angle_rad;
    }
  }
}

TEST(PavementMotion, LeftTurnCentreIsToTheLeftAndTheGroundTurnsClockwise) {
  PavementMotion m;
  m.kind = MotionKind::kLeftTurn;
  m.speed_m_s = 20.0;
  m.turning_radius_m = 100.0;
  EXPECT_LT((TurningCentre_m(m) - Eigen::Vector3d(0, 100, 0)).norm(), 1e-12);
  EXPECT_LT((AngularVelocity_rad_s(m) - Eigen::Vector3d(0, 0, -0.2)).norm(), 1e-15);
  m.kind = MotionKind::kRightTurn;
  EXPECT_LT((TurningCentre_m(m) - Eigen::Vector3d(0, -100, 0)).norm(), 1e-12);
  EXPECT_LT((AngularVelocity_rad_s(m) - Eigen::Vector3d(0, 0, 0.2)).norm(), 1e-15);
}

TEST(PavementMotion, TurningFieldIsARigidRotationAboutTheTurningCentre) {
  for (const PavementMotion& m : AllMotions()) {
    if (m.kind == MotionKind::kStraight) continue;
    const Eigen::Vector3d centre = TurningCentre_m(m);
    const double omega = m.speed_m_s / m.turning_radius_m;
    for (const Eigen::Vector3d& x : {Eigen::Vector3d(0.1, -0.05, -0.3),
                                     Eigen::Vector3d(-0.2, 0.3, -0.29), Eigen::Vector3d(3, 7, 0)}) {
      const Eigen::Vector3d v = VelocityAt(m, x, 0.0);
      Eigen::Vector3d arm = x - centre;
      arm.z() = 0;  // rotation about the vertical axis through O′
      EXPECT_NEAR(v.dot(arm), 0.0, 1e-12 * v.norm() * arm.norm());
      EXPECT_NEAR(v.norm(), omega * arm.norm(), 1e-12 * v.norm());
      EXPECT_EQ(v.z(), 0.0);
    }
  }
}

TEST(PavementMotion, StraightFieldIsUniform) {
  PavementMotion m;
  m.speed_m_s = 25.0;
  m.slip_angle_rad = 0.05;
  const Eigen::Vector3d v0 = VelocityAt(m, Eigen::Vector3d::Zero(), 0.0);
  EXPECT_EQ(VelocityAt(m, Eigen::Vector3d(1, -2, 3), 4.0), v0);
}

TEST(PavementPose, ToAxleUndoesToPavement) {
  for (const PavementMotion& m : AllMotions()) {
    for (double t : {0.0, 0.013, 0.5}) {
      const PavementPose pose = PoseAt(m, t);
      EXPECT_LT((pose.rotation.transpose() * pose.rotation - Eigen::Matrix3d::Identity()).norm(),
                1e-14);
      EXPECT_NEAR(pose.rotation.determinant(), 1.0, 1e-14);
      for (const Eigen::Vector3d& x :
           {Eigen::Vector3d(0.1, -0.05, -0.3), Eigen::Vector3d(-1.5, 0.3, 0.2)}) {
        EXPECT_LT((ToAxle(pose, ToPavement(pose, x)) - x).norm(), 1e-12);
        EXPECT_LT((ToPavement(pose, ToAxle(pose, x)) - x).norm(), 1e-12);
      }
    }
  }
}

TEST(PavementPose, StartsAsTheAxleFrameTurnedBySlipAndShiftedToTheRoadPlane) {
  for (const PavementMotion& m : AllMotions()) {
    const PavementPose pose = PoseAt(m, 0.0);
    // The pavement origin sits under the axle on the road plane; its x axis is the travel
    // direction (cos α, sin α, 0) — so the Surface's x runs along the travel.
    EXPECT_LT((pose.translation_m - Eigen::Vector3d(0, 0, m.height_m)).norm(), 1e-12);
    const Eigen::Vector3d travel(std::cos(m.slip_angle_rad), std::sin(m.slip_angle_rad), 0);
    EXPECT_LT((pose.rotation.col(0) - travel).norm(), 1e-15);
    EXPECT_LT((pose.rotation.col(2) - Eigen::Vector3d::UnitZ()).norm(), 1e-15);
  }
}

TEST(PavementPose, MaterialPointPathsMoveAtTheVelocityField) {
  // A material point X of the pavement is at ToAxle(PoseAt(t), X); its central difference in time
  // must equal VelocityAt there (error O(δt²·|a|), a = ω′²·r for the turns).
  const double dt = 1e-5;
  for (const PavementMotion& m : AllMotions()) {
    for (const Eigen::Vector3d& x_pav :
         {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(0.12, -0.07, 0), Eigen::Vector3d(-2, 1, 0)}) {
      for (double t : {0.0, 0.2, 1.1}) {
        const Eigen::Vector3d here = ToAxle(PoseAt(m, t), x_pav);
        const Eigen::Vector3d ahead = ToAxle(PoseAt(m, t + dt), x_pav);
        const Eigen::Vector3d behind = ToAxle(PoseAt(m, t - dt), x_pav);
        const Eigen::Vector3d v = VelocityAt(m, here, t);
        EXPECT_LT(((ahead - behind) / (2 * dt) - v).norm(), 1e-6 * m.speed_m_s);
        EXPECT_NEAR(here.z(), m.height_m, 1e-12);  // the road stays in its plane
      }
    }
  }
}

TEST(PavementMotion, RightTurnMirrorsTheLeftTurn) {
  // Mirror y → −y (M = diag(1, −1, 1)): a left turn with slip α is a right turn with −α seen in a
  // mirror, v_right(M x) = M v_left(x), and the paths mirror too.
  const Eigen::Matrix3d mirror = Eigen::Vector3d(1, -1, 1).asDiagonal();
  for (const PavementMotion& left : AllMotions()) {
    if (left.kind != MotionKind::kLeftTurn) continue;
    PavementMotion right = left;
    right.kind = MotionKind::kRightTurn;
    right.slip_angle_rad = -left.slip_angle_rad;
    for (const Eigen::Vector3d& x :
         {Eigen::Vector3d(0.1, -0.05, -0.3), Eigen::Vector3d(-0.4, 0.25, -0.29)}) {
      EXPECT_LT((VelocityAt(right, mirror * x, 0) - mirror * VelocityAt(left, x, 0)).norm(), 1e-12);
      const Eigen::Vector3d x_pav(0.2, 0.1, 0);
      EXPECT_LT(
          (ToAxle(PoseAt(right, 0.7), mirror * x_pav) - mirror * ToAxle(PoseAt(left, 0.7), x_pav))
              .norm(),
          1e-12);
    }
  }
}

TEST(PavementMotion, FromCaseTakesKindSpeedRadiusAndSlip) {
  core::OperatingPoint op;
  op.speed_m_s = 50 / 3.6;
  op.turning = core::Turning::kRight;
  op.turning_radius_m = 80;
  op.slip_angle_rad = 3.5 * kDegToRad;
  const PavementMotion m = MotionFromCase(op);
  EXPECT_EQ(m.kind, MotionKind::kRightTurn);
  EXPECT_EQ(m.speed_m_s, op.speed_m_s);
  EXPECT_EQ(m.turning_radius_m, 80.0);
  EXPECT_EQ(m.slip_angle_rad, op.slip_angle_rad);
  EXPECT_EQ(m.height_m, 0.0);
  op.turning = core::Turning::kLeft;
  EXPECT_EQ(MotionFromCase(op).kind, MotionKind::kLeftTurn);
  op.turning = core::Turning::kStraight;
  EXPECT_EQ(MotionFromCase(op).kind, MotionKind::kStraight);
}

TEST(PavementMotion, TheCorneringCasesSlipTowardsTheTurningCentre) {
  // A tire on a curve needs the road's lateral force towards the turning centre (the centripetal
  // force). Under the patch the road drags the tread sideways with its own lateral velocity
  // (−V sin α at the patch centre), so friction pushes the tire that way: the thesis's cornering
  // cases (data/cases/cornering_*, §6.4's 3.5°) must have it on the side of the centre.
  const std::filesystem::path cases = std::filesystem::path(TPN_SOURCE_DIR) / "data/cases";
  for (const char* file : {"cornering_50kmh_left.toml", "cornering_50kmh_right.toml",
                           "cornering_70kmh_left.toml", "cornering_70kmh_right.toml"}) {
    const PavementMotion m = MotionFromCase(core::LoadCase(cases / file).operating);
    const Eigen::Vector3d patch_centre(0.0, 0.0, m.height_m);
    const double road_lateral_m_s = VelocityAt(m, patch_centre, 0.0).y();
    EXPECT_NEAR(std::abs(m.slip_angle_rad), 3.5 * kDegToRad, 1e-12) << file;  // §6.4
    EXPECT_GT(road_lateral_m_s * TurningCentre_m(m).y(), 0.0) << file;
    EXPECT_NEAR(road_lateral_m_s, -m.speed_m_s * std::sin(m.slip_angle_rad), 1e-9) << file;
  }
}

}  // namespace
}  // namespace tpn::pavement
