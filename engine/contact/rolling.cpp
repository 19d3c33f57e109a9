// The rolling tire by explicit dynamics with contact; see rolling.hpp.
#include "contact/rolling.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>
#include <optional>
#include <stdexcept>
#include <utility>

#include <fmt/format.h>
#include <Eigen/Geometry>

#include "core/error.hpp"
#include "core/timing.hpp"
#include "io/archive.hpp"
#include "structure/corotational.hpp"
#include "structure/damping.hpp"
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

// Checkpoint pieces of the contact's state (RollingRun::Save / Load).
void PutHistory(io::ArchiveWriter& out, const std::string& key, const ContactHistory& history) {
  std::vector<std::int64_t> flags;
  std::vector<Eigen::Vector3d> anchors;
  std::vector<double> slips;
  std::vector<double> gaps;
  for (const NodeHistory& h : history) {
    flags.push_back((h.touching ? 1 : 0) + (h.placed ? 2 : 0));
    anchors.push_back(h.anchor_m);
    slips.push_back(h.slip_m);
    gaps.push_back(h.gap_m);
  }
  out.PutInts(key + ".flags", flags);
  out.PutVectors3(key + ".anchor_m", anchors);
  out.PutDoubles(key + ".slip_m", slips);
  out.PutDoubles(key + ".gap_m", gaps);
}

ContactHistory GetHistory(io::ArchiveReader& in, const std::string& key, std::size_t points) {
  const std::vector<std::int64_t> flags = in.GetInts(key + ".flags");
  if (flags.size() != points)
    in.Fail(key + ".flags", fmt::format("{} contact points", flags.size()),
            fmt::format("the {} of this mesh and mesh.contact_points (or none)", points));
  const std::vector<Eigen::Vector3d> anchors = in.GetVectors3(key + ".anchor_m", points);
  const std::vector<double> slips = in.GetDoubles(key + ".slip_m", points);
  const std::vector<double> gaps = in.GetDoubles(key + ".gap_m", points);
  ContactHistory history(points);
  for (std::size_t i = 0; i < points; ++i)
    history[i] = {(flags[i] & 1) != 0, (flags[i] & 2) != 0, anchors[i], slips[i], gaps[i]};
  return history;
}

// The resultants as 7 numbers (the two counts are exact in a double).
void AppendResultants(const ContactResultants& r, std::vector<double>& out) {
  out.insert(out.end(),
             {r.force_N.x(), r.force_N.y(), r.force_N.z(), r.moment_z_Nm, r.area_in_contact_m2,
              static_cast<double>(r.nodes_in_contact), static_cast<double>(r.nodes_slipping)});
}
ContactResultants ResultantsAt(const double* v) {
  ContactResultants r;
  r.force_N = {v[0], v[1], v[2]};
  r.moment_z_Nm = v[3];
  r.area_in_contact_m2 = v[4];
  r.nodes_in_contact = static_cast<int>(v[5]);
  r.nodes_slipping = static_cast<int>(v[6]);
  return r;
}

// The last evaluation without its tangent (the rolling run asks for none).
void PutEvaluation(io::ArchiveWriter& out, const ContactEvaluation& ev) {
  std::vector<std::int64_t> states;
  std::vector<double> numbers;  // gap, pressure, slip per node
  std::vector<Eigen::Vector3d> tractions, points;
  for (const NodeContact& n : ev.nodes) {
    states.push_back(static_cast<std::int64_t>(n.state));
    numbers.insert(numbers.end(), {n.gap_m, n.pressure_Pa, n.slip_m});
    tractions.push_back(n.traction_Pa);
    points.push_back(n.point_m);
  }
  out.PutInts("rolling.last.state", states);
  out.PutDoubles("rolling.last.gap_pressure_slip", numbers);
  out.PutVectors3("rolling.last.traction_Pa", tractions);
  out.PutVectors3("rolling.last.point_m", points);
  PutHistory(out, "rolling.last.history", ev.history);
  out.PutVector("rolling.last.force", ev.force);
  std::vector<double> r;
  AppendResultants(ev.resultants, r);
  out.PutDoubles("rolling.last.resultants", r);
}

ContactEvaluation GetEvaluation(io::ArchiveReader& in, std::size_t nodes, std::size_t history,
                                Eigen::Index dofs) {
  ContactEvaluation ev;
  const std::vector<std::int64_t> states = in.GetInts("rolling.last.state");
  if (states.size() != nodes)
    in.Fail("rolling.last.state", fmt::format("{} contact nodes", states.size()),
            fmt::format("the {} of this mesh", nodes));
  const std::vector<double> numbers = in.GetDoubles("rolling.last.gap_pressure_slip", 3 * nodes);
  const auto tractions = in.GetVectors3("rolling.last.traction_Pa", nodes);
  const auto points = in.GetVectors3("rolling.last.point_m", nodes);
  ev.nodes.resize(nodes);
  for (std::size_t i = 0; i < nodes; ++i) {
    if (states[i] < 0 || states[i] > 2)
      in.Fail("rolling.last.state", fmt::format("{}", states[i]), "0, 1 or 2 (open, stick, slip)");
    ev.nodes[i] = {static_cast<NodeState>(states[i]),
                   numbers[3 * i],
                   numbers[3 * i + 1],
                   tractions[i],
                   points[i],
                   numbers[3 * i + 2]};
  }
  ev.history = GetHistory(in, "rolling.last.history", history);
  ev.force = in.GetVector("rolling.last.force", dofs);
  ev.resultants = ResultantsAt(in.GetDoubles("rolling.last.resultants", 7).data());
  return ev;
}

}  // namespace

ContactOptions ContactOptionsOf(const core::Case& c) {
  ContactOptions o;
  o.friction = c.operating.friction;
  o.face_points = c.mesh.contact_points;
  return o;
}

RollingOptions RollingOptionsOf(const core::Case& c) {
  RollingOptions o;
  o.footprint.contact = ContactOptionsOf(c);
  if (c.run.structural_damping == core::StructuralDamping::kRayleigh)
    o.damping_high_frequency_Hz = kRayleighUpperFrequency_Hz;
  o.steady_start = c.run.rolling_start == core::RollingStart::kSteady;
  o.contact_damping_ratio = c.run.contact_damping;
  o.settle_revolutions = c.run.settle_revolutions;
  o.revolutions = c.run.revolutions;
  o.sample_interval_s = c.run.time_step_s;
  return o;
}

SteadyRollingVelocities SteadyRollingVelocitiesOf(const tire::ShellMesh& mesh,
                                                  const structure::ShellState& state,
                                                  double omega_rad_s) {
  const int stations = mesh.circumferential_divisions;
  const int meridional = mesh.meridional_nodes;
  const auto count = mesh.nodes_m.size();
  if (stations < 3 || static_cast<std::size_t>(stations * meridional) > count ||
      static_cast<std::size_t>(state.NodeCount()) < count) {
    throw std::invalid_argument("SteadyRollingVelocitiesOf: the state does not fit the mesh");
  }
  SteadyRollingVelocities v;
  v.velocity_m_s.assign(count, Eigen::Vector3d::Zero());
  v.angular_velocity_rad_s.assign(count, Eigen::Vector3d::Zero());
  const auto wrap = [](double a) { return std::remainder(a, 2.0 * std::numbers::pi); };
  const Eigen::Vector3d axis = Eigen::Vector3d::UnitY();
  for (int j = 0; j < stations; ++j) {
    const int ahead = (j + 1) % stations;
    const int behind = (j + stations - 1) % stations;
    for (int i = 0; i < meridional; ++i) {
      const auto n = static_cast<std::size_t>(mesh.NodeId(j, i));
      const auto a = static_cast<std::size_t>(mesh.NodeId(ahead, i));
      const auto b = static_cast<std::size_t>(mesh.NodeId(behind, i));
      const Eigen::Vector3d& xa = mesh.nodes_m[a];
      const Eigen::Vector3d& xb = mesh.nodes_m[b];
      // The stations' angles about the axle (mesh.hpp: the axle is the y axis through the origin).
      const double span = wrap(std::atan2(xa.x(), xa.z()) - std::atan2(xb.x(), xb.z()));
      if (std::abs(span) < 1e-12) continue;  // on the axis (no such node on a tire)
      const Eigen::Vector3d dw = (state.displacement_m[a] - state.displacement_m[b]) / span;
      // axial(∂Q/∂φ Qᵀ): the rotation from the station behind to the one ahead, per radian.
      const Eigen::Vector3d turn =
          structure::RotationVector(state.rotation[a] * state.rotation[b].transpose()) / span;
      v.velocity_m_s[n] = omega_rad_s * dw - omega_rad_s * axis.cross(state.displacement_m[n]);
      v.angular_velocity_rad_s[n] =
          omega_rad_s * (state.rotation[n] * axis - axis) + omega_rad_s * turn;
    }
  }
  return v;
}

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
  if (!(contact_damping_ratio >= 0.0 && contact_damping_ratio <= 2.0))
    return fail(
        fmt::format("contact_damping_ratio = {:g}: must be in [0, 2]", contact_damping_ratio));
  if (!(damping_frequency_Hz > 0.0))
    return fail(fmt::format("damping_frequency_Hz = {:g}: must be > 0", damping_frequency_Hz));
  if (!(damping_high_frequency_Hz == 0.0 || damping_high_frequency_Hz > damping_frequency_Hz))
    return fail(
        fmt::format("damping_high_frequency_Hz = {:g}: must be 0 (mass damping only) or above "
                    "damping_frequency_Hz = {:g}",
                    damping_high_frequency_Hz, damping_frequency_Hz));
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

// Everything a rolling run keeps between steps. Heap-held: the contact callback of the
// integrator's problem points at it.
struct RollingRun::Impl {
  const structure::TireStructure& tire;
  const pavement::Surface& surface;
  RollingSetup setup;
  RollingOptions options;
  RollingProgress progress;
  Clock::time_point start = Clock::now();
  RollingResult result;
  bool free_hub = false;
  double omega_rad_s = 0.0;

  structure::CorotationalModel cr;
  structure::LumpedMass mass;
  pavement::PavementMotion motion;
  // The state the integrator's contact callback reads and changes: Mark() and Rewind() keep
  // and restore it with the integrator's.
  struct Dynamic {
    ContactHistory history;
    double height_m = 0.0;
    double heave_velocity = 0.0;
    ContactEvaluation last;
  };
  Dynamic now;
  std::optional<structure::ExplicitIntegrator> integrator;
  Dynamic marked_dynamic;
  std::optional<structure::ExplicitIntegrator> marked_integrator;
  std::vector<Eigen::Vector3d> external_forces_N;  // per model node, or empty

  double heave_mass_kg = 0.0;
  double heave_damping = 0.0;
  double dt = 0.0;
  int settle_steps = 0;
  int record_steps = 0;
  int sample_every = 1;
  int done = 0;           // accepted steps
  int done_at_start = 0;  // of this process (a resumed run starts later)
  Clock::time_point last_report = Clock::now();
  Clock::time_point run_start = Clock::now();
  double fz_min = 1e300;
  double fz_max = -1e300;
  double omega_sum = 0.0;

  Impl(const structure::TireStructure& t, const pavement::Surface& s, const RollingSetup& su,
       const RollingOptions& o, RollingProgress p)
      : tire(t),
        surface(s),
        setup(su),
        options(o),
        progress(std::move(p)),
        cr(structure::MakeCorotationalModel(t.model, t.options.inflation.assembly)) {}

  void Say(const std::string& line) const {
    if (progress) progress(line);
  }
  void Start();
  void Report();
};

void RollingRun::Impl::Start() {
  ThrowIfInvalid(setup, options, tire);

  // 1. The footprint at the load; for the steady start, of the tire spinning at the ω it will
  //    roll at (footprint.hpp, spin_rad_s). That ω needs r_e, which needs the footprint: the
  //    first footprint spins at the unloaded outer radius's ω (or the given free-rolling ω), and
  //    is solved again at its own ω0 when the two differ by more than 0.2 % (standard case,
  //    90 km/h, 1000 N: 3 % apart, F_z's first 10 ms averaged 918 N from the first footprint and
  //    938 N from the second). Scaled masses (s²m) spin at s ω, the ω their centrifugal load
  //    m s² ω² needs.
  const bool given = std::isfinite(setup.free_rolling_omega_rad_s);
  auto start_omega = [&](const FootprintRun& run) {
    const double outer_radius_m = -run.first_touch_height_m;
    const double estimate_m = outer_radius_m - run.footprints.front().deflection_m / 3.0;
    result.effective_radius_m =
        given ? setup.speed_m_s / setup.free_rolling_omega_rad_s : estimate_m;
    return (1.0 - setup.slip_ratio) * setup.speed_m_s / result.effective_radius_m;
  };
  FootprintOptions footprint_options = options.footprint;
  if (options.steady_start && options.spinning_footprint && setup.speed_m_s > 0.0) {
    double rest_radius_m = 0.0;
    for (const Eigen::Vector3d& x : tire.model.nodes_m)
      rest_radius_m = std::max(rest_radius_m, std::hypot(x.x(), x.z()));
    const double omega_guess =
        given ? setup.free_rolling_omega_rad_s : setup.speed_m_s / rest_radius_m;
    footprint_options.spin_rad_s = (1.0 - setup.slip_ratio) * omega_guess * options.mass_scaling;
  }
  result.footprint = SolveFootprints(tire, surface, {setup.load_N}, footprint_options, progress);
  omega_rad_s = start_omega(result.footprint);
  const double spin_rad_s = omega_rad_s * options.mass_scaling;
  if (footprint_options.spin_rad_s > 0.0 &&
      std::abs(spin_rad_s - footprint_options.spin_rad_s) > 2e-3 * spin_rad_s) {
    footprint_options.spin_rad_s = spin_rad_s;
    result.footprint = SolveFootprints(tire, surface, {setup.load_N}, footprint_options, progress);
    omega_rad_s = start_omega(result.footprint);
  }
  const Footprint& fp = result.footprint.footprints.front();
  const ContactSurface& cs = result.footprint.contact;

  // 2. ω: the free hub starts at the r_e estimate and finds its own; a prescribed slip uses the
  //    given free-rolling ω or the estimate (rolling.hpp).
  result.effective_radius_estimated = !given;
  free_hub = setup.free_hub && setup.slip_ratio == 0.0;
  result.omega_start_rad_s = omega_rad_s;

  // 3. The explicit model.
  mass = structure::LumpMass(tire.model, options.dynamics);
  const double s2 = options.mass_scaling * options.mass_scaling;
  for (double& m : mass.translational_kg) m *= s2;
  for (double& m : mass.rotary_kg_m2) m *= s2;
  mass.total_kg *= s2;
  // The penalty's bounce damped out (contact.hpp, "Normal damping").
  SetNormalDamping(result.footprint.contact, mass.translational_kg, options.contact_damping_ratio);

  motion.kind = setup.turning;
  motion.speed_m_s = setup.speed_m_s;
  motion.turning_radius_m = setup.turning_radius_m;
  motion.slip_angle_rad = setup.slip_angle_rad;
  motion.height_m = fp.pavement_height_m;
  // The static friction state, moved into the moving pavement's frame at t = 0 (the two frames
  // differ by the yaw α).
  now.history = fp.history;
  {
    pavement::PavementMotion still;
    still.height_m = fp.pavement_height_m;
    const pavement::PavementPose from = pavement::PoseAt(still, 0.0);
    const pavement::PavementPose to = pavement::PoseAt(motion, 0.0);
    for (NodeHistory& h : now.history)
      h.anchor_m = pavement::ToPavement(to, pavement::ToAxle(from, h.anchor_m));
  }

  // Load control: the pavement's heave (rolling.hpp).
  const double k_v = std::max(fp.vertical_stiffness_N_m, 1.0);
  const double omega_p = 2.0 * std::numbers::pi * options.pavement_heave_Hz;
  heave_mass_kg = k_v / (omega_p * omega_p);
  heave_damping = 2.0 * std::sqrt(k_v * heave_mass_kg);
  now.height_m = fp.pavement_height_m;

  structure::ExplicitProblem problem;
  problem.pressures = tire.inflation;
  problem.hub.tie = tire.rim_tie;
  if (free_hub) {
    problem.hub.mode = structure::HubMode::kFree;
    problem.hub.initial_angular_velocity_rad_s = omega_rad_s;
    problem.hub.rotary_inertia_kg_m2 *= s2;
  } else {
    problem.hub.mode = structure::HubMode::kPrescribed;
    const double omega = omega_rad_s;
    problem.hub.angular_velocity_rad_s = [omega](double) { return omega; };
  }
  problem.contact = [this, &cs](double time_s, const structure::ShellState& state,
                                const std::vector<Eigen::Vector3d>&, Eigen::VectorXd* force) {
    motion.height_m = now.height_m;
    ContactEvaluation ev = EvaluateContact(
        cs, tire.model, state, surface, pavement::PoseAt(motion, time_s), now.history, false, dt);
    // Issue 9: a tread through the road ends the run. Thrown while the integrator evaluates its
    // trial step, before the history is taken: the accepted state is the step before.
    if (const DeepestPenetration deep = DeepestPenetrationOf(cs, ev); deep.Exceeded()) {
      throw core::NumericalError(fmt::format(
          "rolling contact at step {} (t = {:.6g} s): node {} is {:.2f} mm into the road, beyond "
          "the bound of {:.2f} mm (half the shell's thickness: its mid-surface reaches the "
          "road); the last good state (step {}) is kept. Likely causes: a load the contact's "
          "penalty cannot carry on this mesh (penetration_ratio {:g}): the wheel load, or one "
          "concentrated on a node such as the air's traction; or a time step that lets the "
          "tread pass through the road",
          std::lround(time_s / dt), time_s, deep.node, 1e3 * deep.depth_m, 1e3 * deep.bound_m,
          std::lround(time_s / dt) - 1, options.footprint.contact.penetration_ratio));
    }
    now.history = ev.history;  // one evaluation per step: accepted at once
    *force += ev.force;
    for (std::size_t k = 0; k < external_forces_N.size(); ++k)
      force->segment<3>(6 * static_cast<Eigen::Index>(k)) += external_forces_N[k];
    const double fz = ev.resultants.force_N.z();
    now.heave_velocity +=
        dt * (setup.load_N - fz - heave_damping * now.heave_velocity) / heave_mass_kg;
    now.height_m += dt * now.heave_velocity;
    now.last = std::move(ev);
  };

  // Structural damping (rolling.hpp): Rayleigh over [f_ref, f_high], or mass damping alone.
  structure::ExplicitOptions dynamics = options.dynamics;
  if (dynamics.mass_damping_per_s == 0.0 && dynamics.stiffness_damping_s == 0.0) {
    if (options.damping_high_frequency_Hz > 0.0) {
      const structure::RayleighCoefficients c = structure::FitRayleigh(
          options.damping_ratio, options.damping_frequency_Hz, options.damping_high_frequency_Hz);
      dynamics.mass_damping_per_s = c.alpha_per_s;
      dynamics.stiffness_damping_s = c.beta_s;
    } else {
      dynamics.mass_damping_per_s =
          2.0 * options.damping_ratio * 2.0 * std::numbers::pi * options.damping_frequency_Hz;
    }
  }
  const Eigen::SparseMatrix<double> k =
      structure::AssembleStiffness(tire.model, tire.options.inflation.assembly);
  // The stable step shrinks under stiffness damping (explicit_dynamics.hpp).
  result.stable_step =
      structure::EstimateStableStep(k, mass, structure::HeldNodes(problem), dynamics);
  dt = result.stable_step.chosen_s;
  result.time_step_s = dt;
  Say(fmt::format("explicit dynamics: {}{}", result.stable_step.BriefReport(),
                  options.mass_scaling > 1.0
                      ? fmt::format(" (mass scaled ×{:g}², Δt ×{:g})", options.mass_scaling,
                                    options.mass_scaling)
                      : ""));
  Say(dynamics.stiffness_damping_s > 0.0
          ? fmt::format("damping: Rayleigh, α = {:.4g} /s, β = {:.4g} s (ζ = {:g} at {:g} and "
                        "{:g} Hz)",
                        dynamics.mass_damping_per_s, dynamics.stiffness_damping_s,
                        options.damping_ratio, options.damping_frequency_Hz,
                        options.damping_high_frequency_Hz)
          : fmt::format("damping: mass-proportional, α = {:.4g} /s", dynamics.mass_damping_per_s));
  Say(
      fmt::format("rolling at {:.1f} km/h: ω0 = {:.3f} rad/s ({} r_e = {:.4f} m{}), slip ratio "
                  "{:g}, slip angle {:.2f}°{}",
                  setup.speed_m_s * 3.6, omega_rad_s, free_hub ? "free hub from" : "prescribed,",
                  result.effective_radius_m,
                  result.effective_radius_estimated ? " estimated R − δ/3" : " given",
                  setup.slip_ratio, setup.slip_angle_rad * 180.0 / std::numbers::pi,
                  setup.turning == pavement::MotionKind::kStraight
                      ? ""
                      : fmt::format(", turning radius {:g} m", setup.turning_radius_m)));

  structure::InitialConditions initial;
  initial.state = fp.state;
  initial.spin_rad_s = omega_rad_s;
  if (options.steady_start) {
    SteadyRollingVelocities steady = SteadyRollingVelocitiesOf(tire.mesh, fp.state, omega_rad_s);
    // The points in the patch roll on the road, not into it: their velocity normal to it (z, the
    // smooth plane's normal; the road moves along x) is zero, which the central differences
    // across the patch's edges only approach on a fine mesh (rolling.hpp, steady_start).
    for (std::size_t k = 0; k < cs.nodes.size(); ++k) {
      if (fp.nodes[k].state == NodeState::kOpen) continue;
      const auto n = static_cast<std::size_t>(cs.nodes[k]);
      const Eigen::Vector3d spin_velocity =
          omega_rad_s *
          Eigen::Vector3d::UnitY().cross(tire.model.nodes_m[n] + fp.state.displacement_m[n]);
      steady.velocity_m_s[n].z() = -spin_velocity.z();
    }
    steady.velocity_m_s.resize(tire.model.nodes_m.size(), Eigen::Vector3d::Zero());
    steady.angular_velocity_rad_s.resize(tire.model.nodes_m.size(), Eigen::Vector3d::Zero());
    initial.velocity_m_s = std::move(steady.velocity_m_s);
    initial.angular_velocity_rad_s = std::move(steady.angular_velocity_rad_s);
  }
  integrator.emplace(cr, mass, std::move(problem), dynamics, dt, initial);

  const double revolution_s = 2.0 * std::numbers::pi / omega_rad_s;
  settle_steps = static_cast<int>(std::ceil(options.settle_revolutions * revolution_s / dt));
  record_steps = std::max(1, static_cast<int>(std::ceil(options.revolutions * revolution_s / dt)));
  sample_every = std::max(1, static_cast<int>(std::lround(options.sample_interval_s / dt)));
  last_report = Clock::now();
  run_start = Clock::now();
}

void RollingRun::Impl::Report() {
  const int total_steps = settle_steps + record_steps;
  if (SecondsSince(last_report) < 2.0 && done != total_steps) return;
  last_report = Clock::now();
  const double rate = (done - done_at_start) / std::max(1e-9, SecondsSince(run_start));
  Say(
      fmt::format("  {}: t = {:.4f} s of {:.4f} s, {:.0f} steps/s, ETA {:.0f} s, F = ({:.0f}, "
                  "{:.0f}, {:.0f}) N, ω = {:.3f} rad/s",
                  done > settle_steps ? "recording" : "settling", integrator->Time(),
                  total_steps * dt, rate, (total_steps - done) / std::max(rate, 1e-9),
                  now.last.resultants.force_N.x(), now.last.resultants.force_N.y(),
                  now.last.resultants.force_N.z(), integrator->Hub().angular_velocity_rad_s));
}

RollingRun::RollingRun(const structure::TireStructure& tire, const pavement::Surface& surface,
                       const RollingSetup& setup, const RollingOptions& options,
                       RollingProgress progress)
    : impl_(std::make_unique<Impl>(tire, surface, setup, options, std::move(progress))) {
  impl_->Start();
}

RollingRun::~RollingRun() = default;

int RollingRun::SettleSteps() const {
  return impl_->settle_steps;
}
int RollingRun::TotalSteps() const {
  return impl_->settle_steps + impl_->record_steps;
}
int RollingRun::StepsDone() const {
  return impl_->done;
}
double RollingRun::TimeStep_s() const {
  return impl_->dt;
}
double RollingRun::RevolutionTime_s() const {
  return 2.0 * std::numbers::pi / impl_->omega_rad_s;
}
const structure::ExplicitIntegrator& RollingRun::Integrator() const {
  return *impl_->integrator;
}
const RollingResult& RollingRun::Partial() const {
  return impl_->result;
}

void RollingRun::SetExternalForces(std::vector<Eigen::Vector3d> forces_N) {
  impl_->external_forces_N = std::move(forces_N);
}

void RollingRun::Step() {
  impl_->integrator->Step();
}

void RollingRun::Mark() {
  Impl& m = *impl_;
  if (m.marked_integrator)
    *m.marked_integrator = *m.integrator;
  else
    m.marked_integrator.emplace(*m.integrator);
  m.marked_dynamic = m.now;
}

void RollingRun::Rewind() {
  Impl& m = *impl_;
  if (!m.marked_integrator) return;
  *m.integrator = *m.marked_integrator;
  m.now = m.marked_dynamic;
}

RollingFrame RollingRun::Frame() const {
  const Impl& m = *impl_;
  return RollingFrame{*m.integrator, m.result.footprint.contact, m.now.last, m.now.height_m,
                      m.done >= m.settle_steps};
}

void RollingRun::Accept() {
  Impl& m = *impl_;
  ++m.done;
  if (m.done == m.settle_steps) m.result.settle_s = m.integrator->Time();
  const int n = m.done - m.settle_steps;  // recorded steps so far
  if (n > 0 && (n % m.sample_every == 0 || n == m.record_steps)) {
    RollingSample s;
    s.time_s = m.integrator->Time();
    s.contact = m.now.last.resultants;
    s.hub_omega_rad_s = m.integrator->Hub().angular_velocity_rad_s;
    s.hub_torque_N_m = m.integrator->Hub().torque_N_m;
    s.pavement_height_m = m.now.height_m;
    s.energy_balance = m.integrator->Energies().balance_error;
    m.result.samples.push_back(s);
    m.result.mean_force_N += s.contact.force_N;
    m.result.mean_moment_z_Nm += s.contact.moment_z_Nm;
    m.omega_sum += s.hub_omega_rad_s;
    m.fz_min = std::min(m.fz_min, s.contact.force_N.z());
    m.fz_max = std::max(m.fz_max, s.contact.force_N.z());
  }
  m.Report();
}

RollingResult RollingRun::Finish() {
  Impl& m = *impl_;
  RollingResult& result = m.result;
  if (m.settle_steps == 0) result.settle_s = 0.0;
  // F_z averaged over one element-passing period.
  {
    const double passing_s =
        2.0 * std::numbers::pi / (m.tire.mesh.circumferential_divisions * std::abs(m.omega_rad_s));
    const std::size_t window = std::max<std::size_t>(
        1, static_cast<std::size_t>(std::lround(passing_s / (m.sample_every * m.dt))));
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
  const auto count = static_cast<double>(std::max<std::size_t>(result.samples.size(), 1));
  result.mean_force_N /= count;
  result.mean_moment_z_Nm /= count;
  result.mean_omega_rad_s = m.omega_sum / count;
  result.fz_relative_fluctuation = (m.fz_max - m.fz_min) / result.mean_force_N.z();
  if (m.free_hub) {
    result.effective_radius_m = m.setup.speed_m_s / result.mean_omega_rad_s;
    result.effective_radius_estimated = false;
  }
  result.recorded_s = m.integrator->Time() - result.settle_s;
  result.last_patch =
      TracePatch(ContactPatchGrid(m.tire.mesh, result.footprint.contact, m.now.last));
  result.last_contact = m.now.last;
  result.dynamics = m.integrator->Summary();
  result.total_s = SecondsSince(m.start);
  return std::move(result);
}

void RollingRun::Save(io::ArchiveWriter& out) const {
  const Impl& m = *impl_;
  // What stage 1 gave, for Load()'s check of the recomputed footprint.
  out.PutDouble("rolling.footprint.pavement_height_m",
                m.result.footprint.footprints.front().pavement_height_m);
  out.PutDouble("rolling.time_step_s", m.dt);
  out.PutInts("rolling.steps",
              std::vector<std::int64_t>{m.settle_steps, m.record_steps, m.sample_every, m.done});
  m.integrator->Save(out);
  PutHistory(out, "rolling.history", m.now.history);
  out.PutDoubles("rolling.heave", std::vector<double>{m.now.height_m, m.now.heave_velocity});
  PutEvaluation(out, m.now.last);
  out.PutVectors3("rolling.external_forces_N", m.external_forces_N);
  std::vector<double> samples;
  for (const RollingSample& s : m.result.samples) {
    samples.push_back(s.time_s);
    AppendResultants(s.contact, samples);
    samples.insert(samples.end(),
                   {s.hub_omega_rad_s, s.hub_torque_N_m, s.pavement_height_m, s.energy_balance});
  }
  out.PutDoubles("rolling.samples", samples);
  const RollingResult& r = m.result;
  out.PutVector3("rolling.force_sum_N", r.mean_force_N);
  out.PutDoubles("rolling.sums", std::vector<double>{r.settle_s, r.mean_moment_z_Nm, m.omega_sum,
                                                     m.fz_min, m.fz_max});
}

void RollingRun::Load(io::ArchiveReader& in) {
  Impl& m = *impl_;
  const double height_m = m.result.footprint.footprints.front().pavement_height_m;
  const double saved_height_m = in.GetDouble("rolling.footprint.pavement_height_m");
  if (!(std::abs(saved_height_m - height_m) <= 1e-9 * std::max(std::abs(height_m), 1e-3)))
    in.Fail("rolling.footprint.pavement_height_m", fmt::format("{:.12g} m saved", saved_height_m),
            fmt::format("the recomputed static footprint's {:.12g} m (the same case and tire)",
                        height_m));
  const double dt = in.GetDouble("rolling.time_step_s");
  if (!(std::abs(dt - m.dt) <= 1e-9 * m.dt))
    in.Fail("rolling.time_step_s", fmt::format("{:.12g} s saved", dt),
            fmt::format("the recomputed stable step {:.12g} s", m.dt));
  const std::vector<std::int64_t> steps = in.GetInts("rolling.steps");
  if (steps.size() != 4 || steps[0] != m.settle_steps || steps[1] != m.record_steps ||
      steps[2] != m.sample_every || steps[3] < 1 || steps[3] > m.settle_steps + m.record_steps)
    in.Fail("rolling.steps", "other settling, recording or sample counts",
            fmt::format("{} settling and {} recorded steps, sampled every {} (the same run "
                        "length and run.time_step_s)",
                        m.settle_steps, m.record_steps, m.sample_every));
  m.dt = dt;
  m.result.time_step_s = dt;
  m.done = static_cast<int>(steps[3]);
  m.done_at_start = m.done;
  m.integrator->Load(in);
  const std::size_t nodes = m.result.footprint.contact.nodes.size();
  const std::size_t points = m.result.footprint.contact.HistorySize();
  m.now.history = GetHistory(in, "rolling.history", points);
  const std::vector<double> heave = in.GetDoubles("rolling.heave", 2);
  m.now.height_m = heave[0];
  m.now.heave_velocity = heave[1];
  m.now.last = GetEvaluation(in, nodes, points, m.tire.model.DofCount());
  m.external_forces_N = in.GetVectors3("rolling.external_forces_N");
  if (!m.external_forces_N.empty() && m.external_forces_N.size() != m.tire.model.nodes_m.size())
    in.Fail("rolling.external_forces_N", fmt::format("{} entries", m.external_forces_N.size()),
            fmt::format("one per model node ({}) or none", m.tire.model.nodes_m.size()));
  const std::vector<double> samples = in.GetDoubles("rolling.samples");
  constexpr std::size_t kPerSample = 12;
  if (samples.size() % kPerSample != 0)
    in.Fail("rolling.samples", fmt::format("{} numbers", samples.size()),
            "12 per sample (time, 7 contact resultants, ω, torque, pavement height, balance)");
  m.result.samples.clear();
  for (std::size_t k = 0; k < samples.size(); k += kPerSample) {
    RollingSample s;
    s.time_s = samples[k];
    s.contact = ResultantsAt(&samples[k + 1]);
    s.hub_omega_rad_s = samples[k + 8];
    s.hub_torque_N_m = samples[k + 9];
    s.pavement_height_m = samples[k + 10];
    s.energy_balance = samples[k + 11];
    m.result.samples.push_back(s);
  }
  m.result.mean_force_N = in.GetVector3("rolling.force_sum_N");
  const std::vector<double> sums = in.GetDoubles("rolling.sums", 5);
  m.result.settle_s = sums[0];
  m.result.mean_moment_z_Nm = sums[1];
  m.omega_sum = sums[2];
  m.fz_min = sums[3];
  m.fz_max = sums[4];
}

RollingResult Roll(const structure::TireStructure& tire, const pavement::Surface& surface,
                   const RollingSetup& setup, const RollingOptions& options,
                   const RollingProgress& progress, const RollingObserver& observer) {
  RollingRun run(tire, surface, setup, options, progress);
  while (run.StepsDone() < run.TotalSteps()) {
    run.Step();
    if (observer) observer(run.Frame());
    run.Accept();
  }
  return run.Finish();
}

}  // namespace tpn::contact
