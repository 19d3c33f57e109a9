#include "fluid/verification.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <Eigen/Dense>
#include <map>

#include "core/timing.hpp"
#include "fluid/immersed.hpp"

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

BodySurface Icosphere(const Eigen::Vector3d& centre_m, double radius_m, int subdivisions) {
  const double t = (1.0 + std::sqrt(5.0)) / 2.0;
  std::vector<Eigen::Vector3d> v = {{-1, t, 0}, {1, t, 0}, {-1, -t, 0}, {1, -t, 0},
                                    {0, -1, t}, {0, 1, t}, {0, -1, -t}, {0, 1, -t},
                                    {t, 0, -1}, {t, 0, 1}, {-t, 0, -1}, {-t, 0, 1}};
  for (auto& x : v) x.normalize();
  std::vector<std::array<int, 3>> f = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11},
                                       {1, 5, 9},  {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
                                       {3, 9, 4},  {3, 4, 2},  {3, 2, 6},   {3, 6, 8},  {3, 8, 9},
                                       {4, 9, 5},  {2, 4, 11}, {6, 2, 10},  {8, 6, 7},  {9, 8, 1}};
  for (int s = 0; s < subdivisions; ++s) {
    std::map<std::pair<int, int>, int> mid;
    const auto midpoint = [&](int a, int b) {
      const auto key = std::minmax(a, b);
      const auto it = mid.find(key);
      if (it != mid.end()) return it->second;
      v.push_back((v[static_cast<std::size_t>(a)] + v[static_cast<std::size_t>(b)]).normalized());
      const int id = static_cast<int>(v.size()) - 1;
      mid.emplace(key, id);
      return id;
    };
    std::vector<std::array<int, 3>> g;
    for (const auto& tr : f) {
      const int a = midpoint(tr[0], tr[1]), b = midpoint(tr[1], tr[2]), c = midpoint(tr[2], tr[0]);
      g.push_back({tr[0], a, c});
      g.push_back({tr[1], b, a});
      g.push_back({tr[2], c, b});
      g.push_back({a, b, c});
    }
    f = std::move(g);
  }
  BodySurface out;
  for (const auto& x : v) out.vertices_m.push_back(centre_m + radius_m * x);
  out.triangles = std::move(f);
  return out;
}

std::vector<double> FitToneAmplitudes(const std::vector<double>& times_s,
                                      const std::vector<double>& values,
                                      const std::vector<double>& frequencies_Hz) {
  const auto n = static_cast<Eigen::Index>(times_s.size());
  const auto m = static_cast<Eigen::Index>(2 * frequencies_Hz.size() + 1);
  Eigen::MatrixXd A(n, m);
  Eigen::VectorXd b(n);
  for (Eigen::Index r = 0; r < n; ++r) {
    const double t = times_s[static_cast<std::size_t>(r)];
    for (std::size_t f = 0; f < frequencies_Hz.size(); ++f) {
      const double w = 2.0 * std::numbers::pi * frequencies_Hz[f];
      A(r, static_cast<Eigen::Index>(2 * f)) = std::sin(w * t);
      A(r, static_cast<Eigen::Index>(2 * f + 1)) = std::cos(w * t);
    }
    A(r, m - 1) = 1.0;
    b[r] = values[static_cast<std::size_t>(r)];
  }
  const Eigen::VectorXd x = A.colPivHouseholderQr().solve(b);
  std::vector<double> amp;
  for (std::size_t f = 0; f < frequencies_Hz.size(); ++f)
    amp.push_back(
        std::hypot(x[static_cast<Eigen::Index>(2 * f)], x[static_cast<Eigen::Index>(2 * f + 1)]));
  return amp;
}

SphereResult RunPulsatingSphere(const SphereCase& c) {
  const auto start = core::Clock::now();
  const double sound = c.air.SoundSpeed_m_s();
  const double fmax = *std::max_element(c.frequencies_Hz.begin(), c.frequencies_Hz.end());
  const double h = sound / fmax / c.cells_per_wavelength;
  const double interior = c.receiver_distance_m + 0.05;
  const Axis axis = GradedAxis(0.0, interior, h, 0.0, c.sponge_thickness_m, 1.1);
  SolverOptions o;
  o.air = c.air;
  o.viscous = false;
  for (int f = 0; f < 6; ++f) {
    auto& face = o.faces[static_cast<std::size_t>(f)];
    face.kind = (f % 2 == 0) ? BoundaryKind::kSlip : BoundaryKind::kOpen;
    if (f % 2 == 1) face.sponge_thickness_m = c.sponge_thickness_m;
  }
  Solver solver(MakeGrid(axis, axis, axis), o);
  BodySurface sphere = Icosphere(Eigen::Vector3d::Zero(), c.radius_m, 4);
  std::vector<Eigen::Vector3d> normals;
  for (const auto& x : sphere.vertices_m) normals.push_back(x.normalized());
  // U(t) and U'(t): half-cosine ramp times the sum of tones.
  const auto motion = [&](double t, double* u, double* a) {
    const double Tr = c.ramp_s;
    double r = 1.0, dr = 0.0;
    if (t < Tr) {
      r = 0.5 * (1.0 - std::cos(std::numbers::pi * t / Tr));
      dr = 0.5 * std::numbers::pi / Tr * std::sin(std::numbers::pi * t / Tr);
    }
    double s = 0.0, ds = 0.0;
    for (double f : c.frequencies_Hz) {
      const double w = 2.0 * std::numbers::pi * f;
      s += c.surface_velocity_m_s * std::sin(w * t);
      ds += c.surface_velocity_m_s * w * std::cos(w * t);
    }
    *u = r * s;
    *a = dr * s + r * ds;
  };
  sphere.velocities_m_s.assign(sphere.vertices_m.size(), Eigen::Vector3d::Zero());
  sphere.accelerations_m_s2.assign(sphere.vertices_m.size(), Eigen::Vector3d::Zero());
  ImmersedBody body(solver, sphere);
  const Eigen::Vector3d receiver = Eigen::Vector3d::Ones().normalized() * c.receiver_distance_m;
  const double travel = (c.receiver_distance_m - c.radius_m) / sound;
  const double t_start = c.ramp_s + travel + 1e-3;
  const double t_end = t_start + c.window_s;
  const double dt_max = solver.StableStep();
  const int steps = static_cast<int>(std::ceil(t_end / dt_max));
  const double dt = t_end / steps;
  std::vector<double> times, values;
  for (int s = 0; s < steps; ++s) {
    // The boundary's motion at the start of the step (its within-step variation is second
    // order at ωdt ≤ 0.06).
    double u = 0.0, a = 0.0;
    motion(solver.Time_s(), &u, &a);
    for (std::size_t v = 0; v < normals.size(); ++v) {
      sphere.velocities_m_s[v] = u * normals[v];
      sphere.accelerations_m_s2[v] = a * normals[v];
    }
    body.Update(sphere);
    solver.Step(dt);
    if (solver.Time_s() >= t_start) {
      times.push_back(solver.Time_s());
      values.push_back(solver.InterpolatePressure_Pa(receiver));
    }
  }
  const auto amp = FitToneAmplitudes(times, values, c.frequencies_Hz);
  SphereResult r;
  for (std::size_t f = 0; f < c.frequencies_Hz.size(); ++f) {
    const double k = 2.0 * std::numbers::pi * c.frequencies_Hz[f] / sound;
    const double ka = k * c.radius_m;
    ToneComparison t;
    t.frequency_Hz = c.frequencies_Hz[f];
    t.computed_Pa = amp[f];
    t.analytic_Pa = c.air.density_kg_m3 * sound * c.surface_velocity_m_s *
                    (c.radius_m / c.receiver_distance_m) * ka / std::sqrt(1.0 + ka * ka);
    t.difference_dB = 20.0 * std::log10(t.computed_Pa / t.analytic_Pa);
    r.tones.push_back(t);
  }
  r.spacing_m = h;
  r.cells = solver.grid().CellCount();
  r.ghost_cells = body.statistics().ghost_cells;
  r.steps = steps;
  r.seconds = core::SecondsSince(start);
  return r;
}

}  // namespace tpn::fluid
