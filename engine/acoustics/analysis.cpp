// Pressure record → Welch spectrum → one-third-octave band table → overall levels (Eq 4.23, 6.1).
#include "acoustics/analysis.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "acoustics/levels.hpp"
#include "acoustics/option_checks.hpp"
#include "acoustics/tones.hpp"
#include "core/error.hpp"

namespace tpn::acoustics {
namespace {

// The analysed bands: nominal in [fmin, fmax] and upper edge at or below the Nyquist frequency.
std::vector<Band> AnalysedBands(const AnalysisOptions& options, double sample_rate_Hz) {
  std::vector<Band> bands;
  for (const Band& b : ThirdOctaveBands(options.fmin_Hz, options.fmax_Hz)) {
    if (b.upper_Hz <= 0.5 * sample_rate_Hz) bands.push_back(b);
  }
  return bands;
}

double MeanSquarePa2(std::span<const double> pressure_Pa) {
  double sum = 0.0;
  for (double p : pressure_Pa) sum += p * p;
  return sum / static_cast<double>(pressure_Pa.size());
}

// Eq 6.1 over the (weighted or Z) band levels whose nominal frequency lies in [fmin, fmax].
enum class Level { kZ, kWeighted, kBroadbandWeighted };

double OverallDb(const std::vector<BandLevel>& bands, Level which, double fmin_Hz, double fmax_Hz) {
  std::vector<double> levels;
  levels.reserve(bands.size());
  for (const BandLevel& b : bands) {
    if (b.band.nominal_Hz < fmin_Hz || b.band.nominal_Hz > fmax_Hz) continue;
    levels.push_back(which == Level::kZ          ? b.z_dB
                     : which == Level::kWeighted ? b.weighted_dB
                                                 : b.broadband_weighted_dB);
  }
  return SumLevelsDb(levels);
}

// The closest two of the tones below the Nyquist frequency, in bins; infinite for fewer than two.
double ToneSpacingBins(std::vector<double> tones_Hz, double df_Hz, double nyquist_Hz) {
  std::erase_if(tones_Hz, [&](double f) { return f >= nyquist_Hz; });
  std::sort(tones_Hz.begin(), tones_Hz.end());
  double spacing_Hz = std::numeric_limits<double>::infinity();
  for (std::size_t i = 1; i < tones_Hz.size(); ++i)
    spacing_Hz = std::min(spacing_Hz, tones_Hz[i] - tones_Hz[i - 1]);
  return spacing_Hz / df_Hz;
}

}  // namespace

double RequiredToneSpacingBins(const AnalysisOptions& options) {
  return 2.0 * options.tone_half_width_bins + 2.0;
}

bool AnalysisOptions::IsValid(std::string* why) const {
  return detail::ReportCheck(detail::CheckAnalysisOptions(*this), why);
}

AnalysisResult AnalysePressure(std::span<const double> pressure_Pa, double sample_rate_Hz,
                               const AnalysisOptions& options) {
  detail::ThrowIfFailed(detail::CheckAnalysisOptions(options));
  const Spectrum spectrum = Welch(pressure_Pa, sample_rate_Hz, options.welch);
  const double mean_square = MeanSquarePa2(pressure_Pa);
  if (!std::isfinite(mean_square)) {
    throw core::NumericalError("acoustics: the pressure record contains NaN or Inf samples");
  }

  const std::vector<Band> bands = AnalysedBands(options, sample_rate_Hz);
  const std::vector<double> powers = BandPowersPa2(spectrum, bands);
  const double spacing_bins =
      ToneSpacingBins(options.separated_tones_Hz, spectrum.df_Hz, 0.5 * sample_rate_Hz);
  const bool separable = spacing_bins >= RequiredToneSpacingBins(options);
  std::vector<double> broadband = powers;
  if (!options.separated_tones_Hz.empty() && separable) {
    WelchOptions tone_welch = options.welch;
    tone_welch.window = options.tone_window;
    tone_welch.segment_length = spectrum.segment_length;
    broadband =
        BandPowersPa2(WithoutTones(Welch(pressure_Pa, sample_rate_Hz, tone_welch),
                                   options.separated_tones_Hz, options.tone_half_width_bins),
                      bands);
  } else if (!options.separated_tones_Hz.empty()) {
    broadband = BandPowersPa2(
        WithoutTones(spectrum, options.separated_tones_Hz, options.coarse_tone_half_width_bins),
        bands);
  }
  AnalysisResult r;
  r.tones_separated = options.separated_tones_Hz.empty() || separable;
  r.tone_spacing_bins = spacing_bins;
  r.weighting = options.weighting;
  r.bands.reserve(bands.size());
  for (std::size_t j = 0; j < bands.size(); ++j) {
    BandLevel level;
    level.band = bands[j];
    level.power_Pa2 = powers[j];
    level.z_dB = LevelFromPowerDb(powers[j]);  // Eq 4.23
    const double weighting_dB = WeightingDb(options.weighting, bands[j].mid_Hz);
    level.weighted_dB = level.z_dB + weighting_dB;
    level.broadband_power_Pa2 = broadband[j];
    level.broadband_weighted_dB = LevelFromPowerDb(broadband[j]) + weighting_dB;
    r.bands.push_back(level);
  }
  constexpr double kAll = std::numeric_limits<double>::infinity();
  const double lo_Hz = options.band_limited_fmin_Hz;
  const double hi_Hz = options.band_limited_fmax_Hz;
  r.overall_weighted_dB = OverallDb(r.bands, Level::kWeighted, 0.0, kAll);  // Eq 6.1
  r.overall_z_dB = OverallDb(r.bands, Level::kZ, 0.0, kAll);
  r.band_limited_weighted_dB = OverallDb(r.bands, Level::kWeighted, lo_Hz, hi_Hz);
  r.overall_broadband_weighted_dB = OverallDb(r.bands, Level::kBroadbandWeighted, 0.0, kAll);
  r.band_limited_broadband_weighted_dB =
      OverallDb(r.bands, Level::kBroadbandWeighted, lo_Hz, hi_Hz);
  r.rms_Pa = std::sqrt(mean_square);
  r.spl_dB = LevelFromPowerDb(mean_square);  // Eq 4.23
  r.df_Hz = spectrum.df_Hz;
  r.segment_length = spectrum.segment_length;
  r.segments = spectrum.segments;
  r.samples_used = spectrum.samples_used;
  return r;
}

RecordHalves AnalyseHalves(std::span<const double> pressure_Pa, double sample_rate_Hz,
                           const AnalysisOptions& options) {
  detail::ThrowIfFailed(detail::CheckAnalysisOptions(options));
  const std::size_t n = pressure_Pa.size();
  AnalysisOptions at_whole_resolution = options;
  at_whole_resolution.welch.segment_length =
      ResolvedSegmentLength(options.welch, n, sample_rate_Hz);
  const std::size_t half = std::min(n, std::max(n / 2, at_whole_resolution.welch.segment_length));
  RecordHalves h;
  h.first = AnalysePressure(pressure_Pa.first(half), sample_rate_Hz, at_whole_resolution);
  h.second = AnalysePressure(pressure_Pa.last(half), sample_rate_Hz, at_whole_resolution);
  h.half_samples = half;
  h.shared_samples = 2 * half > n ? 2 * half - n : 0;
  return h;
}

}  // namespace tpn::acoustics
