// The air around the tire as one object that is stepped in time: the grid of the case's air
// domain, the solver, the tire as an immersed body, the microphones and the SPL map, and the
// regrids while settling. `tpn air` drives it with a rigidly rolling shape (air_run.hpp); the
// coupled run drives it with the rolling structure's surface motion, step by step.
//
// Timeline: the air starts at t = 0 at rest (or with the wind). The microphones and the map
// record from record_start_s to end_s. The grid is adapted (Eq 4.21–4.25) after 1/8 revolution
// and then every mesh.air_adapt_interval_revolutions, up to 0.1 revolution before the recording
// (mesh.air_adapt_while_recording: on through the recording too). Each transfer onto a new grid
// is heard at the microphones as a click.
#pragma once

#include <functional>
#include <memory>
#include <string>

#include "core/case.hpp"
#include "fluid/immersed.hpp"
#include "fluid/solver.hpp"
#include "fsi/air_run.hpp"

namespace tpn::fsi {

struct AirModelSchedule {
  double revolution_s = 0;           // of the tire: sets the regrid times
  double record_start_s = 0;         // the microphones record from here
  double end_s = 0;                  // to here
  int snapshots = 0;                 // air-field snapshots during the recording
  double progress_interval_s = 2.0;  // wall-clock seconds between progress lines
};

class AirModel {
 public:
  // Places the microphones around `envelope`, builds the domain and the first grid, and attaches
  // `body` (positions, velocities, accelerations in the air frame). Fills the placement part of
  // `result` (envelope, probes, recorder, map, domain). Throws core::InputError as RunAir does.
  AirModel(const core::Case& c, fluid::BodySurface body, const acoustics::TireEnvelope& envelope,
           AirModelSchedule schedule, AirProgress progress, AirRunResult& result);
  AirModel(const AirModel&) = delete;
  AirModel& operator=(const AirModel&) = delete;
  ~AirModel();

  // New surface motion of the body (same triangles); it is rebuilt only if a vertex moved
  // more than 5 % of a cell.
  void UpdateBody(const fluid::BodySurface& body);
  // Steps the air to t_s (≤ end_s) with steps at most the stable step, recording and regridding
  // on the way. Throws core::NumericalError if the air state fails (the last good state kept).
  void AdvanceTo(double t_s);
  // The coupled run's steps (coupled_run.hpp). AdvanceTrial(t) steps as AdvanceTo does but
  // keeps the microphones' samples pending and neither regrids nor snapshots. Mark() keeps the
  // air's state and Rewind() returns to it, dropping what is pending (a coupling iteration).
  // CommitSamples() records the pending samples; RegridIfDue() then adapts the grid or writes a
  // field snapshot if one is due.
  void AdvanceTrial(double t_s);
  void Mark();
  void Rewind();
  void CommitSamples();
  void RegridIfDue();
  // The air's traction on the body shared out to its vertices (N): a third of each triangle's
  // traction × area to each corner (the load the structure feels, Eq 4.15).
  [[nodiscard]] std::vector<Eigen::Vector3d> VertexForces_N() const;
  [[nodiscard]] double Time_s() const;
  [[nodiscard]] double StableStep_s() const;
  [[nodiscard]] Eigen::Vector3d Force_N() const;  // of the air on the body, now
  // The run's statistics into the result (cells, steps, timings).
  void Finish();

  // Checkpoints, between structure steps (nothing pending): the grid and the air's state, the
  // stable-step and schedule counters (next regrid, next snapshot), the steps, and what the
  // result has gathered (regrid reports, force samples, snapshots, the microphones' and the
  // map's records, the timings). The body is not saved: the coupled run hands the air its
  // surface (UpdateBody) before every step, and its shape is the RollingSurface's. Load()
  // builds the solver on the saved grid and the immersed body on the current body, then
  // restores the state; core::InputError (naming the archive and key) if it does not fit.
  void Save(io::ArchiveWriter& out) const;
  void Load(io::ArchiveReader& in);

 private:
  // The microphones' (and the map's) pressures after one step.
  struct Sample {
    double time_s = 0;
    double step_s = 0;
    std::vector<double> pressures_Pa, map_pressures_Pa;
  };
  struct Marked {
    fluid::FlowState state;
    double time_s = 0;
    int steps = 0;
    double dt_s = 0;
    int steps_since_dt = 0;
    bool valid = false;
  };
  void Advance(double t_s, bool trial);
  [[nodiscard]] Sample Listen(double t_s, double step_s) const;
  void Record(const Sample& sample);
  void SnapshotOrRegridIfDue(double t_s);
  void Report(double t_s, double elapsed_s);
  void Regrid();

  const core::Case& case_;
  AirModelSchedule schedule_;
  AirProgress say_;
  AirRunResult& result_;
  fluid::BodySurface body_;
  fluid::SolverOptions solver_options_;
  std::unique_ptr<fluid::Solver> solver_;
  std::unique_ptr<fluid::ImmersedBody> immersed_;
  double dt_ = 0;
  int steps_since_dt_ = 0;
  double next_regrid_s_ = -1;
  double regrid_interval_s_ = 0;
  double snapshot_interval_s_ = 0;
  double next_snapshot_s_ = 0;
  double air_s_ = 0;  // wall clock in AdvanceTo
  double last_report_s_ = 0;
  Marked marked_;
  std::vector<Sample> pending_;
  std::vector<AirForceSample> pending_forces_;
};

}  // namespace tpn::fsi
