#include "fsi/coupled_run.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <numbers>
#include <optional>

#include "core/error.hpp"
#include "core/timing.hpp"
#include "fsi/air_model.hpp"
#include "fsi/checkpoint.hpp"
#include "fsi/rolling_surface.hpp"
#include "fsi/tire_body.hpp"
#include "graph/step_graph.hpp"
#include "io/archive.hpp"
#include "pavement/surface.hpp"
#include "structure/tire_structure.hpp"

namespace tpn::fsi {

namespace {

// Half the length of the flat patch of a loaded body: the largest |x| of the vertices within
// 1 mm of its lowest point.
double PatchHalfLength_m(const fluid::BodySurface& body) {
  double z_min = 1e9;
  for (const auto& v : body.vertices_m) z_min = std::min(z_min, v.z());
  double half = 0.0;
  for (const auto& v : body.vertices_m)
    if (v.z() < z_min + 1e-3) half = std::max(half, std::abs(v.x()));
  return half;
}

// The options that shape the run, as the checkpoint records them (a resumed run must be asked
// for the same). Doubles at 17 digits: the text compares equal only for the same values.
std::string RunOptionsText(const CoupledRunOptions& o, const contact::RollingOptions& ro,
                           double structure_settle_revolutions, const core::Case& c) {
  const CouplingOptions& k = o.coupling;
  return fmt::format(
      "coupling = {}; fsi_max_iterations = {}; fsi_stress_tolerance = {:.17g}; "
      "fsi_displacement_tolerance = {:.17g}; acceleration = {}; initial_relaxation = {:.17g}; "
      "reuse_steps = {}; continue_unconverged = {}; settle_revolutions = {:.17g}; "
      "revolutions = {:.17g}; snapshots = {}; preset = {}; fmax_Hz = {:.17g}; spl_map = {}; "
      "structure_settle_revolutions = {:.17g}",
      o.mode == CouplingMode::kTwoWay ? "two-way" : "one-way", k.max_iterations, k.stress_tolerance,
      k.displacement_tolerance, static_cast<int>(k.acceleration), k.initial_relaxation,
      k.reuse_steps, o.continue_unconverged, ro.settle_revolutions, ro.revolutions, o.snapshots,
      static_cast<int>(c.mesh.preset), c.run.fmax_Hz, c.output.spl_map,
      structure_settle_revolutions);
}

// What a checkpoint holds besides its header, in the order written (fsi/checkpoint.hpp).
struct CheckpointParts {
  double axle_height_m = 0;
  double t0_s = 0;
  int air_steps_per_structure_step = 0;
  const RollingSurface* surface = nullptr;  // the slot of the last structure step
  double surface_time_s = 0;
  const contact::RollingRun* rolling = nullptr;
  const AirModel* air = nullptr;
  const InterfaceCoupling* coupler = nullptr;  // two-way
};

void WriteCheckpoint(const std::filesystem::path& file, const CheckpointHeader& header,
                     const CheckpointParts& p) {
  io::ArchiveWriter out{std::string(kCheckpointKind)};
  PutCheckpointHeader(out, header);
  out.PutDoubles("run.frame", std::vector<double>{p.axle_height_m, p.t0_s, p.surface_time_s});
  out.PutInt("run.air_steps_per_structure_step", p.air_steps_per_structure_step);
  p.surface->Save(out);
  p.rolling->Save(out);
  p.air->Save(out);
  out.PutBool("run.two_way", p.coupler != nullptr);
  if (p.coupler != nullptr) p.coupler->Save(out);
  out.WriteTo(file);
}

}  // namespace

CoupledRunOptions CoupledRunOptionsFromCase(const core::Case& c) {
  CoupledRunOptions o;
  o.mode =
      c.run.coupling == core::Coupling::kTwoWay ? CouplingMode::kTwoWay : CouplingMode::kOneWay;
  o.coupling.max_iterations = c.run.fsi_max_iterations;
  o.coupling.stress_tolerance = c.run.fsi_tolerance;
  o.coupling.displacement_tolerance = c.run.fsi_tolerance;
  o.continue_unconverged = c.run.on_fsi_failure == core::OnFailure::kContinue;
  return o;
}

std::vector<double> ElementPassingTones_Hz(int circumferential_divisions, double omega_rad_s,
                                           double fmax_Hz) {
  std::vector<double> tones;
  const double f = circumferential_divisions * omega_rad_s / (2.0 * std::numbers::pi);
  for (int k = 1; circumferential_divisions > 0 && f > 0 && k * f <= 1.2 * fmax_Hz && k <= 50; ++k)
    tones.push_back(k * f);
  return tones;
}

CoupledRunResult RunCoupled(const core::Case& c, const CoupledRunOptions& options,
                            const AirProgress& progress) {
  const auto start = core::Clock::now();
  const auto say = [&](const std::string& line) {
    if (progress) progress(line);
  };
  if (std::string why; !options.coupling.IsValid(&why)) {
    core::InputErrorInfo info;
    info.file = c.source_file.string();
    info.problem = "coupling options: " + why;
    throw core::InputError(info);
  }
  if (options.checkpoint_every_steps < 0 ||
      (options.checkpoint_every_steps > 0 && options.checkpoint_dir.empty()))
    throw core::InputError(core::ValueError(
        "checkpoint_every_steps", static_cast<double>(options.checkpoint_every_steps),
        "needs a checkpoint folder and a count ≥ 0", "0 (none), or N > 0 with checkpoint_dir"));
  const bool two_way = options.mode == CouplingMode::kTwoWay;
  CoupledRunResult result;
  result.mode = options.mode;
  contact::RollingOptions ro = contact::RollingOptionsOf(c);
  if (options.settle_revolutions >= 0) ro.settle_revolutions = options.settle_revolutions;
  if (options.revolutions >= 0) ro.revolutions = options.revolutions;
  const double structure_settle_revolutions = options.structure_settle_revolutions >= 0
                                                  ? options.structure_settle_revolutions
                                                  : c.run.structure_settle_revolutions;
  if (!(structure_settle_revolutions <= 100.0))
    throw core::InputError(core::ValueError("structure_settle_revolutions",
                                            structure_settle_revolutions, "out of range",
                                            "0 to 100 revolutions"));
  const double air_settle_revolutions = ro.settle_revolutions;
  // The structure's settling is both: alone, then with the air.
  ro.settle_revolutions += structure_settle_revolutions;
  // The checkpoint's header, and the checkpoint to resume from, checked before any work.
  CheckpointHeader header = MakeCheckpointHeader(
      c, RunOptionsText(options, ro, structure_settle_revolutions, c), options.checkpoint_labels);
  std::optional<io::ArchiveReader> resume;
  int first_step = 2;  // the first step fired by the graph (the first is taken below)
  if (!options.resume_from.empty()) {
    resume.emplace(options.resume_from, kCheckpointKind);
    const CheckpointHeader saved = GetCheckpointHeader(*resume);
    CheckCheckpointMatches(saved, header, *resume);
    first_step = saved.step + 1;
    say(fmt::format("resuming from {}: step {} of {}, t = {:.6f} s simulated{}",
                    options.resume_from.string(), saved.step, saved.total_steps, saved.time_s,
                    saved.after_failure ? " (the last converged step before a failure)" : ""));
  }
  const structure::TireStructure tire = structure::BuildTireStructure(c);
  result.circumferential_divisions = tire.mesh.circumferential_divisions;
  const int model_nodes = static_cast<int>(tire.model.nodes_m.size());
  const pavement::Surface surface =
      pavement::SurfaceFromCase(c.pavement, c.source_file.parent_path());
  const contact::RollingSetup setup = contact::SetupFromCase(c.operating);
  const double revolution_s = 2.0 * std::numbers::pi *
                              c.tire_spec.geometry.effective_rolling_radius_m /
                              std::max(setup.speed_m_s, 1e-9);
  say(fmt::format(
      "coupled run, {}: {}{:.2f} + {:.2f} revolutions",
      two_way ? fmt::format("two-way (Eq 4.17–4.20, ≤ {} iterations, ε = {:g})",
                            options.coupling.max_iterations, options.coupling.stress_tolerance)
              : "one-way: the structure drives the air",
      structure_settle_revolutions > 0
          ? fmt::format("{:.2f} of the structure alone + ", structure_settle_revolutions)
          : "",
      air_settle_revolutions, ro.revolutions));
  contact::RollingRun rolling(tire, surface, setup, ro, progress);
  const structure::ExplicitIntegrator& in = rolling.Integrator();
  // The structure's steps alone, before the air starts.
  const int alone_steps =
      std::min(rolling.SettleSteps(),
               static_cast<int>(std::ceil(structure_settle_revolutions *
                                          rolling.RevolutionTime_s() / rolling.TimeStep_s())));

  // The first step of rolling: the loaded shape the air keeps (also after the structure's steps
  // alone, so that the air's domain and body do not depend on them), and the air itself. Two
  // buffers of the surface: one-way, the structure fills one while the air reads the other.
  std::array<std::optional<RollingSurface>, 2> slots;
  std::array<double, 2> slot_time_s{};
  double t0 = 0.0;
  double axle_height = 0.0;
  if (resume) {
    const std::vector<double> frame = resume->GetDoubles("run.frame", 3);
    axle_height = frame[0];
    t0 = frame[1];
    slot_time_s = {frame[2], frame[2]};
    result.air_steps_per_structure_step = resume->GetInt32("run.air_steps_per_structure_step");
    slots[0].emplace(RollingSurface::Load(tire.mesh, *resume));
    rolling.Load(*resume);
  } else {
    rolling.Step();
    axle_height = -rolling.Frame().pavement_height_m;
    slots[0].emplace(tire.mesh, in.State(), axle_height, in.Hub().angle_rad);
    if (alone_steps > 0) {
      const auto begin = core::Clock::now();
      rolling.Accept();
      for (int s = 1; s < alone_steps; ++s) {
        rolling.Step();
        rolling.Accept();
      }
      say(fmt::format("structure alone: {} steps, t = {:.4f} s, {:.1f} s; the air starts now",
                      alone_steps, in.Time(), core::SecondsSince(begin)));
      rolling.Step();
      first_step += alone_steps;  // a checkpoint's step count already holds them
    }
    t0 = in.Time() - in.TimeStep();
  }
  slots[1].emplace(*slots[0]);
  const auto sample = [&](int slot) {
    slots[static_cast<std::size_t>(slot)]->Sample(in.State(), in.Velocities(),
                                                  in.AngularVelocities(), in.Accelerations(),
                                                  in.Hub().angle_rad);
    slot_time_s[static_cast<std::size_t>(slot)] = in.Time() - t0;
  };
  std::unique_ptr<AirModel> air;
  {
    const fluid::BodySurface& body = slots[0]->Body();
    AirModelSchedule schedule;
    schedule.revolution_s = revolution_s;
    schedule.record_start_s = air_settle_revolutions * revolution_s;
    schedule.end_s = schedule.record_start_s + ro.revolutions * revolution_s;
    schedule.snapshots = options.snapshots;
    schedule.progress_interval_s = options.progress_interval_s;
    result.air.revolution_s = revolution_s;
    result.air.omega_rad_s = setup.speed_m_s / c.tire_spec.geometry.effective_rolling_radius_m;
    air = std::make_unique<AirModel>(c, body,
                                     TireEnvelopeOf(body, axle_height, PatchHalfLength_m(body)),
                                     schedule, progress, result.air);
  }
  const auto air_to = [&](int slot, bool marked) {
    const auto s = static_cast<std::size_t>(slot);
    if (marked) air->Rewind();
    air->UpdateBody(slots[s]->Body());
    const int before = result.air.steps;
    air->AdvanceTrial(slot_time_s[s]);
    result.air_steps_per_structure_step =
        std::max(result.air_steps_per_structure_step, result.air.steps - before);
  };
  InterfaceCoupling coupler(options.coupling);
  if (resume) {
    air->Load(*resume);
    if (resume->GetBool("run.two_way") != two_way)
      resume->Fail("run.two_way", "saved with the other coupling", "the same run.coupling");
    if (two_way) coupler.Load(*resume);
    if (!resume->AtEnd())
      resume->Fail("", "has values after the last one this tpn reads", "a checkpoint of this tpn");
    resume.reset();
  } else {
    sample(0);
    air_to(0, false);
    air->CommitSamples();
    air->RegridIfDue();
    rolling.Accept();
  }

  // The remaining steps, each a firing of the step graph.
  const int total_steps = rolling.TotalSteps();
  int step = first_step;  // the structure's step being taken
  const auto checkpoint = [&](int done, bool after_failure) {
    const auto begin = core::Clock::now();
    header.step = done;
    header.total_steps = total_steps;
    header.time_s = in.Time();
    header.after_failure = after_failure;
    // One-way the slot of the last step holds its sample; two-way there is one slot.
    const int slot = two_way ? 0 : done % 2;
    CheckpointParts parts;
    parts.axle_height_m = axle_height;
    parts.t0_s = t0;
    parts.air_steps_per_structure_step = result.air_steps_per_structure_step;
    parts.surface = &*slots[static_cast<std::size_t>(slot)];
    parts.surface_time_s = slot_time_s[static_cast<std::size_t>(slot)];
    parts.rolling = &rolling;
    parts.air = air.get();
    parts.coupler = two_way ? &coupler : nullptr;
    const std::filesystem::path file = options.checkpoint_dir / kCheckpointFileName;
    WriteCheckpoint(file, header, parts);
    say(fmt::format("checkpoint: step {} of {}, t = {:.6f} s → {} ({:.1f} MB, {:.2f} s)", done,
                    total_steps, in.Time(), file.string(),
                    static_cast<double>(std::filesystem::file_size(file)) / 1e6,
                    core::SecondsSince(begin)));
  };
  const auto flatten = [](const std::vector<Eigen::Vector3d>& v) {
    Eigen::VectorXd x(3 * static_cast<Eigen::Index>(v.size()));
    for (std::size_t i = 0; i < v.size(); ++i)
      x.segment<3>(3 * static_cast<Eigen::Index>(i)) = v[i];
    return x;
  };
  const auto unflatten = [](const Eigen::VectorXd& x) {
    std::vector<Eigen::Vector3d> v(static_cast<std::size_t>(x.size() / 3));
    for (std::size_t i = 0; i < v.size(); ++i)
      v[i] = x.segment<3>(3 * static_cast<Eigen::Index>(i));
    return v;
  };
  auto last_coupling_log = core::Clock::now();
  graph::StepTasks tasks;
  tasks.microphones = [&] { air->CommitSamples(); };
  tasks.remesh = [&] { air->RegridIfDue(); };
  tasks.output = [&] { rolling.Accept(); };
  if (!two_way) {
    tasks.structure = [&] { rolling.Step(); };
    tasks.surface = [&] { sample(step % 2); };
    tasks.air = [&] { air_to((step - 1) % 2, false); };
  } else {
    tasks.coupling = [&] {
      // Eq 4.17–4.18 on the interface: d = the vertices' velocities, τ = the air's loads on
      // them. Both solvers start every iteration from their marked states.
      const CouplingStatistics before = coupler.statistics();
      rolling.Mark();
      air->Mark();
      const double hub_angle_rad = in.Hub().angle_rad;
      const double t_next_s = in.Time() + in.TimeStep() - t0;
      RollingSurface& surf = *slots[0];
      const InterfaceCoupling::FluidSolve fluid = [&](const Eigen::VectorXd& d) {
        surf.SetVelocities(unflatten(d));
        slot_time_s[0] = t_next_s;
        air_to(0, true);
        return flatten(air->VertexForces_N());
      };
      const InterfaceCoupling::StructureSolve structure = [&](const Eigen::VectorXd& traction) {
        rolling.Rewind();
        rolling.SetExternalForces(surf.NodeLoads(unflatten(traction), hub_angle_rad, model_nodes));
        rolling.Step();
        sample(0);
        return flatten(surf.Body().velocities_m_s);
      };
      Eigen::VectorXd d = flatten(surf.Body().velocities_m_s);  // the last step's: the predictor
      Eigen::VectorXd traction;
      const CouplingStepReport report = coupler.Step(fluid, structure, d, traction);
      if (!report.converged) {
        const std::string what = fmt::format(
            "two-way coupling not converged in step {} (t = {:.6f} s) after {} iterations "
            "(run.fsi_max_iterations): r_τ = {:.3g}, r_d = {:.3g} against {:g} (run.fsi_tolerance, "
            "Eq 4.19–4.20)",
            step, t_next_s, report.iterations, report.stress_residual, report.displacement_residual,
            options.coupling.stress_tolerance);
        if (!options.continue_unconverged) {
          std::string kept;
          if (!options.checkpoint_dir.empty()) {
            // Back to the last converged step: the marked states, its surface sample, and the
            // coupler without the failed attempt (checkpoint.hpp).
            rolling.Rewind();
            air->Rewind();
            sample(0);
            coupler.Forget(before);
            checkpoint(step - 1, true);
            kept = fmt::format("; its state is in {}",
                               (options.checkpoint_dir / kCheckpointFileName).string());
          }
          throw core::NumericalError(
              what + fmt::format("; the run stops at the last converged step, t = "
                                 "{:.6f} s{} (run.on_fsi_failure = \"continue\" goes on)",
                                 t_next_s - in.TimeStep(), kept));
        }
        if (coupler.statistics().not_converged <= 3) say("warning: " + what + "; going on");
      }
      // The iterations logged with the progress: this step's and the run's so far.
      if (core::SecondsSince(last_coupling_log) > options.progress_interval_s) {
        last_coupling_log = core::Clock::now();
        const CouplingStatistics& st = coupler.statistics();
        say(fmt::format(
            "coupling: step {} of {}, {} iterations (r_τ = {:.2g}, r_d = {:.2g}); {:.2f} per "
            "step so far, most {}, {} not converged",
            step, total_steps, report.iterations, report.stress_residual,
            report.displacement_residual, st.MeanIterations(), st.most_iterations,
            st.not_converged));
      }
    };
  }
  graph::StepGraph graph(two_way ? graph::Pipeline::kTwoWay : graph::Pipeline::kOneWay, tasks);
  const int every = options.checkpoint_every_steps;
  for (step = first_step; step <= total_steps; ++step) {
    graph.Fire();
    if (every > 0 && step % every == 0 && step < total_steps) checkpoint(step, false);
  }
  result.graph_steps = (first_step - 2 - alone_steps) + graph.Fired();
  if (!two_way) {
    // The air catches up with the last step.
    air_to((total_steps) % 2, false);
    air->CommitSamples();
    air->RegridIfDue();
  }
  air->Finish();
  result.coupling = coupler.statistics();
  if (two_way)
    say(fmt::format("two-way coupling: {:.2f} iterations per step (most {}), {} not converged",
                    result.coupling.MeanIterations(), result.coupling.most_iterations,
                    result.coupling.not_converged));
  result.rolling = rolling.Finish();
  result.air.deflection_m = result.rolling.footprint.footprints.front().deflection_m;
  result.air.patch_length_m = result.rolling.footprint.footprints.front().patch.length_m;
  result.air.patch_width_m = result.rolling.footprint.footprints.front().patch.width_m;
  result.total_s = core::SecondsSince(start);
  return result;
}

}  // namespace tpn::fsi
