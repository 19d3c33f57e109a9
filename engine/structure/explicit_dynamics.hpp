// Explicit central-difference dynamics of the co-rotational shell (issue 4, "rolling"; DESIGN.md
// §6 "Rolling": explicit central difference, no factorisation per step, stick–slip handled by
// the contact callback).
//
// Frame and sign (the axle frame of tire/mesh.hpp: axle y, x forward, z up, patch at −z). The
// axle is fixed, the pavement moves at −V·e_x under it, and the hub turns about +y with angular
// velocity ω > 0 for forward rolling: the patch point (0, 0, −r) then moves at ω e_y × (−r e_z) =
// −ωr e_x, with the pavement. Every angular velocity and torque below is about +y.
//
// Mass (LumpMass). Translational: HRZ lumping (Hinton, Rock & Zienkiewicz 1976, Earthquake Eng.
// Struct. Dyn. 4, 245–249) of the consistent ρt ∫ N_i N_j dA: the diagonal of the consistent
// matrix scaled so that each element keeps its mass. For the bilinear quad row sums are positive
// too and equal HRZ on parallelograms; HRZ is the usual choice for shells because it stays
// positive for any element and keeps the nodal shares proportional to the consistent diagonal.
// Rotary: one scalar I_i per node (isotropic, the drilling axis included), the larger of the
// HRZ-lumped physical ρt³/12 and rotary_inertia_factor · m_i h_i²/12, h_i the shortest edge of
// the elements at node i. Why: with ρt³/12 the thickness-shear/rotation frequencies of an element
// of size h are ≈ √(12κG/ρ)/t, a factor ~ (h/t)·√(3κG/E) above the membrane ones: on a 4 mm
// isotropic plate with 0.1 m elements the step is 23× shorter with ρt³/12 than with the scaling
// (3.1e-6 vs 7.1e-5 s, measured in the unit test's model). (The standard tire happens to be
// limited by its stiff, belted tread membrane even with ρt³/12: 1.76e-5 s either way.) Scaling the
// rotary inertia of explicit shells up to the translational mass times h²/12 is the classical
// remedy (Key & Beisinger 1971, "The transient dynamic analysis of thin shells by the finite
// element method", 3rd Conf. Matrix Methods in Structural Mechanics; Belytschko, Lin & Tsay 1984,
// Comput. Methods Appl. Mech. Engrg 42, 225–251; Belytschko, Liu & Moran, Nonlinear Finite
// Elements for Continua and Structures, 2000, ch. 9 on the critical step of explicit shells): then
// the rotations no longer limit the step, the membrane (translational) modes do. Effect on what the
// air hears: the extra rotary inertia per area ρt·h²/12 enters a bending wave of wavenumber k like
// the Rayleigh–Timoshenko rotary-inertia term, lowering its frequency by ≈ (kh)²·factor/24 — 0.6 %
// at 20 elements per wavelength for the default factor 1.5 — only where the scaled value exceeds
// the physical one, and vanishing as h → 0. On the standard tire the tread (t = 15 mm ≥ h) keeps
// its physical rotary inertia; the thin sidewall gets the scaled one. Sound up to 2.5 kHz has
// structural wavelengths ≫ h, so the scaling changes no audible mode materially. With the scalar
// (isotropic) rotary inertia the rotational equation I ω̇ = m has no gyroscopic term ω × (I ω): it
// vanishes identically for I ∝ identity, so the angular velocities are integrated exactly like the
// translational ones.
//
// Step (class ExplicitIntegrator). The central-difference method in its velocity-Verlet form
// (algebraically identical to the leapfrog v_(n+½) = v_(n−½) + Δt M⁻¹ f_n, x_(n+1) = x_n + Δt
// v_(n+½); Belytschko, Liu & Moran ch. 6, Box 6.1), so that positions, velocities, accelerations
// and energies are all available at the same time t_n:
//   v_(n+½) = v_n + ½Δt a_n;  x_(n+1) = x_n + Δt v_(n+½);  R_(n+1) = exp([Δt ω_(n+½)]×) R_n;
//   f_(n+1) = f_pressure(x_(n+1)) + f_callback − f_int(x_(n+1));
//   v_(n+1) = v_(n+½) + ½Δt M⁻¹ f_(n+1)   (with the damping terms below).
// Stable for Δt ≤ 2/ω_max (EstimateStableStep). On the standard tire Δt_crit = 1.76e-5 s,
// limited by the membrane across the tread's 5.3 mm meridional segments (tire/profile.hpp puts
// twice the sidewall's node density on the tread; bench/bench_explicit.cpp prints the edges). f_int
// = CorotationalInternalForces(kNone), the follower pressure = AssembleFollowerPressure on the
// current positions.
//
// Damping (ExplicitOptions). Mass-proportional C = αM acting on the velocity RELATIVE to the
// rigid rotation of the hub, v − ω_hub e_y × (x − x_hub) and ω − ω_hub e_y (a rolling tire must
// not be braked by damping of its rigid rotation), taken at t_(n+1) in the second half-kick
// (implicit there, the mass being diagonal: unconditionally stable); its reaction moment about y
// goes to the hub (explicitly, from the half-step velocities), so that the damping is internal:
// it conserves angular momentum and dissipates α Σ (m|v_rel|² + I|ω_rel|²) ≥ 0.
// Stiffness-proportional C = βK_t, with K_t v formed as the directional difference of the internal
// force along the relative velocity v_(n+½) (one extra CorotationalInternalForces per step: doubles
// the step's cost), explicit, so it lowers the stable step to (2/ω_max)(√(1+ζ²) − ζ), ζ = βω_max/2
// (Belytschko, Liu & Moran ch. 6, stability of the central difference method). A mode of circular
// frequency ω gets ζ(ω) = α/(2ω) + βω/2 (damping.hpp, Chopra §11.4): α = 2ζω for a ratio ζ at ω by
// mass damping, β = 2ζ/ω by stiffness damping, FitRayleigh for a band.
//
// Hub (HubMotion): a rigid rim/hub at the tie's reference node to which the bead nodes are slaved
// exactly (x_b = x_hub + R_y(φ)(x_b,0 − x_hub), R_b = R_y(φ) R_b,0, velocities ω e_y × (x_b −
// x_hub)); translations and rotations about x and z held. Either ω(t) is prescribed (φ advances
// by the midpoint rule; the report gives the torque the drive must apply), or the hub is free
// with rotary inertia I_hub + Σ_b (m_b r_b⊥² + I_b) and an applied torque T(t):
//   I_total ω̇ = T + Σ_b [(x_b − x_hub) × f_b + m_b]_y        (rigid-body reduction, f = residual)
// (the beads' centripetal accelerations are radial and give no moment about y).
//
// Energies (ExplicitEnergies): kinetic (translational + rotary + hub), strain (Σ ½dᵀK0d),
// trapezoidal work of the pressure, the callback forces and the hub torque, ½Δt-trapezoidal
// damping dissipation; the balance error |ΔE_kin + ΔE_strain − W_pressure − W_callback − W_hub
// + D| (Δ from the initial state) relative to the largest E_kin + E_strain seen (Belytschko, Liu
// & Moran ch. 6, energy balance: an error above ~1 % flags an instability).
//
// Call order: LumpMass; EstimateStableStep (validates options.time_step_s against the bound);
// ExplicitIntegrator(cr, mass, problem, options, step.chosen_s, initial); then Step() or
// Run(steps, observer). Faults (a NaN/Inf, an element that degenerates) end the step with
// core::NumericalError naming the step, time and quantity; the integrator then still holds the
// last good state (State(), Velocities(), Energies() of the last completed step).
//
// Longer than the usual 400 lines (explicit_dynamics.cpp ≈ 800): mass, step estimate and the
// integrator share their data layout and validation, and splitting them would spread one
// algorithm over three files.
#pragma once

#include <functional>
#include <limits>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/SparseCore>

#include "structure/corotational.hpp"
#include "structure/linear_static.hpp"
#include "structure/rigid_tie.hpp"
#include "structure/shell_model.hpp"

namespace tpn::io {
class ArchiveWriter;
class ArchiveReader;
}  // namespace tpn::io

namespace tpn::structure {

struct ExplicitOptions {
  // f in the rotary inertia I_i = max(HRZ ρt³/12, f·m_i h_i²/12) (file comment); ≥ 0, 0 keeps
  // the physical rotary inertia. Measured (tests/unit/structure/explicit_dynamics_test.cpp, bench/
  // bench_explicit.cpp): on isotropic plates (h/t = 10 … 25) the rotations still limit the step at
  // f = 1 (5 % short of the translational limit), and from f = 1.5 on the translations do; the
  // standard tire is limited by its tread membrane at any f ≥ 0, and its tread nodes (t > h) keep
  // their physical rotary inertia, only the thin sidewall's is raised.
  double rotary_inertia_factor = 1.5;
  // Δt = safety_factor · Δt_crit when time_step_s = 0. 0.9 is the customary margin of explicit
  // codes (Belytschko, Liu & Moran ch. 6): nonlinearity, contact and pre-stress raise ω_max above
  // the estimate (the inflated tangent of the standard tire: +0.4 %). In (0, 1].
  double safety_factor = 0.9;
  // The step in s; 0 chooses safety_factor · Δt_crit. A step above Δt_crit is an InputError from
  // EstimateStableStep. ≥ 0.
  double time_step_s = 0.0;
  // α of C = αM on the velocity relative to the hub's rigid rotation (1/s); ζ = α/(2ω). ≥ 0.
  double mass_damping_per_s = 0.0;
  // β of C = βK_t (s); ζ = βω/2; costs one extra internal-force evaluation per step. ≥ 0.
  double stiffness_damping_s = 0.0;
  // Relative tolerance of the Lanczos estimate of ω_max² (Spectra SymEigsSolver). (0, 1e-2].
  double eigen_tolerance = 1e-8;

  // False with "field = value: rule" in *why (if non-null).
  bool IsValid(std::string* why) const;
};

// Lumped (diagonal) mass, per node. Nodes of no element (the hub) get zero.
struct LumpedMass {
  std::vector<double> translational_kg;
  std::vector<double> rotary_kg_m2;           // as used (scaled, file comment)
  std::vector<double> physical_rotary_kg_m2;  // HRZ-lumped ρt³/12, for comparison
  std::vector<double> shortest_edge_m;        // h_i, 0 for nodes of no element
  double total_kg = 0.0;                      // Σ translational = Σ_e ρ t A_e
  int scaled_nodes = 0;                       // nodes whose rotary inertia was raised
};

// HRZ-lumped mass of the model (file comment). Throws core::InputError for an invalid model or
// options, core::NumericalError for a degenerate element.
LumpedMass LumpMass(const ShellModel& model, const ExplicitOptions& options);

// The 6·nodes diagonal M of a LumpedMass (m, m, m, I, I, I per node), for modal references.
Eigen::SparseMatrix<double> LumpedMassMatrix(const LumpedMass& mass);

struct StableStep {
  double omega_max_rad_s = 0.0;  // largest ω of M⁻¹K on the unheld DOFs
  double critical_s = 0.0;       // 2/ω_max, reduced for stiffness damping (file comment)
  double chosen_s = 0.0;         // options.time_step_s, or safety_factor · critical_s
  double rotation_share = 0.0;   // share of the top mode's kinetic energy on rotational DOFs
  int dominant_node = -1;        // node with the largest share of that energy
  std::string limited_by;        // "translations (membrane) at node 123, rotation share 0.02"
  [[nodiscard]] std::string BriefReport() const;
};

// ω_max of M⁻¹K (K the linear stiffness of AssembleStiffness, or an inflated tangent K_t − L)
// over the DOFs of the nodes not in held_nodes (fixed, tied and hub nodes), by Lanczos on
// M^(−½) K M^(−½) (Spectra). Throws core::InputError for invalid options, a size mismatch, an
// unheld node without mass, or options.time_step_s > critical_s (naming the option, its value and
// the bound); core::NumericalError if the Lanczos does not converge.
StableStep EstimateStableStep(const Eigen::SparseMatrix<double>& stiffness, const LumpedMass& mass,
                              const std::vector<int>& held_nodes, const ExplicitOptions& options);

enum class HubMode {
  kNone,        // no hub: every node not in fixed_nodes is free
  kPrescribed,  // ω(t) given
  kFree,        // ω from the hub equation with torque T(t)
};

struct HubMotion {
  HubMode mode = HubMode::kNone;
  // reference_node = the hub, tied_nodes = the beads (TireStructure::rim_tie).
  RigidTie tie;
  // kPrescribed: ω(t) in rad/s about +y (> 0 rolls forward, file comment). Required.
  std::function<double(double time_s)> angular_velocity_rad_s;
  // Rim + hub rotary inertia about y, the beads' share is added (kPrescribed: only for the drive
  // torque reported, ≥ 0; kFree: > 0). The default 0.25 kg·m² is
  // that of a ≈ 9 kg passenger-car wheel with its mass near the 0.19 m rim radius (0.7·m·r²);
  // steady free rolling does not depend on it, only the spin-up transient. > 0.
  double rotary_inertia_kg_m2 = 0.25;
  // kFree: applied torque about +y (drive > 0, brake < 0); empty = 0 (free rolling).
  std::function<double(double time_s)> torque_N_m;
  // kFree: the hub's ω at t = 0 (InitialConditions::spin_rad_s is used when this is NaN).
  double initial_angular_velocity_rad_s = std::numeric_limits<double>::quiet_NaN();
};

// Adds nodal forces (6 per node, global, N and N·m) to *force at (time_s, state): called once per
// step at the new state x_(n+1), with the velocity v_(n+½) (the latest one known before the force;
// half a step behind x, the usual lag of explicit contact). *force is zeroed before each call.
using ExplicitForceFn =
    std::function<void(double time_s, const ShellState& state,
                       const std::vector<Eigen::Vector3d>& velocity_m_s, Eigen::VectorXd* force)>;

struct ExplicitProblem {
  std::vector<PressureLoad> pressures;  // follower pressure on the current surface
  std::vector<int> fixed_nodes;         // held at their initial state (all 6 DOFs)
  HubMotion hub;
  ExplicitForceFn contact;  // may be empty
};

// The nodes EstimateStableStep must treat as held for `problem` (fixed, tied beads, hub).
std::vector<int> HeldNodes(const ExplicitProblem& problem);

struct InitialConditions {
  ShellState state;         // e.g. the inflated equilibrium of SolveNonlinearStatic
  double spin_rad_s = 0.0;  // rigid rotation ω0 about the axle (+y through the hub or origin)
  // Added to the spin (one per node, or empty for none).
  std::vector<Eigen::Vector3d> velocity_m_s;
  std::vector<Eigen::Vector3d> angular_velocity_rad_s;
};

struct ExplicitEnergies {
  double kinetic_J = 0.0;  // translational + rotary + hub (beads included in I_total ω²/2)
  double strain_J = 0.0;
  double pressure_work_J = 0.0;
  double callback_work_J = 0.0;
  double hub_work_J = 0.0;     // of the drive torque (kPrescribed) or T(t) (kFree)
  double damping_J = 0.0;      // dissipated, ≥ 0
  double balance_error = 0.0;  // relative, see the file comment
};

struct HubState {
  double angle_rad = 0.0;
  double angular_velocity_rad_s = 0.0;
  double angular_acceleration_rad_s2 = 0.0;
  double torque_N_m = 0.0;       // applied to the hub: the drive's (prescribed) or T(t) (free)
  double bead_moment_N_m = 0.0;  // Σ_b moment about y of the beads' residual forces
  // The reaction of the mass damping of the free nodes' relative motion, about y (file comment).
  double damping_moment_N_m = 0.0;
  double rotary_inertia_kg_m2 = 0.0;  // I_total incl. the beads
};

struct ExplicitSummary {
  int steps = 0;
  double time_step_s = 0.0;
  // The largest |imbalance| seen over the largest E_kin + E_strain seen (a start from rest has
  // tiny energies in its first steps, whose relative imbalance alone would mean nothing).
  double max_balance_error = 0.0;
  double internal_force_s = 0.0;  // CorotationalInternalForces (both, with β damping)
  double pressure_s = 0.0;
  double callback_s = 0.0;
  double update_s = 0.0;  // kicks, drift, hub, energies
  double total_s = 0.0;
  [[nodiscard]] std::string BriefReport() const;
};

class ExplicitIntegrator {
 public:
  // Observer called after every step of Run (output sampling).
  using Observer = std::function<void(const ExplicitIntegrator&)>;

  // Evaluates the forces at the initial state. `cr` and `mass` must outlive the integrator.
  // Throws core::InputError for invalid options, sizes, node ids, a free node without mass, a
  // missing ω(t), or time_step_s ≤ 0; core::NumericalError if the initial state is not finite.
  ExplicitIntegrator(const CorotationalModel& cr, const LumpedMass& mass, ExplicitProblem problem,
                     const ExplicitOptions& options, double time_step_s,
                     const InitialConditions& initial);

  // One step t → t + Δt; on a fault (file comment) the last good step stays current.
  void Step();
  // `steps` steps, observer (may be empty) after each.
  void Run(int steps, const Observer& observer = {});

  [[nodiscard]] double Time() const { return time_s_; }
  [[nodiscard]] int StepCount() const { return step_; }
  [[nodiscard]] double TimeStep() const { return dt_s_; }
  [[nodiscard]] const ShellState& State() const { return state_; }
  [[nodiscard]] const std::vector<Eigen::Vector3d>& Velocities() const { return v_; }
  [[nodiscard]] const std::vector<Eigen::Vector3d>& AngularVelocities() const { return w_; }
  [[nodiscard]] const std::vector<Eigen::Vector3d>& Accelerations() const { return a_; }
  [[nodiscard]] const ExplicitEnergies& Energies() const { return energies_; }
  [[nodiscard]] const HubState& Hub() const { return hub_; }
  [[nodiscard]] const ExplicitSummary& Summary() const { return summary_; }
  // Total angular momentum about the axle y through the hub (or the origin): Σ m (r × v)_y + I ω_y
  // over the free nodes + I_total ω_hub.
  [[nodiscard]] double AngularMomentumY() const;

  // Checkpoints (explicit_dynamics_archive.cpp): what a step carries to the next — time, step
  // count, the shell state, velocities and accelerations, the last forces (the work trapezoid's
  // left end), the energies with their running extremes, the hub, the summary's counts and
  // timings. Everything else is fixed by the constructor's arguments or scratch. Load() needs an
  // integrator built as the saved one was (same model, mass, problem and options): it refuses,
  // by core::InputError naming the key, another node count or a time step differing by more
  // than 1e-9 relative, then takes the saved Δt and state, so that its steps repeat the saved
  // run's bit for bit.
  void Save(io::ArchiveWriter& out) const;
  void Load(io::ArchiveReader& in);

 private:
  // Velocities of the initial conditions, forces, accelerations and energies at t = 0.
  void Start(const InitialConditions& initial);
  // f_new = f_pressure + f_callback − f_int (− βK_t v_rel) at `state` into force_new_ and its
  // parts; returns the strain energy. Fail()s on a fault.
  double EvaluateForces(const ShellState& state, const std::vector<Eigen::Vector3d>& v,
                        const std::vector<Eigen::Vector3d>& w, double omega_hub, double time_s,
                        int step);
  // Σ over hub and beads of the moment about y of force_new_.
  [[nodiscard]] double BeadMoment(const ShellState& state) const;
  // Moment about y on the hub of the mass damping's reaction, at v_half_/w_half_.
  [[nodiscard]] double DampingMoment(const ShellState& state, double omega_hub) const;
  // The second half kick v_half → v_new (mass damping implicit), accelerations; slaved nodes
  // from the hub's ω and ω̇.
  void Kick(const ShellState& state, double half_step_s, double omega_hub, double rate_hub);
  // Kinetic energy and damping power of v_new_/w_new_.
  void Tally(const ShellState& state, double omega_hub, double* kinetic_J, double* power_W) const;
  void PlaceHub(double angle_rad, ShellState* state) const;
  void SlavedVelocities(const ShellState& state, double omega_rad_s,
                        std::vector<Eigen::Vector3d>* v, std::vector<Eigen::Vector3d>* w) const;
  [[noreturn]] void Fail(int step, double time_s, const std::string& what) const;
  // The new velocities, accelerations and forces become the current ones (swaps, no copies).
  void CommitNewKinematics();

  const CorotationalModel* cr_;
  const LumpedMass* mass_;
  ExplicitProblem problem_;
  ExplicitOptions options_;
  double dt_s_;
  int nodes_ = 0;
  std::vector<char> free_, slaved_;  // per node: integrated / moving with the hub
  std::vector<int> free_nodes_;
  std::vector<int> slaved_nodes_;  // the hub, then its beads
  int hub_node_ = -1;
  Eigen::Vector3d axle_m_ = Eigen::Vector3d::Zero();  // the hub's position (or the origin)
  std::vector<Eigen::Vector3d> slaved_initial_m_;     // x − axle at t = 0, per slaved node
  std::vector<Eigen::Matrix3d> slaved_initial_rotation_;
  double min_edge_m_ = 1.0;

  double time_s_ = 0.0;
  int step_ = 0;
  ShellState state_, trial_, perturbed_;
  // At t_n: velocities, angular velocities, accelerations, angular accelerations; and the
  // half-step and new (trial) ones. Swapped on commit: no allocation per step.
  std::vector<Eigen::Vector3d> v_, w_, a_, alpha_;
  std::vector<Eigen::Vector3d> v_half_, w_half_, v_new_, w_new_, a_new_, alpha_new_;
  std::vector<Eigen::Vector3d> positions_;
  Eigen::VectorXd force_, pressure_, callback_, force_new_, pressure_new_, callback_new_, kv_;
  ExplicitEnergies energies_;
  double initial_energy_J_ = 0.0, max_energy_J_ = 0.0, max_imbalance_J_ = 0.0;
  double damping_power_W_ = 0.0;
  HubState hub_;
  ExplicitSummary summary_;
};

// Translational velocities of a rigid rotation ω about the axle +y through `axle_m`:
// ω e_y × (x − axle), x the state's positions (for InitialConditions::velocity_m_s or checks).
std::vector<Eigen::Vector3d> RigidSpinVelocities(const ShellModel& model, const ShellState& state,
                                                 double spin_rad_s,
                                                 const Eigen::Vector3d& axle_m = {0, 0, 0});

}  // namespace tpn::structure
