#include "fluid/verification_radiation.hpp"

#include <Eigen/QR>
#include <algorithm>
#include <cmath>
#include <complex>
#include <numbers>

#include "core/timing.hpp"
#include "fluid/verification.hpp"

namespace tpn::fluid {

namespace {

struct Echo {
  double incident_Pa = 0;
  double returned_Pa = 0;
  std::int64_t cells = 0;
  int steps = 0;
};

// One pulse run: octant [0, D]³ with slip planes at 0 and open faces (behind the sponge when
// `sponge`) at D; the receiver's max |p| before and after t = (r + 6b)/c.
Echo RunPulseEcho(const SpongeCase& c, bool sponge) {
  const double h = TamPulseWavelength_m(c.half_width_m) / c.cells_per_wavelength;
  const double layer = sponge ? c.sponge_thickness_m : 0.0;
  const Axis axis = GradedAxis(0.0, c.interior_half_size_m, h, 0.0, layer, c.growth);
  SolverOptions o;
  o.air = c.air;
  o.viscous = false;
  o.courant = c.courant;
  o.filter_strength = c.filter_strength;
  for (int f = 0; f < 6; ++f) {
    auto& b = o.faces[static_cast<std::size_t>(f)];
    b.kind = (f % 2 == 0) ? BoundaryKind::kSlip : BoundaryKind::kOpen;
    if (f % 2 == 1) {
      b.sponge_thickness_m = layer;
      b.sponge_rate_1_s = c.sponge_rate_1_s;
    }
  }
  Solver solver(MakeGrid(axis, axis, axis), o);
  const double alpha = std::log(2.0) / (c.half_width_m * c.half_width_m);
  solver.SetState([&](const Eigen::Vector3d& x, double* p, Eigen::Vector3d* u) {
    *p = c.amplitude_Pa * std::exp(-alpha * x.squaredNorm());
    u->setZero();
  });
  const double sound = c.air.SoundSpeed_m_s();
  const double r = c.receiver_distance_m;
  const Eigen::Vector3d receiver = Eigen::Vector3d::Constant(r / std::sqrt(3.0));
  const double outer = axis.Upper_m();
  const double t_split = (r + 6.0 * c.half_width_m) / sound;
  const double t_end = (2.0 * std::sqrt(3.0) * outer - r + 6.0 * c.half_width_m) / sound;
  const double dt_max = solver.StableStep();
  Echo e;
  e.steps = static_cast<int>(std::ceil(t_end / dt_max));
  e.cells = solver.grid().CellCount();
  const double dt = t_end / e.steps;
  for (int s = 0; s < e.steps; ++s) {
    solver.Step(dt);
    const double p = std::abs(solver.InterpolatePressure_Pa(receiver));
    double& slot = solver.Time_s() < t_split ? e.incident_Pa : e.returned_Pa;
    slot = std::max(slot, p);
  }
  return e;
}

}  // namespace

SpongeResult RunSpongeAbsorption(const SpongeCase& c) {
  const auto start = core::Clock::now();
  const Echo with = RunPulseEcho(c, true);
  const Echo without = RunPulseEcho(c, false);
  SpongeResult r;
  r.incident_Pa = with.incident_Pa;
  // The analytic peak of |p| at r: scan the direct passage finely (the extremes of
  // (r − ct) e^{−α(r−ct)²} are at r − ct = ±1/√(2α)).
  const double sound = c.air.SoundSpeed_m_s();
  const double t_split = (c.receiver_distance_m + 6.0 * c.half_width_m) / sound;
  for (int i = 0; i <= 4000; ++i)
    r.incident_analytic_Pa =
        std::max(r.incident_analytic_Pa,
                 std::abs(TamPulsePressure_Pa(c.amplitude_Pa, c.half_width_m, sound,
                                              c.receiver_distance_m, t_split * i / 4000.0)));
  r.returned_Pa = with.returned_Pa;
  r.ratio = with.returned_Pa / with.incident_Pa;
  r.ratio_dB = 20.0 * std::log10(r.ratio);
  r.returned_no_sponge_Pa = without.returned_Pa;
  r.ratio_no_sponge = without.returned_Pa / without.incident_Pa;
  r.ratio_no_sponge_dB = 20.0 * std::log10(r.ratio_no_sponge);
  r.cells = with.cells;
  r.steps = with.steps;
  r.seconds = core::SecondsSince(start);
  return r;
}

namespace {

// Complex amplitude of e^{iωt} of the monopole field (DESIGN.md §6) for Q = Q0 sin ωt of a
// Gaussian of width w, at distance r_m: i ω ρ0 Q0 e^{−(kw)²/2} e^{−ikr}/(4πr).
std::complex<double> MonopoleAmplitude(double omega, double k, double rho0, double q0, double w,
                                       double r_m) {
  const std::complex<double> i(0.0, 1.0);
  return i * omega * rho0 * q0 * std::exp(-0.5 * k * k * w * w) * std::exp(-i * k * r_m) /
         (4.0 * std::numbers::pi * r_m);
}

// Half-cosine ramp from 0 at t = 0 to 1 at t = ramp.
double Ramp(double t, double ramp) {
  if (t >= ramp) return 1.0;
  if (t <= 0.0) return 0.0;
  return 0.5 * (1.0 - std::cos(std::numbers::pi * t / ramp));
}

}  // namespace

GroundMonopoleResult RunGroundMonopole(const GroundMonopoleCase& c) {
  const auto start = core::Clock::now();
  const double sound = c.air.SoundSpeed_m_s();
  const double rho0 = c.air.density_kg_m3;
  const double f_max = *std::max_element(c.frequencies_Hz.begin(), c.frequencies_Hz.end());
  const double ppw = c.size == VerificationSize::kQuick ? 8.0 : 14.0;
  const double h = sound / f_max / ppw;
  // Interior: the receivers plus 0.05 m, at least 0.25 m; the ground (or its sponge) below.
  double x_max = 0.25, y_max = 0.25, z_max = 0.25;
  for (const auto& p : c.receivers_m) {
    x_max = std::max(x_max, p.x() + 0.05);
    y_max = std::max(y_max, p.y() + 0.05);
    z_max = std::max(z_max, p.z() + 0.05);
  }
  const double L = c.sponge_thickness_m;
  const Axis ax = GradedAxis(0.0, x_max, h, 0.0, L, c.growth);
  const Axis ay = GradedAxis(0.0, y_max, h, 0.0, L, c.growth);
  const Axis az = GradedAxis(0.0, z_max, h, c.ground ? 0.0 : L, L, c.growth);
  SolverOptions o;
  o.air = c.air;
  o.viscous = c.viscous;
  o.courant = c.courant;
  o.filter_strength = c.filter_strength;
  o.faces[0].kind = BoundaryKind::kSlip;  // x = 0 through the source
  o.faces[2].kind = BoundaryKind::kSlip;  // y = 0 through the source
  for (int f : {1, 3, 5}) {
    o.faces[static_cast<std::size_t>(f)].kind = BoundaryKind::kOpen;
    o.faces[static_cast<std::size_t>(f)].sponge_thickness_m = L;
    o.faces[static_cast<std::size_t>(f)].sponge_rate_1_s = c.sponge_rate_1_s;
  }
  if (c.ground) {
    o.faces[4].kind = c.ground_kind;  // the pavement at rest
  } else {
    o.faces[4].kind = BoundaryKind::kOpen;
    o.faces[4].sponge_thickness_m = L;
    o.faces[4].sponge_rate_1_s = c.sponge_rate_1_s;
  }
  Solver solver(MakeGrid(ax, ay, az), o);

  // Tone amplitudes Q_m such that each gives pressure_scale at 0.2 m in free field.
  std::vector<double> omega, q0;
  for (double f : c.frequencies_Hz) {
    omega.push_back(2.0 * std::numbers::pi * f);
    q0.push_back(c.pressure_scale_Pa * 4.0 * std::numbers::pi * 0.2 / (omega.back() * rho0));
  }
  VolumeSource src;
  src.centre_m = Eigen::Vector3d(0.0, 0.0, c.source_height_m);
  src.width_m = c.source_width_m;
  src.flow_m3_s = [&, ramp = c.ramp_s](double t) {
    double q = 0.0;
    for (std::size_t m = 0; m < omega.size(); ++m) q += q0[m] * std::sin(omega[m] * t);
    return 0.25 * Ramp(t, ramp) * q;  // a quarter of the source lies in the quarter domain
  };
  solver.AddSource(src);

  // Transient: the ramp, the travel to the farthest receiver's image path and 1 ms for the
  // sponge's weak echoes to pass; then the fit window.
  double r_far = 0.0;
  for (const auto& p : c.receivers_m)
    r_far = std::max(r_far, (p + Eigen::Vector3d(0, 0, c.source_height_m)).norm());
  const double t_fit = c.ramp_s + r_far / sound + 1.0e-3;
  const double t_end = t_fit + c.window_s;
  const double dt_max = solver.StableStep();
  GroundMonopoleResult res;
  res.steps = static_cast<int>(std::ceil(t_end / dt_max));
  res.cells = solver.grid().CellCount();
  res.spacing_m = h;
  const double dt = t_end / res.steps;
  std::vector<double> times;
  std::vector<std::vector<double>> samples(c.receivers_m.size());
  for (int s = 0; s < res.steps; ++s) {
    solver.Step(dt);
    if (solver.Time_s() < t_fit) continue;
    times.push_back(solver.Time_s() - t_fit);
    for (std::size_t n = 0; n < c.receivers_m.size(); ++n)
      samples[n].push_back(solver.InterpolatePressure_Pa(c.receivers_m[n]));
  }

  // Least squares p ≈ a0 + a1 t + Σ (s_m sin ω_m t + c_m cos ω_m t), times from t_fit (the
  // phases are taken back to t = 0 below).
  const auto nt = static_cast<Eigen::Index>(times.size());
  const auto nf = static_cast<Eigen::Index>(omega.size());
  Eigen::MatrixXd A(nt, 2 + 2 * nf);
  for (Eigen::Index i = 0; i < nt; ++i) {
    const double t = times[static_cast<std::size_t>(i)];
    A(i, 0) = 1.0;
    A(i, 1) = t / c.window_s;
    for (Eigen::Index m = 0; m < nf; ++m) {
      A(i, 2 + 2 * m) = std::sin(omega[static_cast<std::size_t>(m)] * t);
      A(i, 3 + 2 * m) = std::cos(omega[static_cast<std::size_t>(m)] * t);
    }
  }
  const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(A);
  const std::complex<double> i1(0.0, 1.0);
  for (std::size_t n = 0; n < c.receivers_m.size(); ++n) {
    const Eigen::VectorXd b = Eigen::Map<const Eigen::VectorXd>(samples[n].data(), nt);
    const Eigen::VectorXd x = qr.solve(b);
    const Eigen::Vector3d& p = c.receivers_m[n];
    const double r_direct = (p - src.centre_m).norm();
    const double r_image = (p + src.centre_m).norm();
    for (std::size_t m = 0; m < omega.size(); ++m) {
      const double k = omega[m] / sound;
      // p = s sin ωτ + c cos ωτ = Im(P' e^{iωτ}) with P' = s + i c, τ = t − t_fit.
      const std::complex<double> computed =
          std::complex<double>(x(2 + 2 * static_cast<Eigen::Index>(m)),
                               x(3 + 2 * static_cast<Eigen::Index>(m))) *
          std::exp(-i1 * omega[m] * t_fit);
      const std::complex<double> direct =
          MonopoleAmplitude(omega[m], k, rho0, q0[m], c.source_width_m, r_direct);
      const std::complex<double> analytic =
          c.ground ? direct + MonopoleAmplitude(omega[m], k, rho0, q0[m], c.source_width_m, r_image)
                   : direct;
      MonopoleTone tone;
      tone.receiver = static_cast<int>(n);
      tone.frequency_Hz = c.frequencies_Hz[m];
      tone.computed_Pa = std::abs(computed);
      tone.analytic_Pa = std::abs(analytic);
      tone.free_field_Pa = std::abs(direct);
      tone.level_difference_dB = 20.0 * std::log10(tone.computed_Pa / tone.analytic_Pa);
      tone.phase_difference_rad = std::arg(computed / analytic);
      res.max_abs_level_difference_dB =
          std::max(res.max_abs_level_difference_dB, std::abs(tone.level_difference_dB));
      res.tones.push_back(tone);
    }
  }
  res.seconds = core::SecondsSince(start);
  return res;
}

}  // namespace tpn::fluid
