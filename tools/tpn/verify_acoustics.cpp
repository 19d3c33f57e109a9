// `tpn verify acoustics` and `tpn verify coupling`: the air solver's verification cases
// (fluid/verification.hpp, fluid/verification_radiation.hpp, fluid/les.hpp) and the coupling's
// (fsi/verification_piston.hpp) against their analytic references.
//
// The tolerances are those of tests/verification/fluid, tests/unit/fluid/les_test.cpp and
// tests/verification/coupling_test.cpp (issue 5, the radiation issue and issue 6); quick runs the
// tests' sizes, standard finer grids of the same physics.
#include <fmt/format.h>

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <utility>
#include <vector>

#include "fluid/les.hpp"
#include "fluid/verification.hpp"
#include "fluid/verification_radiation.hpp"
#include "fsi/verification_piston.hpp"
#include "verify_checks.hpp"

namespace tpn::cli::verify {
namespace {

constexpr const char* kTamPulse = "analytic p(r, t), Tam & Webb 1993 (DESIGN.md 6)";
constexpr const char* kPistonExact =
    "m x'' + rho0 c x' + k x = 0, exact (fsi/verification_piston.hpp)";

struct AirSizes {
  std::vector<double> pulse_ppw;
  double sphere_ppw = 0;
  fluid::VerificationSize monopole_size = fluid::VerificationSize::kQuick;
  int taylor_green_cells = 0;
};

AirSizes SizesOf(Preset p) {
  if (p == Preset::kQuick) return {{10.0, 20.0}, 10.0, fluid::VerificationSize::kQuick, 32};
  return {{10.0, 20.0, 28.0}, 14.0, fluid::VerificationSize::kStandard, 64};
}

CaseResult PulseRows(const AirSizes& p) {
  // Issue 5: peak error ≤ 2 % after 0.3 m at 10 cells per wavelength (and finer); observed L2
  // order of the design order 4 between the last two levels (order + 0.3 > 4).
  const fluid::PulseConvergence conv =
      fluid::RunTamPulseConvergence(fluid::PulseCase{}, p.pulse_ppw);
  CaseResult out;
  std::vector<double> ppw, l2;
  for (const auto& l : conv.levels) {
    out.rows.push_back(
        Check("Tam pulse", fmt::format("peak after 0.3 m, {:g} ppw (Pa)", l.cells_per_wavelength),
              l.peak_computed_Pa, l.peak_analytic_Pa, kTamPulse, 100.0 * l.peak_error, "%", 2.0));
    ppw.push_back(l.cells_per_wavelength);
    l2.push_back(l.l2_error);
  }
  const auto n = conv.levels.size();
  out.rows.push_back(
      Check("Tam pulse",
            fmt::format("L2 order, {:g}->{:g} ppw", conv.levels[n - 2].cells_per_wavelength,
                        conv.levels[n - 1].cells_per_wavelength),
            conv.observed_order, 4.0, "design order 4 (low-storage RK4, Carpenter & Kennedy 1994)",
            conv.observed_order - 4.0, "", 0.3, Bound::kLower));
  Refinement r = MakeRefinement("Tam pulse", "L2 error after 0.3 m", "cells per wavelength",
                                "||p - p_exact|| / ||p_exact||", ppw, l2);
  r.observed_order = conv.observed_order;  // the engine's, the one checked above
  out.refinements.push_back(std::move(r));
  return out;
}

CaseResult SpongeRows() {
  // Radiation issue: the pulse leaving the domain returns with ≤ 3 % of its amplitude; the
  // direct passage within 5 % of the analytic peak (the receiver's trilinear interpolation loses
  // up to (kh)²/8 ≈ 5 % at 10 cells per wavelength).
  const fluid::SpongeResult r = fluid::RunSpongeAbsorption(fluid::SpongeCase{});
  return {{Check("sponge exterior", "incident peak at 0.15 m (Pa)", r.incident_Pa,
                 r.incident_analytic_Pa, kTamPulse, Percent(r.incident_Pa, r.incident_analytic_Pa),
                 "%", 5.0),
           Check("sponge exterior", "returned/incident", r.ratio, 0.0,
                 "a non-reflecting exterior returns nothing", 100.0 * r.ratio, "%", 3.0,
                 Bound::kUpper)},
          {}};
}

CaseResult MonopoleRows(const AirSizes& p) {
  // Radiation issue: direct + image source above the rigid ground within 1 dB at each receiver
  // and tone.
  fluid::GroundMonopoleCase c;
  c.size = p.monopole_size;
  const fluid::GroundMonopoleResult r = fluid::RunGroundMonopole(c);
  CaseResult out;
  for (const auto& t : r.tones) {
    const Eigen::Vector3d& x = c.receivers_m[static_cast<std::size_t>(t.receiver)];
    const double azimuth_deg = std::atan2(x.y(), x.x()) * 180.0 / std::numbers::pi;
    out.rows.push_back(Check("ground monopole",
                             fmt::format("|p| {:.2f} m {:.0f} deg, {:g} Hz (Pa)",
                                         std::hypot(x.x(), x.y()), azimuth_deg, t.frequency_Hz),
                             t.computed_Pa, t.analytic_Pa,
                             "monopole + image source, rho0 Q'(t - r/c)/(4 pi r)",
                             t.level_difference_dB, "dB", 1.0));
  }
  return out;
}

CaseResult SphereRows(const AirSizes& p) {
  // Issue 5: the pulsating sphere's field within 1 dB from 500 to 2500 Hz.
  fluid::SphereCase c;
  c.cells_per_wavelength = p.sphere_ppw;
  const fluid::SphereResult r = fluid::RunPulsatingSphere(c);
  CaseResult out;
  for (const auto& t : r.tones)
    out.rows.push_back(Check(
        "pulsating sphere", fmt::format("|p| at 0.2 m, {:g} Hz (Pa)", t.frequency_Hz),
        t.computed_Pa, t.analytic_Pa, "rho0 c U0 (a/r) ka / sqrt(1 + (ka)^2), pulsating sphere",
        t.difference_dB, "dB", 1.0));
  return out;
}

CaseResult TaylorGreenRows(const AirSizes& p) {
  // Issue 5: the kinetic energy decay within 2 % of e^{−4νt/L²} (Re = 10, Mach 0.05, C = 0.10).
  fluid::TaylorGreenCase c;
  c.cells = p.taylor_green_cells;
  const fluid::TaylorGreenResult r = fluid::RunTaylorGreen(c);
  return {{Check("Taylor-Green vortex", fmt::format("E/E0 after 1 e-fold, {} cells", c.cells),
                 r.energy_ratio_computed, r.energy_ratio_analytic,
                 "exp(-4 nu t / L^2), Taylor & Green 1937", 100.0 * r.relative_error, "%", 2.0)},
          {}};
}

CaseResult SmagorinskyRows() {
  // Issue 5: the sub-grid viscosity is exactly zero for a uniform flow and a rigid rotation.
  Eigen::Matrix3d rotation;  // U = ω × x, ω = (1, −2, 3) rad/s: ∇U antisymmetric
  rotation << 0, -3, -2, 3, 0, -1, 2, 1, 0;
  const double uniform = fluid::SmagorinskyViscosity(1.2, 0.1, 0.01, 1e9, Eigen::Matrix3d::Zero());
  const double rigid = fluid::SmagorinskyViscosity(1.2, 0.1, 0.01, 1e9, 1000.0 * rotation);
  const char* source = "Eq 4.13: mu_t depends on the strain rate only";
  return {
      {Check("Smagorinsky", "mu_t, uniform flow (Pa s)", uniform, 0.0, source, uniform, "Pa s",
             0.0),
       Check("Smagorinsky", "mu_t, rigid rotation (Pa s)", rigid, 0.0, source, rigid, "Pa s", 0.0)},
      {}};
}

// The partitioned coupling (fsi/coupling.hpp) on the piston closing an anechoic air tube, against
// the radiation-damped oscillator m ẍ + ρ0 c ẋ + k x = 0 (fsi/verification_piston.hpp).
CaseResult PistonRows(Preset preset) {
  // Issue 6's coupling suite. Air of Table 4.2, f0 = 500 Hz, ζ = 0.1, four periods; the thesis's
  // tolerances (0.1 %, 15 iterations): max |x − x_exact| ≤ 1 % of x0 at 40 cells per wavelength.
  fsi::PistonAirOptions o;
  o.cells_per_wavelength = preset == Preset::kQuick ? 40.0 : 80.0;
  const fsi::PistonAirResult r = fsi::SolvePistonAir(o);
  return {{Check("piston-air tube",
                 fmt::format("max |x - x_exact| / x0, {:g} cells per wavelength",
                             o.cells_per_wavelength),
                 r.max_error_relative, 0.0, kPistonExact, 100.0 * r.max_error_relative, "%", 1.0,
                 Bound::kUpper),
           Check("piston-air tube", "steps not converged in 15 iterations",
                 static_cast<double>(r.coupling.not_converged), 0.0,
                 "Eq 4.19-4.20 met within 15 iterations (DESIGN.md 4, fsi)",
                 static_cast<double>(r.coupling.not_converged), "", 0.0, Bound::kUpper)},
          {}};
}

CaseResult PistonOrderRows() {
  // Design order 2 (leapfrog air, trapezoidal piston, second-order face pressure) at fixed
  // Courant number, from 40 to 80 cells per wavelength with tight coupling tolerances; accepted
  // above 1.7 (order + 0.3 > 2).
  const auto error = [](double ppw) {
    fsi::PistonAirOptions o;
    o.cells_per_wavelength = ppw;
    o.coupling.stress_tolerance = 1e-10;
    o.coupling.displacement_tolerance = 1e-10;
    o.coupling.max_iterations = 50;
    return fsi::SolvePistonAir(o).max_error_relative;
  };
  const std::vector<double> ppw = {40.0, 80.0};
  const std::vector<double> errors = {error(ppw[0]), error(ppw[1])};
  Refinement r = MakeRefinement("piston-air tube", "max |x - x_exact| / x0", "cells per wavelength",
                                "max |x - x_exact| / x0", ppw, errors);
  const double order = r.observed_order;
  return {{Check("piston-air tube", "observed order, 40 -> 80 cells per wavelength", order, 2.0,
                 "design order 2 (leapfrog air, trapezoidal piston)", order - 2.0, "", 0.3,
                 Bound::kLower)},
          {std::move(r)}};
}

CaseResult AccelerationRows() {
  // The accelerations change how the fixed point is reached, not where it is: plain, Aitken and
  // IQN-ILS iteration to 1e-10 give the same motion (reference: plain iteration; tolerance
  // 1e-6 of x0, far above the 1e-10 tolerances' effect).
  fsi::PistonAirOptions o;
  o.coupling.stress_tolerance = 1e-10;
  o.coupling.displacement_tolerance = 1e-10;
  o.coupling.max_iterations = 50;
  CaseResult out;
  o.coupling.acceleration = fsi::Acceleration::kNone;
  const fsi::PistonAirResult plain = fsi::SolvePistonAir(o);
  for (const auto& [name, a] : {std::pair{"Aitken", fsi::Acceleration::kAitken},
                                std::pair{"IQN-ILS", fsi::Acceleration::kIqnIls}}) {
    o.coupling.acceleration = a;
    const fsi::PistonAirResult r = fsi::SolvePistonAir(o);
    double worst = 0.0;
    for (std::size_t s = 0; s < plain.displacement_m.size(); ++s)
      worst = std::max(worst, std::abs(r.displacement_m[s] - plain.displacement_m[s]));
    worst /= o.initial_displacement_m;
    out.rows.push_back(
        Check("piston-air tube",
              fmt::format("{} vs plain iteration, max |dx| / x0 (mean {:.2f} iterations)", name,
                          r.coupling.MeanIterations()),
              worst, 0.0, "the plain iteration's fixed point", worst, "", 1e-6, Bound::kUpper));
  }
  return out;
}

std::string Listed(const std::vector<double>& v) {
  std::string s;
  for (double x : v) s += fmt::format("{}{:g}", s.empty() ? "" : ", ", x);
  return s;
}

}  // namespace

std::vector<VerifyCase> AcousticsCases(Preset preset) {
  const AirSizes p = SizesOf(preset);
  return {
      {"pulse", fmt::format("Tam pulse, {} cells per wavelength", Listed(p.pulse_ppw)),
       [p] { return PulseRows(p); }},
      {"sponge", "sponge exterior, Tam pulse's echo at 10 cells per wavelength", SpongeRows},
      {"ground-monopole",
       fmt::format("monopole above the rigid ground, {} cells per wavelength",
                   p.monopole_size == fluid::VerificationSize::kQuick ? 8 : 14),
       [p] { return MonopoleRows(p); }},
      {"sphere", fmt::format("pulsating sphere, {:g} cells per wavelength", p.sphere_ppw),
       [p] { return SphereRows(p); }},
      {"taylor-green", fmt::format("Taylor-Green vortex, {} cells", p.taylor_green_cells),
       [p] { return TaylorGreenRows(p); }},
      {"smagorinsky", "Smagorinsky viscosity of a uniform flow and a rigid rotation",
       SmagorinskyRows},
  };
}

std::vector<VerifyCase> CouplingCases(Preset preset) {
  return {
      {"piston",
       fmt::format("piston closing an air tube, {} cells per wavelength",
                   preset == Preset::kQuick ? 40 : 80),
       [preset] { return PistonRows(preset); }},
      {"piston-order", "piston-air tube, observed order (40, 80 cells per wavelength)",
       PistonOrderRows},
      {"accelerations", "piston-air tube, plain vs Aitken vs IQN-ILS iteration", AccelerationRows},
  };
}

}  // namespace tpn::cli::verify
