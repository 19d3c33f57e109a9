// AnalysisOptions checks and the band selection of AnalysePressure.
#include "acoustics/analysis.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "core/error.hpp"

namespace tpn::acoustics {
namespace {

TEST(AnalysisOptions, DefaultsAreValid) {
  EXPECT_TRUE(AnalysisOptions{}.IsValid(nullptr));
}

TEST(AnalysisOptions, ReversedRangeIsRejectedWithItsName) {
  AnalysisOptions o;
  o.fmax_Hz = 10.0;  // below fmin_Hz = 20
  std::string why;
  EXPECT_FALSE(o.IsValid(&why));
  EXPECT_NE(why.find("fmax_Hz"), std::string::npos) << why;
  o = AnalysisOptions{};
  o.band_limited_fmin_Hz = -1.0;
  EXPECT_FALSE(o.IsValid(&why));
  EXPECT_NE(why.find("band_limited_fmin_Hz"), std::string::npos) << why;
  o = AnalysisOptions{};
  o.welch.overlap = 2.0;
  EXPECT_FALSE(o.IsValid(&why));
  EXPECT_NE(why.find("overlap"), std::string::npos) << why;
}

TEST(AnalysePressure, InvalidOptionsThrowInputError) {
  const std::vector<double> p(70000, 0.0);
  AnalysisOptions o;
  o.fmin_Hz = 0.0;
  EXPECT_THROW((void)AnalysePressure(p, 50000.0, o), core::InputError);
}

TEST(AnalysePressure, DropsBandsAboveNyquistAndFillsBookkeeping) {
  // Thesis sample rate 20 kHz: Nyquist 10 kHz; the 8 kHz band's upper edge (8.91 kHz) fits,
  // the 10 kHz band's (11.2 kHz) does not.
  const double fs = 20000.0;
  std::vector<double> p(40000);
  for (std::size_t n = 0; n < p.size(); ++n) p[n] = std::sin(0.1 * static_cast<double>(n));
  const AnalysisResult r = AnalysePressure(p, fs, AnalysisOptions{});
  ASSERT_FALSE(r.bands.empty());
  EXPECT_EQ(r.bands.front().band.Label(), "20");
  EXPECT_EQ(r.bands.back().band.Label(), "8000");
  EXPECT_EQ(r.segment_length, 32768u);  // automatic rule at 20 kHz
  EXPECT_EQ(r.segments, 2u);            // ceil((40000 − 32768)/16384) + 1: at 0 and 7232
  EXPECT_EQ(r.samples_used, 40000u);
  EXPECT_NEAR(r.rms_Pa, std::sqrt(0.5), 1e-3);  // sine of unit amplitude; 1e-3 for the ends
  EXPECT_EQ(r.weighting, Weighting::kA);
}

TEST(AnalysePressure, NanSampleIsANumericalError) {
  std::vector<double> p(70000, 0.0);
  p[12345] = std::nan("");
  EXPECT_THROW((void)AnalysePressure(p, 50000.0, AnalysisOptions{}), core::NumericalError);
}

TEST(AnalyseHalves, ADecayingToneLosesWhatItsEnvelopeSays) {
  // p = e^(−t/τ) sin(2π 500 t) over T: the mean square of the second half over the first is
  // e^(−T/τ) (∫ e^(−2t/τ) over [T/2, T] against [0, T/2]), and any window shifted by T/2 sees
  // the same ratio. T = 0.1 s, τ = 0.05 s: −10 log10(e²) = −8.69 dB. Tolerance 0.3 dB.
  const double fs = 50000.0, tau = 0.05;
  std::vector<double> p(5000);
  for (std::size_t n = 0; n < p.size(); ++n) {
    const double t = static_cast<double>(n) / fs;
    p[n] = std::exp(-t / tau) * std::sin(2.0 * std::numbers::pi * 500.0 * t);
  }
  AnalysisOptions o;
  o.fmin_Hz = 100.0;
  o.fmax_Hz = 2500.0;
  o.welch.segment_length = 1024;  // three segments a half, each shifted by T/2 from its pair
  const RecordHalves h = AnalyseHalves(p, fs, o);
  fmt::print("decaying tone: second half − first {:+.3f} dB (envelope: −8.686)\n",
             h.BroadbandChange_dB());
  EXPECT_EQ(h.shared_samples, 0u);
  EXPECT_NEAR(h.BroadbandChange_dB(), -20.0 * std::log10(std::numbers::e), 0.3);
}

TEST(AnalyseHalves, AStrongToneIsTakenOutOfEachHalfAsOutOfTheWhole) {
  // The quick mesh's case: a short record (0.3 s, 2048-sample segments at 20 kHz) whose
  // element-passing tone (158 Hz and harmonics) stands 40 dB over white noise. Each half,
  // analysed at the whole record's resolution, keeps the whole's unweighted 100–2500 Hz level
  // without the tones within 1.2 dB (3σ of a one-segment Blackman–Harris estimate over ≈ 240
  // bins). Analysed at its own resolution (1024 samples, 6.5 bins between the tones, too close
  // for Blackman–Harris, so Hann's ±3 bins), a half counts the tones' leakage as broadband:
  // printed, and checked to be more than 3 dB over.
  const double fs = 20000.0;
  std::mt19937_64 rng(11);
  std::normal_distribution<double> normal(0.0, 0.01);
  std::vector<double> p(6000);
  for (std::size_t n = 0; n < p.size(); ++n) {
    const double t = static_cast<double>(n) / fs;
    p[n] = normal(rng);
    for (int k = 1; k <= 6; ++k) p[n] += std::sin(2.0 * std::numbers::pi * 158.3 * k * t + k) / k;
  }
  AnalysisOptions o;
  o.weighting = Weighting::kZ;
  o.fmin_Hz = 100.0;
  o.fmax_Hz = 2500.0;
  for (int k = 1; k <= 6; ++k) o.separated_tones_Hz.push_back(158.3 * k);
  const AnalysisResult whole = AnalysePressure(p, fs, o);
  const RecordHalves h = AnalyseHalves(p, fs, o);
  const AnalysisResult own = AnalysePressure(std::span<const double>(p).first(3000), fs, o);
  fmt::print(
      "tone over noise: whole {:.2f}, halves {:.2f} / {:.2f} dB without the tones; the first "
      "half at its own resolution {:.2f}\n",
      whole.overall_broadband_weighted_dB, h.first.overall_broadband_weighted_dB,
      h.second.overall_broadband_weighted_dB, own.overall_broadband_weighted_dB);
  EXPECT_EQ(h.first.segment_length, whole.segment_length);
  EXPECT_TRUE(h.first.tones_separated);
  EXPECT_NEAR(h.first.overall_broadband_weighted_dB, whole.overall_broadband_weighted_dB, 1.2);
  EXPECT_NEAR(h.second.overall_broadband_weighted_dB, whole.overall_broadband_weighted_dB, 1.2);
  EXPECT_FALSE(own.tones_separated);
  EXPECT_GT(own.overall_broadband_weighted_dB - whole.overall_broadband_weighted_dB, 3.0);
}

TEST(AnalyseHalves, ARecordOfOneSegmentHasOverlappingHalves) {
  // 1.2 segments: each half is one segment, the record's first and its last; they share
  // 2·L − N samples.
  std::vector<double> p(1229, 0.0);
  for (std::size_t n = 0; n < p.size(); ++n) p[n] = std::sin(0.3 * static_cast<double>(n));
  AnalysisOptions o;
  o.fmin_Hz = 100.0;
  o.fmax_Hz = 2500.0;
  o.welch.segment_length = 1024;
  const RecordHalves h = AnalyseHalves(p, 20000.0, o);
  EXPECT_EQ(h.half_samples, 1024u);
  EXPECT_EQ(h.shared_samples, 2u * 1024u - 1229u);
  EXPECT_NEAR(h.SharedFraction(), 819.0 / 1024.0, 1e-12);
  EXPECT_EQ(h.first.segments, 1u);
}

TEST(AnalyseHalves, StationaryNoiseKeepsItsLevel) {
  // Gaussian white noise, 4 s at 50 kHz: each half's A-weighted level over 100–2500 Hz comes
  // from 5 Welch segments of 32768 samples, ≈ 1000 bins of 1.5 Hz above 1 kHz where the weighting
  // puts most of it, ≈ 7000 degrees of freedom: a standard deviation of ≈ 0.07 dB per half, 0.1 dB
  // for their difference. Tolerance 0.3 dB, 3σ. (A 0.2 s record, ≈ 300 degrees of freedom, moves
  // by 0.44 dB between its halves with this seed.)
  std::mt19937_64 rng(7);
  std::normal_distribution<double> normal(0.0, 1.0);
  std::vector<double> p(200000);
  for (double& x : p) x = normal(rng);
  AnalysisOptions o;
  o.fmin_Hz = 100.0;
  o.fmax_Hz = 2500.0;
  const RecordHalves h = AnalyseHalves(p, 50000.0, o);
  fmt::print("white noise: second half − first {:+.3f} dB\n", h.BroadbandChange_dB());
  EXPECT_NEAR(h.BroadbandChange_dB(), 0.0, 0.3);
}

}  // namespace
}  // namespace tpn::acoustics
