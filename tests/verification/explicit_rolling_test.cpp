// Explicit dynamics of the whole quick-preset tire (engine/structure/explicit_dynamics) against
// the laws a rigidly spinning body obeys: with the hub free and no torque the angular momentum
// about the axle is conserved and the strain stays centrifugal; with the hub prescribed the tire
// follows it and the drive torque's impulse equals the change of angular momentum; mass damping
// relative to the hub leaves the spin alone. Each test prints its figures.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <numbers>
#include <vector>

#include "core/case.hpp"
#include "structure/explicit_dynamics.hpp"
#include "structure/nonlinear_static.hpp"
#include "structure/tire_structure.hpp"

namespace tpn::structure {
namespace {

constexpr double kPi = std::numbers::pi;

const TireStructure& Quick() {
  static const TireStructure s = BuildTireStructure(
      core::LoadCase(std::filesystem::path(TPN_SOURCE_DIR) / "data/cases/quick_70kmh.toml"));
  return s;
}

struct TireRun {
  const TireStructure& s = Quick();
  CorotationalModel cr = MakeCorotationalModel(s.model, s.options.assembly);
  ExplicitOptions options;
  LumpedMass mass;
  ExplicitProblem problem;
  StableStep step;

  TireRun(HubMode mode, double alpha_per_s) {
    options.mass_damping_per_s = alpha_per_s;
    mass = LumpMass(s.model, options);
    problem.hub.mode = mode;
    problem.hub.tie = s.rim_tie;
    step = EstimateStableStep(AssembleStiffness(s.model, s.options.assembly), mass,
                              HeldNodes(problem), options);
    std::printf("quick tire: %zu shells; %s\n", s.model.quads.size(), step.BriefReport().c_str());
  }
};

// Uninflated quick tire started in a rigid spin at 60 rad/s, hub free, no torque, one revolution.
struct FreeSpin {
  double momentum_error = 0.0, max_strain_ratio = 0.0, omega_ratio = 0.0, angle_rad = 0.0;
  double balance = 0.0;
};
FreeSpin SpinFreely(double alpha_per_s) {
  TireRun setup(HubMode::kFree, alpha_per_s);
  InitialConditions ic;
  ic.state = ShellState::AtRest(static_cast<int>(setup.s.model.nodes_m.size()));
  ic.spin_rad_s = 60.0;
  ExplicitIntegrator run(setup.cr, setup.mass, setup.problem, setup.options, setup.step.chosen_s,
                         ic);
  const double l0 = run.AngularMomentumY();
  const int steps = static_cast<int>(std::ceil(2 * kPi / 60.0 / setup.step.chosen_s));
  FreeSpin out;
  run.Run(steps, [&](const ExplicitIntegrator& r) {
    out.momentum_error = std::max(out.momentum_error, std::abs(r.AngularMomentumY() / l0 - 1));
    out.max_strain_ratio =
        std::max(out.max_strain_ratio, r.Energies().strain_J / r.Energies().kinetic_J);
  });
  out.omega_ratio = run.Hub().angular_velocity_rad_s / 60.0;
  out.angle_rad = run.Hub().angle_rad;
  out.balance = run.Summary().max_balance_error;
  std::printf(
      "  α = %g /s, %d steps (%.4f s): |ΔL/L| ≤ %.2e, max strain/kinetic %.2e, ω/ω0 = "
      "%.6f, hub angle %.5f rad (2π = %.5f), balance %.2e\n  %s\n",
      alpha_per_s, steps, run.Time(), out.momentum_error, out.max_strain_ratio, out.omega_ratio,
      out.angle_rad, 2 * kPi, out.balance, run.Summary().BriefReport().c_str());
  return out;
}

TEST(ExplicitRolling, FreelySpinningTireConservesAngularMomentumOverARevolution) {
  const FreeSpin r = SpinFreely(0.0);
  // Internal forces are moment-free and the hub reduction is exact: L is conserved up to the
  // O(Δt²) error of the velocity-Verlet estimate (issue 4 asks < 0.1 %).
  EXPECT_LT(r.momentum_error, 1e-3);
  // Only the centrifugal load strains the tire: E_strain/E_kin ~ ρv²/E ≪ 1 (v = 18 m/s; measured
  // 8e-3 at the peak of the undamped breathing, twice the static centrifugal state). A tire whose
  // rotation cost strain (a non-invariant force) would hold E_strain ~ E_kin.
  EXPECT_LT(r.max_strain_ratio, 3e-2);
  // The hub's ω is not conserved: the light hub (0.25 kg·m² + beads) exchanges momentum with the
  // tire's torsional mode, which the centrifugal breathing of the soft uninflated tire excites
  // (measured ±1.4 % undamped, −0.4 % with α = 50/s). 3 % bounds that; a hub that lost or gained
  // momentum (a wrong reduction) would drift without bound.
  EXPECT_NEAR(r.omega_ratio, 1.0, 0.03);
  EXPECT_NEAR(r.angle_rad, 2 * kPi, 0.01 * 2 * kPi);
  EXPECT_LT(r.balance, 1e-3);
}

TEST(ExplicitRolling, MassDampingRelativeToTheHubLeavesTheSpinAlone) {
  // α = 2ζω for ζ = 0.04 at 100 Hz ≈ 50/s: absolute damping would take 1 − exp(−αt) ≈ 99.5 % of
  // the spin's energy over the revolution (t = 0.105 s); relative to the hub only the centrifugal
  // breathing is damped.
  const FreeSpin r = SpinFreely(2 * 0.04 * 2 * kPi * 100.0);
  EXPECT_LT(r.momentum_error, 1e-3);
  EXPECT_NEAR(r.omega_ratio, 1.0, 0.01);  // the torsional oscillation is damped (see above)
  EXPECT_LT(r.balance, 1e-3);
}

TEST(ExplicitRolling, PrescribedHubCarriesTheTireAndItsTorqueMatchesTheMomentum) {
  TireRun setup(HubMode::kPrescribed, 0.0);
  const double ramp_s = 0.02, end_s = 0.04;
  setup.problem.hub.angular_velocity_rad_s = [ramp_s](double t) {
    return t >= ramp_s ? 60.0 : 30.0 * (1.0 - std::cos(kPi * t / ramp_s));
  };
  InitialConditions ic;
  ic.state = ShellState::AtRest(static_cast<int>(setup.s.model.nodes_m.size()));
  ExplicitIntegrator run(setup.cr, setup.mass, setup.problem, setup.options, setup.step.chosen_s,
                         ic);
  const double l0 = run.AngularMomentumY();
  double impulse = 0.0, torque_prev = run.Hub().torque_N_m, peak_torque = 0.0;
  run.Run(static_cast<int>(end_s / setup.step.chosen_s), [&](const ExplicitIntegrator& r) {
    impulse += 0.5 * (torque_prev + r.Hub().torque_N_m) * r.TimeStep();
    torque_prev = r.Hub().torque_N_m;
    peak_torque = std::max(peak_torque, std::abs(torque_prev));
  });
  const double dl = run.AngularMomentumY() - l0;
  // Mean angle the crown has turned through (atan2 about y of every node off the rim), against
  // the hub's: the tire follows up to its torsional lag.
  const ShellModel& m = setup.s.model;
  double lag = 0.0, outer_m = 0.0;
  int counted = 0;
  for (const Eigen::Vector3d& x0 : m.nodes_m)
    outer_m = std::max(outer_m, std::hypot(x0.x(), x0.z()));
  for (std::size_t i = 0; i < m.nodes_m.size(); ++i) {
    const Eigen::Vector3d& x0 = m.nodes_m[i];
    if (std::hypot(x0.x(), x0.z()) < outer_m - 0.01) continue;  // the crown only
    const Eigen::Vector3d x = x0 + run.State().displacement_m[i];
    // Angle about +y from x0 to x: positive ω turns −z towards −x (explicit_dynamics.hpp).
    const double turned =
        std::atan2(x0.z() * x.x() - x0.x() * x.z(), x0.x() * x.x() + x0.z() * x.z());
    lag += std::remainder(run.Hub().angle_rad - turned, 2 * kPi);
    ++counted;
  }
  lag /= counted;
  std::printf(
      "  hub angle %.4f rad at %.3f s (ideal %.4f); crown lag %.2e rad over %d nodes; "
      "impulse %.6g vs ΔL %.6g N·m·s; peak drive torque %.3g N·m; balance %.2e\n",
      run.Hub().angle_rad, run.Time(), 60.0 * (run.Time() - 0.5 * ramp_s), lag, counted, impulse,
      dl, peak_torque, run.Summary().max_balance_error);
  ASSERT_GT(counted, 0);
  EXPECT_NEAR(run.Hub().angle_rad, 60.0 * (run.Time() - 0.5 * ramp_s), 1e-3);
  // A tire that did not follow would lag by the whole 1.8 rad.
  EXPECT_LT(std::abs(lag), 0.05);
  EXPECT_NEAR(impulse, dl, 5e-3 * std::abs(dl));
  EXPECT_LT(run.Summary().max_balance_error, 1e-3);
}

// Mean radius of the crown nodes (rest radius within 10 mm of the largest) in state `q`.
double CrownRadius(const ShellModel& m, const ShellState& q) {
  double outer_m = 0.0, sum = 0.0;
  int count = 0;
  for (const Eigen::Vector3d& x : m.nodes_m) outer_m = std::max(outer_m, std::hypot(x.x(), x.z()));
  for (std::size_t i = 0; i < m.nodes_m.size(); ++i) {
    if (std::hypot(m.nodes_m[i].x(), m.nodes_m[i].z()) < outer_m - 0.01) continue;
    const Eigen::Vector3d x = m.nodes_m[i] + q.displacement_m[i];
    sum += std::hypot(x.x(), x.z());
    ++count;
  }
  return sum / count;
}

TEST(ExplicitRolling, SpinningInflatedTireGrowsAsTheStaticCentrifugalSolve) {
  // The inflated quick tire spun up rigidly at ω = 60 rad/s with the hub prescribed, its
  // breathing damped out (α = 300/s relative to the hub: ζ ≈ 0.2 at 100 Hz), settles on the
  // static equilibrium under inflation plus the centrifugal loads m_i ω² r⊥_i of the same lumped
  // masses (steady rotation: no relative velocity, so no damping force, no Coriolis force).
  // The static loads are dead (at the inflated positions), the dynamic ones follow the growth:
  // the difference is the spin softening (ω/ω_breathing)² ~ 1 %, hence a 2 % tolerance
  // (measured +0.24 %).
  const TireStructure& s = Quick();
  const CorotationalModel cr = MakeCorotationalModel(s.model, s.options.assembly);
  LinearStaticProblem inflation;
  inflation.constraints = s.rim_constraints;
  inflation.pressures = s.inflation;
  const NonlinearStaticResult inflated = SolveNonlinearStatic(cr, inflation, s.options.inflation);
  const double omega = 60.0;
  ExplicitOptions options;
  options.mass_damping_per_s = 300.0;
  const LumpedMass mass = LumpMass(s.model, options);
  LinearStaticProblem spun = inflation;
  const std::vector<Eigen::Vector3d> x_inflated = inflated.state.Positions(s.model);
  std::vector<char> on_rim(s.model.nodes_m.size(), 0);
  for (int b : s.rim_tie.tied_nodes) on_rim[static_cast<std::size_t>(b)] = 1;
  on_rim[static_cast<std::size_t>(s.hub_node)] = 1;
  for (std::size_t i = 0; i < x_inflated.size(); ++i) {
    if (on_rim[i]) continue;
    NodalLoad load;
    load.node = static_cast<int>(i);
    load.load.head<3>() = mass.translational_kg[i] * omega * omega *
                          Eigen::Vector3d(x_inflated[i].x(), 0.0, x_inflated[i].z());
    spun.nodal_loads.push_back(load);
  }
  const NonlinearStaticResult centrifugal = SolveNonlinearStatic(cr, spun, s.options.inflation);
  const double r_inflated = CrownRadius(s.model, inflated.state);
  const double static_growth = CrownRadius(s.model, centrifugal.state) - r_inflated;

  ExplicitProblem problem;
  problem.pressures = s.inflation;
  problem.hub.mode = HubMode::kPrescribed;
  problem.hub.tie = s.rim_tie;
  problem.hub.angular_velocity_rad_s = [omega](double) { return omega; };
  const StableStep step = EstimateStableStep(AssembleStiffness(s.model, s.options.assembly), mass,
                                             HeldNodes(problem), options);
  InitialConditions ic;
  ic.state = inflated.state;
  ic.spin_rad_s = omega;
  ExplicitIntegrator run(cr, mass, problem, options, step.chosen_s, ic);
  const int steps = static_cast<int>(0.05 / step.chosen_s);
  double peak = 0.0;
  run.Run(steps, [&](const ExplicitIntegrator& r) {
    peak = std::max(peak, CrownRadius(s.model, r.State()) - r_inflated);
  });
  const double dynamic_growth = CrownRadius(s.model, run.State()) - r_inflated;
  std::printf(
      "  centrifugal crown growth at %g rad/s: dynamic %.4f mm after %.3f s (peak %.4f mm), "
      "static %.4f mm (%+.2f %%); balance %.2e\n",
      omega, 1e3 * dynamic_growth, run.Time(), 1e3 * peak, 1e3 * static_growth,
      100 * (dynamic_growth / static_growth - 1), run.Summary().max_balance_error);
  ASSERT_GT(static_growth, 0.0);
  EXPECT_NEAR(dynamic_growth, static_growth, 0.02 * static_growth);
}

}  // namespace
}  // namespace tpn::structure
