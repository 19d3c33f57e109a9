// The air solver's verification cases against analytic acoustics (tests/verification and
// `tpn verify acoustics` run the same functions): Tam's Gaussian pulse with its convergence
// order, the low-Reynolds Taylor–Green vortex. Each returns the computed figure, the analytic
// one and the run statistics; the caller compares at its tolerance.
#pragma once

#include <cstdint>
#include <vector>

#include "fluid/solver.hpp"

namespace tpn::fluid {

// Tam & Webb's 3-D Gaussian pulse p(r, 0) = A e^{−α r²}, U = 0, α = ln 2/b² (DESIGN.md §6):
// p(r, t) = (A/2r)[(r − ct) e^{−α(r−ct)²} + (r + ct) e^{−α(r+ct)²}] (and its limit at r = 0).
double TamPulsePressure_Pa(double amplitude_Pa, double half_width_m, double sound_speed_m_s,
                           double r_m, double t_s);
// The pulse's characteristic wavelength 2π/√(2α): r·p travels as (r − ct)e^{−α(r−ct)²}, whose
// spectrum k·e^{−k²/4α} peaks at k = √(2α). "10 cells per wavelength" means h = this/10.
double TamPulseWavelength_m(double half_width_m);

struct PulseCase {
  double half_width_m = 0.03;  // b
  double travel_m = 0.3;       // distance the peak travels before the comparison (the issue)
  double amplitude_Pa = 1.0;
  double cells_per_wavelength = 10.0;
  AirModel air;  // Table 4.2
  double courant = SolverOptions{}.courant;
  double filter_strength = SolverOptions{}.filter_strength;
};

struct PulseResult {
  double cells_per_wavelength = 0;
  double spacing_m = 0;
  std::int64_t cells = 0;
  int steps = 0;
  double time_s = 0;
  double peak_computed_Pa = 0;  // max over the cells of p at the final time
  double peak_analytic_Pa = 0;  // the same over the analytic values at the cell centres
  double peak_error = 0;        // relative
  double l2_error = 0;  // ‖p − p_exact‖₂/‖p_exact‖₂ over the cells at the final time
  double seconds = 0;   // wall clock
};

// The pulse on one octant with slip planes through its centre (exact by symmetry) and open
// faces beyond the reach of the wave at the final time.
PulseResult RunTamPulse(const PulseCase& c);

// The pulse at several resolutions and the observed order log(e_i/e_{i+1})/log(h_i/h_{i+1}) of
// the L2 error between the last two.
struct PulseConvergence {
  std::vector<PulseResult> levels;
  double observed_order = 0;
};
PulseConvergence RunTamPulseConvergence(PulseCase c,
                                        const std::vector<double>& cells_per_wavelength);

// The 2-D Taylor–Green vortex u = U sin(x/L) cos(y/L), v = −U cos(x/L) sin(y/L) in a periodic
// box, at Re = UL/ν and Mach U/c small: the kinetic energy decays as e^{−4νt/L²} (an exact
// solution of the incompressible equations). The case is dimensionless in SI clothes (L = 1 m).
struct TaylorGreenCase {
  double reynolds = 10.0;
  double mach = 0.05;
  int cells = 32;              // per 2πL in x and y (4 cells in z)
  double decay_e_folds = 1.0;  // run until the analytic energy has fallen by e^{−this}
  double smagorinsky_constant = 0.10;
};

struct TaylorGreenResult {
  double energy_ratio_computed = 0;  // E(t)/E(0)
  double energy_ratio_analytic = 0;
  double relative_error = 0;
  int steps = 0;
  double seconds = 0;
};
TaylorGreenResult RunTaylorGreen(const TaylorGreenCase& c);

// A closed icosphere (20·4^subdivisions triangles, outward), for the immersed-boundary cases.
struct BodySurface;
BodySurface Icosphere(const Eigen::Vector3d& centre_m, double radius_m, int subdivisions);

// A sphere of radius a pulsating radially with U(t) = ramp(t)·Σ_f U0 sin(2πf t), made by the
// immersed boundary's moving surface (the same path the tire takes), on an octant with slip
// planes through its centre and graded sponge layers outside. The amplitude of each tone at a
// receiver is fitted by least squares after the transient and compared with the exact
// |p| = ρ0 c U0 (a/r) ka/√(1 + (ka)²).
struct SphereCase {
  double radius_m = 0.05;
  double receiver_distance_m = 0.2;
  std::vector<double> frequencies_Hz = {500.0, 1000.0, 1600.0, 2500.0};
  double surface_velocity_m_s = 1e-3;  // U0 per tone (linear acoustics: ~0.4 Pa at 2500 Hz)
  double cells_per_wavelength = 10.0;  // at the highest frequency
  double sponge_thickness_m = 0.4;
  double ramp_s = 2e-3;
  double window_s = 4e-3;
  AirModel air;
};

struct ToneComparison {
  double frequency_Hz = 0;
  double computed_Pa = 0;  // amplitude
  double analytic_Pa = 0;
  double difference_dB = 0;
};

struct SphereResult {
  std::vector<ToneComparison> tones;
  double spacing_m = 0;
  std::int64_t cells = 0;
  std::int64_t ghost_cells = 0;
  int steps = 0;
  double seconds = 0;
};
SphereResult RunPulsatingSphere(const SphereCase& c);

// Amplitudes of the given tones in a record by least squares on sin, cos and a constant.
std::vector<double> FitToneAmplitudes(const std::vector<double>& times_s,
                                      const std::vector<double>& values,
                                      const std::vector<double>& frequencies_Hz);

}  // namespace tpn::fluid
