#include "fsi/coupled_run.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <numbers>
#include <optional>

#include "core/timing.hpp"
#include "fsi/air_model.hpp"
#include "fsi/rolling_surface.hpp"
#include "fsi/tire_body.hpp"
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

CoupledRunResult RunCoupled(const core::Case& c, const CoupledRunOptions& options,
                            const AirProgress& progress) {
  const auto start = core::Clock::now();
  const auto say = [&](const std::string& line) {
    if (progress) progress(line);
  };
  CoupledRunResult result;
  const structure::TireStructure tire = structure::BuildTireStructure(c);
  result.circumferential_divisions = tire.mesh.circumferential_divisions;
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

  std::optional<RollingSurface> tire_surface;
  std::unique_ptr<AirModel> air;
  double t0 = 0.0;
  const contact::RollingObserver observer = [&](const contact::RollingFrame& f) {
    const auto& in = f.integrator;
    if (!air) {
      // The first step of rolling: the loaded shape the air keeps, and the air itself.
      t0 = in.Time() - in.TimeStep();
      const double axle_height = -f.pavement_height_m;
      tire_surface.emplace(tire.mesh, in.State(), axle_height, in.Hub().angle_rad);
      const fluid::BodySurface& body = tire_surface->Body();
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
    tire_surface->Sample(in.State(), in.Velocities(), in.AngularVelocities(), in.Accelerations(),
                         in.Hub().angle_rad);
    air->UpdateBody(tire_surface->Body());
    const int before = result.air.steps;
    air->AdvanceTo(in.Time() - t0);
    result.air_steps_per_structure_step =
        std::max(result.air_steps_per_structure_step, result.air.steps - before);
  };
  say(
      fmt::format("coupled run, one-way: the structure drives the air; {:.2f} + {:.2f} "
                  "revolutions",
                  ro.settle_revolutions, ro.revolutions));
  result.rolling = contact::Roll(tire, surface, setup, ro, progress, observer);
  if (air) air->Finish();
  result.air.deflection_m = result.rolling.footprint.footprints.front().deflection_m;
  result.air.patch_length_m = result.rolling.footprint.footprints.front().patch.length_m;
  result.air.patch_width_m = result.rolling.footprint.footprints.front().patch.width_m;
  result.total_s = core::SecondsSince(start);
  return result;
}

}  // namespace tpn::fsi
