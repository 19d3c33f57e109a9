#include "fluid/les.hpp"

#include <algorithm>
#include <cmath>

namespace tpn::fluid {

double StrainRateNorm(const Eigen::Matrix3d& grad_u) {
  const Eigen::Matrix3d e = 0.5 * (grad_u + grad_u.transpose());  // Eq 4.11
  return std::sqrt(e.cwiseProduct(e).sum());
}

double MixingLengthSquared(double smagorinsky_constant, double filter_width_m,
                           double wall_distance_m) {
  const double l = std::min(smagorinsky_constant * filter_width_m, kVonKarman * wall_distance_m);
  return l * l;
}

double SmagorinskyViscosity(double density_kg_m3, double smagorinsky_constant,
                            double filter_width_m, double wall_distance_m,
                            const Eigen::Matrix3d& grad_u) {
  return std::sqrt(2.0) * density_kg_m3 *
         MixingLengthSquared(smagorinsky_constant, filter_width_m, wall_distance_m) *
         StrainRateNorm(grad_u);  // Eq 4.13
}

}  // namespace tpn::fluid
