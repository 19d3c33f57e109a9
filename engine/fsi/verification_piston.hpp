// Verification of the partitioned coupling (coupling.hpp) on a problem with a known answer: a
// piston of mass m and stiffness k per unit area closing a tube of air that is long enough that
// nothing comes back.
//
// The air's reaction on a piston moving with velocity v is the plane-wave radiation pressure
// ρ0 c v. So the exact motion is that of a damped oscillator, m ẍ + ρ0 c ẋ + k x = 0, with
// ω0 = √(k/m) and ζ = ρ0 c / (2 √(k m)). From rest at x0 it is
//   x(t) = x0 e^(−ζω0 t) (cos ω_d t + ζω0/ω_d sin ω_d t),   ω_d = ω0 √(1 − ζ²).
// The coupled solution has the two sub-models of the real run, in one dimension. The air is
// linear acoustics on a staggered grid with leapfrog steps (second order). It is driven at x = 0
// by the piston's mean velocity over the step, and it returns the pressure at the piston
// (second-order extrapolation from the first two cells). The piston uses Newmark's average
// acceleration (trapezoidal, implicit) under that pressure. Each step couples them through
// InterfaceCoupling until Eq 4.19–4.20 hold.
#pragma once

#include <vector>

#include "fsi/coupling.hpp"

namespace tpn::fsi {

struct PistonAirOptions {
  double density_kg_m3 = 1.205;     // Table 4.2
  double bulk_modulus_Pa = 1.42e5;  // Table 4.2 (c = 343.3 m/s)
  double frequency_Hz = 500.0;      // undamped frequency f0 = ω0/2π
  double damping_ratio = 0.1;       // ζ from the radiation: sets m = ρ0 c/(2 ζ ω0), k = m ω0²
  double cells_per_wavelength = 40.0;  // at f0
  double courant = 0.9;                // c dt/h
  double periods = 4.0;                // simulated time in periods of f0
  double initial_displacement_m = 1e-4;
  CouplingOptions coupling;
};

struct PistonAirResult {
  std::vector<double> time_s, displacement_m, exact_m;
  double max_error_relative = 0;  // max_t |x − x_exact| / x0
  double mass_kg_m2 = 0, stiffness_N_m3 = 0;
  double cell_m = 0, step_s = 0;
  int cells = 0, steps = 0;
  CouplingStatistics coupling;
};

// x(t) of the damped oscillator above from rest at x0 (ζ < 1).
double PistonExact_m(const PistonAirOptions& o, double t_s);

// Runs the coupled piston and tube. Throws core::InputError for options out of range.
PistonAirResult SolvePistonAir(const PistonAirOptions& options);

}  // namespace tpn::fsi
