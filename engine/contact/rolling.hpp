// The rolling tire in time (issue 4, "Rolling"; thesis Ch 3, 5, 6) in the Lagrangian frame: the
// axle fixed, the pavement moving under it (pavement/motion.hpp), the rim turning.
//
// Stages:
//   1. the static footprint at the wheel load (footprint.hpp): inflation, then the pavement
//      brought up under load control — the state, pavement height, friction history and the
//      vertical stiffness k_v = ∂F_z/∂z of the loaded tire; for the steady start, of the tire
//      spinning at ω0, grown under its centrifugal load (RollingOptions::spinning_footprint);
//   2. the tire set rolling at ω0 (with the velocities of steady rolling, or spinning as a rigid
//      body: RollingOptions::steady_start), the pavement set moving, and
//      the explicit central-difference integration (structure/explicit_dynamics.hpp) of the
//      co-rotational shell under follower pressure with the contact of contact.hpp called every
//      step (its friction history accepted every step);
//   3. `settle_revolutions` rolled to reach the steady state, then `revolutions` recorded:
//      forces, hub state, contact counts and energies at a fixed sample interval.
// Why explicit: a rolling revolution needs ~5000 steps of 2·10⁻⁵ s for the air model anyway, and an
// explicit step costs one internal-force evaluation (no factorisation), stick–slip included; an
// implicit generalized-α step would need a factorisation and 3–5 Newton iterations per step
// (≈ 1.5 s on the standard mesh: 2 hours a revolution). The stable step is computed
// (EstimateStableStep); rotary inertia is scaled (explicit_dynamics.hpp) and `mass_scaling`
// multiplies all masses by s² to lengthen the step by s — only for slow, quasi-static rolling
// (10 km/h, Fig 5.6–5.7), where inertia forces are small: it is reported, never silent.
//
// Rim. Prescribed ω (the slip ratio's, S = 1 − ω r_e/V, Eq 5.6, r_e the free-rolling radius) or
// a free hub under zero torque, which finds the free-rolling ω by itself (zero torque = zero
// longitudinal force without rolling resistance). r_e for a prescribed slip comes from
// RollingSetup::free_rolling_omega_rad_s, else from the estimate r_e = R − δ/3 (R the unloaded
// outer radius, δ the static deflection; the classic rigid-tread estimate, e.g. Pacejka, "Tire
// and Vehicle Dynamics", 2012, §7.2), reported as such.
//
// Load. The pavement's height is a degree of freedom: m_p z̈ = W − F_z − c ż, with m_p = k_v/ω_p²
// (ω_p = 2π·pavement_heave_Hz, default 15 Hz: a car's wheel hop, so the load follows the tire
// slowly, below its first modes) and critical damping c = 2√(k_v m_p). The mean F_z is W; the
// centrifugal growth at speed raises the pavement's mean position instead of the load.
#pragma once

#include <functional>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "contact/contact.hpp"
#include "contact/footprint.hpp"
#include "core/case.hpp"
#include "pavement/motion.hpp"
#include "pavement/surface.hpp"
#include "structure/explicit_dynamics.hpp"
#include "structure/tire_structure.hpp"

namespace tpn::io {
class ArchiveWriter;
class ArchiveReader;
}  // namespace tpn::io

namespace tpn::contact {

// The operating point of a rolling run (core::OperatingPoint in SI).
struct RollingSetup {
  double speed_m_s = 70.0 / 3.6;
  double load_N = 3000.0;
  double slip_ratio = 0.0;  // S = 1 − ω r_e / V; > 0 braking, < 0 driving
  bool free_hub = true;     // S = 0 only: the rim free under zero torque (file comment)
  pavement::MotionKind turning = pavement::MotionKind::kStraight;
  double turning_radius_m = 100.0;
  double slip_angle_rad = 0.0;
  // The free-rolling ω if known (from a free-hub run); NaN: the r_e = R − δ/3 estimate.
  double free_rolling_omega_rad_s = std::numeric_limits<double>::quiet_NaN();
};

struct RollingOptions {
  FootprintOptions footprint;           // stage 1, and the contact law of the run
  structure::ExplicitOptions dynamics;  // stage 2 (step, damping, rotary inertia)
  double settle_revolutions = 0.5;      // ≥ 0
  double revolutions = 1.0;             // recorded, > 0
  double sample_interval_s = 2e-5;      // forces and hub sampled at this interval (or every step)
  double mass_scaling = 1.0;            // s ≥ 1: masses × s², Δt × s (file comment)
  double pavement_heave_Hz = 15.0;      // f_p of the load control (file comment), > 0
  // Structural damping: mass-proportional, on the motion relative to the hub (it costs nothing
  // per step and does not brake the rigid rotation), α = 2ζ·2πf_ref, so ζ = damping_ratio at
  // f_ref and ζ·f_ref/f elsewhere. Defaults: the thesis's ζ = 0.04 (§3.5) at 100 Hz, the first
  // tread modes (93.6 Hz, Fig 3.13): the spin-up transient and the hub's torsion die out within
  // the settling; the ~750 Hz element-passing artefact (DESIGN.md §5 (e)) is hardly damped
  // (ζ ≈ 0.005). Stiffness-proportional damping fitted at 100 Hz alone would shorten the
  // stable step ~8×; fitted with the mass part over 100–2500 Hz (damping_high_frequency_Hz, what
  // case files choose by default, core::RunControl::structural_damping) it costs ≈ 0.76× the
  // step, gives ζ ≥ 0.0154 across the thesis's band instead of the thesis's 0.04 "for all
  // frequencies", and takes the standard case's CPX rear from 103.1 to 98.3 dB(A) (README).
  // Used unless dynamics.mass_damping_per_s or stiffness_damping_s is set; 0 = undamped.
  double damping_ratio = 0.04;
  double damping_frequency_Hz = 100.0;
  // > damping_frequency_Hz: Rayleigh damping C = αM + βK_t instead, with ζ = damping_ratio at
  // both frequencies (structure/damping.hpp, two-point fit) and below it between them — nearer
  // the thesis's "0.04 for all frequencies" (§3.5) across the analysed band, for a stable step
  // shortened by βω_max/2 (explicit_dynamics.hpp: ≈ 0.76× with 100–2500 Hz on the standard
  // mesh). 0: mass damping alone.
  double damping_high_frequency_Hz = 0.0;
  // How the tire is set rolling (stage 2). True: with the velocities of steady rolling
  // (SteadyRollingVelocities): the static footprint's deformation stands still in space while the
  // material turns through it, so the patch's edges start with the radial and rotation rates they
  // have when rolling; the nodes in the patch start with no velocity into the road. False: the
  // footprint's state turned as a rigid body (the material entering and leaving the patch starts
  // with none of them). Standard case, first 0.05 revolution: F_z rms 793 N spinning, 167 N
  // steady; the CPX level moves by 0.2 dB.
  bool steady_start = true;
  // With the steady start, the footprint is that of the tire spinning at ω0 (footprint.hpp,
  // spin_rad_s): the tread has grown under its centrifugal load before it rolls. False: the
  // footprint at rest, which meets that load as a step at t = 0 — on the standard case at
  // 90 km/h F_z then starts 28 % above the load and rings at 250–500 Hz for ≈ 0.1 s, the
  // "315–400 Hz hump" of the coupled runs (README, "The start's centrifugal step").
  bool spinning_footprint = true;
  // ζ_N of the contact's normal damping (contact.hpp, "Normal damping"): 1 = critical, near the
  // inelastic landing of the thesis's constraint contact (restitution 0.14); 0 = an undamped
  // penalty spring (the tread bounces on it at ≈ 1.5 kHz on the standard mesh). [0, 2].
  double contact_damping_ratio = 1.0;

  bool IsValid(std::string* why) const;
};

// The contact law and rolling options a case file asks for: operating.friction,
// mesh.contact_points, run.structural_damping, run.rolling_start, run.contact_damping,
// run.settle_revolutions,
// run.revolutions and run.time_step_s (the sample interval); the rest at their defaults.
ContactOptions ContactOptionsOf(const core::Case& c);
RollingOptions RollingOptionsOf(const core::Case& c);

// What the velocities of steady rolling at ω (rad/s, about +y) add to the rigid spin ω × (X + u)
// of a deformed state. In the Lagrangian frame steady rolling is a deformation w(φ) that stands
// still in space, φ the angle about the axle (atan2(x, z)), through which the material turns at
// ω: x(t) = R_y(ωt) X + w(φ + ωt), so v = ω × X + ω ∂w/∂φ, and with Q(φ) the nodes' rotation
// the angular velocity is ω Q e_y + ω axial(∂Q/∂φ Qᵀ). ∂/∂φ by central differences over the
// stations (second order on the uniform mesh). One entry per mesh node; the additions to
// structure::InitialConditions' spin.
struct SteadyRollingVelocities {
  std::vector<Eigen::Vector3d> velocity_m_s;
  std::vector<Eigen::Vector3d> angular_velocity_rad_s;
};
SteadyRollingVelocities SteadyRollingVelocitiesOf(const tire::ShellMesh& mesh,
                                                  const structure::ShellState& state,
                                                  double omega_rad_s);

// The upper frequency of the Rayleigh fit that case files choose (run.structural_damping =
// "rayleigh"): the top of the thesis's band, 500–2500 Hz (Eq 4.26).
inline constexpr double kRayleighUpperFrequency_Hz = 2500.0;

// One sample of the recorded run.
struct RollingSample {
  double time_s = 0.0;
  ContactResultants contact;  // Fx, Fy, Fz, Mz of the pavement on the tire (axle frame)
  double hub_omega_rad_s = 0.0;
  double hub_torque_N_m = 0.0;  // drive (prescribed ω) or applied (free hub: 0)
  double pavement_height_m = 0.0;
  double energy_balance = 0.0;  // ExplicitEnergies::balance_error
};

// What an observer sees after each step of the recorded stage.
struct RollingFrame {
  const structure::ExplicitIntegrator& integrator;
  const ContactSurface& surface;     // the contact nodes (ids of contact.nodes)
  const ContactEvaluation& contact;  // of this step
  double pavement_height_m;
  bool recording;  // false while settling
};

struct RollingResult {
  FootprintRun footprint;  // stage 1 (one load)
  structure::StableStep stable_step;
  double time_step_s = 0.0;
  double omega_start_rad_s = 0.0;   // ω0 the run started with
  double effective_radius_m = 0.0;  // r_e used for ω (estimate, given, or V/ω of the free hub)
  bool effective_radius_estimated = false;
  double mean_omega_rad_s = 0.0;       // recorded stage
  std::vector<RollingSample> samples;  // recorded stage
  ContactEvaluation last_contact;      // at the end
  PatchOutline last_patch;             // its interpolated outline (patch.hpp), pavement frame
  structure::ExplicitSummary dynamics;
  double settle_s = 0.0;    // simulated time settled
  double recorded_s = 0.0;  // simulated time recorded
  double total_s = 0.0;     // wall clock
  // Means over the recorded stage.
  Eigen::Vector3d mean_force_N = Eigen::Vector3d::Zero();
  double mean_moment_z_Nm = 0.0;
  double fz_relative_fluctuation = 0.0;  // (max − min)/mean of F_z over the recorded stage
  // The same of F_z averaged over one element-passing period 2π/(N ω) (moving mean): the
  // fluctuation left once the faceted tread's impacts (DESIGN.md §5 (e)) are averaged out.
  double fz_smoothed_fluctuation = 0.0;
};

using RollingObserver = std::function<void(const RollingFrame&)>;
using RollingProgress = std::function<void(const std::string&)>;

// The run of Roll as an object stepped from outside: the coupled run (fsi/coupled_run.hpp) drives
// it from its step graph. Roll() is this stepped to the end:
//   RollingRun run(...);  while (run.StepsDone() < run.TotalSteps()) { run.Step(); run.Accept(); }
// Step() advances the integrator (with its contact and the pavement's heave); Accept() counts the
// step and samples it. Between the two, Rewind() undoes the steps since the last Mark(): the
// partitioned coupling repeats a step under a new air traction (Eq 4.17–4.18).
class RollingRun {
 public:
  // Stage 1 (the static footprint) and the explicit model. Throws as Roll does. The run keeps
  // `tire` and `surface` by reference, so both must outlive it.
  RollingRun(const structure::TireStructure& tire, const pavement::Surface& surface,
             const RollingSetup& setup, const RollingOptions& options,
             RollingProgress progress = {});
  // A temporary tire or surface would die at the end of the statement and leave the run reading
  // freed memory (AddressSanitizer found it twice in tests); these make that a compile error.
  RollingRun(structure::TireStructure&& tire, const pavement::Surface& surface,
             const RollingSetup& setup, const RollingOptions& options,
             RollingProgress progress = {}) = delete;
  RollingRun(const structure::TireStructure& tire, pavement::Surface&& surface,
             const RollingSetup& setup, const RollingOptions& options,
             RollingProgress progress = {}) = delete;
  RollingRun(const RollingRun&) = delete;
  RollingRun& operator=(const RollingRun&) = delete;
  ~RollingRun();

  [[nodiscard]] int SettleSteps() const;
  [[nodiscard]] int TotalSteps() const;  // settling + recording
  [[nodiscard]] int StepsDone() const;   // accepted
  [[nodiscard]] double TimeStep_s() const;
  [[nodiscard]] double RevolutionTime_s() const;  // 2π/ω0
  [[nodiscard]] const structure::ExplicitIntegrator& Integrator() const;
  // The result so far: the footprint of stage 1, the stable step, ω0, the samples.
  [[nodiscard]] const RollingResult& Partial() const;

  // Loads (N) added to the contact's, per model node, in every step until changed; empty: none.
  void SetExternalForces(std::vector<Eigen::Vector3d> forces_N);
  void Step();
  void Mark();
  void Rewind();
  // The step just taken, as an observer of Roll sees it.
  [[nodiscard]] RollingFrame Frame() const;
  void Accept();
  // The means, the patch and the summary. The run cannot step after this.
  [[nodiscard]] RollingResult Finish();

  // Checkpoints, after Accept(). Save() writes the dynamic state: the integrator, the contact
  // history and last evaluation, the pavement's heave, the external loads, the accepted steps,
  // the samples and their running sums. Stage 1 (the static footprint) is not saved: the
  // constructor recomputes it (it is deterministic), and Load() refuses, by core::InputError
  // naming the key, a recomputed footprint whose pavement height or time step differs from the
  // saved one by more than 1e-9 (relative), or other step counts (another case or options).
  // Load() then continues from the saved steps; the wall-clock rate of the progress line
  // counts the steps taken since.
  void Save(io::ArchiveWriter& out) const;
  void Load(io::ArchiveReader& in);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// Rolls the tire (file comment). Throws core::InputError for invalid options or setup, or a graded
// mesh; core::NumericalError if a stage fails (naming it), the last good state then lost only for
// that stage.
RollingResult Roll(const structure::TireStructure& tire, const pavement::Surface& surface,
                   const RollingSetup& setup, const RollingOptions& options,
                   const RollingProgress& progress = {}, const RollingObserver& observer = {});

// The setup of a case's operating point (free hub when S = 0).
RollingSetup SetupFromCase(const core::OperatingPoint& op);

}  // namespace tpn::contact
