#include "fsi/air_model.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <utility>

#include "core/error.hpp"
#include "core/timing.hpp"
#include "io/archive.hpp"
#include "pavement/motion.hpp"

namespace tpn::fsi {

namespace {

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

// Steps between recomputations of the stable step (it changes with the flow only slowly).
constexpr int kStableStepInterval = 20;

}  // namespace

AirModel::AirModel(const core::Case& c, fluid::BodySurface body,
                   const acoustics::TireEnvelope& envelope, AirModelSchedule schedule,
                   AirProgress progress, AirRunResult& result)
    : case_(c),
      schedule_(schedule),
      say_(std::move(progress)),
      result_(result),
      body_(std::move(body)) {
  const auto say = [&](const std::string& line) {
    if (say_) say_(line);
  };
  result.envelope = envelope;
  result.revolution_s = schedule.revolution_s;
  result.probes = acoustics::PlaceMicrophones(c.microphones, envelope);
  for (auto& p : acoustics::ThesisCollectionPoints(envelope)) result.probes.push_back(p);
  result.domain = AirDomainFor(c, envelope, result.probes);
  const AirDomain& d = result.domain;
  fluid::Grid grid = InitialAirGrid(d, c.source_file.string());
  solver_options_ = AirSolverOptions(c, d, pavement::MotionFromCase(c.operating));
  solver_ = std::make_unique<fluid::Solver>(std::move(grid), solver_options_);
  immersed_ = std::make_unique<fluid::ImmersedBody>(*solver_, body_);
  result.body_build_s += immersed_->statistics().last_build_s;
  const double over_target =
      static_cast<double>(solver_->grid().CellCount()) / static_cast<double>(d.target_cells);
  say(fmt::format(
      "air: {} cells ({} × {} × {}), h = {:.1f} mm in Ω_i (λ/10 at {:g} Hz), body {} solid / {} "
      "ghost cells, build {:.2f} s{}",
      solver_->grid().CellCount(), solver_->grid().Cells(0), solver_->grid().Cells(1),
      solver_->grid().Cells(2), 1e3 * d.wave_spacing_m, d.fmax_Hz,
      immersed_->statistics().solid_cells, immersed_->statistics().ghost_cells,
      immersed_->statistics().last_build_s,
      over_target > 1.1 ? fmt::format("; {:.1f} % above mesh.fluid_cells = {}: the band's λ/10 "
                                      "needs them, and each step costs that much more",
                                      100.0 * (over_target - 1.0), d.target_cells)
                        : ""));

  acoustics::ProbeRecorderOptions ro;
  ro.sample_rate_Hz = c.output.probe_sample_rate_Hz;
  result.recorder.emplace(result.probes, ro);
  if (c.output.spl_map) {
    acoustics::SplMapOptions so = acoustics::DefaultSplMap(envelope);
    so.height_m = c.output.spl_map_height_m;
    so.spacing_m = c.output.spl_map_spacing_m;
    so.x_min_m = std::max(so.x_min_m, d.tire_lo_m.x());  // inside the grid, outside the sponge
    so.x_max_m = std::min(so.x_max_m, d.tire_hi_m.x());
    so.y_min_m = std::max(so.y_min_m, d.tire_lo_m.y());
    so.y_max_m = std::min(so.y_max_m, d.tire_hi_m.y());
    result.spl_map.emplace(so, envelope);
  }
  next_regrid_s_ = schedule.revolution_s / 8.0;
  regrid_interval_s_ = c.mesh.air_adapt_interval_revolutions * schedule.revolution_s;
  snapshot_interval_s_ = schedule.snapshots > 0
                             ? (schedule.end_s - schedule.record_start_s) / schedule.snapshots
                             : 0.0;
  next_snapshot_s_ = schedule.record_start_s;
  dt_ = solver_->StableStep();
}

AirModel::~AirModel() = default;

void AirModel::UpdateBody(const fluid::BodySurface& body) {
  body_ = body;
  immersed_->Update(body_);
}

double AirModel::Time_s() const {
  return solver_->Time_s();
}
double AirModel::StableStep_s() const {
  return solver_->StableStep();
}
Eigen::Vector3d AirModel::Force_N() const {
  return immersed_->Force_N();
}

void AirModel::Regrid() {
  RegridReport report;
  fluid::Grid adapted = AdaptAirGrid(*solver_, result_.domain, case_.mesh.air_indicator, &report);
  // Issue 9: a target the adaptation cannot reach ends the run, the air left as it was.
  if (!report.converged && case_.run.on_adapt_failure == core::OnFailure::kStop)
    throw core::NumericalError(fmt::format(
        "air regrid at t = {:.6g} s (air step {}): the adaptation cannot reach its target of {} "
        "cells: {}; the air is kept as before the regrid ({} cells); likely cause: "
        "mesh.fluid_cells or mesh.air_h_min_mm out of the grid's reach for this domain "
        "(run.on_adapt_failure = \"continue\" goes on with the closest grid, {} cells)",
        report.time_s, result_.steps, result_.domain.target_cells, report.message,
        report.cells_before, report.cells_after));
  auto next = std::make_unique<fluid::Solver>(std::move(adapted), solver_options_);
  TransferAirState(*solver_, *next);
  immersed_.reset();
  solver_ = std::move(next);
  immersed_ = std::make_unique<fluid::ImmersedBody>(*solver_, body_);
  result_.body_build_s += immersed_->statistics().last_build_s;
  report.seconds += immersed_->statistics().last_build_s;
  if (say_)
    say_(fmt::format(
        "regrid at t = {:.4f} s: {} → {} cells, {} iterations of the h_ep search, h_ep = {:.1f} "
        "mm{}, {:.2f} s",
        report.time_s, report.cells_before, report.cells_after, report.iterations,
        1e3 * report.h_ep_m,
        report.converged ? "" : " (target not reached: " + report.message + ")", report.seconds));
  result_.regrids.push_back(report);
  dt_ = solver_->StableStep();
  steps_since_dt_ = 0;
}

AirModel::Sample AirModel::Listen(double t_s, double step_s) const {
  Sample sample;
  sample.time_s = t_s;
  sample.step_s = step_s;
  sample.pressures_Pa.resize(result_.probes.size());
  for (std::size_t p = 0; p < result_.probes.size(); ++p)
    sample.pressures_Pa[p] = solver_->InterpolatePressure_Pa(result_.probes[p].position_m);
  if (result_.spl_map) {
    const auto& pts = result_.spl_map->Points();
    sample.map_pressures_Pa.resize(pts.size());
    for (std::size_t q = 0; q < pts.size(); ++q)
      sample.map_pressures_Pa[q] =
          result_.spl_map->InsideTire()[q] ? 0.0 : solver_->InterpolatePressure_Pa(pts[q]);
  }
  return sample;
}

void AirModel::Record(const Sample& sample) {
  result_.recorder->Record(sample.time_s, sample.pressures_Pa);
  if (result_.spl_map) result_.spl_map->Accumulate(sample.map_pressures_Pa, sample.step_s);
}

void AirModel::SnapshotOrRegridIfDue(double t) {
  if (t >= schedule_.record_start_s && snapshot_interval_s_ > 0 && t >= next_snapshot_s_) {
    result_.snapshots.push_back(Snapshot(*solver_));
    next_snapshot_s_ += snapshot_interval_s_;
  }
  // Regrids while settling end 0.1 revolution before the recording, so that the last
  // transfer's click (ρ and ρU interpolated onto the new grid, the body's staircase redrawn) has
  // left through the sponge: one regrid at 70 km/h on the quick grid puts ≈ 10 Pa rms at the
  // CPX microphone for a tenth of a revolution, against < 0.1 Pa without regrids.
  if (next_regrid_s_ > 0 && !case_.mesh.air_adapt_while_recording &&
      next_regrid_s_ > schedule_.record_start_s - 0.1 * schedule_.revolution_s)
    next_regrid_s_ = -1.0;
  if (next_regrid_s_ > 0 && t >= next_regrid_s_) {
    Regrid();
    next_regrid_s_ = regrid_interval_s_ > 0 ? next_regrid_s_ + regrid_interval_s_ : -1.0;
  }
}

void AirModel::Advance(double t_s, bool trial) {
  const auto start = core::Clock::now();
  const double t_end = std::min(t_s, schedule_.end_s);
  while (solver_->Time_s() < t_end - 1e-12) {
    if (++steps_since_dt_ >= kStableStepInterval) {
      dt_ = solver_->StableStep();
      steps_since_dt_ = 0;
    }
    const double step = std::min(dt_, t_end - solver_->Time_s());
    solver_->Step(step);
    ++result_.steps;
    const double t = solver_->Time_s();
    if (trial) {
      // Kept until Commit(): the force sample too, so that a rewound trial leaves no trace.
      if (t >= schedule_.record_start_s) pending_.push_back(Listen(t, step));
      if (result_.steps % 50 == 0) pending_forces_.push_back({t, immersed_->Force_N()});
      continue;
    }
    if (t >= schedule_.record_start_s) Record(Listen(t, step));
    if (result_.steps % 50 == 0) result_.forces.push_back({t, immersed_->Force_N()});
    SnapshotOrRegridIfDue(t);
    Report(t, air_s_ + core::SecondsSince(start));
  }
  air_s_ += core::SecondsSince(start);
}

void AirModel::Report(double t, double elapsed_s) {
  if (!say_ || elapsed_s - last_report_s_ <= schedule_.progress_interval_s) return;
  last_report_s_ = elapsed_s;
  const double rate = result_.steps / elapsed_s;
  const double eta = (schedule_.end_s - t) / std::max(dt_, 1e-12) / std::max(rate, 1e-9);
  say_(fmt::format("{} t = {:.4f} / {:.4f} s, {:.0f} steps/s, ETA {:.0f} s",
                   t < schedule_.record_start_s ? "settling" : "recording", t, schedule_.end_s,
                   rate, eta));
}

void AirModel::AdvanceTo(double t_s) {
  Advance(t_s, false);
}

void AirModel::AdvanceTrial(double t_s) {
  Advance(t_s, true);
}

void AirModel::Mark() {
  marked_.state = solver_->state();
  marked_.time_s = solver_->Time_s();
  marked_.steps = result_.steps;
  marked_.dt_s = dt_;
  marked_.steps_since_dt = steps_since_dt_;
  marked_.valid = true;
  pending_.clear();
  pending_forces_.clear();
}

void AirModel::Rewind() {
  if (!marked_.valid) return;
  solver_->mutable_state() = marked_.state;
  solver_->SetTime(marked_.time_s);
  result_.steps = marked_.steps;
  dt_ = marked_.dt_s;
  steps_since_dt_ = marked_.steps_since_dt;
  pending_.clear();
  pending_forces_.clear();
}

void AirModel::CommitSamples() {
  const auto start = core::Clock::now();
  for (const Sample& s : pending_) Record(s);
  for (const auto& f : pending_forces_) result_.forces.push_back(f);
  pending_.clear();
  pending_forces_.clear();
  marked_.valid = false;
  air_s_ += core::SecondsSince(start);
  Report(solver_->Time_s(), air_s_);
}

void AirModel::RegridIfDue() {
  const auto start = core::Clock::now();
  SnapshotOrRegridIfDue(solver_->Time_s());
  air_s_ += core::SecondsSince(start);
}

std::vector<Eigen::Vector3d> AirModel::VertexForces_N() const {
  const auto traction = immersed_->Traction_Pa();
  const auto area = immersed_->TriangleAreas_m2();
  std::vector<Eigen::Vector3d> f(body_.vertices_m.size(), Eigen::Vector3d::Zero());
  for (std::size_t t = 0; t < traction.size(); ++t)
    for (const int v : body_.triangles[t])
      f[static_cast<std::size_t>(v)] += traction[t] * (area[t] / 3.0);
  return f;
}

void AirModel::Finish() {
  result_.air_s = air_s_;
  result_.cells = solver_->grid().CellCount();
  result_.ghost_cells = immersed_->statistics().ghost_cells;
  result_.min_spacing_m = solver_->grid().MinSpacing_m();
  result_.mean_step_s = solver_->Time_s() / std::max(result_.steps, 1);
}

void AirModel::Save(io::ArchiveWriter& out) const {
  fluid::SaveGrid(solver_->grid(), out);
  solver_->SaveState(out);
  out.PutDoubles("air_model.schedule",
                 std::vector<double>{dt_, next_regrid_s_, next_snapshot_s_, air_s_, last_report_s_,
                                     result_.body_build_s});
  out.PutInts("air_model.steps", std::vector<std::int64_t>{steps_since_dt_, result_.steps});
  std::vector<double> regrids;
  std::vector<std::int64_t> regrid_counts;
  std::string messages;
  for (const RegridReport& r : result_.regrids) {
    regrids.insert(regrids.end(), {r.time_s, r.h_ep_m, r.seconds});
    regrid_counts.insert(regrid_counts.end(),
                         {r.cells_before, r.cells_after, r.iterations, r.converged ? 1 : 0});
    messages += r.message + '\n';
  }
  out.PutDoubles("air_model.regrids", regrids);
  out.PutInts("air_model.regrid_counts", regrid_counts);
  out.PutString("air_model.regrid_messages", messages);
  std::vector<double> force_times;
  std::vector<Eigen::Vector3d> forces;
  for (const AirForceSample& f : result_.forces) {
    force_times.push_back(f.time_s);
    forces.push_back(f.force_N);
  }
  out.PutDoubles("air_model.force_times_s", force_times);
  out.PutVectors3("air_model.forces_N", forces);
  out.PutInt("air_model.snapshots", static_cast<std::int64_t>(result_.snapshots.size()));
  for (const AirSnapshot& snap : result_.snapshots) {
    out.PutDouble("snapshot.time_s", snap.time_s);
    for (const auto& c : snap.centres_m) out.PutDoubles("snapshot.centres_m", c);
    out.PutDoubles("snapshot.pressure_Pa", snap.pressure_Pa);
    out.PutVectors3("snapshot.velocity_m_s", snap.velocity_m_s);
    out.PutInts("snapshot.kind", std::vector<std::int64_t>(snap.kind.begin(), snap.kind.end()));
  }
  result_.recorder->Save(out);
  out.PutBool("air_model.spl_map", result_.spl_map.has_value());
  if (result_.spl_map) result_.spl_map->Save(out);
}

void AirModel::Load(io::ArchiveReader& in) {
  fluid::Grid grid = fluid::LoadGrid(in);
  immersed_.reset();  // it refers to the solver it is attached to
  solver_ = std::make_unique<fluid::Solver>(std::move(grid), solver_options_);
  immersed_ = std::make_unique<fluid::ImmersedBody>(*solver_, body_);
  solver_->LoadState(in);
  const std::vector<double> schedule = in.GetDoubles("air_model.schedule", 6);
  dt_ = schedule[0];
  next_regrid_s_ = schedule[1];
  next_snapshot_s_ = schedule[2];
  air_s_ = schedule[3];
  last_report_s_ = schedule[4];
  result_.body_build_s = schedule[5];
  const std::vector<std::int64_t> steps = in.GetInts("air_model.steps");
  if (steps.size() != 2) in.Fail("air_model.steps", "not 2 counts", "2");
  steps_since_dt_ = static_cast<int>(steps[0]);
  result_.steps = static_cast<int>(steps[1]);
  const std::vector<double> regrids = in.GetDoubles("air_model.regrids");
  const std::size_t count = regrids.size() / 3;
  const std::vector<std::int64_t> counts = in.GetInts("air_model.regrid_counts");
  const std::string messages = in.GetString("air_model.regrid_messages");
  if (regrids.size() != 3 * count || counts.size() != 4 * count)
    in.Fail("air_model.regrid_counts", "arrays of different regrid counts", "one entry per regrid");
  result_.regrids.clear();
  std::size_t from = 0;
  for (std::size_t k = 0; k < count; ++k) {
    RegridReport r;
    r.time_s = regrids[3 * k];
    r.h_ep_m = regrids[3 * k + 1];
    r.seconds = regrids[3 * k + 2];
    r.cells_before = counts[4 * k];
    r.cells_after = counts[4 * k + 1];
    r.iterations = static_cast<int>(counts[4 * k + 2]);
    r.converged = counts[4 * k + 3] != 0;
    const std::size_t end = std::min(messages.find('\n', from), messages.size());
    r.message = messages.substr(from, end - from);
    from = end + 1;
    result_.regrids.push_back(r);
  }
  const std::vector<double> force_times = in.GetDoubles("air_model.force_times_s");
  const std::vector<Eigen::Vector3d> forces =
      in.GetVectors3("air_model.forces_N", force_times.size());
  result_.forces.clear();
  for (std::size_t k = 0; k < forces.size(); ++k)
    result_.forces.push_back({force_times[k], forces[k]});
  const std::int64_t snapshots = in.GetInt("air_model.snapshots");
  if (snapshots < 0 || snapshots > 100000)
    in.Fail("air_model.snapshots", fmt::format("{}", snapshots), "0 to 100000");
  result_.snapshots.clear();
  for (std::int64_t k = 0; k < snapshots; ++k) {
    AirSnapshot snap;
    snap.time_s = in.GetDouble("snapshot.time_s");
    for (auto& c : snap.centres_m) c = in.GetDoubles("snapshot.centres_m");
    snap.pressure_Pa = in.GetDoubles("snapshot.pressure_Pa");
    snap.velocity_m_s = in.GetVectors3("snapshot.velocity_m_s", snap.pressure_Pa.size());
    const std::vector<std::int64_t> kind = in.GetInts("snapshot.kind");
    snap.kind.assign(kind.begin(), kind.end());
    result_.snapshots.push_back(std::move(snap));
  }
  result_.recorder->Load(in);
  if (in.GetBool("air_model.spl_map") != result_.spl_map.has_value())
    in.Fail(
        "air_model.spl_map", "saved with the other output.spl_map",
        fmt::format("a checkpoint of a run with output.spl_map = {}", result_.spl_map.has_value()));
  if (result_.spl_map) result_.spl_map->Load(in);
  pending_.clear();
  pending_forces_.clear();
  marked_.valid = false;
  if (say_)
    say_(fmt::format("air restored at t = {:.6f} s: {} cells, {} regrids so far, {} steps",
                     solver_->Time_s(), solver_->grid().CellCount(), result_.regrids.size(),
                     result_.steps));
}

}  // namespace tpn::fsi
