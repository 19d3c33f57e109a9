// Verification of the air solver's radiation to its exterior (tests/verification/fluid and
// `tpn verify acoustics` run the same functions): the absorbing sponge exterior, measured by the
// echo of Tam's pulse, and a monopole above the rigid pavement against the direct + image-source
// solution. Each returns the computed figures, the analytic ones and the run statistics; the
// caller compares at its tolerance.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "fluid/solver.hpp"

namespace tpn::fluid {

// kQuick: the test suite's size (≤ ~150 000 cells, ≤ ~1000 steps, seconds on one core);
// kStandard: `--preset standard`, finer cells for the same physics.
enum class VerificationSize { kQuick, kStandard };

// ---- A. Absorbing exterior ----------------------------------------------------------------
//
// Tam's pulse (verification.hpp) starts at the centre of an octant (slip planes x = y = z = 0
// through it); the outer faces are kOpen behind a sponge carried by GradedAxis cells. A receiver
// on the diagonal records p(t): the incident amplitude is max |p| during the direct passage,
// the returned one max |p| from t = (r + 6b)/c (the direct pulse is below 10⁻¹⁰ of its peak)
// to the end, which is late enough for the first-order echo of the farthest corner to pass
// (t_end = (2√3 D − r + 6b)/c, D the outer half size). The same run without any sponge (open
// faces at the interior's edge) shows what the sponge adds.
struct SpongeCase {
  double half_width_m = 0.03;  // b of the pulse; its wavelength is 5.3 b = 0.16 m
  double amplitude_Pa = 1.0;
  double interior_half_size_m = 0.3;   // uniform cells h over [0, this] on each axis
  double receiver_distance_m = 0.15;   // r, on the diagonal x = y = z
  double cells_per_wavelength = 10.0;  // h = TamPulseWavelength_m(b)/this
  // The sponge design (the test's DISABLED_DesignSweep prints the table that chose it): a layer
  // of about two pulse wavelengths (0.3 m), cells growing by 5 %, the automatic rate 5c/L. The
  // echo is set by the growth, not by the rate or thickness: at 10 cells per wavelength it is
  // 0.7 % with uniform layer cells, 1.3 % at 1.05, 3.7 % at 1.1 and 9 % at 1.2, whatever the
  // thickness (0.16–0.5 m) and rate (2–20 c/L); the stretched cells reflect the pulse's short
  // waves before the sponge can damp them.
  double sponge_thickness_m = 0.3;
  double sponge_rate_1_s = 0.0;  // 0 = automatic 5c/L (solver.hpp)
  double growth = 1.05;
  AirModel air;  // Table 4.2
  double courant = SolverOptions{}.courant;
  double filter_strength = SolverOptions{}.filter_strength;
};

struct SpongeResult {
  double incident_Pa = 0;            // max |p| at the receiver during the direct passage
  double incident_analytic_Pa = 0;   // the same from TamPulsePressure_Pa
  double returned_Pa = 0;            // max |p| at the receiver after the direct passage
  double ratio = 0;                  // returned/incident
  double ratio_dB = 0;               // 20 log10(ratio)
  double returned_no_sponge_Pa = 0;  // the same without the sponge (open faces only)
  double ratio_no_sponge = 0;
  double ratio_no_sponge_dB = 0;
  std::int64_t cells = 0;  // of the run with the sponge
  int steps = 0;
  double seconds = 0;  // wall clock of both runs
};

SpongeResult RunSpongeAbsorption(const SpongeCase& c);

// ---- B. Monopole above the rigid ground ---------------------------------------------------
//
// A Gaussian volume source of width w at height h_s above the pavement z = 0 (kWall at rest),
// driven by Q(t) = ramp(t) Σ_m Q_m sin(ω_m t) with a half-cosine ramp. Slip planes x = 0 and
// y = 0 through the source (exact by symmetry, a quarter of the half space, so the solver is
// given Q/4); the other faces are open behind sponges. Reference (DESIGN.md §6): the monopole
// p = ρ0 Q̇(t − r/c)/(4πr) of the source and its image at −h_s, so for a tone Q0 sin ωt the
// complex amplitude of e^{iωt} (p = Im P e^{iωt}) is
//   P = i ω ρ0 Q0 e^{−(kw)²/2} Σ_n e^{−i k r_n}/(4π r_n),
// where e^{−(kw)²/2} is the 3-D Fourier transform of the normalised Gaussian at |k| = ω/c: the
// field outside a spherically symmetric source is the point field times that transform, exactly.
// Each tone's amplitude at each receiver comes from a least-squares fit of 1, t, sin ω_m t and
// cos ω_m t over a window after the transient.
struct GroundMonopoleCase {
  VerificationSize size = VerificationSize::kQuick;  // 8 (quick) or 14 cells per λ at f_max
  std::vector<double> frequencies_Hz = {500.0, 1000.0, 1600.0, 2500.0};
  double source_height_m = 0.1;
  double source_width_m = 0.015;  // w, about one quick cell
  // Receivers (x, y ≥ 0): 100 mm high at horizontal distances 0.15, 0.2, 0.25 m and azimuths
  // 0°, 30°, 60°.
  std::vector<Eigen::Vector3d> receivers_m = {{0.15, 0.0, 0.1},
                                              {0.2 * 0.8660254037844386, 0.1, 0.1},
                                              {0.125, 0.25 * 0.8660254037844386, 0.1}};
  double pressure_scale_Pa = 1.0;  // each tone's free-field amplitude at 0.2 m
  double ramp_s = 1.5e-3;          // half-cosine ramp of the drive
  double window_s = 4.0e-3;        // the fit's window (two periods of 500 Hz)
  bool ground = true;  // false: the ground is replaced by a sponge (free field above z = 0)
  BoundaryKind ground_kind = BoundaryKind::kWall;  // kWall (the pavement) or kSlip
  double sponge_thickness_m = 0.4;                 // 0.6 λ at 500 Hz, 2.9 λ at 2500 Hz
  double sponge_rate_1_s = 0.0;                    // 0 = automatic 5c/L
  double growth = 1.05;  // as SpongeCase: the stretching's echo stays below 1.5 %
  bool viscous = false;  // Euler: the acoustic boundary layer (0.06 mm at 1 kHz) is not resolved
  AirModel air;
  double courant = SolverOptions{}.courant;
  double filter_strength = SolverOptions{}.filter_strength;
};

struct MonopoleTone {
  int receiver = 0;
  double frequency_Hz = 0;
  double computed_Pa = 0;    // |P| of the fit
  double analytic_Pa = 0;    // |P| of the direct + image reference (direct only without ground)
  double free_field_Pa = 0;  // |P| of the direct source alone
  double level_difference_dB = 0;   // 20 log10(computed/analytic)
  double phase_difference_rad = 0;  // arg(P_computed/P_analytic) in (−π, π]
};

struct GroundMonopoleResult {
  std::vector<MonopoleTone> tones;  // receiver-major
  double max_abs_level_difference_dB = 0;
  double spacing_m = 0;
  std::int64_t cells = 0;
  int steps = 0;
  double seconds = 0;
};

GroundMonopoleResult RunGroundMonopole(const GroundMonopoleCase& c);

}  // namespace tpn::fluid
