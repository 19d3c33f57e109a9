// What `tpn air` and `tpn run` both write about the air: the microphones' records and spectra,
// the SPL map, the air-field snapshots, and the air's part of summary.json.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "acoustics/analysis.hpp"
#include "core/case.hpp"
#include "fsi/air_run.hpp"

namespace tpn::cli {

// A tone of the mesh marked in spectra.csv and separated from the broadband levels.
struct MarkedTone {
  double frequency_Hz = 0;
  std::string name;
};

// The element-passing tone and its harmonics (fsi::ElementPassingTones_Hz), named "element
// passing ×k".
std::vector<MarkedTone> ElementPassingTones(int stations, double omega_rad_s, double fmax_Hz);

// Every microphone's record through the case's band (run.fmin_Hz … run.fmax_Hz), the tones
// separated from the broadband levels (acoustics/tones.hpp).
std::vector<acoustics::AnalysisResult> AnalyseAir(const core::Case& c, const fsi::AirRunResult& r,
                                                  const std::vector<MarkedTone>& tones = {});

// The same per microphone for the two halves of the recording (acoustics::AnalyseHalves): how
// far the level still moves while it is recorded. Empty where a half is too short to analyse.
std::vector<std::optional<acoustics::RecordHalves>> AnalyseAirHalves(
    const core::Case& c, const fsi::AirRunResult& r, const std::vector<MarkedTone>& tones = {});

// summary.json's "settling" of one microphone: the level without the tones of each half, the
// fraction of a half's samples the two share (a record under two Welch segments), and the
// change, second − first (the smaller the more they share: shared samples move both halves
// alike). null when the halves could not be analysed.
nlohmann::ordered_json SettlingJson(const std::optional<acoustics::RecordHalves>& halves);

// A note for each microphone whose level without the tones moves by more than threshold_dB
// between the halves of the recording: the run had not settled, and its level depends on the
// recording's length.
void PrintSettlingNotes(const fsi::AirRunResult& r,
                        const std::vector<std::optional<acoustics::RecordHalves>>& halves,
                        double threshold_dB = acoustics::kUnsettledChange_dB);

// A note when the tones could not be separated cleanly (acoustics::AnalysisResult::
// tones_separated) at some microphone: how many tone periods a segment held, how many it needs,
// and what part of a revolution that is on a mesh of `circumferential_divisions`.
void PrintToneSeparationNote(const std::vector<acoustics::AnalysisResult>& analyses,
                             int circumferential_divisions);

// spectra.csv: microphone, band_Hz, power_Pa2, level_dB, level_dBA and, when tones are given,
// level_dBA_without_tones (the band's broadband) and a column `artefact` naming the tones (e.g.
// "element passing ×2") that fall in the band.
std::string SpectraCsv(const fsi::AirRunResult& r, const std::vector<acoustics::AnalysisResult>& a,
                       const std::vector<MarkedTone>& tones = {});

// Writes probes.csv (if output.probes), spectra.csv, air_forces_file (the air's force on the
// tire), spl_map.csv|svg (if the run made a map, titled map_title) and fields/air.pvd + .vtr
// (if it took snapshots) into `out`, which must exist.
void WriteAirFiles(const std::filesystem::path& out, const core::Case& c,
                   const fsi::AirRunResult& r, const std::vector<acoustics::AnalysisResult>& a,
                   const std::vector<MarkedTone>& tones, const std::string& air_forces_file,
                   const std::string& map_title);

// summary.json parts: the regrids and the air's grid and steps. Nothing in them depends on the
// wall clock: the same case gives the same summary.json (issue 9).
nlohmann::json RegridsJson(const fsi::AirRunResult& r);
// timings.json part: the wall-clock seconds of each regrid, in order.
nlohmann::json RegridSeconds(const fsi::AirRunResult& r);
nlohmann::json AirJson(const fsi::AirRunResult& r);

// The table of levels printed at the end of a run (with the broadband's when there are tones).
void PrintLevels(const fsi::AirRunResult& r, const std::vector<acoustics::AnalysisResult>& a,
                 bool with_tones = false);

}  // namespace tpn::cli
