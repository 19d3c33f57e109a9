#include "fsi/verification_piston.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "core/error.hpp"

namespace tpn::fsi {

namespace {

void Require(bool ok, const std::string& key, double value, const std::string& accepted) {
  if (!ok)
    throw core::InputError(
        core::ValueError("piston–air verification: " + key, value, "out of range", accepted));
}

// The air in the tube: pressure at the cell centres (time level n), velocity at the faces (level
// n − ½; face 0 is the piston's).
struct Tube {
  std::vector<double> pressure_Pa, velocity_m_s;
};

}  // namespace

double PistonExact_m(const PistonAirOptions& o, double t_s) {
  const double w0 = 2.0 * std::numbers::pi * o.frequency_Hz;
  const double z = o.damping_ratio;
  const double wd = w0 * std::sqrt(1.0 - z * z);
  return o.initial_displacement_m * std::exp(-z * w0 * t_s) *
         (std::cos(wd * t_s) + z * w0 / wd * std::sin(wd * t_s));
}

PistonAirResult SolvePistonAir(const PistonAirOptions& o) {
  Require(o.density_kg_m3 > 0, "density_kg_m3", o.density_kg_m3, "> 0");
  Require(o.bulk_modulus_Pa > 0, "bulk_modulus_Pa", o.bulk_modulus_Pa, "> 0");
  Require(o.frequency_Hz > 0, "frequency_Hz", o.frequency_Hz, "> 0");
  Require(o.damping_ratio > 0 && o.damping_ratio < 1, "damping_ratio", o.damping_ratio,
          "0 < ζ < 1");
  Require(o.cells_per_wavelength >= 4, "cells_per_wavelength", o.cells_per_wavelength, "≥ 4");
  Require(o.courant > 0 && o.courant <= 1, "courant", o.courant, "0 < c dt/h ≤ 1");
  Require(o.periods > 0 && o.periods <= 1000, "periods", o.periods, "0 to 1000");
  std::string why;
  if (!o.coupling.IsValid(&why))
    throw core::InputError(core::ValueError("piston–air verification: coupling", 0.0, why,
                                            "the ranges of CouplingOptions"));

  const double rho = o.density_kg_m3, kappa = o.bulk_modulus_Pa;
  const double c = std::sqrt(kappa / rho);
  const double w0 = 2.0 * std::numbers::pi * o.frequency_Hz;
  PistonAirResult r;
  r.mass_kg_m2 = rho * c / (2.0 * o.damping_ratio * w0);
  r.stiffness_N_m3 = r.mass_kg_m2 * w0 * w0;
  r.cell_m = c / o.frequency_Hz / o.cells_per_wavelength;
  r.step_s = o.courant * r.cell_m / c;
  const double t_end = o.periods / o.frequency_Hz;
  r.steps = static_cast<int>(std::ceil(t_end / r.step_s - 1e-9));
  // Long enough that the wave reflected at the far end is not back within t_end.
  r.cells = static_cast<int>(std::ceil(0.5 * c * t_end / r.cell_m)) + 8;
  const auto n = static_cast<std::size_t>(r.cells);
  const double m = r.mass_kg_m2, k = r.stiffness_N_m3, h = r.cell_m, dt = r.step_s;

  Tube air{std::vector<double>(n, 0.0), std::vector<double>(n + 1, 0.0)};
  double x = o.initial_displacement_m, v = 0.0, a = -k * x / m;
  Tube air_next = air;
  double x_next = x, v_next = v, a_next = a;

  // The air's step under the piston position x^(n+1): returns the pressure on the piston.
  const auto fluid = [&](const Eigen::VectorXd& d) {
    air_next = air;
    auto& p = air_next.pressure_Pa;
    auto& u = air_next.velocity_m_s;
    u[0] = (d[0] - x) / dt;  // the piston's mean velocity over the step
    for (std::size_t j = 1; j < n; ++j) u[j] -= dt / (rho * h) * (p[j] - p[j - 1]);
    u[n] = p[n - 1] / (rho * c);  // outgoing wave at the far end (never heard back)
    for (std::size_t i = 0; i < n; ++i) p[i] -= kappa * dt / h * (u[i + 1] - u[i]);
    Eigen::VectorXd traction(1);
    traction[0] = 1.5 * p[0] - 0.5 * p[1];  // at x = 0, from the centres at h/2 and 3h/2
    return traction;
  };
  // Newmark's average acceleration under the pressure τ^(n+1): returns x^(n+1).
  const auto structure = [&](const Eigen::VectorXd& tau) {
    const double predictor = x + dt * v + 0.25 * dt * dt * a;
    a_next = (-tau[0] - k * predictor) / (m + 0.25 * k * dt * dt);
    x_next = predictor + 0.25 * dt * dt * a_next;
    v_next = v + 0.5 * dt * (a + a_next);
    Eigen::VectorXd d(1);
    d[0] = x_next;
    return d;
  };

  InterfaceCoupling coupling(o.coupling);
  r.time_s.push_back(0.0);
  r.displacement_m.push_back(x);
  r.exact_m.push_back(x);
  Eigen::VectorXd d(1), traction(1);
  for (int s = 1; s <= r.steps; ++s) {
    d[0] = x + dt * v + 0.5 * dt * dt * a;
    coupling.Step(fluid, structure, d, traction);
    air = air_next;
    x = x_next;
    v = v_next;
    a = a_next;
    const double t = s * dt;
    r.time_s.push_back(t);
    r.displacement_m.push_back(x);
    r.exact_m.push_back(PistonExact_m(o, t));
    r.max_error_relative =
        std::max(r.max_error_relative, std::abs(x - r.exact_m.back()) / o.initial_displacement_m);
  }
  r.coupling = coupling.statistics();
  return r;
}

}  // namespace tpn::fsi
