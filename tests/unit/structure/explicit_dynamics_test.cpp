// Explicit central-difference dynamics (engine/structure/explicit_dynamics): lumped mass, the
// stable step against the dense eigenvalue and against the real stability limit, free vibration
// (period and energy), the hub (prescribed and free, angular momentum and the drive torque),
// damping relative to the hub, thread-count independence, and faults.
#include "structure/explicit_dynamics.hpp"

#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "io/archive.hpp"
#include "structure/modal.hpp"

namespace tpn::structure {
namespace {

constexpr double kPi = std::numbers::pi;

// nx × ny quads on [0, a] × [0, b] (z = 0), jittered inside when `jitter`, one section.
ShellModel Plate(int nx, int ny, double a, double b, const ShellSection& section, bool jitter) {
  ShellModel m;
  for (int j = 0; j <= ny; ++j) {
    for (int i = 0; i <= nx; ++i) {
      double x = a * i / nx, y = b * j / ny;
      if (jitter && i > 0 && i < nx && j > 0 && j < ny) {
        x += 0.2 * a / nx * std::sin(1.7 * i + 2.3 * j);
        y += 0.2 * b / ny * std::cos(2.9 * i - 1.1 * j);
      }
      m.nodes_m.emplace_back(x, y, jitter ? 0.02 * x * y : 0.0);
    }
  }
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i < nx; ++i) {
      const int n0 = j * (nx + 1) + i;
      m.quads.push_back({n0, n0 + 1, n0 + nx + 2, n0 + nx + 1});
      m.section_of_element.push_back(0);
    }
  }
  m.sections.push_back(section);
  return m;
}

// Aluminium strip 0.2 × 0.05 m, 20 mm thick, 6 × 1 elements: a cantilever clamped at x = 0.
struct Strip {
  ShellModel model = Plate(6, 1, 0.2, 0.05, IsotropicSection(70e9, 0.3, 0.02, 2700), false);
  std::vector<int> clamped{0, 7};  // nodes at x = 0
  int tip = 6;                     // node at (0.2, 0)
};

// An annulus r ∈ [0.15, 0.25] in the x–z plane (axle y), 16 × 2 quads, steel 3 mm, its inner
// nodes tied to a hub node at the origin (last node, used by no element).
struct Ring {
  ShellModel model;
  RigidTie tie;
  Ring() {
    const int nc = 16, nr = 3;
    for (int j = 0; j < nc; ++j) {
      const double phi = 2 * kPi * j / nc;
      for (int i = 0; i < nr; ++i) {
        const double r = 0.15 + 0.05 * i;
        model.nodes_m.emplace_back(r * std::sin(phi), 0.0, -r * std::cos(phi));
      }
    }
    for (int j = 0; j < nc; ++j) {
      const int jn = (j + 1) % nc;
      for (int i = 0; i + 1 < nr; ++i) {
        model.quads.push_back({j * nr + i, j * nr + i + 1, jn * nr + i + 1, jn * nr + i});
        model.section_of_element.push_back(0);
      }
      tie.tied_nodes.push_back(j * nr);
    }
    model.sections.push_back(IsotropicSection(2e11, 0.3, 0.003, 7800));
    tie.reference_node = static_cast<int>(model.nodes_m.size());
    model.nodes_m.emplace_back(0.0, 0.0, 0.0);
  }
};

Eigen::MatrixXd Restrict(const Eigen::MatrixXd& a, const std::vector<int>& dofs) {
  Eigen::MatrixXd r(dofs.size(), dofs.size());
  for (std::size_t i = 0; i < dofs.size(); ++i) {
    for (std::size_t j = 0; j < dofs.size(); ++j) r(i, j) = a(dofs[i], dofs[j]);
  }
  return r;
}

std::vector<int> FreeDofList(int nodes, const std::vector<int>& held) {
  std::vector<int> dofs;
  for (int n = 0; n < nodes; ++n) {
    if (std::find(held.begin(), held.end(), n) != held.end()) continue;
    for (int c = 0; c < kDofsPerNode; ++c) dofs.push_back(GlobalDof(n, c));
  }
  return dofs;
}

// Small random velocities (m/s, rad/s) on every node, fixed seed.
InitialConditions RandomVelocities(const ShellModel& m, double scale) {
  InitialConditions ic;
  ic.state = ShellState::AtRest(static_cast<int>(m.nodes_m.size()));
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (std::size_t i = 0; i < m.nodes_m.size(); ++i) {
    ic.velocity_m_s.emplace_back(scale * u(rng), scale * u(rng), scale * u(rng));
    ic.angular_velocity_rad_s.emplace_back(scale * u(rng), scale * u(rng), scale * u(rng));
  }
  return ic;
}

TEST(ExplicitDynamics, LumpedMassSumsToTheElementMasses) {
  const ShellSection section = IsotropicSection(2e9, 0.3, 0.004, 1100);
  const ShellModel m = Plate(5, 4, 0.5, 0.4, section, true);
  const LumpedMass mass = LumpMass(m, ExplicitOptions{});
  // Reference: Σ_e ρ t A_e with A_e from the consistent element mass, Σ_ij M_e(6i, 6j) = ρ t A_e.
  double reference = 0.0;
  for (int e = 0; e < static_cast<int>(m.quads.size()); ++e) {
    const ElementMatrix me = ShellMass(m.ElementCoordinates(e), section, false);
    for (int i = 0; i < 4; ++i) {
      for (int j = 0; j < 4; ++j) reference += me(6 * i, 6 * j);
    }
  }
  double sum = 0.0;
  for (double mi : mass.translational_kg) {
    EXPECT_GT(mi, 0.0);  // HRZ is positive on any element
    sum += mi;
  }
  EXPECT_NEAR(sum, reference, 1e-12 * reference);
  EXPECT_NEAR(mass.total_kg, reference, 1e-12 * reference);
  // Rotary inertia: max(physical, f m h²/12); on this thin plate the scaled one wins everywhere.
  EXPECT_EQ(mass.scaled_nodes, static_cast<int>(m.nodes_m.size()));
  for (std::size_t i = 0; i < m.nodes_m.size(); ++i) {
    const double h = mass.shortest_edge_m[i];
    const double f = ExplicitOptions{}.rotary_inertia_factor;
    EXPECT_NEAR(mass.rotary_kg_m2[i], f * mass.translational_kg[i] * h * h / 12.0,
                1e-14 * mass.rotary_kg_m2[i]);
    EXPECT_GE(mass.rotary_kg_m2[i], mass.physical_rotary_kg_m2[i]);
  }
  // A rectangle: every corner of an element gets a quarter (HRZ = row sum on parallelograms).
  const ShellModel one = Plate(1, 1, 0.3, 0.2, section, false);
  const LumpedMass q = LumpMass(one, ExplicitOptions{});
  for (double mi : q.translational_kg) EXPECT_NEAR(mi, 1100 * 0.004 * 0.06 / 4, 1e-15);
  ExplicitOptions physical;
  physical.rotary_inertia_factor = 0.0;
  const LumpedMass p = LumpMass(one, physical);
  for (double ii : p.rotary_kg_m2)
    EXPECT_NEAR(ii, 1100 * std::pow(0.004, 3) / 12 * 0.06 / 4, 1e-18);
}

TEST(ExplicitDynamics, StableStepMatchesTheDenseLargestEigenvalue) {
  const ShellModel m = Plate(3, 2, 0.3, 0.2, IsotropicSection(2e9, 0.3, 0.004, 1100), true);
  const std::vector<int> held{0, 4, 8};                                   // the x = 0 edge
  for (double factor : {ExplicitOptions{}.rotary_inertia_factor, 0.0}) {  // scaled, physical
    ExplicitOptions options;
    options.rotary_inertia_factor = factor;
    const LumpedMass mass = LumpMass(m, options);
    const Eigen::SparseMatrix<double> k = AssembleStiffness(m, AssemblyOptions{});
    const StableStep step = EstimateStableStep(k, mass, held, options);
    // Reference: the largest eigenvalue of the dense pencil (K_ff, M_ff) by Eigen.
    const std::vector<int> dofs = FreeDofList(static_cast<int>(m.nodes_m.size()), held);
    const Eigen::MatrixXd kd = Restrict(Eigen::MatrixXd(k), dofs);
    const Eigen::MatrixXd md = Restrict(Eigen::MatrixXd(LumpedMassMatrix(mass)), dofs);
    Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> dense(kd, md);
    const double omega_ref = std::sqrt(dense.eigenvalues().maxCoeff());
    // Lanczos tolerance 1e-8 on ω² → ≤ ~1e-8 on ω.
    std::printf("factor %.1f: ω_max %.9g rad/s (dense %.9g); %s\n", factor, step.omega_max_rad_s,
                omega_ref, step.limited_by.c_str());
    EXPECT_NEAR(step.omega_max_rad_s, omega_ref, 1e-7 * omega_ref) << step.BriefReport();
    EXPECT_NEAR(step.critical_s, 2.0 / omega_ref, 1e-7 * 2.0 / omega_ref);
    EXPECT_NEAR(step.chosen_s, 0.9 * step.critical_s, 1e-15);
    // Physical ρt³/12 on a 4 mm plate with 0.1 m elements: the rotations limit the step;
    // scaled, the translations do (the point of the scaling).
    if (factor == 0.0) {
      EXPECT_GT(step.rotation_share, 0.5) << step.limited_by;
    } else {
      EXPECT_LT(step.rotation_share, 0.5) << step.limited_by;
    }
  }
}

TEST(ExplicitDynamics, StepAboveTheBoundIsRejectedNamingTheOption) {
  const ShellModel m = Plate(2, 2, 0.3, 0.2, IsotropicSection(2e9, 0.3, 0.004, 1100), false);
  const LumpedMass mass = LumpMass(m, ExplicitOptions{});
  const Eigen::SparseMatrix<double> k = AssembleStiffness(m, AssemblyOptions{});
  const StableStep automatic = EstimateStableStep(k, mass, {0, 3, 6}, ExplicitOptions{});
  ExplicitOptions options;
  options.time_step_s = 1.01 * automatic.critical_s;
  try {
    (void)EstimateStableStep(k, mass, {0, 3, 6}, options);
    FAIL() << "a step above the critical one was accepted";
  } catch (const core::InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("time_step_s"), std::string::npos) << what;
    EXPECT_NE(what.find("critical step"), std::string::npos) << what;
  }
  options.time_step_s = 0.5 * automatic.critical_s;
  EXPECT_DOUBLE_EQ(EstimateStableStep(k, mass, {0, 3, 6}, options).chosen_s,
                   0.5 * automatic.critical_s);
  std::string why;
  options.safety_factor = 1.5;
  EXPECT_FALSE(options.IsValid(&why));
  EXPECT_NE(why.find("safety_factor"), std::string::npos) << why;
}

// Runs `steps` at `ratio` × Δt_crit from small random velocities; returns the largest
// (E_kin + E_strain)/E_0 seen, or +∞ if the run ended with a NumericalError.
double EnergyGrowth(double ratio, int steps) {
  const ShellModel m = Plate(3, 2, 0.3, 0.2, IsotropicSection(2e9, 0.3, 0.004, 1100), true);
  const LumpedMass mass = LumpMass(m, ExplicitOptions{});
  ExplicitProblem problem;
  problem.fixed_nodes = {0, 4, 8};
  const StableStep step = EstimateStableStep(AssembleStiffness(m, AssemblyOptions{}), mass,
                                             HeldNodes(problem), ExplicitOptions{});
  const CorotationalModel cr = MakeCorotationalModel(m, AssemblyOptions{});
  ExplicitIntegrator run(cr, mass, problem, ExplicitOptions{}, ratio * step.critical_s,
                         RandomVelocities(m, 1e-3));
  const double e0 = run.Energies().kinetic_J + run.Energies().strain_J;
  double growth = 1.0;
  try {
    for (int k = 0; k < steps; ++k) {
      run.Step();
      growth = std::max(growth, (run.Energies().kinetic_J + run.Energies().strain_J) / e0);
    }
  } catch (const core::NumericalError&) {
    return std::numeric_limits<double>::infinity();
  }
  return growth;
}

TEST(ExplicitDynamics, CentralDifferenceIsStableBelowTheEstimateAndDivergesJustAbove) {
  // Linear theory (Belytschko, Liu & Moran ch. 6): at ω_max Δt = 2.1 the top mode grows by 1.88
  // per step, so 300 steps amplify round-off beyond any bound. At ωΔt = 1.8 the scheme conserves
  // ½v² + ½ω²x²/(1 − (ωΔt/2)²) exactly, so the measured ½v² + ½ω²x² of a mode stays within a
  // factor 1/(1 − 0.9²) = 5.26 of its start, however long the run.
  const double below = EnergyGrowth(0.9, 3000);
  const double above = EnergyGrowth(1.05, 300);
  std::printf("largest energy ratio: %.4g at 0.9 Δt_crit (3000 steps), %.4g at 1.05 (300)\n", below,
              above);
  EXPECT_LT(below, 1.0 / (1.0 - 0.81));
  EXPECT_GT(above, 1e6);
}

// The cantilever strip started in its lowest mode (lumped mass, from modal.hpp's dense solver).
struct StripRun {
  double period_s = 0.0, reference_period_s = 0.0, max_energy_drift = 0.0, periods = 0.0;
  double final_energy_ratio = 0.0, elapsed_s = 0.0, max_balance_error = 0.0;
};
StripRun RunStrip(double alpha_per_s, int periods_wanted, double beta_s = 0.0) {
  const Strip s;
  ExplicitOptions options;
  options.mass_damping_per_s = alpha_per_s;
  options.stiffness_damping_s = beta_s;
  const LumpedMass mass = LumpMass(s.model, options);
  const Eigen::SparseMatrix<double> k = AssembleStiffness(s.model, AssemblyOptions{});
  const std::vector<int> dofs = FreeDofList(static_cast<int>(s.model.nodes_m.size()), s.clamped);
  const Eigen::MatrixXd kd = Restrict(Eigen::MatrixXd(k), dofs);
  const Eigen::MatrixXd md = Restrict(Eigen::MatrixXd(LumpedMassMatrix(mass)), dofs);
  const ModalResult modes = LowestModesDense(kd, md, 1);
  StripRun out;
  out.reference_period_s = 1.0 / modes.frequencies_Hz[0];
  // Initial shape: the mode, scaled to a tip deflection of 1e-5 of the length (linear range).
  Eigen::VectorXd phi = Eigen::VectorXd::Zero(s.model.DofCount());
  for (std::size_t i = 0; i < dofs.size(); ++i) phi(dofs[i]) = modes.shapes(i, 0);
  phi *= 2e-6 / phi(GlobalDof(s.tip, 2));
  InitialConditions ic;
  ic.state = ShellState::AtRest(static_cast<int>(s.model.nodes_m.size()));
  ic.state.Apply(phi);
  ExplicitProblem problem;
  problem.fixed_nodes = s.clamped;
  const StableStep step = EstimateStableStep(k, mass, s.clamped, options);
  const CorotationalModel cr = MakeCorotationalModel(s.model, AssemblyOptions{});
  ExplicitIntegrator run(cr, mass, problem, options, step.chosen_s, ic);
  const double e0 = run.Energies().kinetic_J + run.Energies().strain_J;
  const int steps = static_cast<int>(periods_wanted * out.reference_period_s / step.chosen_s) + 1;
  std::vector<double> crossings;  // downward zero crossings of the tip deflection
  double previous = run.State().displacement_m[static_cast<std::size_t>(s.tip)].z();
  run.Run(steps, [&](const ExplicitIntegrator& r) {
    const double z = r.State().displacement_m[static_cast<std::size_t>(s.tip)].z();
    if (previous > 0.0 && z <= 0.0) {
      crossings.push_back(r.Time() - r.TimeStep() * z / (z - previous));
    }
    previous = z;
    const double e = r.Energies().kinetic_J + r.Energies().strain_J;
    if (alpha_per_s == 0.0)
      out.max_energy_drift = std::max(out.max_energy_drift, std::abs(e / e0 - 1));
  });
  out.periods = static_cast<double>(crossings.size()) - 1.0;
  out.period_s = (crossings.back() - crossings.front()) / out.periods;
  out.final_energy_ratio = (run.Energies().kinetic_J + run.Energies().strain_J) / e0;
  out.elapsed_s = run.Time();
  out.max_balance_error = run.Summary().max_balance_error;
  return out;
}

TEST(ExplicitDynamics, FreeVibrationKeepsItsEnergyAndTheModalPeriod) {
  const StripRun r = RunStrip(0.0, 22);
  std::printf("%.0f periods: %.7g s vs modal %.7g s (%.2e); energy drift %.2e, balance %.2e\n",
              r.periods, r.period_s, r.reference_period_s, r.period_s / r.reference_period_s - 1,
              r.max_energy_drift, r.max_balance_error);
  ASSERT_GE(r.periods, 20.0);
  // Undamped central difference is symplectic: energy oscillates by O((ω1Δt)²), no drift.
  EXPECT_LT(r.max_energy_drift, 0.01);
  // Period vs the lowest mode of the same lumped-mass model: the scheme lengthens it by
  // (ω1Δt)²/24 ≈ 1e-5 here and the amplitude (1e-5 L) adds no measurable stiffening, so 0.5 %
  // bounds the error with a margin while a wrong mass or stiffness by 1 % would fail it.
  EXPECT_NEAR(r.period_s, r.reference_period_s, 0.005 * r.reference_period_s)
      << "periods " << r.periods;
  EXPECT_LT(r.max_balance_error, 1e-3);
}

TEST(ExplicitDynamics, MassDampingDampsAVibrationAtHalfAlpha) {
  // With C = αM the mode's amplitude decays as exp(−αt/2), its energy as exp(−αt); α = 2ζω1 with
  // ζ = 0.01. Energy at the end vs exp(−α t), within 2 % (the energy of a damped mode oscillates
  // by ~ζ over a cycle).
  const StripRun undamped = RunStrip(0.0, 1);
  const double alpha = 2 * 0.01 * 2 * kPi / undamped.reference_period_s;
  const StripRun r = RunStrip(alpha, 20);
  const double expected = std::exp(-alpha * r.elapsed_s);
  std::printf("α = %.4g /s over %.4g s: energy ratio %.5f, exp(−αt) = %.5f; balance %.2e\n", alpha,
              r.elapsed_s, r.final_energy_ratio, expected, r.max_balance_error);
  EXPECT_NEAR(r.final_energy_ratio, expected, 0.02 * expected);
  EXPECT_LT(r.max_balance_error, 1e-2);  // dissipation accounted for
}

TEST(ExplicitDynamics, StiffnessDampingDampsAVibrationAtBetaOmegaSquared) {
  // C = βK: ζ = βω/2, energy decays as exp(−βω1² t); β = 2ζ/ω1 with ζ = 0.01, same 2 % band.
  const StripRun undamped = RunStrip(0.0, 1);
  const double omega1 = 2 * kPi / undamped.reference_period_s;
  const double beta = 2 * 0.01 / omega1;
  const StripRun r = RunStrip(0.0, 10, beta);  // 10 periods: β shortens the step 3×
  const double expected = std::exp(-beta * omega1 * omega1 * r.elapsed_s);
  std::printf("β = %.4g s over %.4g s: energy ratio %.5f, exp(−βω²t) = %.5f; balance %.2e\n", beta,
              r.elapsed_s, r.final_energy_ratio, expected, r.max_balance_error);
  EXPECT_NEAR(r.final_energy_ratio, expected, 0.02 * expected);
  EXPECT_LT(r.max_balance_error, 1e-2);
}

// The ring spinning about its axle with its hub free (ω0 = 60 rad/s) or prescribed.
struct RingSpin {
  double omega_ratio = 0.0, momentum_error = 0.0, max_balance_error = 0.0, strain_J = 0.0;
  double kinetic_J = 0.0, time_s = 0.0;
};
RingSpin SpinRing(double alpha_per_s, int steps) {
  const Ring ring;
  ExplicitOptions options;
  options.mass_damping_per_s = alpha_per_s;
  const LumpedMass mass = LumpMass(ring.model, options);
  ExplicitProblem problem;
  problem.hub.mode = HubMode::kFree;
  problem.hub.tie = ring.tie;
  problem.hub.rotary_inertia_kg_m2 = 0.01;
  const StableStep step = EstimateStableStep(AssembleStiffness(ring.model, AssemblyOptions{}), mass,
                                             HeldNodes(problem), options);
  const CorotationalModel cr = MakeCorotationalModel(ring.model, AssemblyOptions{});
  InitialConditions ic;
  ic.state = ShellState::AtRest(static_cast<int>(ring.model.nodes_m.size()));
  ic.spin_rad_s = 60.0;
  ExplicitIntegrator run(cr, mass, problem, options, step.chosen_s, ic);
  const double l0 = run.AngularMomentumY();
  RingSpin out;
  run.Run(steps, [&](const ExplicitIntegrator& r) {
    out.momentum_error = std::max(out.momentum_error, std::abs(r.AngularMomentumY() / l0 - 1));
  });
  out.omega_ratio = run.Hub().angular_velocity_rad_s / 60.0;
  out.max_balance_error = run.Summary().max_balance_error;
  out.strain_J = run.Energies().strain_J;
  out.kinetic_J = run.Energies().kinetic_J;
  out.time_s = run.Time();
  return out;
}

TEST(ExplicitDynamics, FreeHubSpinConservesAngularMomentum) {
  const RingSpin r = SpinRing(0.0, 2000);
  std::printf("free spin: |ΔL/L| ≤ %.2e, ω/ω0 − 1 = %.2e, strain/kinetic %.2e, balance %.2e\n",
              r.momentum_error, r.omega_ratio - 1, r.strain_J / r.kinetic_J, r.max_balance_error);
  // Internal forces are moment-free (rigid-rotation invariance), the hub reduction exact: L is
  // conserved to the O(Δt²) oscillation of the velocity-Verlet estimate of it.
  EXPECT_LT(r.momentum_error, 1e-6);
  EXPECT_NEAR(r.omega_ratio, 1.0, 1e-4);
  EXPECT_LT(r.strain_J, 1e-4 * r.kinetic_J);  // centrifugal strain only (steel, ρω²r² ≪ E)
  EXPECT_LT(r.max_balance_error, 1e-4);
}

TEST(ExplicitDynamics, MassDampingRelativeToTheHubDoesNotBrakeARigidSpin) {
  // α = 300/s over 2000 steps: damping of the absolute velocity would take exp(−α t) of the
  // spin's energy away (t ≈ 2000 Δt); relative to the hub the spin keeps its ω and momentum.
  const RingSpin r = SpinRing(300.0, 2000);
  std::printf("damped spin over %.4f s (αt = %.2f): |ΔL/L| ≤ %.2e, ω/ω0 − 1 = %.2e, balance %.2e\n",
              r.time_s, 300.0 * r.time_s, r.momentum_error, r.omega_ratio - 1, r.max_balance_error);
  ASSERT_GT(300.0 * r.time_s, 1.0);  // absolute damping would have taken > 63 % of the energy
  EXPECT_NEAR(r.omega_ratio, 1.0, 1e-4);
  EXPECT_LT(r.momentum_error, 1e-5);
  EXPECT_LT(r.max_balance_error, 1e-4);
}

TEST(ExplicitDynamics, PrescribedHubDrivesTheRingAndItsTorqueMatchesTheMomentum) {
  const Ring ring;
  const LumpedMass mass = LumpMass(ring.model, ExplicitOptions{});
  ExplicitProblem problem;
  problem.hub.mode = HubMode::kPrescribed;
  problem.hub.tie = ring.tie;
  const double ramp_s = 0.004;
  // A smooth ramp 0 → 60 rad/s (continuous ω̇, so the trapezoidal hub work has no kink error).
  problem.hub.angular_velocity_rad_s = [&](double t) {
    return t >= ramp_s ? 60.0 : 30.0 * (1.0 - std::cos(kPi * t / ramp_s));
  };
  const StableStep step = EstimateStableStep(AssembleStiffness(ring.model, AssemblyOptions{}), mass,
                                             HeldNodes(problem), ExplicitOptions{});
  const CorotationalModel cr = MakeCorotationalModel(ring.model, AssemblyOptions{});
  InitialConditions ic;
  ic.state = ShellState::AtRest(static_cast<int>(ring.model.nodes_m.size()));
  ExplicitIntegrator run(cr, mass, problem, ExplicitOptions{}, step.chosen_s, ic);
  const double l0 = run.AngularMomentumY();
  double impulse = 0.0, torque_prev = run.Hub().torque_N_m;
  const int steps = static_cast<int>(2 * ramp_s / step.chosen_s);
  run.Run(steps, [&](const ExplicitIntegrator& r) {
    impulse += 0.5 * (torque_prev + r.Hub().torque_N_m) * r.TimeStep();
    torque_prev = r.Hub().torque_N_m;
  });
  // dL/dt = T (no other external moment): the drive torque reported is the one the ring needs.
  const double dl = run.AngularMomentumY() - l0;
  std::printf("drive impulse %.8g N·m·s vs ΔL %.8g; balance %.2e\n", impulse, dl,
              run.Summary().max_balance_error);
  EXPECT_NEAR(impulse, dl, 1e-3 * std::abs(dl));
  // The ring follows: its momentum is that of a rigid spin at the hub's ω within the elastic lag.
  double rigid_inertia = run.Hub().rotary_inertia_kg_m2;
  for (std::size_t i = 0; i < ring.model.nodes_m.size(); ++i) {
    const bool tied = std::find(ring.tie.tied_nodes.begin(), ring.tie.tied_nodes.end(),
                                static_cast<int>(i)) != ring.tie.tied_nodes.end();
    if (tied || static_cast<int>(i) == ring.tie.reference_node) continue;
    const Eigen::Vector3d& x = ring.model.nodes_m[i];
    rigid_inertia +=
        mass.translational_kg[i] * (x.x() * x.x() + x.z() * x.z()) + mass.rotary_kg_m2[i];
  }
  EXPECT_NEAR(run.AngularMomentumY(), rigid_inertia * 60.0, 0.01 * rigid_inertia * 60.0);
  EXPECT_NEAR(run.Hub().angle_rad, 60.0 * (run.Time() - 0.5 * ramp_s), 1e-3);
  EXPECT_LT(run.Summary().max_balance_error, 1e-3);
}

TEST(ExplicitDynamics, OneAndTwoThreadsGiveTheSameResult) {
  const Ring ring;
  ExplicitOptions options;
  options.mass_damping_per_s = 50.0;
  options.stiffness_damping_s = 1e-7;
  const LumpedMass mass = LumpMass(ring.model, options);
  ExplicitProblem problem;
  problem.hub.mode = HubMode::kFree;
  problem.hub.tie = ring.tie;
  problem.pressures = {{0, 1e4}, {5, -2e4}};
  const CorotationalModel cr = MakeCorotationalModel(ring.model, AssemblyOptions{});
  const StableStep step = EstimateStableStep(AssembleStiffness(ring.model, AssemblyOptions{}), mass,
                                             HeldNodes(problem), options);
  auto run_with = [&](int threads) {
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism,
                              static_cast<std::size_t>(threads));
    InitialConditions ic = RandomVelocities(ring.model, 1e-2);
    ic.spin_rad_s = 30.0;
    ExplicitIntegrator run(cr, mass, problem, options, step.chosen_s, ic);
    run.Run(300);
    return run.State().AsVector();
  };
  const Eigen::VectorXd one = run_with(1), two = run_with(2);
  std::printf("1 vs 2 threads: |Δ|/|q| = %.3g\n", (one - two).norm() / one.norm());
  EXPECT_LE((one - two).norm(), 1e-12 * one.norm());
}

TEST(ExplicitDynamics, SavedAndLoadedIntegratorStepsOnBitForBit) {
  // A checkpoint after 120 steps loaded into a freshly built integrator: both then take the same
  // 150 steps to the same bits (state, velocities, energies, hub), with both dampings, follower
  // pressure and a free hub, so that every term of the step reads restored data.
  const Ring ring;
  ExplicitOptions options;
  options.mass_damping_per_s = 50.0;
  options.stiffness_damping_s = 1e-7;
  const LumpedMass mass = LumpMass(ring.model, options);
  ExplicitProblem problem;
  problem.hub.mode = HubMode::kFree;
  problem.hub.tie = ring.tie;
  problem.pressures = {{0, 1e4}, {5, -2e4}};
  const CorotationalModel cr = MakeCorotationalModel(ring.model, AssemblyOptions{});
  const StableStep step = EstimateStableStep(AssembleStiffness(ring.model, AssemblyOptions{}), mass,
                                             HeldNodes(problem), options);
  InitialConditions ic = RandomVelocities(ring.model, 1e-2);
  ic.spin_rad_s = 30.0;
  ExplicitIntegrator original(cr, mass, problem, options, step.chosen_s, ic);
  original.Run(120);
  io::ArchiveWriter out("test integrator");
  original.Save(out);
  ExplicitIntegrator resumed(cr, mass, problem, options, step.chosen_s, ic);
  io::ArchiveReader in(out.Bytes(), "integrator.tpnck", "test integrator");
  resumed.Load(in);
  EXPECT_TRUE(in.AtEnd());
  ASSERT_EQ(resumed.StepCount(), 120);
  original.Run(150);
  resumed.Run(150);
  EXPECT_EQ(resumed.Time(), original.Time());
  const Eigen::VectorXd a = original.State().AsVector(), b = resumed.State().AsVector();
  EXPECT_EQ((a - b).cwiseAbs().maxCoeff(), 0.0);
  for (std::size_t i = 0; i < ring.model.nodes_m.size(); ++i) {
    EXPECT_EQ(original.Velocities()[i], resumed.Velocities()[i]) << i;
    EXPECT_EQ(original.Accelerations()[i], resumed.Accelerations()[i]) << i;
  }
  EXPECT_EQ(original.Energies().damping_J, resumed.Energies().damping_J);
  EXPECT_EQ(original.Energies().balance_error, resumed.Energies().balance_error);
  EXPECT_EQ(original.Hub().angle_rad, resumed.Hub().angle_rad);
  EXPECT_EQ(original.Hub().angular_velocity_rad_s, resumed.Hub().angular_velocity_rad_s);
  EXPECT_GT(original.Energies().damping_J, 0.0);  // the damping terms did act

  // Another model (the strip's 14 nodes) refuses the ring's checkpoint, naming the key.
  const Strip strip;
  const LumpedMass strip_mass = LumpMass(strip.model, ExplicitOptions{});
  ExplicitProblem held;
  held.fixed_nodes = strip.clamped;
  const CorotationalModel strip_cr = MakeCorotationalModel(strip.model, AssemblyOptions{});
  InitialConditions rest;
  rest.state = ShellState::AtRest(static_cast<int>(strip.model.nodes_m.size()));
  ExplicitIntegrator other(strip_cr, strip_mass, held, ExplicitOptions{}, 1e-7, rest);
  io::ArchiveReader again(out.Bytes(), "integrator.tpnck", "test integrator");
  try {
    other.Load(again);
    ADD_FAILURE() << "a checkpoint of another model was loaded";
  } catch (const core::InputError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("integrator.nodes"), std::string::npos) << message;
    EXPECT_NE(message.find("integrator.tpnck"), std::string::npos) << message;
  }
}

TEST(ExplicitDynamics, AFaultNamesTheStepAndKeepsTheLastGoodState) {
  const ShellModel m = Plate(3, 2, 0.3, 0.2, IsotropicSection(2e9, 0.3, 0.004, 1100), false);
  const LumpedMass mass = LumpMass(m, ExplicitOptions{});
  ExplicitProblem problem;
  problem.fixed_nodes = {0, 4, 8};
  const CorotationalModel cr = MakeCorotationalModel(m, AssemblyOptions{});
  const StableStep step = EstimateStableStep(AssembleStiffness(m, AssemblyOptions{}), mass,
                                             HeldNodes(problem), ExplicitOptions{});
  // A node thrown 0.35 m in one step, through its element (0.1 m): the element inverts.
  InitialConditions ic;
  ic.state = ShellState::AtRest(static_cast<int>(m.nodes_m.size()));
  ic.velocity_m_s.assign(m.nodes_m.size(), Eigen::Vector3d::Zero());
  ic.velocity_m_s[5] = Eigen::Vector3d(0.0, -0.35 / step.chosen_s, 0.0);  // through its element
  ExplicitIntegrator run(cr, mass, problem, ExplicitOptions{}, step.chosen_s, ic);
  const Eigen::VectorXd before = run.State().AsVector();
  try {
    run.Run(5);
    FAIL() << "an inverted element was not reported";
  } catch (const core::NumericalError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("step 1 "), std::string::npos) << what;
  }
  EXPECT_EQ(run.StepCount(), 0);
  EXPECT_EQ((run.State().AsVector() - before).norm(), 0.0);
  // A contact callback that returns NaN is reported the same way, at its step.
  int calls = 0;
  problem.contact = [&calls](double, const ShellState&, const std::vector<Eigen::Vector3d>&,
                             Eigen::VectorXd* f) {
    if (++calls > 4) (*f)(13) = std::numeric_limits<double>::quiet_NaN();
  };
  ExplicitIntegrator nan_run(cr, mass, problem, ExplicitOptions{}, step.chosen_s,
                             RandomVelocities(m, 1e-3));
  EXPECT_THROW(nan_run.Run(1000), core::NumericalError);
  EXPECT_EQ(nan_run.StepCount(), 3);  // calls 1–4: the initial state and steps 1–3
  EXPECT_TRUE(nan_run.State().AsVector().allFinite());
}

TEST(ExplicitDynamics, InvalidSetupsAreInputErrors) {
  const Ring ring;
  const LumpedMass mass = LumpMass(ring.model, ExplicitOptions{});
  const CorotationalModel cr = MakeCorotationalModel(ring.model, AssemblyOptions{});
  InitialConditions ic;
  ic.state = ShellState::AtRest(static_cast<int>(ring.model.nodes_m.size()));
  ExplicitProblem problem;
  problem.hub.mode = HubMode::kPrescribed;  // without ω(t)
  problem.hub.tie = ring.tie;
  EXPECT_THROW((void)ExplicitIntegrator(cr, mass, problem, ExplicitOptions{}, 1e-6, ic),
               core::InputError);
  problem.hub.mode = HubMode::kNone;  // the hub node has no mass and is not held
  EXPECT_THROW((void)ExplicitIntegrator(cr, mass, problem, ExplicitOptions{}, 1e-6, ic),
               core::InputError);
  problem.hub.mode = HubMode::kFree;
  EXPECT_THROW((void)ExplicitIntegrator(cr, mass, problem, ExplicitOptions{}, 0.0, ic),
               core::InputError);
}

}  // namespace
}  // namespace tpn::structure
