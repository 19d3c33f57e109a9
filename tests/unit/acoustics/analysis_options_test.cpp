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
  EXPECT_EQ(r.segments, 1u);            // floor((40000 − 32768)/16384) + 1
  EXPECT_EQ(r.samples_used, 32768u);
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
  const RecordHalves h = AnalyseHalves(p, fs, o);
  fmt::print("decaying tone: second half − first {:+.3f} dB (envelope: −8.686)\n",
             h.BroadbandChange_dB());
  EXPECT_NEAR(h.BroadbandChange_dB(), -20.0 * std::log10(std::numbers::e), 0.3);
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
