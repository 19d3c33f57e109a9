// What a study's cases gave, read back from their folders: the plain data that the analyses
// (analysis.hpp) and the report (report.hpp) work on. The runner (runner.hpp) fills it.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace tpn::studies {

// A factor's value in one case: the text written into the case file ("70", "left"), and the
// number when it is one.
struct FactorValue {
  std::string text;
  std::optional<double> number;
};

// One one-third-octave band of the analysed microphone's spectrum (spectra.csv of `tpn run`).
struct SpectrumBand {
  double band_Hz = 0;    // nominal centre frequency
  double level_dBA = 0;  // A-weighted, without the element-passing tones of the mesh
};

struct CaseResult {
  std::string id;  // "c003": the case's folder under cases/
  // The factors of the case in the study's order (key = the case-file key, "operating.speed_kmh").
  std::vector<std::pair<std::string, FactorValue>> factors;
  bool ok = false;
  std::string message;  // why it failed (empty when ok)
  // Every numeric leaf of the case's summary.json by its dotted path
  // ("microphones.cpx_rear.overall_dBA_without_tones", "footprints.0.area_mm2").
  std::map<std::string, double> metrics;
  std::vector<SpectrumBand> spectrum;  // empty unless the analysis wrote spectra.csv

  // The value of a factor, or nullptr when the case has no such factor.
  [[nodiscard]] const FactorValue* Factor(std::string_view key) const;
  // The metric, or nullopt when the case's summary has none by that path.
  [[nodiscard]] std::optional<double> Metric(std::string_view path) const;
};

}  // namespace tpn::studies
