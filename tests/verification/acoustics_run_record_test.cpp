// The tones of a real run taken out of its record (acoustics/analysis.hpp, tone_window): the CPX
// rear microphone of the quick default case (data/cases/quick_70kmh.toml, 0.5 + 0.5 revolutions
// of settling, 3 recorded; tpn at 23:54 UTC on 2026-12-21), kept as a 32-bit float WAV at 50 kHz
// in tests/data/quick_70kmh_cpx_rear.wav. Its element-passing tone, 24 × the mean rotation of
// 58.494 rad/s = 223.431 Hz (summary.json, element_passing_Hz), and harmonics stand 35–45 dB over
// the broadband and are modulated by the rolling.
// What must hold: the level without the tones does not depend on how long the record is, and it
// agrees with an estimate that uses no window at all to remove the tones — a least-squares fit of
// the harmonics subtracted from the record before its spectrum.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <span>
#include <vector>

#include "acoustics/analysis.hpp"
#include "io/record.hpp"

namespace tpn::acoustics {
namespace {

constexpr double kElementPassing_Hz = 223.431;

struct Record {
  std::vector<double> pressure_Pa;
  double sample_rate_Hz = 0;
};

Record RunRecord() {
  const io::PressureRecord r =
      io::ReadPressureRecord(TPN_SOURCE_DIR "/tests/data/quick_70kmh_cpx_rear.wav", {});
  return {r.pressure_Pa, r.sample_rate_Hz};
}

// The analysis of `tpn run` for this case: A-weighted, 100–1000 Hz (run.fmin_Hz, fmax_Hz), the
// tones up to 1.2·fmax.
AnalysisOptions RunAnalysis() {
  AnalysisOptions o;
  o.fmin_Hz = 100.0;
  o.fmax_Hz = 1000.0;
  for (int k = 1; k * kElementPassing_Hz <= 1200.0; ++k)
    o.separated_tones_Hz.push_back(k * kElementPassing_Hz);
  return o;
}

// The first `fraction` of the record, analysed.
AnalysisResult Part(const Record& r, double fraction, const AnalysisOptions& o) {
  const auto n = static_cast<std::size_t>(fraction * static_cast<double>(r.pressure_Pa.size()));
  return AnalysePressure(std::span<const double>(r.pressure_Pa).first(n), r.sample_rate_Hz, o);
}

// The record less its least-squares fit by a constant and the harmonics of f0 below the Nyquist
// frequency (one sine and one cosine each).
std::vector<double> WithoutFittedHarmonics(const Record& r, double f0_Hz) {
  const auto n = static_cast<Eigen::Index>(r.pressure_Pa.size());
  const auto harmonics = static_cast<Eigen::Index>(0.5 * r.sample_rate_Hz / f0_Hz);
  Eigen::MatrixXd a(n, 1 + 2 * harmonics);
  for (Eigen::Index i = 0; i < n; ++i) {
    const double phase = 2.0 * std::numbers::pi * f0_Hz * static_cast<double>(i) / r.sample_rate_Hz;
    a(i, 0) = 1.0;
    for (Eigen::Index k = 1; k <= harmonics; ++k) {
      a(i, 2 * k - 1) = std::cos(static_cast<double>(k) * phase);
      a(i, 2 * k) = std::sin(static_cast<double>(k) * phase);
    }
  }
  const Eigen::Map<const Eigen::VectorXd> p(r.pressure_Pa.data(), n);
  const Eigen::VectorXd fit = a * a.colPivHouseholderQr().solve(p);
  const Eigen::VectorXd rest = p - fit;
  return {rest.data(), rest.data() + n};
}

TEST(RunRecordTones, TheLevelWithoutTheTonesDoesNotDependOnTheRecordLength) {
  // The whole 3 revolutions, the first 1.5 and the first 1.0 (segments of 8192, 4096 and 4096
  // samples, 37, 18 and 18 tone periods): 66.99, 67.01 and 67.93 dB(A) (before Welch's segments
  // were spread over the whole record, 67.16, 66.34 and 67.53). Tolerance: 1.5 dB
  // between the longest and any shorter one (a one- or two-segment estimate of this broadband
  // scatters by ≈ ±0.5 dB, and the three see different stretches of a rolling tire). With the
  // levels' Hann window and ±3 bins in place of Blackman–Harris and ±5, the same three give
  // 77.33, 80.12 and 80.26 dB(A) (printed; checked to spread by more than 2 dB): the tones'
  // leakage, growing as the segments shorten, was counted as broadband.
  const Record r = RunRecord();
  ASSERT_EQ(r.sample_rate_Hz, 50000.0);
  const AnalysisOptions o = RunAnalysis();
  AnalysisOptions hann = o;
  hann.tone_window = Window::kHann;
  hann.tone_half_width_bins = 3.0;
  std::vector<double> levels;
  std::vector<double> hann_levels;
  for (const double fraction : {1.0, 0.5, 1.0 / 3.0}) {
    const AnalysisResult a = Part(r, fraction, o);
    EXPECT_TRUE(a.tones_separated) << fraction;
    levels.push_back(a.overall_broadband_weighted_dB);
    hann_levels.push_back(Part(r, fraction, hann).overall_broadband_weighted_dB);
    fmt::print(
        "{:.2f} of the record: {} samples a segment, {:.1f} tone periods; without the "
        "tones {:.2f} dB(A) (Hann ±3: {:.2f})\n",
        fraction, a.segment_length, a.tone_spacing_bins, levels.back(), hann_levels.back());
  }
  for (std::size_t i = 1; i < levels.size(); ++i) EXPECT_NEAR(levels[i], levels[0], 1.5) << i;
  EXPECT_GT(*std::max_element(hann_levels.begin(), hann_levels.end()) - hann_levels[0], 2.0);
}

TEST(RunRecordTones, TheLevelWithoutTheTonesAgreesWithAFitOfTheHarmonics) {
  // The harmonics (all 111 below the Nyquist frequency) fitted by least squares at the measured
  // element-passing frequency and subtracted; the rest analysed with no tone taken out. A fit
  // at a fixed frequency and amplitude leaves the tones' modulation in the record, so it is an
  // upper estimate of the broadband; tolerance 1.5 dB. 66.99 against 67.48 dB(A) (67.16 against
  // 67.18 before Welch's segments were spread over the whole record).
  const Record r = RunRecord();
  const AnalysisOptions o = RunAnalysis();
  const double separated = Part(r, 1.0, o).overall_broadband_weighted_dB;
  AnalysisOptions plain = o;
  plain.separated_tones_Hz.clear();
  const std::vector<double> rest = WithoutFittedHarmonics(r, kElementPassing_Hz);
  const double fitted = AnalysePressure(rest, r.sample_rate_Hz, plain).overall_weighted_dB;
  fmt::print("without the tones {:.2f} dB(A); the record less its fitted harmonics {:.2f}\n",
             separated, fitted);
  EXPECT_NEAR(separated, fitted, 1.5);
}

}  // namespace
}  // namespace tpn::acoustics
