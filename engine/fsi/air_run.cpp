#include "fsi/air_run.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <numbers>

#include "contact/footprint.hpp"
#include "contact/rolling.hpp"
#include "core/error.hpp"
#include "core/timing.hpp"
#include "fluid/immersed.hpp"
#include "fsi/air_model.hpp"
#include "fsi/tire_body.hpp"
#include "pavement/surface.hpp"
#include "structure/tire_structure.hpp"

namespace tpn::fsi {

AirRunResult RunAir(const core::Case& c, const AirRunOptions& options,
                    const AirProgress& progress) {
  const auto say = [&](const std::string& line) {
    if (progress) progress(line);
  };
  AirRunResult result;
  // 1. The tire's shape.
  const auto shape_start = core::Clock::now();
  const structure::TireStructure tire = structure::BuildTireStructure(c);
  structure::ShellState state =
      structure::ShellState::AtRest(static_cast<int>(tire.mesh.nodes_m.size()));
  double axle_height = 0.0;
  double patch_half_length = 0.0;
  if (options.on_road) {
    contact::FootprintOptions fo;
    fo.contact = contact::ContactOptionsOf(c);
    const pavement::Surface surface =
        pavement::SurfaceFromCase(c.pavement, c.source_file.parent_path());
    const contact::FootprintRun run = contact::SolveFootprints(
        tire, surface, {c.operating.load_N}, fo, [&](const std::string& l) { say(l); });
    const contact::Footprint& f = run.footprints.front();
    state = f.state;
    axle_height = -f.pavement_height_m;
    patch_half_length = 0.5 * f.patch.length_m;
    result.deflection_m = f.deflection_m;
    result.patch_length_m = f.patch.length_m;
    result.patch_width_m = f.patch.width_m;
  } else {
    double r = 0.0;
    const fluid::BodySurface rest = TireBody(tire.mesh, state, 0.0);
    for (const auto& v : rest.vertices_m) r = std::max(r, -v.z());
    axle_height = r + options.lift_m;
  }
  // The shell state has the hub node too; TireBody reads the mesh nodes only.
  fluid::BodySurface body = TireBody(tire.mesh, state, axle_height);
  const double r_e = c.tire_spec.geometry.effective_rolling_radius_m;
  result.omega_rad_s = c.operating.speed_m_s / r_e;
  result.revolution_s = 2.0 * std::numbers::pi / std::max(result.omega_rad_s, 1e-9);
  SetRigidRolling(body, axle_height, result.omega_rad_s);
  const acoustics::TireEnvelope envelope = TireEnvelopeOf(body, axle_height, patch_half_length);
  result.shape_s = core::SecondsSince(shape_start);

  // 2. The air, stepped to the end of the recording.
  const double settle_rev =
      options.settle_revolutions >= 0 ? options.settle_revolutions : c.run.settle_revolutions;
  const double record_rev = options.revolutions >= 0 ? options.revolutions : c.run.revolutions;
  AirModelSchedule schedule;
  schedule.revolution_s = result.revolution_s;
  schedule.record_start_s = settle_rev * result.revolution_s;
  schedule.end_s = schedule.record_start_s + record_rev * result.revolution_s;
  schedule.snapshots = options.snapshots;
  schedule.progress_interval_s = options.progress_interval_s;
  AirModel air(c, std::move(body), envelope, schedule, progress, result);
  air.AdvanceTo(schedule.end_s);
  air.Finish();
  return result;
}

}  // namespace tpn::fsi
