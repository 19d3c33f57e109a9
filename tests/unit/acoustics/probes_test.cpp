// ProbeRecorder resampling, its checks, probes.csv and the per-probe analysis.
#include "acoustics/probes.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/error.hpp"

namespace tpn::acoustics {
namespace {

constexpr double kPi = std::numbers::pi;

std::vector<Probe> TwoProbes() {
  return {{"a", Eigen::Vector3d(-0.2, 0.3, 0.1)}, {"b", Eigen::Vector3d(0.2, 0.3, 0.1)}};
}

// Solver steps around 1e-5 s, varying by ±20 % in a fixed irregular pattern.
double Step(int n) {
  return 1e-5 * (1.0 + 0.2 * std::sin(0.7 * n) * std::cos(1.3 * n));
}

TEST(ProbeRecorder, ResamplesAToneFromAnIrregularStep) {
  const double f = 1000.0, fs = 50000.0;
  ProbeRecorder r(TwoProbes());
  double t = 0.0;
  for (int n = 0; t < 0.02; ++n) {
    const double p[2] = {std::sin(2 * kPi * f * t), -2.0 * std::sin(2 * kPi * f * t)};
    r.Record(t, p);
    t += Step(n);
  }
  const std::vector<double>& times = r.Times();
  ASSERT_GT(times.size(), 900u);  // ~0.02 s × 50 kHz
  double worst = 0.0;
  for (std::size_t k = 0; k < times.size(); ++k) {
    // t0 = 0, so the instants are k/fs computed the same way: bit-for-bit equal.
    ASSERT_EQ(times[k], static_cast<double>(k) / fs) << k;
    const double exact = std::sin(2 * kPi * f * times[k]);
    worst = std::max(worst, std::abs(r.Samples(0)[k] - exact));
    ASSERT_NEAR(r.Samples(1)[k], -2.0 * r.Samples(0)[k], 1e-12);  // same weights for each probe
  }
  // Linear interpolation error ≤ (π f h)²/2 · A = 7.1e-4 for h ≤ 1.2e-5 s: within 1e-3 of A = 1.
  EXPECT_LT(worst, 1e-3);
  EXPECT_LE(r.LargestStep_s(), 1.2e-5 + 1e-18);
}

TEST(ProbeRecorder, RejectsNonIncreasingTimeAndNonFinitePressure) {
  ProbeRecorder r(TwoProbes());
  const double p[2] = {0.0, 0.0};
  r.Record(1e-3, p);
  EXPECT_THROW(r.Record(1e-3, p), core::NumericalError);    // equal time
  EXPECT_THROW(r.Record(0.5e-3, p), core::NumericalError);  // going back
  const double bad[2] = {0.0, std::nan("")};
  try {
    r.Record(2e-3, bad);
    FAIL() << "expected core::NumericalError";
  } catch (const core::NumericalError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("'b'"), std::string::npos) << what;    // the probe
    EXPECT_NE(what.find("0.002"), std::string::npos) << what;  // the time
    EXPECT_NE(what.find("nan"), std::string::npos) << what;    // the value
  }
  const double one[1] = {0.0};
  EXPECT_THROW(r.Record(3e-3, one), std::invalid_argument);  // span size ≠ probe count
  EXPECT_EQ(r.Times().size(), 1u);                           // nothing recorded by the failures
}

TEST(ProbeRecorder, DuplicateNamesAndBadRateAreInputErrors) {
  std::vector<Probe> twice = TwoProbes();
  twice[1].name = "a";
  EXPECT_THROW(ProbeRecorder{twice}, core::InputError);
  ProbeRecorderOptions o;
  o.sample_rate_Hz = 0.0;
  EXPECT_FALSE(o.IsValid(nullptr));
  EXPECT_THROW((ProbeRecorder{TwoProbes(), o}), core::InputError);
}

TEST(ProbesCsv, HeaderNamesTheProbesAndOneRowPerSample) {
  ProbeRecorder r(TwoProbes());
  for (int n = 0; n <= 101; ++n) {  // 0 … 1.01 ms in steps of 10 µs → samples at 0, 20 µs … 1 ms
    const double p[2] = {1.0 * n, 0.25};
    r.Record(n * 1e-5, p);
  }
  ASSERT_EQ(r.Times().size(), 51u);
  const std::string csv = ProbesCsv(r);
  EXPECT_EQ(csv.substr(0, csv.find('\n')), "time_s,a_Pa,b_Pa");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 52);  // header + 51 rows
  EXPECT_NE(csv.find("\n2e-05,2,0.25\n"), std::string::npos) << csv.substr(0, 200);
}

TEST(MaxUsefulFrequency, IsTheOneDecibelPointOfLinearInterpolation) {
  const double h = 2e-5;
  const double f = MaxUsefulFrequency_Hz(h);
  const double x = f * h, sinc = std::sin(kPi * x) / (kPi * x);
  // Definition: 20·log10(sinc²(f h)) = −1 dB, to 1e-9 dB (bisection to 2^-60).
  EXPECT_NEAR(20.0 * std::log10(sinc * sinc), -1.0, 1e-9);
  EXPECT_NEAR(f, 9300.0, 50.0);  // ≈ 0.186/h, the figure quoted in probes.hpp (±50 Hz)
  EXPECT_THROW((void)MaxUsefulFrequency_Hz(0.0), std::invalid_argument);
}

TEST(AnalyseProbes, CalibratorToneGives94DbInThe1kHzBand) {
  // A 1 Pa rms (amplitude √2 Pa) 1 kHz tone: the 94 dB of an acoustic calibrator,
  // 20·log10(1 / 2e-5) = 93.98 dB (Eq 4.23). Recorded at a 10 µs solver step for 0.5 s.
  ProbeRecorder r(TwoProbes());
  for (int n = 0; n <= 50000; ++n) {
    const double t = n * 1e-5;
    const double p[2] = {std::sqrt(2.0) * std::sin(2 * kPi * 1000.0 * t), 0.0};
    r.Record(t, p);
  }
  const std::vector<AnalysisResult> results = AnalyseProbes(r, AnalysisOptions{});
  ASSERT_EQ(results.size(), 2u);
  const auto band = std::find_if(results[0].bands.begin(), results[0].bands.end(),
                                 [](const BandLevel& b) { return b.band.Label() == "1000"; });
  ASSERT_NE(band, results[0].bands.end());
  const double expected = 20.0 * std::log10(1.0 / 2e-5);
  // 0.1 dB: Hann leakage stays in the band; interpolation loses 0.003 dB at f h = 0.01.
  EXPECT_NEAR(band->z_dB, expected, 0.1);
  EXPECT_NEAR(band->weighted_dB, expected, 0.1);   // A-weighting is 0 dB at 1 kHz (IEC 61672-1)
  EXPECT_NEAR(results[0].spl_dB, expected, 0.01);  // time-domain rms, whole periods ± 1 sample
}

TEST(AnalyseProbes, TooShortARecordNamesTheProbe) {
  ProbeRecorder r(TwoProbes());
  const double p[2] = {0.0, 0.0};
  r.Record(0.0, p);
  r.Record(1e-4, p);
  try {
    (void)AnalyseProbes(r, AnalysisOptions{});
    FAIL() << "expected core::InputError";
  } catch (const core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("probe 'a'"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace tpn::acoustics
