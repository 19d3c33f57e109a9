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

// A microphone of a case whose record had not settled: its level without the tones moved by more
// than a threshold between the record's halves (`microphones.<name>.settling.change_dB` of
// `tpn run`'s summary.json), so the case's level depends on how long it was recorded.
struct UnsettledRecord {
  std::string id;          // the case
  std::string microphone;  // its name in the case ("cpx_rear")
  double change_dB = 0;    // second half − first half
};

// Every microphone of every ok case whose |change_dB| exceeds threshold_dB, in case order and,
// within a case, in the order of the microphones' names.
std::vector<UnsettledRecord> UnsettledRecords(const std::vector<CaseResult>& results,
                                              double threshold_dB);

}  // namespace tpn::studies
