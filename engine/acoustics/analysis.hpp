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
  double tone_half_width_bins = 3.0;  // bins each side of a tone taken as the tone's, > 0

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
  double rms_Pa = 0;  // of the whole record, time domain
  double spl_dB = 0;  // Eq 4.23 of rms_Pa
  double df_Hz = 0;
  std::size_t segment_length = 0;
  std::size_t segments = 0;
  std::size_t samples_used = 0;
};

// Welch spectrum → bands → levels, with and without the separated tones. Throws core::InputError
// for invalid options or a record too short for one segment (the caller adds the file name).
AnalysisResult AnalysePressure(std::span<const double> pressure_Pa, double sample_rate_Hz,
                               const AnalysisOptions& options);

// Whether a record is stationary: its first and second halves analysed alike. A run that has not
// settled (a start still ringing down, a flow still developing) shows as a level that moves
// between them, and then depends on how long it was recorded. Each half has half the record's
// frequency resolution (Welch's segment length resolved for the half), so a half's levels differ
// from the whole record's by that too; compare the halves with each other. Throws as
// AnalysePressure when a half is too short for one segment.
struct RecordHalves {
  AnalysisResult first, second;
  // second − first, dB: of the overall weighted level without the separated tones.
  [[nodiscard]] double BroadbandChange_dB() const {
    return second.overall_broadband_weighted_dB - first.overall_broadband_weighted_dB;
  }
};
RecordHalves AnalyseHalves(std::span<const double> pressure_Pa, double sample_rate_Hz,
                           const AnalysisOptions& options);

}  // namespace tpn::acoustics
