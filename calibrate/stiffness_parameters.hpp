// The tire constants the footprint calibration fits (thesis §3.5): per shell group (tread,
// sidewall) the equivalent single-layer E circumferential, E cross-section, G and ν (the eight of
// Tables 3.1/3.3), and optionally the two thicknesses, the density and the tread's profile (the
// crown radius and the tread width: ASSUMPTIONS of data/tires/piarc_smooth.toml, whose
// cross-section drawing the thesis text does not give). A candidate is a vector of
// these constants, each scaled by its expected value (Table 3.1), so that every coordinate of the
// search is of order one and the bounds read as in the thesis: ±90 % is [0.1, 1.9].
//
// The shoulder fillet follows the sidewall group (data/tires/piarc_smooth.toml: "the sidewall row
// of Table 3.3 is repeated"; the thesis has two property groups), so a candidate sets both.
#pragma once

#include <string>
#include <vector>

#include "core/tire_file.hpp"

namespace tpn::calibrate {

enum class ShellGroup { kTread, kSidewall };
enum class Constant {
  kECircumferential,
  kECross,
  kShear,
  kPoisson,
  kThickness,
  kDensity,
  kCrownRadius,  // geometry.crown_radius_mm (group: the tread)
  kTreadWidth,   // geometry.tread_width_mm (group: the tread)
};

struct StiffnessParameter {
  ShellGroup group = ShellGroup::kTread;
  Constant constant = Constant::kECircumferential;
  double expected = 0.0;  // SI; the scale: coordinate 1 is this value (Table 3.1)
  double lower = 0.1;     // bounds of the scaled coordinate (thesis: ±90 %)
  double upper = 1.9;

  // "tread.E_circumferential_MPa", … as the tire file's keys (materials.<group>.<key>, or
  // geometry.<group>_thickness_mm, geometry.crown_radius_mm, geometry.tread_width_mm).
  [[nodiscard]] std::string Name() const;
  // The value in the tire file's unit (MPa, mm, kg/m³ or none) for a scaled coordinate.
  [[nodiscard]] double FileValue(double scaled) const;
};

struct ParameterChoice {
  bool thicknesses = false;  // tread and sidewall thickness
  bool density = false;      // one density for both groups (it moves no static footprint)
  // The crown radius and the tread width. The patch's width at light loads and its saturation
  // at heavy ones follow them more than any stiffness (README, calibrate stiffness).
  bool profile = false;
  double bound_ratio = 0.9;  // bounds ±90 % of the expected value (§3.5), (0, 1)
  // Bounds of the profile: ±50 % (±90 % would allow a tread wider than the section).
  double profile_bound_ratio = 0.5;
};

// The parameters of `choice`, their expected values taken from `expected` (the tire whose
// constants seed the search, e.g. data/tires/piarc_smooth_table_3_1.toml). Order: the tread's
// E_circ, E_cross, G, ν, then the sidewall's, then thicknesses, then density, then the crown
// radius and the tread width.
std::vector<StiffnessParameter> StiffnessParameters(const core::TireSpec& expected,
                                                    const ParameterChoice& choice);

// The scaled coordinates of the constants in `tire` (its tread and sidewall groups).
std::vector<double> ScaledValues(const std::vector<StiffnessParameter>& parameters,
                                 const core::TireSpec& tire);

// `tire` with the constants of scaled vector `x` (size = parameters): the tread group, the
// sidewall and shoulder groups, the thicknesses, the densities or the profile.
core::TireSpec WithParameters(core::TireSpec tire,
                              const std::vector<StiffnessParameter>& parameters,
                              const std::vector<double>& x);

// Eq 3.4–3.5 for the plane-stress shell (tire/material.hpp: |ν12| < √(E1/E2), equivalently
// 1 − ν12ν21 > 0) with a margin: ν12²·E2/E1 ≤ `margin`² (margin < 1 keeps the stiffness away from
// singular). Returns x with each group's ν lowered onto that bound where it is above it, and
// every coordinate clamped into its bounds: the projection that keeps every candidate of the
// search admissible (a GA's offspring or a gradient step never crash a run).
std::vector<double> ProjectAdmissible(const std::vector<StiffnessParameter>& parameters,
                                      std::vector<double> x, double margin = 0.98);

// Per group (tread, sidewall), g = ν12²·E2/E1 of the scaled vector x: the Eq 3.4 constraint
// function that the Ipopt refinement bounds by margin². Fills `gradient` (one row per group,
// ∂g/∂x) when non-null. Pre-condition: `parameters` as StiffnessParameters returns them (the
// eight constants are always there).
std::vector<double> PoissonConstraints(const std::vector<StiffnessParameter>& parameters,
                                       const std::vector<double>& x,
                                       std::vector<std::vector<double>>* gradient = nullptr);

}  // namespace tpn::calibrate
