// The sub-grid model of the LES: Smagorinsky's eddy viscosity (Eq 4.12–4.13) with the
// near-wall limit of Mason & Thomson (1992).
#pragma once

#include <Eigen/Core>

namespace tpn::fluid {

// √(e:e) of the strain rate e = ½(∇U + ∇Uᵀ) (Eq 4.11), for grad(i, j) = ∂u_i/∂x_j. Zero for a
// uniform flow and for a rigid rotation (∇U antisymmetric), whatever the rotation rate.
double StrainRateNorm(const Eigen::Matrix3d& grad_u);

// μ_t = √2 ρ l² √(e:e) (Eq 4.13 with l = C·Δ), the mixing length limited near walls to
// l = min(C·Δ, κ·d) with κ = 0.41 and d the distance to the nearest wall (Mason & Thomson 1992):
// without the limit the eddy viscosity of a coarse wall cell swamps the wall's shear layer.
// Δ = (h_x h_y h_z)^(1/3) is the filter width. Pass d = +∞ away from walls.
double SmagorinskyViscosity(double density_kg_m3, double smagorinsky_constant,
                            double filter_width_m, double wall_distance_m,
                            const Eigen::Matrix3d& grad_u);

// The squared mixing length l² = min(C·Δ, κ·d)² of the formula above (the part that depends
// only on the grid and the walls, kept per cell by the solver).
double MixingLengthSquared(double smagorinsky_constant, double filter_width_m,
                           double wall_distance_m);

inline constexpr double kVonKarman = 0.41;

}  // namespace tpn::fluid
