#include "fsi/air_run.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <numbers>

#include "contact/footprint.hpp"
#include "core/error.hpp"
#include "core/timing.hpp"
#include "fluid/immersed.hpp"
#include "fsi/tire_body.hpp"
#include "pavement/surface.hpp"
#include "structure/tire_structure.hpp"

namespace tpn::fsi {

namespace {

acoustics::TireEnvelope EnvelopeOf(const fluid::BodySurface& body, double axle_height_m,
                                   double patch_half_length_m) {
  acoustics::TireEnvelope e;
  double r = 0.0, ylo = 1e9, yhi = -1e9;
  for (const auto& v : body.vertices_m) {
    r = std::max(r, std::hypot(v.x(), v.z() - axle_height_m));
    ylo = std::min(ylo, v.y());
    yhi = std::max(yhi, v.y());
  }
  e.outer_radius_m = r;
  e.section_width_m = yhi - ylo;
  e.centre_y_m = 0.5 * (ylo + yhi);
  e.axle_height_m = std::min(axle_height_m, r);
  e.patch_half_length_m = patch_half_length_m > 0 ? patch_half_length_m : 0.01;
  return e;
}

AirSnapshot Snapshot(const fluid::Solver& s) {
  const fluid::Grid& g = s.grid();
  AirSnapshot snap;
  snap.time_s = s.Time_s();
  for (int a = 0; a < 3; ++a)
    for (int i = 0; i < g.Cells(a); ++i)
      snap.centres_m[static_cast<std::size_t>(a)].push_back(
          g.axes[static_cast<std::size_t>(a)].Centre_m(i));
  for (int k = 0; k < g.Cells(2); ++k)
    for (int j = 0; j < g.Cells(1); ++j)
      for (int i = 0; i < g.Cells(0); ++i) {
        const std::size_t p = g.Index(i, j, k);
        snap.pressure_Pa.push_back(s.Pressure_Pa(p));
        snap.velocity_m_s.push_back(s.Velocity_m_s(p));
        snap.kind.push_back(static_cast<int>(s.cell_kinds()[p]));
      }
  return snap;
}

}  // namespace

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
    fo.contact.friction = c.operating.friction;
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
  result.envelope = EnvelopeOf(body, axle_height, patch_half_length);
  result.shape_s = core::SecondsSince(shape_start);

  // 2. Probes and the domain.
  result.probes = acoustics::PlaceMicrophones(c.microphones, result.envelope);
  for (auto& p : acoustics::ThesisCollectionPoints(result.envelope)) result.probes.push_back(p);
  result.domain = AirDomainFor(c, result.envelope, result.probes);
  const AirDomain& d = result.domain;
  fluid::Grid grid = InitialAirGrid(d, c.source_file.string());
  const pavement::PavementMotion motion = pavement::MotionFromCase(c.operating);
  const fluid::SolverOptions solver_options = AirSolverOptions(c, d, motion);
  auto solver = std::make_unique<fluid::Solver>(std::move(grid), solver_options);
  auto immersed = std::make_unique<fluid::ImmersedBody>(*solver, body);
  result.body_build_s += immersed->statistics().last_build_s;
  say(
      fmt::format("air: {} cells ({} × {} × {}), h = {:.1f} mm in Ω_i (λ/10 at {:g} Hz), body {} "
                  "solid / {} ghost cells, build {:.2f} s",
                  solver->grid().CellCount(), solver->grid().Cells(0), solver->grid().Cells(1),
                  solver->grid().Cells(2), 1e3 * d.wave_spacing_m, d.fmax_Hz,
                  immersed->statistics().solid_cells, immersed->statistics().ghost_cells,
                  immersed->statistics().last_build_s));

  acoustics::ProbeRecorderOptions ro;
  ro.sample_rate_Hz = c.output.probe_sample_rate_Hz;
  result.recorder.emplace(result.probes, ro);
  if (c.output.spl_map) {
    acoustics::SplMapOptions so = acoustics::DefaultSplMap(result.envelope);
    so.height_m = c.output.spl_map_height_m;
    so.spacing_m = c.output.spl_map_spacing_m;
    so.x_min_m = std::max(so.x_min_m, d.tire_lo_m.x());  // inside the grid, outside the sponge
    so.x_max_m = std::min(so.x_max_m, d.tire_hi_m.x());
    so.y_min_m = std::max(so.y_min_m, d.tire_lo_m.y());
    so.y_max_m = std::min(so.y_max_m, d.tire_hi_m.y());
    result.spl_map.emplace(so, result.envelope);
  }

  // 3. Time stepping.
  const double settle_rev =
      options.settle_revolutions >= 0 ? options.settle_revolutions : c.run.settle_revolutions;
  const double record_rev = options.revolutions >= 0 ? options.revolutions : c.run.revolutions;
  const double t_settle = settle_rev * result.revolution_s;
  const double t_end = t_settle + record_rev * result.revolution_s;
  double next_regrid = result.revolution_s / 8.0;
  const double regrid_interval = c.mesh.air_adapt_interval_revolutions * result.revolution_s;
  const double snapshot_interval =
      options.snapshots > 0 ? (t_end - t_settle) / options.snapshots : 0.0;
  double next_snapshot = t_settle;
  const auto air_start = core::Clock::now();
  auto last_report = air_start;
  double dt = solver->StableStep();
  std::vector<double> pressures(result.probes.size());
  std::vector<double> map_pressures;
  int steps_since_dt = 0;
  while (solver->Time_s() < t_end - 1e-12) {
    if (++steps_since_dt >= 20) {
      dt = solver->StableStep();
      steps_since_dt = 0;
    }
    const double step = std::min(dt, t_end - solver->Time_s());
    solver->Step(step);
    ++result.steps;
    const double t = solver->Time_s();
    if (t >= t_settle) {
      for (std::size_t p = 0; p < result.probes.size(); ++p)
        pressures[p] = solver->InterpolatePressure_Pa(result.probes[p].position_m);
      result.recorder->Record(t, pressures);
      if (result.spl_map) {
        const auto& pts = result.spl_map->Points();
        map_pressures.resize(pts.size());
        for (std::size_t q = 0; q < pts.size(); ++q)
          map_pressures[q] =
              result.spl_map->InsideTire()[q] ? 0.0 : solver->InterpolatePressure_Pa(pts[q]);
        result.spl_map->Accumulate(map_pressures, step);
      }
      if (options.snapshots > 0 && t >= next_snapshot) {
        result.snapshots.push_back(Snapshot(*solver));
        next_snapshot += snapshot_interval;
      }
    }
    if (result.steps % 50 == 0) result.forces.push_back({t, immersed->Force_N()});
    // Regrids while settling end 0.1 revolution before the recording, so that the last
    // transfer's click (ρ and ρU interpolated onto the new grid, the body's staircase redrawn) has
    // left through the sponge: one regrid at 70 km/h on the quick grid puts ≈ 10 Pa rms at the
    // CPX microphone for a tenth of a revolution, against < 0.1 Pa without regrids.
    if (next_regrid > 0 && !c.mesh.air_adapt_while_recording &&
        next_regrid > t_settle - 0.1 * result.revolution_s)
      next_regrid = -1.0;
    if (next_regrid > 0 && t >= next_regrid) {
      RegridReport report;
      fluid::Grid adapted = AdaptAirGrid(*solver, d, c.mesh.air_indicator, &report);
      auto next = std::make_unique<fluid::Solver>(std::move(adapted), solver_options);
      TransferAirState(*solver, *next);
      immersed.reset();
      solver = std::move(next);
      immersed = std::make_unique<fluid::ImmersedBody>(*solver, body);
      result.body_build_s += immersed->statistics().last_build_s;
      report.seconds += immersed->statistics().last_build_s;
      say(fmt::format(
          "regrid at t = {:.4f} s: {} → {} cells, {} iterations of the h_ep search, "
          "h_ep = {:.1f} mm{}, {:.2f} s",
          report.time_s, report.cells_before, report.cells_after, report.iterations,
          1e3 * report.h_ep_m,
          report.converged ? "" : " (target not reached: " + report.message + ")", report.seconds));
      result.regrids.push_back(report);
      dt = solver->StableStep();
      steps_since_dt = 0;
      next_regrid = regrid_interval > 0 ? next_regrid + regrid_interval : -1.0;
    }
    if (core::SecondsSince(last_report) > options.progress_interval_s) {
      last_report = core::Clock::now();
      const double elapsed = core::SecondsSince(air_start);
      const double rate = result.steps / elapsed;
      const double eta = (t_end - t) / std::max(dt, 1e-12) / std::max(rate, 1e-9);
      say(fmt::format("{} t = {:.4f} / {:.4f} s, {:.0f} steps/s, ETA {:.0f} s",
                      t < t_settle ? "settling" : "recording", t, t_end, rate, eta));
    }
  }
  result.air_s = core::SecondsSince(air_start);
  result.cells = solver->grid().CellCount();
  result.ghost_cells = immersed->statistics().ghost_cells;
  result.min_spacing_m = solver->grid().MinSpacing_m();
  result.mean_step_s = t_end / std::max(result.steps, 1);
  return result;
}

}  // namespace tpn::fsi
