// The outputs of `tpn run` read back from a results folder for the run report (report.hpp), each
// checked on the way in: a missing or malformed required file is a core::InputError that names
// the file, the line or key and what `tpn run` writes there.
#pragma once

#include <array>
#include <filesystem>
#include <limits>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

namespace tpn::cli::report {

// One microphone of summary.json.
struct MicrophoneLevels {
  std::string name;
  double overall_dBA = 0;             // the case's whole band (run.fmin_Hz … run.fmax_Hz)
  double overall_500_2500Hz_dBA = 0;  // the band the thesis reports
  // The same without the element-passing tones (NaN in a summary from before tpn had them).
  double overall_500_2500Hz_without_tones_dBA = std::numeric_limits<double>::quiet_NaN();
  std::array<double, 3> position_mm{};  // axle frame: x forward, y lateral, z above the road
  // The level without the tones over the case's band, over the recording's first and second
  // half (summary.json's "settling"; NaN when the run has none): a run that had not settled
  // moves between them.
  double first_half_dBA = std::numeric_limits<double>::quiet_NaN();
  double second_half_dBA = std::numeric_limits<double>::quiet_NaN();
};

// spectra.csv: the A-weighted one-third-octave levels of every microphone on one band list.
struct Spectra {
  std::vector<std::string> band_labels;        // nominal frequency as written ("100", "1250")
  std::vector<std::string> artefacts;          // per band: the tones marked there, "" for none
  std::vector<std::string> microphones;        // in file order
  std::vector<std::vector<double>> level_dBA;  // [microphone][band]
};

// forces.csv: the pavement's force on the tire during the recorded stage.
struct ForceHistory {
  std::vector<double> time_s, fx_N, fy_N, fz_N;
  std::vector<double> contact_area_mm2;  // empty if the column is absent
};

// footprint.csv: the static footprint (one row per load).
struct FootprintRow {
  double load_N = 0, length_mm = 0, width_mm = 0, area_mm2 = 0, peak_kPa = 0, mean_kPa = 0;
};

// spl_map.csv: a regular grid on a horizontal plane, x fastest; NaN inside the tire.
struct SplGrid {
  std::vector<double> x_mm, y_mm;  // grid lines, ascending
  double z_mm = 0;
  std::vector<double> spl_dB;  // x_mm.size() × y_mm.size(), index j·nx + i
};

struct RunOutputs {
  std::filesystem::path dir;
  nlohmann::ordered_json summary;  // the whole summary.json, for the tables echoed in the page
  std::vector<MicrophoneLevels> microphones;
  Spectra spectra;
  // A tire rolling in air (summary inputs.in_air) touches no pavement: no forces.csv and no
  // footprint.csv, and the two are left empty.
  bool in_air = false;
  ForceHistory forces;
  std::vector<FootprintRow> footprints;
  std::optional<SplGrid> spl_map;  // absent without --spl-map
};

// Reads summary.json (from `tpn run`), spectra.csv, forces.csv and footprint.csv (required unless
// the tire rolled in air) and
// spl_map.csv (optional) from `dir`. Throws core::InputError naming the file and what is wrong: a
// file missing or unreadable, JSON that does not parse, a key or column missing or of the wrong
// type, a number that does not parse, a summary of another command, spectra whose microphones or
// bands disagree with the summary or with each other, fewer than two force samples, a map that is
// not a regular grid ordered x fastest.
RunOutputs ReadRunOutputs(const std::filesystem::path& dir);

// The value at the dotted `key` of summary.json ("air.steps"), or nullptr if absent.
const nlohmann::ordered_json* Find(const nlohmann::ordered_json& summary, const std::string& key);

}  // namespace tpn::cli::report
