// From a pressure record to the band table and overall levels that CPX/OBSI reports contain.
#pragma once

#include <span>
#include <string>
#include <vector>

#include "acoustics/bands.hpp"
#include "acoustics/spectrum.hpp"
#include "acoustics/weighting.hpp"

namespace tpn::acoustics {

struct AnalysisOptions {
  Weighting weighting = Weighting::kA;
  // Bands analysed, by nominal frequency; bands whose upper edge lies above the Nyquist frequency
  // are dropped. 20 Hz … 20 kHz is the audible range of IEC 61260-1's nominal labels.
  double fmin_Hz = 20.0;
  double fmax_Hz = 20000.0;
  // The band-limited overall level the thesis reports (its figures are over 500–2500 Hz).
  double band_limited_fmin_Hz = 500.0;
  double band_limited_fmax_Hz = 2500.0;
  WelchOptions welch;
  // Known tones to separate from the broadband (tones.hpp), e.g. the tire mesh's element-passing
  // harmonics (DESIGN.md §5 (e)). Empty: the broadband levels equal the levels.
  std::vector<double> separated_tones_Hz;
  // The tones are separated from a second Welch spectrum, of the same segments, under this
  // window. Why not the levels' Hann: the quick mesh's element-passing tones stand 35–45 dB over
  // the broadband, and Hann's sidelobes carry them past any few bins; the leakage was then counted
  // as broadband, and grew as the segments shortened. The 70 km/h quick case's CPX rear level
  // without the tones, from the first 3, 1.5 and 1.0 of 3 recorded revolutions: 77.4, 80.1 and
  // 80.3 dB(A) with Hann, 67.2, 66.3 and 67.5 with Blackman–Harris; a least-squares fit of the
  // harmonics subtracted from the whole record, using no window to take them out, leaves 67.2
  // (tests/verification/acoustics_run_record_test.cpp).
  Window tone_window = Window::kBlackmanHarris;
  // Bins each side of a tone taken as the tone's, > 0: Blackman–Harris's main lobe (±4 bins) and
  // a bin of drift.
  double tone_half_width_bins = 5.0;
  // When the tones lie closer than 2·tone_half_width_bins + 2 bins (too few tone periods in a
  // segment: a short record, a low tone), no bin between them is clear of both main lobes, and
  // the tones are separated as before instead, from the Hann spectrum with this half width (its
  // main lobe ±2 bins and one of drift); AnalysisResult::tones_separated is then false, and the
  // levels without the tones carry the tones' leakage.
  double coarse_tone_half_width_bins = 3.0;

  bool IsValid(std::string* why) const;
};

struct BandLevel {
  Band band;
  double power_Pa2 = 0;    // band power (mean square)
  double z_dB = 0;         // unweighted band level, Eq 4.23
  double weighted_dB = 0;  // z_dB + weighting at the exact mid-band frequency
  // The same without the separated tones (AnalysisOptions::separated_tones_Hz).
  double broadband_power_Pa2 = 0;
  double broadband_weighted_dB = 0;
};

struct AnalysisResult {
  Weighting weighting = Weighting::kA;
  std::vector<BandLevel> bands;
  double overall_weighted_dB = 0;       // Eq 6.1 over all analysed bands
  double overall_z_dB = 0;              // the same, unweighted
  double band_limited_weighted_dB = 0;  // Eq 6.1 over band_limited_fmin … fmax
  // The two weighted overall levels without the separated tones.
  double overall_broadband_weighted_dB = 0;
  double band_limited_broadband_weighted_dB = 0;
  // Whether the tones were separated under AnalysisOptions::tone_window (true without tones),
  // and the closest two tones' distance in bins (infinite for fewer than two tones).
  bool tones_separated = true;
  double tone_spacing_bins = 0;
  double rms_Pa = 0;  // of the whole record, time domain
  double spl_dB = 0;  // Eq 4.23 of rms_Pa
  double df_Hz = 0;
  std::size_t segment_length = 0;
  std::size_t segments = 0;
  std::size_t samples_used = 0;
};

// The closest spacing, in bins, that the tones need to be separated under options.tone_window:
// their main lobes (±tone_half_width_bins each) and a bin of flank between them,
// 2·tone_half_width_bins + 2 (12 with the defaults).
double RequiredToneSpacingBins(const AnalysisOptions& options);

// Welch spectrum → bands → levels, with and without the separated tones. Throws core::InputError
// for invalid options or a record too short for one segment (the caller adds the file name).
AnalysisResult AnalysePressure(std::span<const double> pressure_Pa, double sample_rate_Hz,
                               const AnalysisOptions& options);

// Whether a record is stationary: its first and second halves analysed alike. A run that has not
// settled (a start still ringing down, a flow still developing) shows as a level that moves
// between them, and then depends on how long it was recorded. Both halves are analysed at the
// whole record's frequency resolution (its Welch segment length), so that a separated tone
// leaks into its neighbours and is taken out exactly as in the whole record: at half the
// resolution a tone 35–45 dB over the broadband (the quick mesh's element-passing tone) leaks
// past its ±3 bins and a half's level "without the tones" is then mostly the tone's leakage
// (+17 and +24 dB over the whole record's 67.1 dB(A) at 50 km/h on the quick preset). A record
// shorter than two segments has halves of one segment each, its first and its last: they share
// `shared_samples`, and the change is the smaller for it: a small change with much of each half
// shared says little about the record's trend, but a large one is the record's (shared samples
// move both halves alike: at 61 meridional nodes and 0.5 revolution settled the quick case's
// halves, sharing 69 %, read 50.1 and 44.6 dB(A), and settled 2.0 revolutions 37.6 and 38.2).
// Throws as AnalysePressure when the record is too short for one segment.
struct RecordHalves {
  AnalysisResult first, second;
  std::size_t half_samples = 0;    // samples in each half
  std::size_t shared_samples = 0;  // samples in both halves (0 when the record holds two segments)
  [[nodiscard]] double SharedFraction() const {
    return half_samples == 0 ? 0.0 : double(shared_samples) / double(half_samples);
  }
  // second − first, dB: of the overall weighted level without the separated tones.
  [[nodiscard]] double BroadbandChange_dB() const {
    return second.overall_broadband_weighted_dB - first.overall_broadband_weighted_dB;
  }
};
RecordHalves AnalyseHalves(std::span<const double> pressure_Pa, double sample_rate_Hz,
                           const AnalysisOptions& options);

// A record whose halves' levels without the tones differ by more than this has not settled: its
// level depends on how long it was recorded. The effects the studies look for are of that size
// (Table 7.5: +1.7 dB(A) per doubling of load), so a level that moves more cannot show them.
inline constexpr double kUnsettledChange_dB = 1.0;

}  // namespace tpn::acoustics
