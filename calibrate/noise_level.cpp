#include "calibrate/noise_level.hpp"

#include <fmt/format.h>

#include <chrono>

#include "acoustics/analysis.hpp"
#include "core/error.hpp"
#include "fsi/coupled_run.hpp"

namespace tpn::calibrate {

void CheckNoiseLevelInputs(const core::Case& c, const NoiseLevelOptions& options) {
  if (c.operating.in_air) {
    throw core::InputError(core::ValueError(
        "operating.in_air", "true", "a tire rolling in air touches no road: no friction acts",
        "a case on the road"));
  }
  bool has_microphone = false;
  std::string names;
  for (const core::MicrophoneSpec& m : c.microphones) {
    has_microphone = has_microphone || m.name == options.microphone;
    names += (names.empty() ? "" : ", ") + m.name;
  }
  if (!has_microphone) {
    core::InputErrorInfo info =
        core::ValueError("microphone", options.microphone, "not a microphone of the case",
                         "one of the case's: " + names);
    info.file = c.source_file.string();
    throw core::InputError(info);
  }
  const struct {
    const char* key;
    double value;
    bool zero_allowed;
  } overrides[] = {{"structure_settle_revolutions", options.structure_settle_revolutions, true},
                   {"settle_revolutions", options.settle_revolutions, true},
                   {"revolutions", options.revolutions, false}};
  for (const auto& o : overrides) {
    if (o.value == -1.0 || o.value > 0.0 || (o.zero_allowed && o.value == 0.0)) continue;
    throw core::InputError(core::ValueError(o.key, o.value, "out of range",
                                            o.zero_allowed
                                                ? "≥ 0 revolutions, or -1 for the case's"
                                                : "> 0 revolutions, or -1 for the case's"));
  }
}

NoiseLevel SimulatedNoiseLevel(const core::Case& c, const NoiseLevelOptions& options,
                               const fsi::AirProgress& progress) {
  const auto t0 = std::chrono::steady_clock::now();
  CheckNoiseLevelInputs(c, options);

  fsi::CoupledRunOptions o = fsi::CoupledRunOptionsFromCase(c);
  o.structure_settle_revolutions = options.structure_settle_revolutions;
  o.settle_revolutions = options.settle_revolutions;
  o.revolutions = options.revolutions;
  o.progress_interval_s = options.progress_interval_s;
  const fsi::CoupledRunResult r = fsi::RunCoupled(c, o, progress);

  acoustics::AnalysisOptions ao;
  ao.fmin_Hz = c.run.fmin_Hz;
  ao.fmax_Hz = c.run.fmax_Hz;
  ao.separated_tones_Hz = fsi::ElementPassingTones_Hz(r.circumferential_divisions,
                                                      r.rolling.mean_omega_rad_s, c.run.fmax_Hz);
  const auto analyses = acoustics::AnalyseProbes(*r.air.recorder, ao);
  NoiseLevel level;
  for (std::size_t p = 0; p < analyses.size(); ++p) {
    if (r.air.probes[p].name != options.microphone) continue;
    level.overall_dBA = analyses[p].overall_broadband_weighted_dB;
    level.overall_dBA_with_tones = analyses[p].overall_weighted_dB;
  }
  level.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return level;
}

}  // namespace tpn::calibrate
