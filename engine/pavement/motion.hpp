// The pavement's rigid motion in the AXLE frame (thesis §6.2, Fig 6.1): the tire axle is fixed
// along y through the origin, x points forward, y to the left, z up; the rolling tire's contact
// patch lies near (0, 0, −r). The pavement carries the Surface of surface.hpp in its own frame
// (x along travel, z up) and moves under the tire:
//
//  - straight: a translation at −V·(cos α, sin α, 0);
//  - turning: a rotation about the vertical axis through the turning centre O′ at the angular
//    speed ω′ = V/r′ (the thesis writes ω′ = ω·r̄/r′, with ω·r̄ = V the rolling speed). Left turn:
//    O′ = (0, +r′) and the ground turns clockwise seen from above, Ω = −(V/r′) e_z; right turn:
//    O′ = (0, −r′), Ω = +(V/r′) e_z. Either way the ground under the axle moves at −V e_x.
//
// Slip angle α (tire yaw). The vehicle's travel direction in the axle frame is (cos α, sin α, 0):
// α > 0 means the wheel points to the right of its path (the path veers left of the heading).
// The road then drags the adhering tread toward −y, so the lateral (cornering) force of the road
// on the tire points to −y, to the right — the side the wheel points to. A left turn, whose force
// points to +y toward O′, therefore takes α < 0 in this convention, a right turn α > 0.
// In a turn the whole motion is turned by α about the vertical axis through the contact point
// (0, 0): O′ = R_z(α)·(0, ±r′, 0), Ω unchanged, so the ground under the axle again moves at
// −V (cos α, sin α, 0).
//
// The pavement frame is aligned with the travel direction: at t = 0 it is the axle frame turned by
// α about z and shifted by height_m in z (for α = 0: only shifted), so Surface's x runs along
// the direction of travel and transverse grooves lie across it.
#pragma once

#include <Eigen/Core>

#include "core/case.hpp"

namespace tpn::pavement {

enum class MotionKind { kStraight, kLeftTurn, kRightTurn };

struct PavementMotion {
  MotionKind kind = MotionKind::kStraight;
  double speed_m_s = 0;           // V: speed of the pavement under the axle (the vehicle speed)
  double turning_radius_m = 100;  // r′ (turns only; > 0)
  double slip_angle_rad = 0;      // α (see the header comment for the sign)
  double height_m = 0;  // z of the pavement's top plane in the axle frame (set by the load control)
};

// x_axle = rotation · x_pav + translation_m.
struct PavementPose {
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  Eigen::Vector3d translation_m = Eigen::Vector3d::Zero();
};

// The pose at time t_s. Straight: rotation R_z(α), translation (0, 0, h) − V t (cos α, sin α, 0).
// Turning: rotation R_z(Ω_z t) R_z(α), translation O′ + R_z(Ω_z t)((0, 0, h) − O′).
PavementPose PoseAt(const PavementMotion& m, double t_s);

// x_pav = rotationᵀ (x_axle − translation) and its inverse.
Eigen::Vector3d ToPavement(const PavementPose& pose, const Eigen::Vector3d& x_axle);
Eigen::Vector3d ToAxle(const PavementPose& pose, const Eigen::Vector3d& x_pav);

// The velocity (axle frame, m/s) of the pavement material point that is at x_axle at time t_s:
// uniform −V (cos α, sin α, 0) when straight, Ω × (x_axle − O′) in a turn. The motion is steady,
// so the field does not depend on t_s (kept for callers that integrate paths).
Eigen::Vector3d VelocityAt(const PavementMotion& m, const Eigen::Vector3d& x_axle, double t_s);

// Ω (rad/s, axle frame): 0 when straight, ∓(V/r′) e_z for a left/right turn.
Eigen::Vector3d AngularVelocity_rad_s(const PavementMotion& m);
// O′ in the axle frame (z = 0); only for turns (for kStraight the point at infinity is not
// representable: returns zero).
Eigen::Vector3d TurningCentre_m(const PavementMotion& m);

// The motion of an operating point: kind from op.turning, speed, turning radius and slip angle;
// height_m = 0 (the load control sets it).
PavementMotion MotionFromCase(const core::OperatingPoint& op);

}  // namespace tpn::pavement
