// The simulated overall level of a case at a microphone (the quantity `tpn calibrate friction`
// matches to a measured one, thesis §6.3): the coupled run of fsi/coupled_run.hpp, analysed over
// the case's band, A-weighted, without the element-passing tones of the tire mesh (DESIGN.md
// §5 (e): the mesh's artefact is never counted as physics) — `overall_dBA_without_tones` of
// `tpn run`'s summary.json for the same case and options.
#pragma once

#include <string>

#include "core/case.hpp"
#include "fsi/air_run.hpp"

namespace tpn::calibrate {

struct NoiseLevelOptions {
  std::string microphone = "cpx_rear";  // the position the thesis reports (§4.7.2)
  // Overrides of the case's run.structure_settle_revolutions, run.settle_revolutions and
  // run.revolutions (negative: the case's).
  double structure_settle_revolutions = -1.0;
  double settle_revolutions = -1.0;
  double revolutions = -1.0;
  double progress_interval_s = 1e9;  // of the run's own progress lines (none by default)
};

struct NoiseLevel {
  double overall_dBA = 0;             // without the element-passing tones
  double overall_dBA_with_tones = 0;  // for the record
  double seconds = 0;                 // wall clock of the run
};

// Throws core::InputError for a case in air (no friction acts), a microphone the case does not
// have or an override out of range (revolutions > 0, the settlings ≥ 0, or −1 for the case's):
// what SimulatedNoiseLevel checks before it runs, for callers that check before writing.
void CheckNoiseLevelInputs(const core::Case& c, const NoiseLevelOptions& options);

// Throws core::InputError for a case in air (no friction acts), a microphone the case does not
// have, or a case the models refuse; core::NumericalError when the run fails.
NoiseLevel SimulatedNoiseLevel(const core::Case& c, const NoiseLevelOptions& options,
                               const fsi::AirProgress& progress = {});

}  // namespace tpn::calibrate
