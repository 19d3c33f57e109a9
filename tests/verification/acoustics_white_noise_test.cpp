// White noise: a flat spectrum σ²/(f_s/2) per hertz, so one-third-octave band powers grow with
// the bandwidth, 10·log10 G^(1/3) = 1.0 dB per band (IEC 61260-1, G = 10^(3/10)).
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "acoustics/analysis.hpp"
#include "acoustics/bands.hpp"
#include "acoustics/levels.hpp"
#include "white_noise.hpp"

namespace tpn::acoustics {
namespace {

using testing::WhiteNoise;

TEST(WhiteNoise, BandLevelsRiseOneDecibelPerBand) {
  const double fs = 24000.0;  // Nyquist 12 kHz, above the 10 kHz band's 11.2 kHz upper edge
  const double sigma = 0.1;
  // 200 s: the 100 Hz band (23 Hz wide) averages B·T ≈ 4600 degrees of freedom, a standard
  // deviation of about 0.07 dB; bands above are steadier. Over seeds 1 … 12 the worst deviation
  // seen was 0.17 dB per band and 0.22 dB per increment (seed 7 here: 0.15 and 0.07 dB).
  const std::vector<double> p = WhiteNoise(static_cast<std::size_t>(200 * fs), sigma, 7u);
  AnalysisOptions o;
  o.weighting = Weighting::kZ;
  o.fmin_Hz = 100.0;
  o.fmax_Hz = 10000.0;
  const AnalysisResult r = AnalysePressure(p, fs, o);
  ASSERT_EQ(r.bands.size(), 21u);  // 100 Hz … 10 kHz

  const double step_dB = 10.0 * std::log10(std::pow(10.0, 0.3 / 3.0));  // = 1.0 dB
  for (std::size_t j = 0; j < r.bands.size(); ++j) {
    const Band& b = r.bands[j].band;
    // Theory: σ²·(f2 − f1)/(f_s/2); tolerance 0.3 dB (about 4 standard deviations).
    const double theory_dB = LevelFromPowerDb(sigma * sigma * (b.upper_Hz - b.lower_Hz) / (fs / 2));
    EXPECT_NEAR(r.bands[j].z_dB, theory_dB, 0.3) << b.Label() << " Hz";
    if (j > 0) {
      // Per-band increment 10·log10 G^(1/3) = 1.0 dB; tolerance 0.3 dB.
      EXPECT_NEAR(r.bands[j].z_dB - r.bands[j - 1].z_dB, step_dB, 0.3) << b.Label() << " Hz";
    }
  }
  // The overall Z level is the power of the whole span [f1(100 Hz), f2(10 kHz)], σ²·span/(f_s/2),
  // whose estimate is far steadier than any band's; tolerance 0.05 dB.
  const double span_Hz = r.bands.back().band.upper_Hz - r.bands.front().band.lower_Hz;
  EXPECT_NEAR(r.overall_z_dB, LevelFromPowerDb(sigma * sigma * span_Hz / (fs / 2)), 0.05);
  EXPECT_NEAR(r.spl_dB, LevelFromPowerDb(sigma * sigma), 0.01);  // Eq 4.23 of σ; 0.01 dB
}

}  // namespace
}  // namespace tpn::acoustics
