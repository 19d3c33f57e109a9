// Power spectra of a sampled pressure record: the DFT periodogram of thesis Eq 4.4–4.6 and
// Welch's averaged, windowed periodogram for long records.
#pragma once

#include <cstddef>
#include <span>
#include <string>
#include <vector>

namespace tpn::acoustics {

// A one-sided power spectrum on the DFT bins f_k = k·df, k = 0 … N/2 (Eq 4.4).
// bin_power_Pa2[k] is the power in bin k (Pa², not per Hz), normalised so that the sum over all
// bins equals the mean square of the (windowed, averaged) signal — Eq 4.6's convention.
struct Spectrum {
  double df_Hz = 0.0;                 // bin spacing 1/(N·Δ)
  std::vector<double> bin_power_Pa2;  // N/2 + 1 values
  std::size_t segment_length = 0;     // N, samples per transformed segment
  std::size_t segments = 0;           // segments averaged (1 for the periodogram)
  std::size_t samples_used = 0;       // record samples that entered some segment

  [[nodiscard]] double FrequencyHz(std::size_t k) const { return static_cast<double>(k) * df_Hz; }
  [[nodiscard]] double TotalPowerPa2() const;  // Σ_k P(f_k)
};

// Eq 4.4–4.6 exactly: C_n = Σ_k c_k e^{2πikn/N} over the whole record (rectangular window),
// P(f_0) = |C_0|²/N², P(f_k) = (|C_k|² + |C_{N−k}|²)/N², P(f_{N/2}) = |C_{N/2}|²/N² (N even; for
// odd N the last bin pairs like the others). Parseval: Σ P = mean square of the record.
// Cost is that of one FFT of length N; lengths with large prime factors are slow.
Spectrum Periodogram(std::span<const double> pressure_Pa, double sample_rate_Hz);

// kBlackmanHarris: the minimum 4-term Blackman–Harris window (Harris 1978, Proc. IEEE 66(1),
// Table I): main lobe ±4 bins, highest sidelobe −92 dB, for separating tones that stand far over
// the broadband (acoustics/analysis.hpp); Hann's sidelobes (−31 dB, falling 18 dB per octave)
// leak such a tone into the bins beside its main lobe.
enum class Window { kRectangular, kHann, kBlackmanHarris };

// Welch's method: segments of `segment_length` samples, overlapping by at least `overlap` and
// spread evenly from the record's first sample to its last (so every sample is used), each
// multiplied by the window, transformed, turned into Eq 4.6 bin powers normalised by Σw² instead
// of N so that a stationary signal's total power is its mean square; the segments' powers are
// averaged.
struct WelchOptions {
  // Samples per segment. 0 picks the smallest power of two giving df ≤ 1 Hz (so the 20 Hz band,
  // 4.6 Hz wide, spans several bins), halved until segments at the nominal hop would cover at
  // least 3/4 of the record.
  std::size_t segment_length = 0;
  // Least fraction of a segment shared with the next one (more where the segments are spread to
  // fill the record); 0.5 is the usual choice for a Hann window.
  double overlap = 0.5;
  Window window = Window::kHann;

  // False with a reason naming the field if overlap is outside [0, 1) or a given
  // segment_length is below 16.
  bool IsValid(std::string* why) const;
};

// The segment length Welch() will use for a record of `samples` samples at `sample_rate_Hz`.
std::size_t ResolvedSegmentLength(const WelchOptions& options, std::size_t samples,
                                  double sample_rate_Hz);

// Welch-averaged spectrum. Throws core::InputError (key "welch_segment") if the record is shorter
// than one segment, or if the options are invalid.
Spectrum Welch(std::span<const double> pressure_Pa, double sample_rate_Hz,
               const WelchOptions& options);

}  // namespace tpn::acoustics
