// Periodogram (thesis Eq 4.4–4.6) and Welch's averaged periodogram. Every transform is Eigen's
// unsupported FFT (kissfft backend) in real-to-complex half-spectrum mode.
#include "acoustics/spectrum.hpp"

#include <fmt/format.h>

#include <cmath>
#include <complex>
#include <numbers>
#include <unsupported/Eigen/FFT>

#include "acoustics/option_checks.hpp"
#include "core/error.hpp"

namespace tpn::acoustics {
namespace {

// Bins k = 0 … floor(N/2) of the DFT of a real record of length N.
std::size_t HalfBins(std::size_t n) {
  return n / 2 + 1;
}

// Eq 4.6 folding of |C_k|² onto the one-sided bins: bin 0 once; bins 1 … N/2 − 1 take |C_k|² +
// |C_{N−k}|² = 2|C_k|² (C_{N−k} = conj C_k for a real record); for even N the Nyquist bin N/2 once;
// for odd N the last bin (N−1)/2 pairs with (N+1)/2 like the others. `scale` is 1/N² (Eq 4.6) or
// 1/(N·Σw²) (Welch).
void FoldOneSided(std::vector<double>& abs2, std::size_t n, double scale) {
  const std::size_t bins = abs2.size();
  for (std::size_t k = 0; k < bins; ++k) {
    const bool self_paired = (k == 0) || (n % 2 == 0 && k == n / 2);
    abs2[k] *= self_paired ? scale : 2.0 * scale;
  }
}

// Periodic ("DFT-even") Hann window w_n = ½(1 − cos 2πn/L), n = 0 … L − 1.
std::vector<double> PeriodicHann(std::size_t length) {
  std::vector<double> w(length);
  const double step = 2.0 * std::numbers::pi / static_cast<double>(length);
  for (std::size_t n = 0; n < length; ++n) {
    w[n] = 0.5 - 0.5 * std::cos(step * static_cast<double>(n));
  }
  return w;
}

// Periodic minimum 4-term Blackman–Harris window (Harris 1978, Table I):
// w_n = a0 − a1 cos x + a2 cos 2x − a3 cos 3x, x = 2πn/L.
std::vector<double> PeriodicBlackmanHarris(std::size_t length) {
  constexpr double a0 = 0.35875;
  constexpr double a1 = 0.48829;
  constexpr double a2 = 0.14128;
  constexpr double a3 = 0.01168;
  std::vector<double> w(length);
  const double step = 2.0 * std::numbers::pi / static_cast<double>(length);
  for (std::size_t n = 0; n < length; ++n) {
    const double x = step * static_cast<double>(n);
    w[n] = a0 - a1 * std::cos(x) + a2 * std::cos(2.0 * x) - a3 * std::cos(3.0 * x);
  }
  return w;
}

std::vector<double> MakeWindow(Window window, std::size_t length) {
  if (window == Window::kHann) return PeriodicHann(length);
  if (window == Window::kBlackmanHarris) return PeriodicBlackmanHarris(length);
  return std::vector<double>(length, 1.0);
}

}  // namespace

double Spectrum::TotalPowerPa2() const {
  double sum = 0.0;
  for (double p : bin_power_Pa2) sum += p;
  return sum;
}

// Eq 4.4–4.6. The sign of the exponent in Eq 4.5 (e^{+2πikn/N}) conjugates C_n relative to the
// forward FFT's e^{−2πikn/N}; |C_n| and hence P(f_k) are unchanged.
Spectrum Periodogram(std::span<const double> pressure_Pa, double sample_rate_Hz) {
  detail::RequireSampleRate(sample_rate_Hz);
  detail::RequireSamples(pressure_Pa.size(), 1);
  const std::size_t n = pressure_Pa.size();

  Eigen::FFT<double> fft;
  fft.SetFlag(Eigen::FFT<double>::HalfSpectrum);
  std::vector<std::complex<double>> c(HalfBins(n));
  fft.fwd(c.data(), pressure_Pa.data(), static_cast<Eigen::Index>(n));

  Spectrum s;
  s.df_Hz = sample_rate_Hz / static_cast<double>(n);  // Eq 4.4: 1/(NΔ)
  s.bin_power_Pa2.resize(c.size());
  for (std::size_t k = 0; k < c.size(); ++k) s.bin_power_Pa2[k] = std::norm(c[k]);
  const double nn = static_cast<double>(n);
  FoldOneSided(s.bin_power_Pa2, n, 1.0 / (nn * nn));  // Eq 4.6a–c
  s.segment_length = n;
  s.segments = 1;
  s.samples_used = n;
  return s;
}

bool WelchOptions::IsValid(std::string* why) const {
  return detail::ReportCheck(detail::CheckWelchOptions(*this), why);
}

// Explicit length as given; otherwise the smallest power of two L ≥ max(16, f_s) (df = f_s/L ≤ 1
// Hz), halved while it exceeds the record but not below 16 (a shorter record then fails in Welch).
std::size_t ResolvedSegmentLength(const WelchOptions& options, std::size_t samples,
                                  double sample_rate_Hz) {
  if (options.segment_length != 0) return options.segment_length;
  constexpr std::size_t kMaxLength = std::size_t{1} << 40;  // guards an absurd sample rate
  std::size_t length = detail::kMinSegmentLength;
  while (static_cast<double>(length) < sample_rate_Hz && length < kMaxLength) length *= 2;
  // Halve until segments at the nominal hop cover at least 3/4 of the record: a 1 s record at
  // 48 kHz would otherwise be analysed as one 32768-sample segment. (Welch() then spreads the
  // segments over the whole record; this rule only sets their length.)
  auto covered = [&](std::size_t l) {
    if (l > samples) return std::size_t{0};
    const auto shared = static_cast<std::size_t>(std::lround(options.overlap * double(l)));
    const std::size_t hop = std::max<std::size_t>(1, l - std::min(shared, l));
    return l + (samples - l) / hop * hop;
  };
  while (4 * covered(length) < 3 * samples && length / 2 >= detail::kMinSegmentLength) length /= 2;
  return length;
}

// Welch: K = ceil((N − L)/hop) + 1 segments, hop = L − round(overlap·L), their starts spread
// evenly from 0 to N − L (segment k at ⌊k(N − L)/(K − 1)⌋), so that the last segment ends at the
// record's end and every sample enters a segment: with the starts at multiples of hop the samples
// after the last whole hop were left out, up to 24 % of a one-revolution record (the tail of a
// coupled run, often its best-settled part). Neighbours then share at least `overlap` of a
// segment. Each segment is windowed, transformed and folded as Eq 4.6 with 1/(L·Σw²) in place
// of 1/L², then averaged over K.
Spectrum Welch(std::span<const double> pressure_Pa, double sample_rate_Hz,
               const WelchOptions& options) {
  detail::ThrowIfFailed(detail::CheckWelchOptions(options));
  detail::RequireSampleRate(sample_rate_Hz);
  const std::size_t n = pressure_Pa.size();
  const std::size_t length = ResolvedSegmentLength(options, n, sample_rate_Hz);
  if (n < length) {
    core::InputErrorInfo info;
    info.key = "welch_segment";
    info.value = fmt::format("{}", length);
    info.problem = fmt::format(
        "record of {} samples is shorter than one Welch segment of {} samples", n, length);
    info.accepted = fmt::format("a segment length of at most {} samples, or a longer record", n);
    throw core::InputError(info);
  }
  const auto shared = static_cast<std::size_t>(std::lround(options.overlap * double(length)));
  const std::size_t hop = std::max<std::size_t>(1, length - std::min(shared, length));
  const std::size_t spread = n - length;  // the last segment's start
  const std::size_t segments = (spread + hop - 1) / hop + 1;

  const std::vector<double> w = MakeWindow(options.window, length);
  double sum_w2 = 0.0;
  for (double wi : w) sum_w2 += wi * wi;

  Eigen::FFT<double> fft;
  fft.SetFlag(Eigen::FFT<double>::HalfSpectrum);
  std::vector<double> segment(length);
  std::vector<std::complex<double>> c(HalfBins(length));
  std::vector<double> acc(c.size(), 0.0);
  for (std::size_t s = 0; s < segments; ++s) {
    const std::size_t start = segments == 1 ? 0 : s * spread / (segments - 1);
    const double* x = pressure_Pa.data() + start;
    for (std::size_t i = 0; i < length; ++i) segment[i] = x[i] * w[i];
    fft.fwd(c.data(), segment.data(), static_cast<Eigen::Index>(length));
    for (std::size_t k = 0; k < c.size(); ++k) acc[k] += std::norm(c[k]);
  }
  FoldOneSided(acc, length, 1.0 / (double(length) * sum_w2 * double(segments)));

  Spectrum out;
  out.df_Hz = sample_rate_Hz / static_cast<double>(length);
  out.bin_power_Pa2 = std::move(acc);
  out.segment_length = length;
  out.segments = segments;
  out.samples_used = n;
  return out;
}

}  // namespace tpn::acoustics
