// `tpn spectrum RECORD`: a microphone pressure record → one-third-octave band table, overall
// dB(A) (full band and the thesis's 500–2500 Hz), spectra.csv, summary.json, optional SVG plot.
#include <fmt/format.h>

#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <vector>

#include "acoustics/analysis.hpp"
#include "acoustics/levels.hpp"
#include "cli_options.hpp"
#include "commands.hpp"
#include "core/error.hpp"
#include "io/atomic_file.hpp"
#include "io/csv_writer.hpp"
#include "io/record.hpp"
#include "io/svg_plot.hpp"
#include "tpn_version.hpp"

namespace tpn::cli {
namespace {

struct SpectrumArgs {
  std::string record;
  std::string out;
  std::string weighting = "A";
  double fmin_Hz = 20.0;
  double fmax_Hz = 20000.0;
  std::size_t welch_segment = 0;
  double pa_per_unit = 1.0;
  std::optional<double> temperature_C;
  double k_dB_per_C = 0.0;
  bool plot = false;
  std::vector<double> tones_Hz;  // separated from the broadband levels (acoustics/tones.hpp)
};

// Temperature correction (Eq 2.2) as a level offset; 0 when no temperature was given.
double TemperatureOffsetDb(const SpectrumArgs& a) {
  if (!a.temperature_C) return 0.0;
  return acoustics::TemperatureCorrectedDb(0.0, *a.temperature_C, a.k_dB_per_C);
}

// With tones (--tones), a last column: the weighted level without them.
std::string BandTable(const acoustics::AnalysisResult& r, double offset_dB, bool with_tones) {
  const auto w = acoustics::WeightingName(r.weighting);
  std::string out =
      fmt::format("{:>9}  {:>9}  {:>9}", "band Hz", "L_Z dB", fmt::format("L_{} dB({})", w, w));
  if (with_tones) out += fmt::format("  {:>9}", "w/o tones");
  out += "\n";
  for (const auto& b : r.bands) {
    out += fmt::format("{:>9}  {:>9.1f}  {:>9.1f}", b.band.Label(), b.z_dB + offset_dB,
                       b.weighted_dB + offset_dB);
    if (with_tones) out += fmt::format("  {:>9.1f}", b.broadband_weighted_dB + offset_dB);
    out += "\n";
  }
  return out;
}

std::string SpectraCsv(const acoustics::AnalysisResult& r, double offset_dB, bool with_tones) {
  const std::string w(acoustics::WeightingName(r.weighting));
  std::vector<std::vector<std::string>> rows;
  for (const auto& b : r.bands) {
    rows.push_back({b.band.Label(), fmt::format("{:.6g}", b.band.mid_Hz),
                    fmt::format("{:.6g}", b.band.lower_Hz), fmt::format("{:.6g}", b.band.upper_Hz),
                    fmt::format("{:.6e}", b.power_Pa2), fmt::format("{:.2f}", b.z_dB + offset_dB),
                    fmt::format("{:.2f}", b.weighted_dB + offset_dB)});
    if (with_tones)
      rows.back().push_back(fmt::format("{:.2f}", b.broadband_weighted_dB + offset_dB));
  }
  std::vector<std::string> header = {"nominal_Hz", "mid_Hz", "lower_Hz",      "upper_Hz",
                                     "power_Pa2",  "L_Z_dB", "L_" + w + "_dB"};
  if (with_tones) header.push_back("L_" + w + "_dB_without_tones");
  return io::FormatCsv(header, rows);
}

nlohmann::ordered_json Summary(const SpectrumArgs& a, const io::PressureRecord& rec,
                               const acoustics::AnalysisResult& r, double offset_dB) {
  const std::string w(acoustics::WeightingName(r.weighting));
  nlohmann::ordered_json j;
  j["tpn_version"] = kVersion;
  j["command"] = "spectrum";
  j["inputs"] = {{"record", a.record},
                 {"format", rec.source},
                 {"pa_per_unit", a.pa_per_unit},
                 {"weighting", w},
                 {"fmin_Hz", a.fmin_Hz},
                 {"fmax_Hz", a.fmax_Hz},
                 {"welch_segment", r.segment_length},
                 {"temperature_C", a.temperature_C ? nlohmann::ordered_json(*a.temperature_C)
                                                   : nlohmann::ordered_json()},
                 {"k_dB_per_C", a.k_dB_per_C},
                 {"tones_Hz", a.tones_Hz}};
  j["record"] = {{"samples", rec.pressure_Pa.size()},
                 {"sample_rate_Hz", rec.sample_rate_Hz},
                 {"duration_s", static_cast<double>(rec.pressure_Pa.size()) / rec.sample_rate_Hz},
                 {"rms_Pa", r.rms_Pa},
                 {"spl_dB", r.spl_dB}};
  j["spectrum"] = {{"method", "Welch, Hann window, 50 % overlap; bins per Eq 4.4-4.6"},
                   {"df_Hz", r.df_Hz},
                   {"segment_length", r.segment_length},
                   {"segments", r.segments},
                   {"samples_used", r.samples_used},
                   {"bands", r.bands.size()}};
  j["levels"] = {{"overall_" + w + "_dB", r.overall_weighted_dB + offset_dB},
                 {"overall_Z_dB", r.overall_z_dB + offset_dB},
                 {"overall_500_2500Hz_" + w + "_dB", r.band_limited_weighted_dB + offset_dB},
                 {"temperature_correction_dB", offset_dB}};
  if (!a.tones_Hz.empty()) {
    j["levels"]["tones_separated"] = r.tones_separated;
    j["levels"]["tone_spacing_bins"] = r.tone_spacing_bins;
    j["levels"]["overall_" + w + "_dB_without_tones"] = r.overall_broadband_weighted_dB + offset_dB;
    j["levels"]["overall_500_2500Hz_" + w + "_dB_without_tones"] =
        r.band_limited_broadband_weighted_dB + offset_dB;
  }
  return j;
}

std::string SpectrumSvg(const SpectrumArgs& a, const acoustics::AnalysisResult& r,
                        double offset_dB) {
  const std::string w(acoustics::WeightingName(r.weighting));
  io::BandChart chart;
  chart.title = fmt::format("{} — L_{} = {:.1f} dB({}) overall",
                            std::filesystem::path(a.record).filename().string(), w,
                            r.overall_weighted_dB + offset_dB, w);
  chart.y_label = "Band level (dB re 20 µPa)";
  io::BarSeries weighted{fmt::format("{}-weighted", w), {}, "#1f77b4"};
  io::BarSeries z{"Z (unweighted)", {}, "#c7c7c7"};
  for (const auto& b : r.bands) {
    chart.band_labels.push_back(b.band.Label());
    weighted.values_dB.push_back(b.weighted_dB + offset_dB);
    z.values_dB.push_back(b.z_dB + offset_dB);
  }
  chart.series = {z, weighted};
  chart.footnote = fmt::format(
      "One-third-octave bands (IEC 61260-1), IEC 61672-1 weighting; Welch, {} "
      "segments of {} samples, df = {:.3g} Hz; 500–2500 Hz: {:.1f} dB({})",
      r.segments, r.segment_length, r.df_Hz, r.band_limited_weighted_dB + offset_dB, w);
  return io::BandChartSvg(chart);
}

int RunSpectrum(const SpectrumArgs& a) {
  const auto weighting = acoustics::ParseWeighting(a.weighting);
  if (!weighting) throw OptionError("--weighting", a.weighting, "unknown weighting", "A, C or Z");
  if (!(a.fmin_Hz < a.fmax_Hz))
    throw OptionError("--fmin/--fmax", fmt::format("{:g}/{:g}", a.fmin_Hz, a.fmax_Hz),
                      "empty band range", "fmin < fmax, both in 10 … 20000 Hz");
  if (a.k_dB_per_C != 0.0 && !a.temperature_C)
    throw OptionError("--k-dB-per-C", fmt::format("{:g}", a.k_dB_per_C), "needs --temperature-C",
                      "--temperature-C T together with --k-dB-per-C K (Eq 2.2)");

  io::RecordOptions record_options;
  record_options.pa_per_unit = a.pa_per_unit;
  const io::PressureRecord record = io::ReadPressureRecord(a.record, record_options);

  acoustics::AnalysisOptions options;
  options.weighting = *weighting;
  options.fmin_Hz = a.fmin_Hz;
  options.fmax_Hz = a.fmax_Hz;
  options.welch.segment_length = a.welch_segment;
  options.separated_tones_Hz = a.tones_Hz;
  acoustics::AnalysisResult result;
  try {
    result = acoustics::AnalysePressure(record.pressure_Pa, record.sample_rate_Hz, options);
  } catch (const core::InputError& e) {  // name the record in the message
    auto info = e.info();
    info.file = a.record;
    throw core::InputError(info);
  }
  const double offset = TemperatureOffsetDb(a);
  const std::filesystem::path out =
      a.out.empty() ? std::filesystem::path("results") / record.name : std::filesystem::path(a.out);

  // Everything is computed before anything is written; each file is written atomically.
  const std::string csv = SpectraCsv(result, offset, !a.tones_Hz.empty());
  const std::string json = Summary(a, record, result, offset).dump(2) + "\n";
  const std::string svg = a.plot ? SpectrumSvg(a, result, offset) : "";
  io::CreateOutputDirectory(out);
  io::WriteFileAtomically(out / "spectra.csv", csv);
  io::WriteFileAtomically(out / "summary.json", json);
  if (a.plot) io::WriteFileAtomically(out / "spectrum.svg", svg);

  const auto w = acoustics::WeightingName(result.weighting);
  fmt::print("{}: {} samples at {:g} Hz ({:.3f} s), Welch {} × {} samples, df = {:.3g} Hz\n",
             a.record, record.pressure_Pa.size(), record.sample_rate_Hz,
             static_cast<double>(record.pressure_Pa.size()) / record.sample_rate_Hz,
             result.segments, result.segment_length, result.df_Hz);
  if (a.temperature_C)
    fmt::print("levels corrected to 20 °C (Eq 2.2): T = {:g} °C, K = {:g} dB/°C → {:+.2f} dB\n",
               *a.temperature_C, a.k_dB_per_C, offset);
  fmt::print("{}", BandTable(result, offset, !a.tones_Hz.empty()));
  fmt::print(
      "overall L_{0}: {1:.1f} dB({0})   500–2500 Hz: {2:.1f} dB({0})   unweighted: {3:.1f} dB\n", w,
      result.overall_weighted_dB + offset, result.band_limited_weighted_dB + offset,
      result.overall_z_dB + offset);
  if (!a.tones_Hz.empty())
    fmt::print(
        "without the tones (--tones): overall {1:.1f} dB({0})   500–2500 Hz: {2:.1f} dB({0})\n", w,
        result.overall_broadband_weighted_dB + offset,
        result.band_limited_broadband_weighted_dB + offset);
  if (!a.tones_Hz.empty() && !result.tones_separated)
    fmt::print(
        "note: the tones lie {:.1f} bins apart, fewer than the {:.0f} that Blackman-Harris "
        "needs: taken out of the Hann spectrum (±{:g} bins), so the levels without them still "
        "carry some of their leakage; a longer record (or --welch-segment) separates them\n",
        result.tone_spacing_bins, acoustics::RequiredToneSpacingBins(options),
        options.coarse_tone_half_width_bins);
  fmt::print("wrote {}/spectra.csv, summary.json{}\n", out.string(),
             a.plot ? ", spectrum.svg" : "");
  return 0;
}

}  // namespace

Runner AddSpectrumCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "spectrum",
      "One-third-octave spectrum and overall level of a microphone pressure record.\n"
      "RECORD is a CSV with columns time_s, pressure_Pa (header required) or a WAV file.\n"
      "Prints the band table and overall level; writes spectra.csv and summary.json (and\n"
      "spectrum.svg with --plot) under --out.");
  auto a = std::make_shared<SpectrumArgs>();
  cmd->add_option("RECORD", a->record, "Pressure record: .csv (time_s, pressure_Pa) or .wav")
      ->required();
  cmd->add_option("--out", a->out, "Output folder (default: results/<record name>/)");
  cmd->add_option("--weighting", a->weighting, "Frequency weighting: A, C or Z")
      ->capture_default_str();
  cmd->add_option("--fmin", a->fmin_Hz, "Lowest band, nominal Hz")
      ->capture_default_str()
      ->check(CLI::Range(10.0, 20000.0));
  cmd->add_option("--fmax", a->fmax_Hz,
                  "Highest band, nominal Hz (bands above Nyquist are dropped)")
      ->capture_default_str()
      ->check(CLI::Range(10.0, 20000.0));
  cmd->add_option(
      "--welch-segment", a->welch_segment,
      "Samples per Welch segment, Hann window, 50 % overlap (default: smallest power of two\n"
      "with df <= 1 Hz, halved until the segments cover at least 3/4 of the record)");
  cmd->add_option("--pa-per-unit", a->pa_per_unit, "WAV calibration: pascal per full-scale unit")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  cmd->add_option("--temperature-C", a->temperature_C,
                  "Air temperature of the record; corrects levels to 20 °C (Eq 2.2)")
      ->check(CLI::Range(-30.0, 60.0));
  cmd->add_option("--k-dB-per-C", a->k_dB_per_C, "Temperature coefficient K of Eq 2.2 (dB/°C)")
      ->capture_default_str();
  cmd->add_flag("--plot", a->plot, "Also write spectrum.svg");
  cmd->add_option("--tones", a->tones_Hz,
                  "Known tones (Hz, comma-separated) to separate from the broadband: in a\n"
                  "Blackman-Harris spectrum of the same segments their lines (±5 bins) take\n"
                  "the mean of the bins beside them (Hann and ±3 bins when the tones lie\n"
                  "closer than 12 bins, with a note), and the levels without them are\n"
                  "printed too (e.g. a tire mesh's element-passing tones)")
      ->delimiter(',')
      ->check(CLI::PositiveNumber);
  cmd->footer(
      "Examples:\n"
      "  tpn spectrum data/records/cpx_like_70kmh.csv --plot\n"
      "  tpn spectrum mic.wav --pa-per-unit 20 --weighting A --fmin 100 --fmax 5000\n"
      "  tpn spectrum mic.csv --temperature-C 28 --k-dB-per-C -0.06 --out results/run1");
  return [a]() { return RunSpectrum(*a); };
}

}  // namespace tpn::cli
