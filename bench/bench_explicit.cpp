// Whole-run timer of the explicit rolling step (issue 4 budget: one revolution of the standard
// tire at 70 km/h in ≤ 3 min on 2 cores). Builds the standard tire, inflates it (Newton, rim held),
// estimates the stable step (linear K and the inflated tangent K_t − L, for several rotary-inertia
// factors), then runs N steps (argument 1, default 200) with the hub prescribed at ω = V/r (70
// km/h, r = 0.333 m), the tire spinning rigidly at the start and the follower pressure on. Prints
// seconds per step against one CorotationalInternalForces(kNone) measured in the same process,
// and the projected time of one revolution. No assertions.
#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <numbers>
#include <string>
#include <vector>

#include "core/case.hpp"
#include "structure/corotational.hpp"
#include "structure/explicit_dynamics.hpp"
#include "structure/follower_pressure.hpp"
#include "structure/nonlinear_static.hpp"
#include "structure/tire_structure.hpp"

namespace {

using Clock = std::chrono::steady_clock;

double SecondsSince(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

}  // namespace

int main(int argc, char** argv) {
  using namespace tpn::structure;
  const int steps = argc > 1 ? std::max(1, std::stoi(argv[1])) : 200;
  const tpn::core::Case c =
      tpn::core::LoadCase(std::filesystem::path(TPN_SOURCE_DIR) / "data/cases/standard_70kmh.toml");
  Clock::time_point start = Clock::now();
  const TireStructure s = BuildTireStructure(c);
  fmt::print("standard mesh: {} shells, {} DOFs, {} bead nodes; build {:.3f} s\n",
             s.model.quads.size(), s.model.DofCount(), s.rim_tie.tied_nodes.size(),
             SecondsSince(start));

  start = Clock::now();
  LinearStaticProblem problem;
  problem.constraints = s.rim_constraints;
  problem.pressures = s.inflation;
  const CorotationalModel cr = MakeCorotationalModel(s.model, s.options.assembly);
  const NonlinearStaticResult inflated = SolveNonlinearStatic(cr, problem, s.options.inflation);
  fmt::print("inflation to {:.0f} kPa: {:.3f} s; {}\n", s.inflation_Pa / 1e3, SecondsSince(start),
             inflated.report.BriefReport());

  // One internal-force evaluation, the step's dominant cost (median of 5).
  std::vector<double> t_force;
  for (int k = 0; k < 5; ++k) {
    const Clock::time_point t0 = Clock::now();
    (void)CorotationalInternalForces(cr, inflated.state, Tangent::kNone);
    t_force.push_back(SecondsSince(t0));
  }
  std::sort(t_force.begin(), t_force.end());
  const double force_s = t_force[2];
  fmt::print("CorotationalInternalForces(kNone): {:.4f} s (median of 5)\n", force_s);

  ExplicitProblem rolling;
  rolling.pressures = s.inflation;
  rolling.hub.mode = HubMode::kPrescribed;
  rolling.hub.tie = s.rim_tie;
  const double omega_rad_s = 70.0 / 3.6 / 0.333;
  rolling.hub.angular_velocity_rad_s = [omega_rad_s](double) { return omega_rad_s; };
  const std::vector<int> held = HeldNodes(rolling);

  // Stable step: linear K for several rotary-inertia factors, then the inflated tangent.
  const Eigen::SparseMatrix<double> k = AssembleStiffness(s.model, s.options.assembly);
  for (double factor : {0.0, 1.0, 2.0, 4.0}) {
    ExplicitOptions o;
    o.rotary_inertia_factor = factor;
    start = Clock::now();
    const StableStep st = EstimateStableStep(k, LumpMass(s.model, o), held, o);
    fmt::print(
        "  factor {:3.1f}, linear K:      Δt_crit {:.4g} s, ω_max {:.5g} rad/s ({:.3f} s); {}\n",
        factor, st.critical_s, st.omega_max_rad_s, SecondsSince(start), st.limited_by);
  }
  const ExplicitOptions options;  // the defaults
  const LumpedMass mass = LumpMass(s.model, options);
  const InternalForces tangent =
      CorotationalInternalForces(cr, inflated.state, Tangent::kInitialStress);
  const Eigen::SparseMatrix<double> kt =
      tangent.tangent -
      AssemblePressureLoadStiffness(s.model, inflated.state.Positions(s.model), s.inflation);
  start = Clock::now();
  const StableStep step = EstimateStableStep(kt, mass, held, options);
  fmt::print("  default factor {:.1f}, inflated K_t − L: {} ({:.3f} s)\n",
             options.rotary_inertia_factor, step.BriefReport(), SecondsSince(start));
  fmt::print("  lumped mass {:.4f} kg, {} of {} nodes with scaled rotary inertia\n", mass.total_kg,
             mass.scaled_nodes, mass.translational_kg.size());
  std::string scaled;  // which meridional nodes of station 0 (bead → bead) got the scaled inertia
  for (int i = 0; i < s.mesh.meridional_nodes; ++i) {
    scaled += mass.rotary_kg_m2[static_cast<std::size_t>(i)] >
                      mass.physical_rotary_kg_m2[static_cast<std::size_t>(i)]
                  ? 's'
                  : '.';
  }
  fmt::print("  scaled (s) / physical (.) rotary inertia along a meridian: {}\n", scaled);
  std::string edges;  // shortest adjacent edge per meridional node of station 0, mm
  for (int i = 0; i < s.mesh.meridional_nodes; ++i) {
    edges += fmt::format(" {:.1f}", 1e3 * mass.shortest_edge_m[static_cast<std::size_t>(i)]);
  }
  fmt::print("  shortest adjacent edge along a meridian (mm):{}\n", edges);
  fmt::print("  the top mode's node {} is meridional node {} of {}\n", step.dominant_node,
             step.dominant_node % s.mesh.meridional_nodes, s.mesh.meridional_nodes);

  InitialConditions initial;
  initial.state = inflated.state;
  initial.spin_rad_s = omega_rad_s;
  start = Clock::now();
  ExplicitIntegrator run(cr, mass, rolling, options, step.chosen_s, initial);
  const double setup_s = SecondsSince(start);
  start = Clock::now();
  run.Run(steps);
  const double run_s = SecondsSince(start);
  const double per_step_s = run_s / steps;
  const double revolution_s = 2.0 * std::numbers::pi / omega_rad_s;
  const double revolution_steps = std::ceil(revolution_s / step.chosen_s);
  fmt::print("run: {} steps of {:.4g} s ({:.4g} s simulated), setup {:.3f} s\n", steps,
             step.chosen_s, run.Time(), setup_s);
  fmt::print("  {}\n", run.Summary().BriefReport());
  // The machine may be shared: the in-run force cost (the summary's timer, steps + 1 evaluations)
  // is the fair baseline of the step's overhead; the standalone median is printed too.
  const double in_run_force_s = run.Summary().internal_force_s / (steps + 1);
  fmt::print(
      "  {:.4f} s per step = {:.3f} × one internal-force evaluation measured before the run"
      " ({:.4f} s), {:.3f} × its in-run cost ({:.4f} s); overhead besides the force {:.2f} "
      "ms per step\n",
      per_step_s, per_step_s / force_s, force_s, per_step_s / in_run_force_s, in_run_force_s,
      1e3 * (per_step_s - in_run_force_s));
  fmt::print("  hub: angle {:.4f} rad, ω {:.3f} rad/s, drive torque {:.3f} N·m\n",
             run.Hub().angle_rad, run.Hub().angular_velocity_rad_s, run.Hub().torque_N_m);
  fmt::print(
      "  energies: kinetic {:.4f} J, strain {:.4f} J, pressure work {:.4f} J, hub work "
      "{:.4f} J, balance error {:.2e}\n",
      run.Energies().kinetic_J, run.Energies().strain_J, run.Energies().pressure_work_J,
      run.Energies().hub_work_J, run.Energies().balance_error);
  fmt::print(
      "one revolution at 70 km/h: {:.4f} s = {:.0f} steps → projected {:.1f} s (budget 180 "
      "s: {:.2f} × budget); at Δt = 2e-5 s: {:.1f} s\n",
      revolution_s, revolution_steps, revolution_steps * per_step_s,
      revolution_steps * per_step_s / 180.0, std::ceil(revolution_s / 2e-5) * per_step_s);
  return 0;
}
