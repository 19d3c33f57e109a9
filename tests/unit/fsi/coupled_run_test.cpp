// The one-way coupled run on the quick case: the air follows the rolling structure.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "acoustics/probes.hpp"
#include "core/case.hpp"
#include "core/error.hpp"
#include "fsi/coupled_run.hpp"
#include "support/sanitizers.hpp"

namespace tpn::fsi {
namespace {

TEST(CoupledRun, AirHearsTheRollingStructureLoudestAtTheElementPassingTone) {
  if (tpn::testing::kSanitizedBuild) {
    GTEST_SKIP() << "12 s in Release; CoupledRun.TwoWayStopsWhenAStepDoesNotConverge* runs the "
                    "coupled step graph under the sanitizers";
  }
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
  // A record of T seconds resolves frequencies to 1/T (93 Hz here): a harmonic within that of
  // the band's edges counts (2 × 223.3 Hz sits 0.1 Hz below the 500 Hz band's lower edge).
  const double resolution_Hz = 1.0 / r.rolling.recorded_s;
  bool harmonic = false;
  for (int k = 1; k <= 4; ++k)
    harmonic = harmonic || (k * passing_Hz >= loudest->band.lower_Hz - resolution_Hz &&
                            k * passing_Hz < loudest->band.upper_Hz + resolution_Hz);
  EXPECT_TRUE(harmonic) << "loudest band " << loudest->band.nominal_Hz << " Hz, passing "
                        << passing_Hz << " Hz";
  for (const auto& a : analysis) EXPECT_TRUE(std::isfinite(a.overall_weighted_dB));
}

TEST(CoupledRun, StructureRollsAloneBeforeTheAirStartsAndOneWayItIsTheSameStructure) {
  if (tpn::testing::kSanitizedBuild) {
    GTEST_SKIP() << "11 s in Release; CoupledRun.TwoWayStopsWhenAStepDoesNotConverge* runs the "
                    "coupled step graph under the sanitizers";
  }
  // run.structure_settle_revolutions: the structure rolls 0.25 revolution alone, then the air
  // starts, settles 0.1 and records 0.05 revolution. One-way the air does not act on the
  // structure, so its recorded forces are those of a run that settles all 0.35 revolution with
  // the air, to the bit; the air's clock starts after the structure's first 0.25 revolution.
  core::Case c = core::LoadCase(std::string(TPN_SOURCE_DIR) + "/data/cases/quick_70kmh.toml");
  CoupledRunOptions alone;
  alone.structure_settle_revolutions = 0.25;
  alone.settle_revolutions = 0.1;
  alone.revolutions = 0.05;
  alone.progress_interval_s = 1e9;
  const CoupledRunResult a = RunCoupled(c, alone);
  CoupledRunOptions together = alone;
  together.structure_settle_revolutions = 0.0;
  together.settle_revolutions = 0.35;
  const CoupledRunResult b = RunCoupled(c, together);
  ASSERT_EQ(a.rolling.samples.size(), b.rolling.samples.size());
  ASSERT_GT(a.rolling.samples.size(), 10U);
  for (std::size_t i = 0; i < a.rolling.samples.size(); ++i) {
    EXPECT_EQ(a.rolling.samples[i].time_s, b.rolling.samples[i].time_s) << i;
    EXPECT_EQ(a.rolling.samples[i].contact.force_N, b.rolling.samples[i].contact.force_N) << i;
  }
  EXPECT_EQ(a.rolling.settle_s, b.rolling.settle_s);
  // The air ran 0.15 revolution (within a structure step) instead of 0.4, and recorded from
  // 0.1 revolution of its own time.
  const double revolution_s = a.air.revolution_s;
  const double air_a_s = a.air.steps * a.air.mean_step_s;
  const double air_b_s = b.air.steps * b.air.mean_step_s;
  EXPECT_NEAR(air_a_s, 0.15 * revolution_s, 2 * a.rolling.time_step_s);
  EXPECT_NEAR(air_b_s, 0.40 * revolution_s, 2 * b.rolling.time_step_s);
  ASSERT_FALSE(a.air.recorder->Times().empty());
  EXPECT_NEAR(a.air.recorder->Times().front(), 0.1 * revolution_s, 2 * a.rolling.time_step_s);
  // The steps the structure took alone are no firings of the step graph.
  EXPECT_LT(a.graph_steps, b.graph_steps);
  CoupledRunOptions bad = alone;
  bad.structure_settle_revolutions = 1e3;
  EXPECT_THROW(RunCoupled(c, bad), core::InputError);
}

TEST(CoupledRun, TwoWayConvergesEachStepAndStaysCloseToOneWay) {
  if (tpn::testing::kSanitizedBuild) {
    GTEST_SKIP() << "7 s in Release; CoupledRun.TwoWayStopsWhenAStepDoesNotConverge* runs the "
                    "two-way step graph under the sanitizers";
  }
  // The air's traction on the shell (a few pascals against 190 kPa inflation) must barely move
  // the structure: the partitioned iteration (Eq 4.17–4.20 at 0.1 %) converges in every step in
  // a few iterations, and the level at the CPX rear microphone is that of the one-way run within
  // 1 dB (both runs regrid once, at 1/8 revolution, onto grids that may differ slightly).
  core::Case c = core::LoadCase(std::string(TPN_SOURCE_DIR) + "/data/cases/quick_70kmh.toml");
  CoupledRunOptions o = CoupledRunOptionsFromCase(c);
  o.settle_revolutions = 0.05;
  o.revolutions = 0.05;
  o.progress_interval_s = 1e9;
  o.mode = CouplingMode::kOneWay;
  const CoupledRunResult one = RunCoupled(c, o);
  o.mode = CouplingMode::kTwoWay;
  const CoupledRunResult two = RunCoupled(c, o);
  EXPECT_EQ(one.coupling.steps, 0);
  EXPECT_EQ(two.coupling.steps, two.graph_steps);
  EXPECT_EQ(two.coupling.not_converged, 0);
  EXPECT_GE(two.coupling.MeanIterations(), 1.0);
  EXPECT_LE(two.coupling.most_iterations, 6);
  EXPECT_EQ(one.rolling.samples.size(), two.rolling.samples.size());
  acoustics::AnalysisOptions ao;
  ao.fmin_Hz = c.run.fmin_Hz;
  ao.fmax_Hz = c.run.fmax_Hz;
  const double l1 = acoustics::AnalyseProbes(*one.air.recorder, ao).front().overall_weighted_dB;
  const double l2 = acoustics::AnalyseProbes(*two.air.recorder, ao).front().overall_weighted_dB;
  EXPECT_NEAR(l2, l1, 1.0) << "one-way " << l1 << " dB(A), two-way " << l2 << " dB(A)";
}

TEST(CoupledRun, TwoWayStopsWhenAStepDoesNotConvergeUnlessAskedToGoOn) {
  core::Case c = core::LoadCase(std::string(TPN_SOURCE_DIR) + "/data/cases/quick_70kmh.toml");
  CoupledRunOptions o = CoupledRunOptionsFromCase(c);
  o.mode = CouplingMode::kTwoWay;
  o.structure_settle_revolutions = 0.05;  // a little of the structure alone, then the air
  o.settle_revolutions = 0.0;
  o.revolutions = 0.01;
  o.progress_interval_s = 1e9;
  o.coupling.max_iterations = 1;  // the first iteration compares with the last step's traction
  try {
    (void)RunCoupled(c, o);
    ADD_FAILURE() << "expected core::NumericalError";
  } catch (const core::NumericalError& e) {
    EXPECT_NE(std::string(e.what()).find("not converged"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("on_fsi_failure"), std::string::npos) << e.what();
  }
  o.continue_unconverged = true;
  const CoupledRunResult r = RunCoupled(c, o);
  EXPECT_EQ(r.coupling.not_converged, r.coupling.steps);
  EXPECT_GT(r.coupling.steps, 0);
}

}  // namespace
}  // namespace tpn::fsi
