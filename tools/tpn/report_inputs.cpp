#include "report_inputs.hpp"

#include <fmt/format.h>

#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

#include "core/error.hpp"
#include "io/csv_table.hpp"

namespace tpn::cli::report {
namespace {

namespace fs = std::filesystem;

constexpr const char* kSummaryAccepted = "the summary.json that `tpn run` writes";

[[noreturn]] void Reject(const fs::path& file, std::string key, std::string problem,
                         std::string accepted, int line = 0) {
  core::InputErrorInfo info;
  info.file = file.string();
  info.line = line;
  info.key = std::move(key);
  info.problem = std::move(problem);
  info.accepted = std::move(accepted);
  throw core::InputError(std::move(info));
}

nlohmann::ordered_json ReadSummary(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) {
    Reject(file, "", fs::exists(file) ? "cannot read" : "missing",
           std::string(kSummaryAccepted) + " (run `tpn run CASE --out DIR` first)");
  }
  std::stringstream text;
  text << in.rdbuf();
  try {
    return nlohmann::ordered_json::parse(text.str());
  } catch (const nlohmann::json::parse_error& e) {
    Reject(file, "", fmt::format("not valid JSON ({})", e.what()), kSummaryAccepted);
  }
}

// The value at `key` of the summary, of the given type (number_float standing for any number,
// since the summary writes counts as integers); rejects a missing or mistyped one.
const nlohmann::ordered_json& Require(const fs::path& file, const nlohmann::ordered_json& summary,
                                      const std::string& key, nlohmann::json::value_t type) {
  const nlohmann::ordered_json* value = Find(summary, key);
  if (value == nullptr) Reject(file, key, "missing", kSummaryAccepted);
  const bool number = type == nlohmann::json::value_t::number_float;
  if (number ? !value->is_number() : value->type() != type) {
    Reject(file, key,
           fmt::format("is {} where {} was expected", value->type_name(),
                       nlohmann::ordered_json(type).type_name()),
           kSummaryAccepted);
  }
  return *value;
}

double RequireNumber(const fs::path& file, const nlohmann::ordered_json& summary,
                     const std::string& key) {
  return Require(file, summary, key, nlohmann::json::value_t::number_float).get<double>();
}

std::vector<MicrophoneLevels> Microphones(const fs::path& file,
                                          const nlohmann::ordered_json& summary) {
  const auto& mics = Require(file, summary, "microphones", nlohmann::json::value_t::object);
  if (mics.empty()) Reject(file, "microphones", "is empty", kSummaryAccepted);
  std::vector<MicrophoneLevels> out;
  for (const auto& [name, mic] : mics.items()) {
    const std::string key = "microphones." + name;
    MicrophoneLevels m;
    m.name = name;
    m.overall_dBA = RequireNumber(file, summary, key + ".overall_dBA");
    m.overall_500_2500Hz_dBA = RequireNumber(file, summary, key + ".overall_dBA_500_2500Hz");
    if (mic.contains("overall_dBA_500_2500Hz_without_tones"))
      m.overall_500_2500Hz_without_tones_dBA =
          RequireNumber(file, summary, key + ".overall_dBA_500_2500Hz_without_tones");
    if (mic.contains("settling") && !mic["settling"].is_null()) {  // null: halves too short
      m.first_half_dBA =
          RequireNumber(file, summary, key + ".settling.first_half_dBA_without_tones");
      m.second_half_dBA =
          RequireNumber(file, summary, key + ".settling.second_half_dBA_without_tones");
    }
    const auto& p = Require(file, summary, key + ".position_mm", nlohmann::json::value_t::array);
    if (p.size() != 3 || !p[0].is_number() || !p[1].is_number() || !p[2].is_number())
      Reject(file, key + ".position_mm", "is not three numbers", "[x, y, z] in mm");
    m.position_mm = {p[0].get<double>(), p[1].get<double>(), p[2].get<double>()};
    out.push_back(std::move(m));
  }
  return out;
}

Spectra ReadSpectra(const fs::path& file, const std::vector<MicrophoneLevels>& mics) {
  const io::CsvTable t = io::ReadCsvTable(
      file,
      "spectra.csv as `tpn run` writes it: columns microphone, band_Hz, level_dBA (and "
      "artefact), the same bands for every microphone of summary.json");
  const std::size_t mic_column = t.Column("microphone");
  const std::size_t band_column = t.Column("band_Hz");
  const std::size_t level_column = t.Column("level_dBA");
  const bool marked = t.HasColumn("artefact");
  const std::size_t artefact_column = marked ? t.Column("artefact") : 0;
  Spectra s;
  std::map<std::string, std::size_t> index;
  for (std::size_t r = 0; r < t.rows.size(); ++r) {
    const auto& row = t.rows[r];
    const std::string& mic = row[mic_column];
    if (!index.contains(mic)) {
      if (!s.microphones.empty() && s.level_dBA.back().size() != s.band_labels.size())
        Reject(file, "band_Hz",
               fmt::format("microphone '{}' has {} bands, the first one {}", s.microphones.back(),
                           s.level_dBA.back().size(), s.band_labels.size()),
               t.accepted, t.lines[r]);
      index[mic] = s.microphones.size();
      s.microphones.push_back(mic);
      s.level_dBA.emplace_back();
    } else if (index[mic] != s.microphones.size() - 1) {
      Reject(file, "microphone", fmt::format("rows of '{}' are not together", mic), t.accepted,
             t.lines[r]);
    }
    auto& levels = s.level_dBA.back();
    const std::size_t band = levels.size();
    if (s.microphones.size() == 1) {
      s.band_labels.push_back(row[band_column]);
      s.artefacts.push_back(marked ? row[artefact_column] : "");
    } else if (band >= s.band_labels.size() || row[band_column] != s.band_labels[band]) {
      Reject(file, "band_Hz",
             fmt::format("band '{}' of '{}' is not band {} of the first microphone",
                         row[band_column], mic, band + 1),
             t.accepted, t.lines[r]);
    } else if (marked && !row[artefact_column].empty()) {
      s.artefacts[band] = row[artefact_column];  // the tones are the same for every microphone
    }
    levels.push_back(t.Number(r, level_column));
  }
  if (s.microphones.empty()) Reject(file, "", "has no bands", t.accepted);
  if (s.level_dBA.back().size() != s.band_labels.size())
    Reject(file, "band_Hz",
           fmt::format("microphone '{}' has {} bands, the first one {}", s.microphones.back(),
                       s.level_dBA.back().size(), s.band_labels.size()),
           t.accepted);
  for (const MicrophoneLevels& m : mics) {
    if (!index.contains(m.name))
      Reject(file, "microphone",
             fmt::format("no rows for '{}', a microphone of summary.json", m.name), t.accepted);
  }
  return s;
}

ForceHistory ReadForces(const fs::path& file) {
  const io::CsvTable t =
      io::ReadCsvTable(file,
                       "forces.csv as `tpn run` writes it: columns t_s, Fx_N, Fy_N, Fz_N (and "
                       "contact_area_mm2), at least two samples");
  ForceHistory f;
  f.time_s = t.Numbers("t_s");
  f.fx_N = t.Numbers("Fx_N");
  f.fy_N = t.Numbers("Fy_N");
  f.fz_N = t.Numbers("Fz_N");
  if (t.HasColumn("contact_area_mm2")) f.contact_area_mm2 = t.Numbers("contact_area_mm2");
  if (f.time_s.size() < 2)
    Reject(file, "", fmt::format("{} sample(s)", f.time_s.size()), t.accepted);
  return f;
}

std::vector<FootprintRow> ReadFootprints(const fs::path& file) {
  const io::CsvTable t = io::ReadCsvTable(
      file,
      "footprint.csv as `tpn run` writes it: columns load_N, length_mm, width_mm, area_mm2, "
      "peak_kPa, mean_kPa, at least one row");
  const auto load = t.Numbers("load_N"), length = t.Numbers("length_mm"),
             width = t.Numbers("width_mm"), area = t.Numbers("area_mm2"),
             peak = t.Numbers("peak_kPa"), mean = t.Numbers("mean_kPa");
  if (t.rows.empty()) Reject(file, "", "has no rows", t.accepted);
  std::vector<FootprintRow> rows;
  for (std::size_t r = 0; r < t.rows.size(); ++r) {
    rows.push_back({load[r], length[r], width[r], area[r], peak[r], mean[r]});
    for (const double v : {load[r], length[r], width[r], area[r], peak[r], mean[r]}) {
      if (!(std::isfinite(v) && v >= 0))
        Reject(file, "", "a load, dimension or stress is negative or not finite", t.accepted,
               t.lines[r]);
    }
  }
  return rows;
}

// x fastest: the grid lines are the x of the first row's y and the y of every nx-th row.
SplGrid ReadSplMap(const fs::path& file) {
  const io::CsvTable t = io::ReadCsvTable(
      file,
      "spl_map.csv as `tpn run --spl-map` writes it: columns x_m, y_m, z_m, spl_dB on a regular "
      "grid of at least 2 × 2 points, x fastest");
  const auto x = t.Numbers("x_m"), y = t.Numbers("y_m"), z = t.Numbers("z_m"),
             spl = t.Numbers("spl_dB");
  SplGrid g;
  std::size_t nx = 0;
  while (nx < x.size() && y[nx] == y[0]) ++nx;
  if (nx < 2 || x.size() % nx != 0 || x.size() / nx < 2)
    Reject(file, "",
           fmt::format("{} points are not a grid of at least 2 × 2 with {} per row", x.size(), nx),
           t.accepted);
  const std::size_t ny = x.size() / nx;
  for (std::size_t i = 0; i < nx; ++i) g.x_mm.push_back(1e3 * x[i]);
  for (std::size_t j = 0; j < ny; ++j) g.y_mm.push_back(1e3 * y[j * nx]);
  g.z_mm = 1e3 * z[0];
  // Every row repeats its grid line's coordinate as written, so the tolerance only needs to
  // absorb the text of a tool that wrote fewer digits.
  const double tolerance_mm =
      1e-6 * (std::abs(g.x_mm.back() - g.x_mm.front()) + std::abs(g.y_mm.back() - g.y_mm.front()));
  for (std::size_t k = 0; k < x.size(); ++k) {
    const std::size_t i = k % nx, j = k / nx;
    const bool ascending =
        (i == 0 || g.x_mm[i] > g.x_mm[i - 1]) && (j == 0 || g.y_mm[j] > g.y_mm[j - 1]);
    if (!(std::isfinite(x[k]) && std::isfinite(y[k]) && std::isfinite(z[k]) && ascending &&
          std::abs(1e3 * x[k] - g.x_mm[i]) <= tolerance_mm &&
          std::abs(1e3 * y[k] - g.y_mm[j]) <= tolerance_mm &&
          std::abs(1e3 * (z[k] - z[0])) <= tolerance_mm))
      Reject(file, "", "this point breaks the regular grid (x fastest, ascending x and y, one z)",
             t.accepted, t.lines[k]);
  }
  g.spl_dB = spl;
  return g;
}

}  // namespace

const nlohmann::ordered_json* Find(const nlohmann::ordered_json& summary, const std::string& key) {
  const nlohmann::ordered_json* node = &summary;
  std::size_t begin = 0;
  while (begin <= key.size()) {
    const std::size_t dot = key.find('.', begin);
    const std::string part = key.substr(begin, dot - begin);
    if (!node->is_object() || !node->contains(part)) return nullptr;
    node = &(*node)[part];
    if (dot == std::string::npos) break;
    begin = dot + 1;
  }
  return node;
}

RunOutputs ReadRunOutputs(const fs::path& dir) {
  RunOutputs r;
  r.dir = dir;
  const fs::path summary_file = dir / "summary.json";
  r.summary = ReadSummary(summary_file);
  const auto command = Require(summary_file, r.summary, "command", nlohmann::json::value_t::string)
                           .get<std::string>();
  if (command != "run")
    Reject(summary_file, "command", fmt::format("is '{}'", command),
           "the summary of `tpn run` (command \"run\"); the report is made from a run's outputs");
  Require(summary_file, r.summary, "tpn_version", nlohmann::json::value_t::string);
  Require(summary_file, r.summary, "case.name", nlohmann::json::value_t::string);
  Require(summary_file, r.summary, "inputs", nlohmann::json::value_t::object);
  RequireNumber(summary_file, r.summary, "air.steps");
  RequireNumber(summary_file, r.summary, "air.cells");
  // The wall-clock times are kept apart from the results (timings.json); the page shows them
  // beside the run statistics when the folder has them.
  if (fs::exists(dir / "timings.json")) r.summary["timings_s"] = ReadSummary(dir / "timings.json");
  r.microphones = Microphones(summary_file, r.summary);
  r.spectra = ReadSpectra(dir / "spectra.csv", r.microphones);
  const nlohmann::ordered_json* in_air = Find(r.summary, "inputs.in_air");
  r.in_air = in_air != nullptr && in_air->is_boolean() && in_air->get<bool>();
  if (!r.in_air) {
    r.forces = ReadForces(dir / "forces.csv");
    r.footprints = ReadFootprints(dir / "footprint.csv");
  }
  if (fs::exists(dir / "spl_map.csv")) r.spl_map = ReadSplMap(dir / "spl_map.csv");
  return r;
}

}  // namespace tpn::cli::report
