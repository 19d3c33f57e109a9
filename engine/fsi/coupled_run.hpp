// The tire rolling on the pavement with the air around it (thesis Ch 4): the structure and
// contact of contact/rolling.hpp step in time. The air of air_model.hpp follows them step by
// step. The tire's surface reaches the air as a fixed shape carrying the passing material's
// velocity and acceleration (rolling_surface.hpp).
//
// Coupling (CouplingMode):
//  - kOneWay: the structure drives the air and the air does not push back. The air's pressure
//    on a tread of ~10 kg/m² is a few pascals against the inflation's 190 kPa.
//  - kTwoWay: Eq 4.14–4.20 by the partitioned iteration of coupling.hpp, per structure step.
//    The interface unknown is the surface vertices' velocity (Eq 4.14 in rate form: the air
//    keeps the loaded shape, rolling_surface.hpp); the traction is the air's σ·n shared out to
//    the vertices and carried to the shell's nodes as a load (RollingSurface::NodeLoads). An
//    iteration repeats the structure's step and the air's sub-steps from their marked states.
//
// Each structure step fires the step graph of graph/step_graph.hpp. One-way, the structure's
// step n runs while the air catches up with step n − 1.
//
// Time: the structure may first roll alone (run.structure_settle_revolutions) while its start
// rings down. The air starts after that, at rest (or with the wind). It takes sub-steps of
// at most its own stable step to reach each structure step (sub-cycling). It records from the
// end of the settling to the end of the run, and adapts its grid only while settling
// (air_model.hpp).
//
// Checkpoints (fsi/checkpoint.hpp): every N structure steps the run can save what it carries
// between steps, and a later RunCoupled continues from there to the same bits.
#pragma once

#include <filesystem>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "contact/rolling.hpp"
#include "core/case.hpp"
#include "fsi/air_run.hpp"
#include "fsi/coupling.hpp"

namespace tpn::fsi {

enum class CouplingMode { kOneWay, kTwoWay };

struct CoupledRunOptions {
  CouplingMode mode = CouplingMode::kOneWay;
  CouplingOptions coupling;  // two-way: criteria, iterations, acceleration
  // Two-way: a step not converged within coupling.max_iterations stops the run
  // (core::NumericalError) unless this is set; then it is counted and the run goes on.
  bool continue_unconverged = false;
  // Overrides of the case's run.structure_settle_revolutions, run.settle_revolutions and
  // run.revolutions (negative: the case's).
  double structure_settle_revolutions = -1.0;
  double settle_revolutions = -1.0;
  double revolutions = -1.0;
  int snapshots = 0;                 // air-field snapshots during the recording
  double progress_interval_s = 2.0;  // wall-clock seconds between progress lines

  // Checkpoints (fsi/checkpoint.hpp). Every checkpoint_every_steps structure steps (0: never)
  // from the air's start (none while the structure settles alone: a few seconds to a minute)
  // the run replaces checkpoint_dir/checkpoint.tpnck. With a checkpoint_dir, a two-way step
  // that does not converge (continue_unconverged unset) writes the last converged step's
  // checkpoint before the run stops, also when checkpoint_every_steps = 0.
  int checkpoint_every_steps = 0;
  std::filesystem::path checkpoint_dir;
  // Stored verbatim in the checkpoint's header: what the caller needs to rebuild the case and
  // these options on resume (the CLI keeps its command-line options there).
  std::vector<std::pair<std::string, std::string>> checkpoint_labels;
  // A checkpoint to continue from (empty: start at t = 0). The case and the options above
  // (but for the checkpoint and progress ones) must be the checkpoint's: RunCoupled refuses
  // others with core::InputError naming the file and the key.
  std::filesystem::path resume_from;
};

// The options of a case's [run] keys (coupling, fsi_max_iterations, fsi_tolerance,
// on_fsi_failure).
CoupledRunOptions CoupledRunOptionsFromCase(const core::Case& c);

struct CoupledRunResult {
  contact::RollingResult rolling;  // footprint, forces, hub, contact of the structure
  AirRunResult air;                // microphones, map, regrids, air statistics
  CouplingMode mode = CouplingMode::kOneWay;
  CouplingStatistics coupling;           // two-way: iterations per step, unconverged steps
  int circumferential_divisions = 0;     // of the tire mesh: the element-passing tone's N
  int air_steps_per_structure_step = 0;  // the most sub-steps taken
  long graph_steps = 0;                  // firings of the step graph
  double total_s = 0;                    // wall clock
};

// The element-passing tone of the faceted tire, N·ω/2π for N circumferential divisions, and its
// harmonics up to 1.2·fmax_Hz (at most 50): a numerical artefact (DESIGN.md §5 (e)) that the
// spectra mark and the broadband levels leave out (acoustics/tones.hpp). Empty for N ≤ 0 or
// ω ≤ 0.
std::vector<double> ElementPassingTones_Hz(int circumferential_divisions, double omega_rad_s,
                                           double fmax_Hz);

// Throws core::InputError for a case the models refuse (the air's band, a graded mesh, …);
// core::NumericalError if the structure or the air fails (naming the time and the cause).
CoupledRunResult RunCoupled(const core::Case& c, const CoupledRunOptions& options,
                            const AirProgress& progress = {});

}  // namespace tpn::fsi
