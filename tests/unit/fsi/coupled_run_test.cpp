// The one-way coupled run on the quick case: the air follows the rolling structure.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "acoustics/probes.hpp"
#include "core/case.hpp"
#include "fsi/coupled_run.hpp"

namespace tpn::fsi {
namespace {

TEST(CoupledRun, AirHearsTheRollingStructureLoudestAtTheElementPassingTone) {
  // The quick tire's 24 faceted stations strike the road at N ω/2π ≈ 224 Hz. That tone and its
  // harmonics are the numerical artefact DESIGN.md §5 (e) names. On this mesh they dominate
  // what the structure gives the air: the loudest band of the band 100–1000 Hz at the CPX rear
  // microphone must hold one of its first four harmonics.
  core::Case c = core::LoadCase(std::string(TPN_SOURCE_DIR) + "/data/cases/quick_70kmh.toml");
  CoupledRunOptions o;
  o.settle_revolutions = 0.25;
  o.revolutions = 0.1;
  o.progress_interval_s = 1e9;
  const CoupledRunResult r = RunCoupled(c, o);
  ASSERT_GT(r.air.steps, 0);
  EXPECT_GE(r.air_steps_per_structure_step, 1);
  EXPECT_GT(r.rolling.samples.size(), 10U);
  acoustics::AnalysisOptions ao;
  ao.fmin_Hz = c.run.fmin_Hz;
  ao.fmax_Hz = c.run.fmax_Hz;
  const auto analysis = acoustics::AnalyseProbes(*r.air.recorder, ao);
  ASSERT_EQ(r.air.probes.front().name, "cpx_rear");
  const auto& bands = analysis.front().bands;
  ASSERT_FALSE(bands.empty());
  const auto loudest =
      std::max_element(bands.begin(), bands.end(),
                       [](const auto& a, const auto& b) { return a.weighted_dB < b.weighted_dB; });
  const int stations = r.circumferential_divisions;
  ASSERT_EQ(stations, 24);
  const double passing_Hz = stations * r.rolling.mean_omega_rad_s / (2.0 * std::numbers::pi);
  bool harmonic = false;
  for (int k = 1; k <= 4; ++k)
    harmonic = harmonic || (k * passing_Hz >= loudest->band.lower_Hz &&
                            k * passing_Hz < loudest->band.upper_Hz);
  EXPECT_TRUE(harmonic) << "loudest band " << loudest->band.nominal_Hz << " Hz, passing "
                        << passing_Hz << " Hz";
  for (const auto& a : analysis) EXPECT_TRUE(std::isfinite(a.overall_weighted_dB));
}

}  // namespace
}  // namespace tpn::fsi
