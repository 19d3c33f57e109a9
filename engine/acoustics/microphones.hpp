// Where the pressure is sampled: the standard near-field microphones of CPX (ISO 11819-2) and
// OBSI (AASHTO T 360), user-given points, and the two collection points of thesis §4.5.
//
// Frame (the axle frame of the whole of tpn): x forward (direction of travel), y lateral with +y
// the tire's outer side where the CPX/OBSI microphones stand, z up from the road (road at z = 0).
// SI units throughout.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/case.hpp"

namespace tpn::acoustics {

// The loaded tire as the microphones need it: a cylinder of radius outer_radius_m about the axle
// (the axis along y), section_width_m wide, cut flat by the road. Only used to place the
// microphones and to reject points that lie in the rubber; the tread pattern and the sidewall
// bulge are ignored.
struct TireEnvelope {
  // Unloaded outer (tread) radius R. Example: 0.3015 m for the CPX reference tire
  // 185/60 R15 (thesis §2.4.2.1): 15 in/2 + 0.60 · 185 mm.
  double outer_radius_m = 0.0;
  // Section width w (sidewall to sidewall). 0.185 m for a 185/60 R15.
  double section_width_m = 0.0;
  // Height of the axle above the road under load, h ≤ R (R − h is the vertical deflection).
  double axle_height_m = 0.0;
  // Half the contact patch length along x; ≈ √(R² − h²) for a stiff belt. The OBSI microphones
  // stand at its leading (+) and trailing (−) edges.
  double patch_half_length_m = 0.0;
  // Lateral position of the tire's mid-plane in the axle frame (0 when the frame is centred).
  double centre_y_m = 0.0;

  // False with "key = value: problem; accepted: …" in *why if a length is not positive and finite
  // or axle_height_m > outer_radius_m.
  bool IsValid(std::string* why) const;
};

// Throws core::InputError with the fields of IsValid's message if the envelope is invalid.
void RequireValid(const TireEnvelope& tire);

struct Probe {
  std::string name;            // unique; the probes.csv column is "<name>_Pa"
  Eigen::Vector3d position_m;  // axle frame
};

// Standard mounting distances, in metres.
inline constexpr double kCpxSidewallDistance_m = 0.200;    // ISO 11819-2, thesis Fig 2.16
inline constexpr double kCpxAxleDistance_m = 0.200;        // ahead of / behind the axle
inline constexpr double kCpxHeight_m = 0.100;              // above the road
inline constexpr double kObsiSidewallDistance_m = 0.1016;  // AASHTO T 360: 4 in
inline constexpr double kObsiHeight_m = 0.0762;            // AASHTO T 360: 3 in

// True if `point_m` lies in the tire: its distance from the axle in the x–z plane is < R and
// |y − centre_y| < w/2 (strict, so a point on the envelope counts as outside).
bool IsInsideTire(const TireEnvelope& tire, const Eigen::Vector3d& point_m);

// One probe per spec, in order; a spec with an empty name takes the position's name
// (core::MicrophonePositionName). Positions (thesis §2.4.2; y_s = centre_y + w/2, the sidewall):
//   kCpxRear      (−0.200, y_s + 0.200, 0.100)   ISO 11819-2, thesis Fig 2.16
//   kCpxFront     (+0.200, y_s + 0.200, 0.100)
//   kObsiLeading  (+patch_half_length, y_s + 0.1016, 0.0762)   AASHTO T 360
//   kObsiTrailing (−patch_half_length, y_s + 0.1016, 0.0762)
//   kPoint        (x_m, y_m, z_m) as given
// Throws core::InputError naming the microphone (key "microphones.<name>"), its position and the
// reason if the tire envelope is invalid or a position is not finite, below the road (z < 0) or
// inside the tire (IsInsideTire).
std::vector<Probe> PlaceMicrophones(const std::vector<core::MicrophoneSpec>& specs,
                                    const TireEnvelope& tire);

// The two collection points of thesis §4.5 used for its mesh convergence study (Figs 4.10–4.11):
// (−0.1, 0.05, −0.31) m in the contact patch and (−0.2, 0.29, −0.22) m at the experimental
// (CPX rear) microphone position, given in a frame with the origin at the axle centre and z up.
// Converted to the axle frame as x = x_t, y = centre_y + y_t, z = z_t + axle_height.
//
// The thesis tire's axle stood ~0.31 m above the road, so point 1 lies on the road surface (or,
// for a lower axle, below it) and may fall in the rubber of another envelope. Clamping rule,
// applied in this order so that the result is always in the air:
//   1. z is raised to at least 5 mm above the road (the pressure on the road plane itself is a
//      boundary value the air solver may not interpolate well);
//   2. a point then inside the tire is moved along x, away from the axle (keeping its sign, so
//      point 1 stays at the trailing side), to 5 mm outside the envelope:
//      |x| = √((R + 5 mm)² − (z − h)²).
// Names "collection_1_patch" and "collection_2_microphone". Throws core::InputError if the
// envelope is invalid.
std::vector<Probe> ThesisCollectionPoints(const TireEnvelope& tire);

}  // namespace tpn::acoustics
