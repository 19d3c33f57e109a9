#include "pavement/motion.hpp"

#include <cmath>

#include <Eigen/Geometry>

namespace tpn::pavement {
namespace {

Eigen::Matrix3d RotationZ(double angle_rad) {
  return Eigen::AngleAxisd(angle_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
}

// The unit travel direction (cos α, sin α, 0).
Eigen::Vector3d Travel(const PavementMotion& m) {
  return {std::cos(m.slip_angle_rad), std::sin(m.slip_angle_rad), 0.0};
}

}  // namespace

Eigen::Vector3d AngularVelocity_rad_s(const PavementMotion& m) {
  const double omega = m.speed_m_s / m.turning_radius_m;  // ω′ = V / r′ (§6.2)
  switch (m.kind) {
    case MotionKind::kLeftTurn:
      return {0.0, 0.0, -omega};
    case MotionKind::kRightTurn:
      return {0.0, 0.0, omega};
    case MotionKind::kStraight:
      break;
  }
  return Eigen::Vector3d::Zero();
}

Eigen::Vector3d TurningCentre_m(const PavementMotion& m) {
  const double side = m.kind == MotionKind::kLeftTurn    ? 1.0
                      : m.kind == MotionKind::kRightTurn ? -1.0
                                                         : 0.0;
  return RotationZ(m.slip_angle_rad) * Eigen::Vector3d(0.0, side * m.turning_radius_m, 0.0);
}

PavementPose PoseAt(const PavementMotion& m, double t_s) {
  const Eigen::Vector3d start(0.0, 0.0, m.height_m);
  PavementPose pose;
  if (m.kind == MotionKind::kStraight) {
    pose.rotation = RotationZ(m.slip_angle_rad);
    pose.translation_m = start - m.speed_m_s * t_s * Travel(m);
    return pose;
  }
  const Eigen::Matrix3d turn = RotationZ(AngularVelocity_rad_s(m).z() * t_s);
  const Eigen::Vector3d centre = TurningCentre_m(m);
  pose.rotation = turn * RotationZ(m.slip_angle_rad);
  pose.translation_m = centre + turn * (start - centre);
  return pose;
}

Eigen::Vector3d ToPavement(const PavementPose& pose, const Eigen::Vector3d& x_axle) {
  return pose.rotation.transpose() * (x_axle - pose.translation_m);
}

Eigen::Vector3d ToAxle(const PavementPose& pose, const Eigen::Vector3d& x_pav) {
  return pose.rotation * x_pav + pose.translation_m;
}

Eigen::Vector3d VelocityAt(const PavementMotion& m, const Eigen::Vector3d& x_axle, double /*t_s*/) {
  if (m.kind == MotionKind::kStraight) return -m.speed_m_s * Travel(m);
  return AngularVelocity_rad_s(m).cross(x_axle - TurningCentre_m(m));
}

PavementMotion MotionFromCase(const core::OperatingPoint& op) {
  PavementMotion m;
  switch (op.turning) {
    case core::Turning::kStraight:
      m.kind = MotionKind::kStraight;
      break;
    case core::Turning::kLeft:
      m.kind = MotionKind::kLeftTurn;
      break;
    case core::Turning::kRight:
      m.kind = MotionKind::kRightTurn;
      break;
  }
  m.speed_m_s = op.speed_m_s;
  m.turning_radius_m = op.turning_radius_m;
  m.slip_angle_rad = op.slip_angle_rad;
  return m;
}

}  // namespace tpn::pavement
