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
#include "fsi/rolling_surface.hpp"
#include "fsi/tire_body.hpp"
#include "graph/step_graph.hpp"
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
  const bool two_way = options.mode == CouplingMode::kTwoWay;
  CoupledRunResult result;
  result.mode = options.mode;
  const structure::TireStructure tire = structure::BuildTireStructure(c);
  result.circumferential_divisions = tire.mesh.circumferential_divisions;
  const int model_nodes = static_cast<int>(tire.model.nodes_m.size());
  const pavement::Surface surface =
      pavement::SurfaceFromCase(c.pavement, c.source_file.parent_path());
  contact::RollingOptions ro;
  ro.footprint.contact.friction = c.operating.friction;
  ro.settle_revolutions =
      options.settle_revolutions >= 0 ? options.settle_revolutions : c.run.settle_revolutions;
  ro.revolutions = options.revolutions >= 0 ? options.revolutions : c.run.revolutions;
  ro.sample_interval_s = c.run.time_step_s;
  const contact::RollingSetup setup = contact::SetupFromCase(c.operating);
  const double revolution_s = 2.0 * std::numbers::pi *
                              c.tire_spec.geometry.effective_rolling_radius_m /
                              std::max(setup.speed_m_s, 1e-9);
  say(fmt::format(
      "coupled run, {}: {:.2f} + {:.2f} revolutions",
      two_way ? fmt::format("two-way (Eq 4.17–4.20, ≤ {} iterations, ε = {:g})",
                            options.coupling.max_iterations, options.coupling.stress_tolerance)
              : "one-way: the structure drives the air",
      ro.settle_revolutions, ro.revolutions));
  contact::RollingRun rolling(tire, surface, setup, ro, progress);
  const structure::ExplicitIntegrator& in = rolling.Integrator();

  // The first step of rolling: the loaded shape the air keeps, and the air itself.
  rolling.Step();
  const double t0 = in.Time() - in.TimeStep();
  const double axle_height = -rolling.Frame().pavement_height_m;
  // Two buffers of the surface: one-way, the structure fills one while the air reads the other.
  std::array<std::optional<RollingSurface>, 2> slots;
  std::array<double, 2> slot_time_s{};
  slots[0].emplace(tire.mesh, in.State(), axle_height, in.Hub().angle_rad);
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
    schedule.record_start_s = ro.settle_revolutions * revolution_s;
    schedule.end_s = schedule.record_start_s + ro.revolutions * revolution_s;
    schedule.snapshots = options.snapshots;
    schedule.progress_interval_s = options.progress_interval_s;
    result.air.revolution_s = revolution_s;
    result.air.omega_rad_s = setup.speed_m_s / c.tire_spec.geometry.effective_rolling_radius_m;
    air = std::make_unique<AirModel>(c, body,
                                     TireEnvelopeOf(body, axle_height, PatchHalfLength_m(body)),
                                     schedule, progress, result.air);
  }
  sample(0);
  const auto air_to = [&](int slot, bool marked) {
    const auto s = static_cast<std::size_t>(slot);
    if (marked) air->Rewind();
    air->UpdateBody(slots[s]->Body());
    const int before = result.air.steps;
    air->AdvanceTrial(slot_time_s[s]);
    result.air_steps_per_structure_step =
        std::max(result.air_steps_per_structure_step, result.air.steps - before);
  };
  air_to(0, false);
  air->CommitSamples();
  air->RegridIfDue();
  rolling.Accept();

  // The remaining steps, each a firing of the step graph.
  const int total_steps = rolling.TotalSteps();
  int step = 1;  // the structure's step being taken
  InterfaceCoupling coupler(options.coupling);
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
        if (!options.continue_unconverged)
          throw core::NumericalError(
              what + fmt::format("; the run stops at the last converged step, t = "
                                 "{:.6f} s (run.on_fsi_failure = \"continue\" goes on)",
                                 t_next_s - in.TimeStep()));
        if (coupler.statistics().not_converged <= 3) say("warning: " + what + "; going on");
      }
    };
  }
  graph::StepGraph graph(two_way ? graph::Pipeline::kTwoWay : graph::Pipeline::kOneWay, tasks);
  for (step = 2; step <= total_steps; ++step) graph.Fire();
  result.graph_steps = graph.Fired();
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
