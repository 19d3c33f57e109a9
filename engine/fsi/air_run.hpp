// The air alone around a prescribed rigid rolling tire (`tpn air`): the quickest way to look at
// the flow the tire drags round and the sound it makes without the structure (thesis §4.7.1,
// ventilation noise, when the tire is lifted off the road).
//
// Stages: the tire's shape — the static footprint at the case's load on the road (contact
// module), or the unloaded shape lifted off the road — then that shape rolled rigidly at
// ω = V/r_e (r_e of the tire file): vertex velocities are the tangential part of ω × r, so the
// flattened patch and the wedges at its ends stay where the load put them while the surface
// slides through them. The air starts at rest (or with the wind), settles for
// run.settle_revolutions, then the probes and the SPL map record for run.revolutions. The air
// grid is adapted (Eq 4.21–4.25) after 1/8 revolution and then every
// mesh.air_adapt_interval_revolutions while settling, up to 0.1 revolution before the recording
// (mesh.air_adapt_while_recording: on through the recording too).
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "acoustics/microphones.hpp"
#include "acoustics/probes.hpp"
#include "acoustics/spl_map.hpp"
#include "core/case.hpp"
#include "fluid/grid.hpp"
#include "fsi/air_domain.hpp"

namespace tpn::fsi {

struct AirRunOptions {
  bool on_road = true;  // false: lifted off the road by lift_m (rolling in air, §4.7.1)
  double lift_m = 0.01;
  // Overrides of the case's run.settle_revolutions / run.revolutions (negative: the case's).
  double settle_revolutions = -1.0;
  double revolutions = -1.0;
  // Air-field snapshots for ParaView during the recording (0 = none).
  int snapshots = 0;
  double progress_interval_s = 2.0;  // wall-clock seconds between progress lines
};

struct AirForceSample {
  double time_s = 0;
  Eigen::Vector3d force_N = Eigen::Vector3d::Zero();  // air on tire
};

// A snapshot of the air on its grid (cell centres; interior cells only).
struct AirSnapshot {
  double time_s = 0;
  std::array<std::vector<double>, 3> centres_m;  // per axis
  std::vector<double> pressure_Pa;               // i + nx (j + ny k)
  std::vector<Eigen::Vector3d> velocity_m_s;
  std::vector<int> kind;  // fluid::CellKind
};

struct AirRunResult {
  acoustics::TireEnvelope envelope;
  std::vector<acoustics::Probe> probes;  // the case's microphones, then the collection points
  std::optional<acoustics::ProbeRecorder> recorder;  // set once the probes are placed
  std::optional<acoustics::SplMap> spl_map;
  AirDomain domain;
  double omega_rad_s = 0;
  double revolution_s = 0;
  double deflection_m = 0;
  double patch_length_m = 0;
  double patch_width_m = 0;
  std::vector<RegridReport> regrids;
  std::vector<AirForceSample> forces;
  std::vector<AirSnapshot> snapshots;
  std::int64_t cells = 0;  // of the last grid
  std::int64_t ghost_cells = 0;
  double min_spacing_m = 0;
  int steps = 0;
  double mean_step_s = 0;
  double shape_s = 0;  // footprint (or mesh) time
  double air_s = 0;    // the air steps, regrids included
  double body_build_s = 0;
};

using AirProgress = std::function<void(const std::string&)>;

// Throws core::InputError for a case the air mesh cannot carry (air_domain.hpp), microphones in
// the rubber, etc.; core::NumericalError if the air state becomes non-finite (the last good
// state is kept in the solver; the message names the time and cell).
AirRunResult RunAir(const core::Case& c, const AirRunOptions& options,
                    const AirProgress& progress = {});

}  // namespace tpn::fsi
