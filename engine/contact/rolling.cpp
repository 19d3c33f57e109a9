// The rolling tire by explicit dynamics with contact; see rolling.hpp.
#include "contact/rolling.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "core/error.hpp"
#include "core/timing.hpp"
#include "structure/shell_model.hpp"

namespace tpn::contact {
namespace {

using core::Clock;
using core::SecondsSince;

void ThrowIfInvalid(const RollingSetup& setup, const RollingOptions& options,
                    const structure::TireStructure& tire) {
  std::string why;
  if (!options.IsValid(&why)) {
    core::InputErrorInfo info;
    info.problem = "rolling options: " + why;
    throw core::InputError(info);
  }
  if (!(setup.speed_m_s > 0.0)) {
    throw core::InputError(core::ValueError("operating.speed_kmh", setup.speed_m_s * 3.6,
                                            "a rolling run needs the pavement moving", "> 0 km/h"));
  }
  if (!(setup.load_N > 0.0)) {
    throw core::InputError(
        core::ValueError("operating.load_N", setup.load_N, "not a wheel load", "> 0 N"));
  }
  if (!(std::abs(setup.slip_ratio) < 1.0)) {
    throw core::InputError(core::ValueError("operating.slip_ratio", setup.slip_ratio,
                                            "out of range for a rolling tire", "−1 < S < 1"));
  }
  if (tire.mesh.patch_grading != 0.0) {
    throw core::InputError(core::ValueError(
        "mesh.patch_grading", tire.mesh.patch_grading,
        "the patch of a rolling tire moves around it: the mesh must be uniform", "0"));
  }
}

}  // namespace

bool RollingOptions::IsValid(std::string* why) const {
  auto fail = [why](std::string message) {
    if (why != nullptr) *why = std::move(message);
    return false;
  };
  if (!footprint.IsValid(why)) return false;
  if (!dynamics.IsValid(why)) return false;
  if (!(settle_revolutions >= 0.0 && settle_revolutions <= 100.0))
    return fail(fmt::format("settle_revolutions = {:g}: must be in [0, 100]", settle_revolutions));
  if (!(revolutions > 0.0 && revolutions <= 100.0))
    return fail(fmt::format("revolutions = {:g}: must be in (0, 100]", revolutions));
  if (!(sample_interval_s > 0.0))
    return fail(fmt::format("sample_interval_s = {:g}: must be > 0", sample_interval_s));
  if (!(mass_scaling >= 1.0 && mass_scaling <= 100.0))
    return fail(fmt::format("mass_scaling = {:g}: must be in [1, 100]", mass_scaling));
  if (!(damping_ratio >= 0.0 && damping_ratio <= 1.0))
    return fail(fmt::format("damping_ratio = {:g}: must be in [0, 1]", damping_ratio));
  if (!(damping_frequency_Hz > 0.0))
    return fail(fmt::format("damping_frequency_Hz = {:g}: must be > 0", damping_frequency_Hz));
  if (!(pavement_heave_Hz > 0.0 && pavement_heave_Hz <= 1000.0))
    return fail(fmt::format("pavement_heave_Hz = {:g}: must be in (0, 1000]", pavement_heave_Hz));
  return true;
}

RollingSetup SetupFromCase(const core::OperatingPoint& op) {
  RollingSetup s;
  s.speed_m_s = op.speed_m_s;
  s.load_N = op.load_N;
  s.slip_ratio = op.slip_ratio;
  s.free_hub = op.slip_ratio == 0.0;
  s.turning = op.turning == core::Turning::kLeft    ? pavement::MotionKind::kLeftTurn
              : op.turning == core::Turning::kRight ? pavement::MotionKind::kRightTurn
                                                    : pavement::MotionKind::kStraight;
  s.turning_radius_m = op.turning_radius_m;
  s.slip_angle_rad = op.slip_angle_rad;
  return s;
}

RollingResult Roll(const structure::TireStructure& tire, const pavement::Surface& surface,
                   const RollingSetup& setup, const RollingOptions& options,
                   const RollingProgress& progress, const RollingObserver& observer) {
  const Clock::time_point start = Clock::now();
  ThrowIfInvalid(setup, options, tire);
  auto say = [&](const std::string& s) {
    if (progress) progress(s);
  };
  RollingResult result;

  // 1. The static footprint at the load.
  result.footprint = SolveFootprints(tire, surface, {setup.load_N}, options.footprint, progress);
  const Footprint& fp = result.footprint.footprints.front();
  const ContactSurface& cs = result.footprint.contact;

  // 2. ω: the free hub starts at the r_e estimate and finds its own; a prescribed slip uses the
  //    given free-rolling ω or the estimate (rolling.hpp).
  const double outer_radius_m = -result.footprint.first_touch_height_m;
  const double estimate_m = outer_radius_m - fp.deflection_m / 3.0;
  const bool given = std::isfinite(setup.free_rolling_omega_rad_s);
  result.effective_radius_m = given ? setup.speed_m_s / setup.free_rolling_omega_rad_s : estimate_m;
  result.effective_radius_estimated = !given;
  const bool free_hub = setup.free_hub && setup.slip_ratio == 0.0;
  const double omega_rad_s = (1.0 - setup.slip_ratio) * setup.speed_m_s / result.effective_radius_m;
  result.omega_start_rad_s = omega_rad_s;

  // 3. The explicit model.
  const structure::CorotationalModel cr =
      structure::MakeCorotationalModel(tire.model, tire.options.inflation.assembly);
  structure::LumpedMass mass = structure::LumpMass(tire.model, options.dynamics);
  const double s2 = options.mass_scaling * options.mass_scaling;
  for (double& m : mass.translational_kg) m *= s2;
  for (double& m : mass.rotary_kg_m2) m *= s2;
  mass.total_kg *= s2;

  pavement::PavementMotion motion;
  motion.kind = setup.turning;
  motion.speed_m_s = setup.speed_m_s;
  motion.turning_radius_m = setup.turning_radius_m;
  motion.slip_angle_rad = setup.slip_angle_rad;
  motion.height_m = fp.pavement_height_m;
  // The static friction state, moved into the moving pavement's frame at t = 0 (the two frames
  // differ by the yaw α).
  ContactHistory history = fp.history;
  {
    pavement::PavementMotion still;
    still.height_m = fp.pavement_height_m;
    const pavement::PavementPose from = pavement::PoseAt(still, 0.0);
    const pavement::PavementPose to = pavement::PoseAt(motion, 0.0);
    for (NodeHistory& h : history)
      h.anchor_m = pavement::ToPavement(to, pavement::ToAxle(from, h.anchor_m));
  }

  // Load control: the pavement's heave (rolling.hpp).
  const double k_v = std::max(fp.vertical_stiffness_N_m, 1.0);
  const double omega_p = 2.0 * std::numbers::pi * options.pavement_heave_Hz;
  const double heave_mass_kg = k_v / (omega_p * omega_p);
  const double heave_damping = 2.0 * std::sqrt(k_v * heave_mass_kg);
  double height_m = fp.pavement_height_m;
  double heave_velocity = 0.0;
  double dt = 0.0;  // set below, used by the callback
  ContactEvaluation last;

  structure::ExplicitProblem problem;
  problem.pressures = tire.inflation;
  problem.hub.tie = tire.rim_tie;
  if (free_hub) {
    problem.hub.mode = structure::HubMode::kFree;
    problem.hub.initial_angular_velocity_rad_s = omega_rad_s;
    problem.hub.rotary_inertia_kg_m2 *= s2;
  } else {
    problem.hub.mode = structure::HubMode::kPrescribed;
    problem.hub.angular_velocity_rad_s = [omega_rad_s](double) { return omega_rad_s; };
  }
  problem.contact = [&](double time_s, const structure::ShellState& state,
                        const std::vector<Eigen::Vector3d>&, Eigen::VectorXd* force) {
    motion.height_m = height_m;
    ContactEvaluation ev = EvaluateContact(cs, tire.model, state, surface,
                                           pavement::PoseAt(motion, time_s), history, false);
    history = ev.history;  // one evaluation per step: accepted at once
    *force += ev.force;
    const double fz = ev.resultants.force_N.z();
    heave_velocity += dt * (setup.load_N - fz - heave_damping * heave_velocity) / heave_mass_kg;
    height_m += dt * heave_velocity;
    last = std::move(ev);
  };

  const Eigen::SparseMatrix<double> k =
      structure::AssembleStiffness(tire.model, tire.options.inflation.assembly);
  result.stable_step =
      structure::EstimateStableStep(k, mass, structure::HeldNodes(problem), options.dynamics);
  dt = result.stable_step.chosen_s;
  result.time_step_s = dt;
  say(fmt::format("explicit dynamics: {}{}", result.stable_step.BriefReport(),
                  options.mass_scaling > 1.0
                      ? fmt::format(" (mass scaled ×{:g}², Δt ×{:g})", options.mass_scaling,
                                    options.mass_scaling)
                      : ""));
  say(
      fmt::format("rolling at {:.1f} km/h: ω0 = {:.3f} rad/s ({} r_e = {:.4f} m{}), slip ratio "
                  "{:g}, slip angle {:.2f}°{}",
                  setup.speed_m_s * 3.6, omega_rad_s, free_hub ? "free hub from" : "prescribed,",
                  result.effective_radius_m,
                  result.effective_radius_estimated ? " estimated R − δ/3" : " given",
                  setup.slip_ratio, setup.slip_angle_rad * 180.0 / std::numbers::pi,
                  setup.turning == pavement::MotionKind::kStraight
                      ? ""
                      : fmt::format(", turning radius {:g} m", setup.turning_radius_m)));

  structure::ExplicitOptions dynamics = options.dynamics;
  if (dynamics.mass_damping_per_s == 0.0)
    dynamics.mass_damping_per_s =
        2.0 * options.damping_ratio * 2.0 * std::numbers::pi * options.damping_frequency_Hz;
  structure::InitialConditions initial;
  initial.state = fp.state;
  initial.spin_rad_s = omega_rad_s;
  structure::ExplicitIntegrator integrator(cr, mass, std::move(problem), dynamics, dt, initial);

  const double revolution_s = 2.0 * std::numbers::pi / omega_rad_s;
  const int settle_steps =
      static_cast<int>(std::ceil(options.settle_revolutions * revolution_s / dt));
  const int record_steps =
      std::max(1, static_cast<int>(std::ceil(options.revolutions * revolution_s / dt)));
  const int sample_every =
      std::max(1, static_cast<int>(std::lround(options.sample_interval_s / dt)));
  Clock::time_point last_report = Clock::now();
  const Clock::time_point run_start = Clock::now();
  const int total_steps = settle_steps + record_steps;
  auto report = [&](int done, bool recording) {
    if (SecondsSince(last_report) < 2.0 && done != total_steps) return;
    last_report = Clock::now();
    const double rate = done / std::max(1e-9, SecondsSince(run_start));
    say(
        fmt::format("  {}: t = {:.4f} s of {:.4f} s, {:.0f} steps/s, ETA {:.0f} s, F = ({:.0f}, "
                    "{:.0f}, {:.0f}) N, ω = {:.3f} rad/s",
                    recording ? "recording" : "settling", integrator.Time(), total_steps * dt, rate,
                    (total_steps - done) / std::max(rate, 1e-9), last.resultants.force_N.x(),
                    last.resultants.force_N.y(), last.resultants.force_N.z(),
                    integrator.Hub().angular_velocity_rad_s));
  };

  for (int n = 1; n <= settle_steps; ++n) {
    integrator.Step();
    if (observer) observer(RollingFrame{integrator, cs, last, height_m, false});
    report(n, false);
  }
  result.settle_s = integrator.Time();
  double fz_min = 1e300;
  double fz_max = -1e300;
  double omega_sum = 0.0;
  for (int n = 1; n <= record_steps; ++n) {
    integrator.Step();
    if (observer) observer(RollingFrame{integrator, cs, last, height_m, true});
    if (n % sample_every == 0 || n == record_steps) {
      RollingSample s;
      s.time_s = integrator.Time();
      s.contact = last.resultants;
      s.hub_omega_rad_s = integrator.Hub().angular_velocity_rad_s;
      s.hub_torque_N_m = integrator.Hub().torque_N_m;
      s.pavement_height_m = height_m;
      s.energy_balance = integrator.Energies().balance_error;
      result.samples.push_back(s);
      result.mean_force_N += s.contact.force_N;
      result.mean_moment_z_Nm += s.contact.moment_z_Nm;
      omega_sum += s.hub_omega_rad_s;
      fz_min = std::min(fz_min, s.contact.force_N.z());
      fz_max = std::max(fz_max, s.contact.force_N.z());
    }
    report(settle_steps + n, true);
  }
  // F_z averaged over one element-passing period.
  {
    const double passing_s =
        2.0 * std::numbers::pi / (tire.mesh.circumferential_divisions * std::abs(omega_rad_s));
    const std::size_t window = std::max<std::size_t>(
        1, static_cast<std::size_t>(std::lround(passing_s / (sample_every * dt))));
    if (result.samples.size() > window) {
      const auto width = static_cast<double>(window);
      double lo = 1e300;
      double hi = -1e300;
      double sum = 0.0;
      double mean = 0.0;
      for (std::size_t i = 0; i < result.samples.size(); ++i) {
        sum += result.samples[i].contact.force_N.z();
        if (i >= window) sum -= result.samples[i - window].contact.force_N.z();
        if (i + 1 >= window) {
          lo = std::min(lo, sum / width);
          hi = std::max(hi, sum / width);
        }
        mean += result.samples[i].contact.force_N.z();
      }
      mean /= static_cast<double>(result.samples.size());
      result.fz_smoothed_fluctuation = (hi - lo) / mean;
    }
  }
  const auto count = static_cast<double>(result.samples.size());
  result.mean_force_N /= count;
  result.mean_moment_z_Nm /= count;
  result.mean_omega_rad_s = omega_sum / count;
  result.fz_relative_fluctuation = (fz_max - fz_min) / result.mean_force_N.z();
  if (free_hub) {
    result.effective_radius_m = setup.speed_m_s / result.mean_omega_rad_s;
    result.effective_radius_estimated = false;
  }
  result.recorded_s = integrator.Time() - result.settle_s;
  result.last_patch = TracePatch(ContactPatchGrid(tire.mesh, cs, last));
  result.last_contact = std::move(last);
  result.dynamics = integrator.Summary();
  result.total_s = SecondsSince(start);
  return result;
}

}  // namespace tpn::contact
