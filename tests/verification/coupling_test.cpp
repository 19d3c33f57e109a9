// The coupled piston and air tube (fsi/verification_piston.hpp) against the exact damped
// oscillator m ẍ + ρ0 c ẋ + k x = 0: the error, its observed order, and the iterations.
#include <gtest/gtest.h>

#include <cmath>

#include "core/error.hpp"
#include "fsi/verification_piston.hpp"

namespace tpn::fsi {
namespace {

PistonAirOptions Tight(double cells_per_wavelength) {
  PistonAirOptions o;
  o.cells_per_wavelength = cells_per_wavelength;
  o.coupling.stress_tolerance = 1e-10;
  o.coupling.displacement_tolerance = 1e-10;
  o.coupling.max_iterations = 50;
  return o;
}

TEST(PistonAir, MatchesTheRadiationDampedOscillatorWithTheThesisTolerances) {
  // Air of Table 4.2, f0 = 500 Hz, ζ = 0.1 from the radiation alone, 40 cells per wavelength,
  // four periods, ε_τ = ε_d = 0.1 % and at most 15 iterations (thesis §4.4).
  const PistonAirResult r = SolvePistonAir(PistonAirOptions{});
  EXPECT_LT(r.max_error_relative, 0.01);  // reference: the exact x(t); tolerance 1 % of x0
  EXPECT_EQ(r.coupling.not_converged, 0);
  EXPECT_LE(r.coupling.most_iterations, 15);
  RecordProperty("max_error_relative", std::to_string(r.max_error_relative));
  RecordProperty("mean_iterations", std::to_string(r.coupling.MeanIterations()));
}

TEST(PistonAir, ConvergesAtSecondOrder) {
  // Leapfrog air, trapezoidal piston, second-order face pressure: design order 2 at fixed
  // Courant number. Reference: order 2; accepted above 1.7.
  const double e20 = SolvePistonAir(Tight(20)).max_error_relative;
  const double e40 = SolvePistonAir(Tight(40)).max_error_relative;
  const double e80 = SolvePistonAir(Tight(80)).max_error_relative;
  const double order_coarse = std::log2(e20 / e40), order_fine = std::log2(e40 / e80);
  EXPECT_GT(order_fine, 1.7) << "errors " << e20 << ", " << e40 << ", " << e80;
  EXPECT_GT(order_coarse, 1.5) << "errors " << e20 << ", " << e40 << ", " << e80;
  EXPECT_LT(e80, 2e-3);
  RecordProperty("order", std::to_string(order_fine));
}

TEST(PistonAir, EveryAccelerationGivesTheSameMotion) {
  PistonAirOptions o = Tight(40);
  o.coupling.acceleration = Acceleration::kNone;
  const PistonAirResult plain = SolvePistonAir(o);
  o.coupling.acceleration = Acceleration::kAitken;
  const PistonAirResult aitken = SolvePistonAir(o);
  o.coupling.acceleration = Acceleration::kIqnIls;
  const PistonAirResult iqn = SolvePistonAir(o);
  for (std::size_t s = 0; s < plain.displacement_m.size(); ++s) {
    EXPECT_NEAR(aitken.displacement_m[s], plain.displacement_m[s], 1e-12);
    EXPECT_NEAR(iqn.displacement_m[s], plain.displacement_m[s], 1e-12);
  }
  EXPECT_EQ(
      plain.coupling.not_converged + aitken.coupling.not_converged + iqn.coupling.not_converged, 0);
}

TEST(PistonAir, RejectsOptionsOutOfRange) {
  PistonAirOptions o;
  o.damping_ratio = 1.5;
  EXPECT_THROW((void)SolvePistonAir(o), core::InputError);
  o = PistonAirOptions{};
  o.coupling.max_iterations = 0;
  EXPECT_THROW((void)SolvePistonAir(o), core::InputError);
}

}  // namespace
}  // namespace tpn::fsi
