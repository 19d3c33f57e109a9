// Tones separated from the broadband (acoustics/tones.hpp): white noise, whose band levels are
// known (σ²·bandwidth/(f_s/2)), under a tone and two harmonics 20 dB above it. Taking the tones
// out must give back the noise's levels, and a tone alone must all but vanish.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <vector>

#include "acoustics/analysis.hpp"
#include "acoustics/levels.hpp"
#include "acoustics/spectrum.hpp"
#include "acoustics/tones.hpp"
#include "core/error.hpp"
#include "white_noise.hpp"

namespace tpn::acoustics {
namespace {

using testing::WhiteNoise;

// Tones at k·f0, k = 1 … 3, each of mean square `power_Pa2`, added to p.
void AddHarmonics(std::vector<double>& p, double fs, double f0, double power_Pa2) {
  const double amplitude = std::sqrt(2.0 * power_Pa2);
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double t = static_cast<double>(i) / fs;
    for (int k = 1; k <= 3; ++k)
      p[i] += amplitude * std::sin(2.0 * std::numbers::pi * k * f0 * t + k);
  }
}

constexpr double kFs = 24000.0;
constexpr double kSigma = 0.1;
constexpr double kF0 = 743.3;  // the standard mesh's element passing at 70 km/h, off any bin

// The band power of white noise, σ²·(f2 − f1)/(f_s/2).
double NoiseBandPowerPa2(const Band& b) {
  return kSigma * kSigma * (b.upper_Hz - b.lower_Hz) / (kFs / 2);
}

TEST(ToneSeparation, LongRecordGivesBackTheNoiseUnderTheTones) {
  // 100 s, Welch with df ≤ 1 Hz: the noise's band levels to ≈ 0.1 dB (acoustics_white_noise).
  std::vector<double> p = WhiteNoise(static_cast<std::size_t>(100 * kFs), kSigma, 11u);
  AnalysisOptions o;
  o.weighting = Weighting::kZ;
  o.fmin_Hz = 500.0;
  o.fmax_Hz = 2500.0;
  const Band b800 = ThirdOctaveBands(800, 800).front();
  // Each tone 20 dB above the noise of the 800 Hz band.
  AddHarmonics(p, kFs, kF0, 100.0 * NoiseBandPowerPa2(b800));
  o.separated_tones_Hz = {kF0, 2 * kF0, 3 * kF0};
  const AnalysisResult r = AnalysePressure(p, kFs, o);
  for (const BandLevel& b : r.bands) {
    const double noise_dB = LevelFromPowerDb(NoiseBandPowerPa2(b.band));
    // Without the tones: the noise's level; tolerance 0.3 dB (the white-noise test's, which
    // holds the band estimate's own scatter).
    EXPECT_NEAR(LevelFromPowerDb(b.broadband_power_Pa2), noise_dB, 0.3) << b.band.Label() << " Hz";
  }
  // The bands holding a tone are ≈ 20 dB louder with it (800, 1600, 2000 Hz bands).
  for (const double f : {kF0, 2 * kF0, 3 * kF0}) {
    for (const BandLevel& b : r.bands) {
      if (f >= b.band.lower_Hz && f < b.band.upper_Hz) {
        EXPECT_GT(b.z_dB - LevelFromPowerDb(b.broadband_power_Pa2), 15.0) << b.band.Label();
      }
    }
  }
}

TEST(ToneSeparation, ShortRecordLikeARunKeepsTheBroadbandWithoutBias) {
  // What `tpn run` analyses: half a revolution at 70 km/h, 0.05 s, two Hann segments of 1024
  // samples (df = 23.4 Hz at 24 kHz) that share 83 % of their samples, so a tone's ±3 bins take
  // 140 Hz of the 185 Hz wide 800 Hz band. The same noise is analysed with and without the tones.
  // A band of a single record tells little: a bin of one segment is χ² with 2 degrees of freedom
  // (100 % in power), and where a tone's ±3 bins take most of a band its few flank bins stand in
  // for it. Over seeds 1–16 the with-minus-alone difference of one record reached +7.1 dB in the
  // 630 Hz band (562–708 Hz, of whose 6 bins the 743 Hz tone's take 2), and +6.7 / −6.0 dB with
  // one segment of the first 1024 samples (the earlier form of this test asserted 2 dB per band,
  // on seed 5 alone). So per band the test asserts the mean over the 16 records, within 1.5 dB
  // (630 Hz: +0.97 dB, 1600 Hz +0.54, the others within 0.3), and per record the overall
  // 500–2500 Hz level.
  const std::size_t n = static_cast<std::size_t>(0.05 * kFs);
  const Band b800 = ThirdOctaveBands(800, 800).front();
  AnalysisOptions o;
  o.weighting = Weighting::kZ;
  o.fmin_Hz = 500.0;
  o.fmax_Hz = 2500.0;
  constexpr int kRecords = 16;
  std::vector<double> mean_difference_dB;
  for (int seed = 1; seed <= kRecords; ++seed) {
    const std::vector<double> noise = WhiteNoise(n, kSigma, static_cast<unsigned>(seed));
    std::vector<double> p = noise;
    AddHarmonics(p, kFs, kF0, 100.0 * NoiseBandPowerPa2(b800));
    o.separated_tones_Hz = {};
    const AnalysisResult alone = AnalysePressure(noise, kFs, o);
    o.separated_tones_Hz = {kF0, 2 * kF0, 3 * kF0};
    const AnalysisResult with = AnalysePressure(p, kFs, o);
    ASSERT_EQ(alone.bands.size(), with.bands.size());
    EXPECT_EQ(with.segments, 2u);
    mean_difference_dB.resize(with.bands.size(), 0.0);
    for (std::size_t j = 0; j < with.bands.size(); ++j) {
      const double d = LevelFromPowerDb(with.bands[j].broadband_power_Pa2) - alone.bands[j].z_dB;
      mean_difference_dB[j] += d / kRecords;
    }
    // The overall 500–2500 Hz level: within 1 dB of the noise's (the tones add 13 dB to it).
    EXPECT_NEAR(with.band_limited_broadband_weighted_dB, alone.band_limited_weighted_dB, 1.0)
        << "seed " << seed;
    EXPECT_GT(with.band_limited_weighted_dB - alone.band_limited_weighted_dB, 10.0);
  }
  const std::vector<Band> bands = ThirdOctaveBands(o.fmin_Hz, o.fmax_Hz);
  ASSERT_EQ(bands.size(), mean_difference_dB.size());
  for (std::size_t j = 0; j < bands.size(); ++j) {
    fmt::print("{} Hz: mean difference over {} records {:+.2f} dB\n", bands[j].Label(), kRecords,
               mean_difference_dB[j]);
    EXPECT_LT(std::abs(mean_difference_dB[j]), 1.5) << bands[j].Label() << " Hz";
  }
}

TEST(ToneSeparation, AToneFortyDecibelsOverTheNoiseLeavesTheNoise) {
  // The quick mesh's case: the element-passing tone at 70 km/h (223.4 Hz) and three harmonics,
  // each 40 dB over the noise of the 250 Hz band, one revolution recorded (0.108 s, two 2048-sample
  // segments at 24 kHz spread over its 2592 samples, 11.7 Hz bins, 19 bins between the tones).
  // Without the tones, the overall unweighted 100–1000 Hz level must be the noise's within 1 dB (a
  // band of ≥ 2 bins scatters by ±1.5 dB about its mean; the overall sums 77 bins): −0.59 dB
  // (−0.54 from the first segment alone). With Hann's sidelobes and its ±3 bins, as before:
  // +1.13 dB for these steady tones (printed). A rolling tire's tones, modulated
  // by the rolling, leak further: that is tested on a run's record in acoustics_run_record_test.
  const std::size_t n = static_cast<std::size_t>(0.108 * kFs);
  const std::vector<double> noise = WhiteNoise(n, kSigma, 9u);
  std::vector<double> p = noise;
  constexpr double f0 = 223.4;
  const double tone_Pa2 = 1e4 * NoiseBandPowerPa2(ThirdOctaveBands(250, 250).front());
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double t = static_cast<double>(i) / kFs;
    for (int k = 1; k <= 4; ++k)
      p[i] += std::sqrt(2.0 * tone_Pa2) * std::sin(2.0 * std::numbers::pi * k * f0 * t + k);
  }
  AnalysisOptions o;
  o.weighting = Weighting::kZ;
  o.fmin_Hz = 100.0;
  o.fmax_Hz = 1000.0;
  const AnalysisResult alone = AnalysePressure(noise, kFs, o);
  o.separated_tones_Hz = {f0, 2 * f0, 3 * f0, 4 * f0};
  const AnalysisResult with = AnalysePressure(p, kFs, o);
  EXPECT_TRUE(with.tones_separated);
  EXPECT_NEAR(with.tone_spacing_bins, f0 / with.df_Hz, 1e-9);
  AnalysisOptions hann = o;
  hann.tone_window = Window::kHann;
  hann.tone_half_width_bins = 3.0;
  const AnalysisResult leaky = AnalysePressure(p, kFs, hann);
  fmt::print(
      "noise alone {:.2f} dB; without the tones: Blackman–Harris ±5 bins {:.2f}, Hann ±3 bins "
      "{:.2f}; with them {:.2f}\n",
      alone.overall_weighted_dB, with.overall_broadband_weighted_dB,
      leaky.overall_broadband_weighted_dB, with.overall_weighted_dB);
  EXPECT_NEAR(with.overall_broadband_weighted_dB, alone.overall_weighted_dB, 1.0);
}

TEST(ToneSeparation, TonesTooCloseForTheWindowAreSeparatedCoarselyAndSaySo) {
  // Half a revolution (0.054 s, one 1024-sample segment, 23.4 Hz bins): 9.5 bins between the
  // tones, fewer than the 2·5 + 2 that Blackman–Harris's main lobes need. The tones are then taken
  // out of the Hann spectrum with ±3 bins, and the result says so.
  const std::size_t n = static_cast<std::size_t>(0.054 * kFs);
  std::vector<double> p = WhiteNoise(n, kSigma, 3u);
  AddHarmonics(p, kFs, 223.4, 1.0);
  AnalysisOptions o;
  o.fmin_Hz = 100.0;
  o.fmax_Hz = 1000.0;
  o.separated_tones_Hz = {223.4, 2 * 223.4, 3 * 223.4};
  const AnalysisResult r = AnalysePressure(p, kFs, o);
  EXPECT_EQ(r.segment_length, 1024u);
  EXPECT_NEAR(r.tone_spacing_bins, 223.4 / (kFs / 1024.0), 1e-9);
  EXPECT_FALSE(r.tones_separated);
  AnalysisOptions hann = o;
  hann.tone_window = Window::kHann;
  hann.tone_half_width_bins = 3.0;
  hann.coarse_tone_half_width_bins = 1.0;  // unused: Hann's own ±3 bins fit between the tones
  const AnalysisResult same = AnalysePressure(p, kFs, hann);
  EXPECT_TRUE(same.tones_separated);
  EXPECT_DOUBLE_EQ(same.overall_broadband_weighted_dB, r.overall_broadband_weighted_dB);
  // Without tones there is nothing to separate.
  o.separated_tones_Hz.clear();
  EXPECT_TRUE(AnalysePressure(p, kFs, o).tones_separated);
}

TEST(ToneSeparation, ATonesAloneAllButVanish) {
  // A pure tone and its harmonics, no noise, one Hann segment: what is left is the window's
  // sidelobes in the flanks, ≥ 25 dB under the tone (Hann: −31 dB first sidelobe).
  std::vector<double> p(static_cast<std::size_t>(0.05 * kFs), 0.0);
  AddHarmonics(p, kFs, kF0, 1.0);
  AnalysisOptions o;
  o.weighting = Weighting::kZ;
  o.fmin_Hz = 500.0;
  o.fmax_Hz = 2500.0;
  o.separated_tones_Hz = {kF0, 2 * kF0, 3 * kF0};
  const AnalysisResult r = AnalysePressure(p, kFs, o);
  EXPECT_NEAR(r.overall_z_dB, LevelFromPowerDb(3.0), 0.5);  // three tones of 1 Pa² each
  EXPECT_LT(r.overall_broadband_weighted_dB, r.overall_z_dB - 25.0);
}

TEST(ToneSeparation, LeavesBinsAwayFromTheTonesAndRefusesBadInput) {
  Spectrum s;
  s.df_Hz = 10.0;
  s.bin_power_Pa2.assign(101, 1.0);  // 0 … 1000 Hz
  s.bin_power_Pa2[50] = 1e4;         // a line at 500 Hz
  s.bin_power_Pa2[49] = s.bin_power_Pa2[51] = 1e3;
  const Spectrum out = WithoutTones(s, std::vector<double>{500.0, 5000.0});  // 5 kHz: above Nyquist
  for (std::size_t k = 0; k < out.bin_power_Pa2.size(); ++k)
    EXPECT_DOUBLE_EQ(out.bin_power_Pa2[k], 1.0) << "bin " << k;  // flanks are all 1
  EXPECT_THROW(WithoutTones(s, std::vector<double>{500.0}, 0.0), std::invalid_argument);
  EXPECT_THROW(WithoutTones(s, std::vector<double>{-1.0}), std::invalid_argument);
  // Two tones closer than their widths share no flank bins with each other's lines.
  Spectrum two = s;
  two.bin_power_Pa2[53] = 1e4;
  const Spectrum both = WithoutTones(two, std::vector<double>{500.0, 530.0});
  for (std::size_t k = 45; k <= 58; ++k) EXPECT_DOUBLE_EQ(both.bin_power_Pa2[k], 1.0) << k;
  AnalysisOptions bad;
  bad.tone_half_width_bins = -1.0;
  std::string why;
  EXPECT_FALSE(bad.IsValid(&why));
  EXPECT_NE(why.find("tone_half_width_bins"), std::string::npos) << why;
  bad = AnalysisOptions{};
  bad.separated_tones_Hz = {NAN};
  EXPECT_FALSE(bad.IsValid(&why));
  EXPECT_THROW(AnalysePressure(std::vector<double>(4096, 0.0), kFs, bad), core::InputError);
}

}  // namespace
}  // namespace tpn::acoustics
