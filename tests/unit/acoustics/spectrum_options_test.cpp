// Welch options, segment-length rule, record-length errors and the partial-bin band map.
#include <gtest/gtest.h>

#include <cmath>
#include <numeric>
#include <string>
#include <vector>

#include "acoustics/bands.hpp"
#include "acoustics/spectrum.hpp"
#include "core/error.hpp"

namespace tpn::acoustics {
namespace {

TEST(WelchOptions, DefaultsAreValid) {
  std::string why = "untouched";
  EXPECT_TRUE(WelchOptions{}.IsValid(&why));
  EXPECT_EQ(why, "untouched");  // a valid check leaves the reason alone
  EXPECT_TRUE(WelchOptions{}.IsValid(nullptr));
}

TEST(WelchOptions, OverlapOfOneIsRejectedWithItsName) {
  WelchOptions o;
  o.overlap = 1.0;
  std::string why;
  EXPECT_FALSE(o.IsValid(&why));
  EXPECT_NE(why.find("overlap"), std::string::npos) << why;
  EXPECT_NE(why.find("[0, 1)"), std::string::npos) << why;
  o.overlap = -0.1;
  EXPECT_FALSE(o.IsValid(&why));
  o.overlap = std::nan("");
  EXPECT_FALSE(o.IsValid(&why));
}

TEST(WelchOptions, SegmentBelowSixteenIsRejectedWithItsName) {
  WelchOptions o;
  o.segment_length = 8;
  std::string why;
  EXPECT_FALSE(o.IsValid(&why));
  EXPECT_NE(why.find("welch_segment"), std::string::npos) << why;
  EXPECT_NE(why.find("segment_length"), std::string::npos) << why;
  EXPECT_NE(why.find("= 8"), std::string::npos) << why;
  EXPECT_NE(why.find("16"), std::string::npos) << why;
  o.segment_length = 16;
  EXPECT_TRUE(o.IsValid(&why));
}

TEST(ResolvedSegmentLength, AutomaticRuleGivesAtMostOneHertzBins) {
  const WelchOptions o;
  // 50 kHz: 2^16 = 65536 is the smallest power of two ≥ 50000 (df = 0.763 Hz ≤ 1 Hz).
  EXPECT_EQ(ResolvedSegmentLength(o, 500000, 50000.0), 65536u);
  EXPECT_EQ(ResolvedSegmentLength(o, 500000, 20000.0), 32768u);  // thesis rate, df = 0.61 Hz
  EXPECT_EQ(ResolvedSegmentLength(o, 500000, 32768.0), 32768u);  // exactly 1 Hz
  // A record shorter than that: halved until the segments cover ≥ 3/4 of the record.
  EXPECT_EQ(ResolvedSegmentLength(o, 40000, 50000.0), 32768u);  // 1 segment covers 82 %
  EXPECT_EQ(ResolvedSegmentLength(o, 48000, 48000.0), 16384u);  // 4 segments cover 85 %
  EXPECT_EQ(ResolvedSegmentLength(o, 10, 50000.0), 16u);        // never below 16
  WelchOptions given;
  given.segment_length = 1000;
  EXPECT_EQ(ResolvedSegmentLength(given, 10, 50000.0), 1000u);  // an explicit length is kept
}

TEST(Welch, RecordShorterThanOneSegmentThrowsNamingTheSegmentLength) {
  WelchOptions o;
  o.segment_length = 4096;
  const std::vector<double> p(1000, 0.1);
  try {
    (void)Welch(p, 50000.0, o);
    FAIL() << "expected core::InputError";
  } catch (const core::InputError& e) {
    EXPECT_EQ(e.info().key, "welch_segment");
    EXPECT_EQ(e.info().value, "4096");
    EXPECT_TRUE(e.info().file.empty());  // the caller adds the file
    const std::string msg = e.what();
    EXPECT_NE(msg.find("4096"), std::string::npos) << msg;
    EXPECT_NE(msg.find("1000 samples"), std::string::npos) << msg;
  }
}

TEST(Welch, InvalidOptionsAndSampleRateThrow) {
  const std::vector<double> p(4096, 0.1);
  WelchOptions o;
  o.overlap = 1.5;
  EXPECT_THROW((void)Welch(p, 50000.0, o), core::InputError);
  EXPECT_THROW((void)Welch(p, 0.0, WelchOptions{}), core::InputError);
  EXPECT_THROW((void)Periodogram(std::vector<double>{}, 50000.0), core::InputError);
}

TEST(Welch, SegmentsSpreadOverTheWholeRecord) {
  WelchOptions o;
  o.segment_length = 1000;  // nominal hop = 1000 − round(0.5·1000) = 500
  const std::vector<double> p(4321, 0.0);
  const Spectrum s = Welch(p, 10000.0, o);
  EXPECT_EQ(s.segments, 8u);         // ceil((4321 − 1000)/500) + 1
  EXPECT_EQ(s.samples_used, 4321u);  // starts ⌊k·3321/7⌋: the last segment ends at the end
  EXPECT_EQ(s.bin_power_Pa2.size(), 501u);
  EXPECT_DOUBLE_EQ(s.df_Hz, 10.0);
}

TEST(Welch, TheRecordsTailIsHeard) {
  // A tone only in the last 300 samples of 4321, after the last whole hop (4000): with the
  // segments at multiples of the hop no segment saw it. Spread, only the last of the 8 segments,
  // [3321, 4321), holds it, under its Hann window's samples 700–999. By Parseval the bins then
  // sum to Σ (w_i p_i)² / (Σw² · K) = 15.440 / (375 · 8) = 5.147e-3 (the sum over i = 700…999,
  // computed separately); 1 % for rounding.
  WelchOptions o;
  o.segment_length = 1000;
  std::vector<double> p(4321, 0.0);
  for (std::size_t n = 4021; n < p.size(); ++n) p[n] = std::sin(0.5 * static_cast<double>(n));
  const Spectrum s = Welch(p, 10000.0, o);
  const double total = std::accumulate(s.bin_power_Pa2.begin(), s.bin_power_Pa2.end(), 0.0);
  EXPECT_NEAR(total, 5.147e-3, 0.01 * 5.147e-3);
}

// Bands covering [0, f_s/2] without gap: [0, lower edge of 10 Hz], then 10 Hz … 20 kHz (whose upper
// edge, 22.4 kHz, passes the 22.05 kHz Nyquist frequency).
std::vector<Band> BandsCoveringZeroToNyquist() {
  std::vector<Band> bands;
  Band below;
  below.upper_Hz = ThirdOctaveBand(kLowestBandIndex).lower_Hz;
  bands.push_back(below);
  for (int x = kLowestBandIndex; x <= kHighestBandIndex; ++x) bands.push_back(ThirdOctaveBand(x));
  return bands;
}

TEST(BandPowers, PartialBinWeightingConservesTotalPower) {
  const double fs = 44100.0;
  for (std::size_t n : {std::size_t{4096}, std::size_t{4095}, std::size_t{1000}}) {
    Spectrum s;
    s.df_Hz = fs / static_cast<double>(n);
    s.bin_power_Pa2.resize(n / 2 + 1);
    for (std::size_t k = 0; k < s.bin_power_Pa2.size(); ++k) {
      s.bin_power_Pa2[k] = 1.0 + 0.5 * std::sin(0.37 * static_cast<double>(k));  // arbitrary > 0
    }
    const std::vector<Band> bands = BandsCoveringZeroToNyquist();
    const std::vector<double> power = BandPowersPa2(s, bands);
    const double total = std::accumulate(power.begin(), power.end(), 0.0);
    // Σ band powers = Σ bin powers when the bands tile [0, f_s/2]; rounding only, 1e-12 relative.
    EXPECT_NEAR(total, s.TotalPowerPa2(), 1e-12 * s.TotalPowerPa2()) << "N = " << n;
  }
}

TEST(BandPowers, BandAboveNyquistGetsNothing) {
  Spectrum s;
  s.df_Hz = 10.0;
  s.bin_power_Pa2.assign(101, 1.0);                      // f_s = 2000 Hz
  const std::vector<Band> bands = {ThirdOctaveBand(5)};  // 3150 Hz
  EXPECT_EQ(BandPowersPa2(s, bands)[0], 0.0);
}

}  // namespace
}  // namespace tpn::acoustics
