#include "fluid/verification.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/timing.hpp"

namespace tpn::fluid {

double TamPulsePressure_Pa(double amplitude_Pa, double half_width_m, double sound_speed_m_s,
                           double r_m, double t_s) {
  const double alpha = std::log(2.0) / (half_width_m * half_width_m);
  const double ct = sound_speed_m_s * t_s;
  if (r_m < 1e-9 * half_width_m)  // limit r → 0: A e^{−α c²t²}(1 − 2α c²t²)
    return amplitude_Pa * std::exp(-alpha * ct * ct) * (1.0 - 2.0 * alpha * ct * ct);
  const double a = r_m - ct;
  const double b = r_m + ct;
  return amplitude_Pa / (2.0 * r_m) * (a * std::exp(-alpha * a * a) + b * std::exp(-alpha * b * b));
}

double TamPulseWavelength_m(double half_width_m) {
  const double alpha = std::log(2.0) / (half_width_m * half_width_m);
  return 2.0 * std::numbers::pi / std::sqrt(2.0 * alpha);
}

PulseResult RunTamPulse(const PulseCase& c) {
  const auto start = core::Clock::now();
  const double h = TamPulseWavelength_m(c.half_width_m) / c.cells_per_wavelength;
  // The wave front at the final time sits at travel + 4b; put the open faces one more 4b out so
  // nothing reflected reaches the cells compared.
  const double extent = c.travel_m + 8.0 * c.half_width_m;
  const int n = static_cast<int>(std::ceil(extent / h));
  const Axis axis = UniformAxis(0.0, n * h, n);
  SolverOptions o;
  o.air = c.air;
  o.viscous = false;
  o.courant = c.courant;
  o.filter_strength = c.filter_strength;
  for (int f = 0; f < 6; ++f)
    o.faces[static_cast<std::size_t>(f)].kind =
        (f % 2 == 0) ? BoundaryKind::kSlip : BoundaryKind::kOpen;
  Solver solver(MakeGrid(axis, axis, axis), o);
  const double alpha = std::log(2.0) / (c.half_width_m * c.half_width_m);
  solver.SetState([&](const Eigen::Vector3d& x, double* p, Eigen::Vector3d* u) {
    *p = c.amplitude_Pa * std::exp(-alpha * x.squaredNorm());
    u->setZero();
  });
  const double sound = c.air.SoundSpeed_m_s();
  const double t_end = c.travel_m / sound;
  const double dt_max = solver.StableStep();
  const int steps = static_cast<int>(std::ceil(t_end / dt_max));
  const double dt = t_end / steps;
  for (int s = 0; s < steps; ++s) solver.Step(dt);

  PulseResult r;
  r.cells_per_wavelength = c.cells_per_wavelength;
  r.spacing_m = h;
  r.cells = solver.grid().CellCount();
  r.steps = steps;
  r.time_s = solver.Time_s();
  double e2 = 0.0, a2 = 0.0;
  const Grid& g = solver.grid();
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        const Eigen::Vector3d x(g.axes[0].Centre_m(i), g.axes[1].Centre_m(j),
                                g.axes[2].Centre_m(k));
        const double p = solver.Pressure_Pa(g.Index(i, j, k));
        const double pa =
            TamPulsePressure_Pa(c.amplitude_Pa, c.half_width_m, sound, x.norm(), r.time_s);
        e2 += (p - pa) * (p - pa);
        a2 += pa * pa;
        r.peak_computed_Pa = std::max(r.peak_computed_Pa, p);
        r.peak_analytic_Pa = std::max(r.peak_analytic_Pa, pa);
      }
  r.l2_error = std::sqrt(e2 / a2);
  r.peak_error = (r.peak_computed_Pa - r.peak_analytic_Pa) / r.peak_analytic_Pa;
  r.seconds = core::SecondsSince(start);
  return r;
}

PulseConvergence RunTamPulseConvergence(PulseCase c,
                                        const std::vector<double>& cells_per_wavelength) {
  PulseConvergence out;
  for (double ppw : cells_per_wavelength) {
    c.cells_per_wavelength = ppw;
    out.levels.push_back(RunTamPulse(c));
  }
  if (out.levels.size() >= 2) {
    const auto& a = out.levels[out.levels.size() - 2];
    const auto& b = out.levels.back();
    out.observed_order = std::log(a.l2_error / b.l2_error) / std::log(a.spacing_m / b.spacing_m);
  }
  return out;
}

TaylorGreenResult RunTaylorGreen(const TaylorGreenCase& c) {
  const auto start = core::Clock::now();
  constexpr double L = 1.0, U = 1.0, rho0 = 1.0;
  const double nu = U * L / c.reynolds;
  const double sound = U / c.mach;
  const double box = 2.0 * std::numbers::pi * L;
  const double h = box / c.cells;
  SolverOptions o;
  o.air.density_kg_m3 = rho0;
  o.air.bulk_modulus_Pa = rho0 * sound * sound;
  o.air.kinematic_viscosity_m2_s = nu;
  o.air.smagorinsky_constant = c.smagorinsky_constant;
  for (auto& f : o.faces) f.kind = BoundaryKind::kPeriodic;
  Solver solver(MakeGrid(UniformAxis(0, box, c.cells, true), UniformAxis(0, box, c.cells, true),
                         UniformAxis(0, 4 * h, 4, true)),
                o);
  solver.SetState([&](const Eigen::Vector3d& x, double* p, Eigen::Vector3d* u) {
    const double sx = std::sin(x[0] / L), cx = std::cos(x[0] / L);
    const double sy = std::sin(x[1] / L), cy = std::cos(x[1] / L);
    *u = Eigen::Vector3d(U * sx * cy, -U * cx * sy, 0.0);
    *p = 0.25 * rho0 * U * U * (std::cos(2 * x[0] / L) + std::cos(2 * x[1] / L));
  });
  const double e0 = solver.Diagnostics().kinetic_energy_J;
  const double t_end = c.decay_e_folds * L * L / (4.0 * nu);
  const int steps = static_cast<int>(std::ceil(t_end / solver.StableStep()));
  const double dt = t_end / steps;
  for (int s = 0; s < steps; ++s) solver.Step(dt);
  TaylorGreenResult r;
  r.energy_ratio_computed = solver.Diagnostics().kinetic_energy_J / e0;
  r.energy_ratio_analytic = std::exp(-4.0 * nu * solver.Time_s() / (L * L));
  r.relative_error = (r.energy_ratio_computed - r.energy_ratio_analytic) / r.energy_ratio_analytic;
  r.steps = steps;
  r.seconds = core::SecondsSince(start);
  return r;
}

}  // namespace tpn::fluid
