// The air run's schedule: when the grid is adapted relative to the recording.
#include <gtest/gtest.h>

#include <string>

#include "core/case.hpp"
#include "core/error.hpp"
#include "fsi/air_run.hpp"
#include "support/sanitizers.hpp"

namespace tpn::fsi {
namespace {

AirRunResult RunQuick(bool adapt_while_recording) {
  core::Case c = core::LoadCase(std::string(TPN_SOURCE_DIR) + "/data/cases/quick_70kmh.toml");
  c.mesh.air_adapt_interval_revolutions = 0.01;
  c.mesh.air_adapt_while_recording = adapt_while_recording;
  AirRunOptions o;
  o.on_road = false;  // the lifted tire: no footprint to solve first
  o.settle_revolutions = 0.25;
  o.revolutions = 0.03;
  o.progress_interval_s = 1e9;
  return RunAir(c, o);
}

TEST(AirRun, GridAdaptsWhileSettlingUntilATenthOfARevolutionBeforeRecording) {
  if (tpn::testing::kSanitizedBuild) {
    GTEST_SKIP() << "8 s in Release; AirRun.ARegridThatCannotReachItsTarget* regrids the air under "
                    "the sanitizers";
  }
  // Regrids at 1/8 revolution and every 0.01 after it: 0.125, 0.135, 0.145 fall before
  // 0.25 − 0.1 = 0.15; by default none later (each transfer is heard as a click).
  const AirRunResult settling = RunQuick(false);
  ASSERT_EQ(settling.regrids.size(), 3U);
  for (const auto& r : settling.regrids) EXPECT_LE(r.time_s, 0.15 * settling.revolution_s + 1e-12);
  // Asked to, it keeps adapting through the recording (to 0.28 revolution: 16 regrids).
  const AirRunResult recording = RunQuick(true);
  EXPECT_GE(recording.regrids.size(), 15U);
  EXPECT_GT(recording.regrids.back().time_s, 0.25 * recording.revolution_s);
}

TEST(AirRun, ARegridThatCannotReachItsTargetStopsTheRunUnlessAskedToGoOn) {
  // Issue 9: with air_h_min_mm = 60 the quick grid's smallest cells (held at λ/10 = 34 mm) cap
  // it at 22 984 cells, under the 30 000 target's tolerance: the first regrid (1/8 revolution)
  // ends the run, the air as it was (20 332 cells); asked to go on, the run keeps the closest grid.
  core::Case c = core::LoadCase(std::string(TPN_SOURCE_DIR) + "/data/cases/quick_70kmh.toml");
  c.mesh.air_h_min_m = 0.060;
  AirRunOptions o;
  o.on_road = false;
  o.settle_revolutions = 0.23;  // the first regrid (0.125) is before 0.23 − 0.1: no second one
  o.revolutions = 0.01;
  o.progress_interval_s = 1e9;
  try {
    (void)RunAir(c, o);
    FAIL() << "expected core::NumericalError";
  } catch (const core::NumericalError& e) {
    const std::string what = e.what();
    for (const char* part :
         {"air regrid at t = ", "the adaptation cannot reach its target of 30000 cells",
          "the air is kept as before the regrid (20332 cells)", "likely cause",
          "run.on_adapt_failure = \"continue\""})
      EXPECT_NE(what.find(part), std::string::npos) << part << " in: " << what;
  }
  c.run.on_adapt_failure = core::OnFailure::kContinue;
  const AirRunResult r = RunAir(c, o);
  ASSERT_FALSE(r.regrids.empty());
  EXPECT_FALSE(r.regrids.front().converged);
  EXPECT_EQ(r.regrids.front().cells_after, 22984);
}

}  // namespace
}  // namespace tpn::fsi
