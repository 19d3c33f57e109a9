// The effective-friction calibration (issue 7; thesis §6.3) on a level the model itself made at a
// known friction: the quick case's CPX rear level without the element-passing tones at μ = 0.7
// (one-way, 0.5 revolution of the structure alone, 0.25 settled with the air, 0.5 recorded, as
// the noise validation runs) is taken as "measured", and the search of friction_search.hpp with
// the coupled runs of noise_level.hpp, started at μ = 0.3, must find a friction whose level
// matches it within 0.5 dB. ≈ 5 coupled runs, ≈ 100 s.
//
// What it shows about the quick preset (measured for issue 7, same runs): the level jumps by ≈ 7
// dB between μ = 0.005 (81.0 dB(A)) and 0.01 (88.3), then falls slowly, 88.1 at 0.2 to 86.3 at
// 1.0. So the level at μ = 0.7 is met again near 0.85–1.0: a level fixes μ only to a range,
// which the test asserts rather than μ = 0.7 itself.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "calibrate/friction_search.hpp"
#include "calibrate/noise_level.hpp"
#include "core/case.hpp"
#include "support/sanitizers.hpp"

namespace tpn::calibrate {
namespace {

TEST(FrictionCalibration, FindsAFrictionThatReproducesALevelTheModelMadeAtAKnownFriction) {
  if (tpn::testing::kSanitizedBuild) {
    GTEST_SKIP()
        << "66 s in Release; FrictionSearch.* and CoupledRun.TwoWayStops* run the search and the "
           "coupled run under the sanitizers";
  }
  const core::Case c =
      core::LoadCase(std::filesystem::path(TPN_SOURCE_DIR) / "data/cases/quick_70kmh.toml");
  NoiseLevelOptions lo;
  lo.settle_revolutions = 0.25;
  lo.revolutions = 0.5;
  const auto level_at = [&](double mu) {
    core::Case ci = c;
    ci.operating.friction = mu;
    const NoiseLevel l = SimulatedNoiseLevel(ci, lo);
    fmt::print(
        "μ = {:.4f}: {:.2f} dB(A) at CPX rear without the tones ({:.2f} with them), {:.1f} s\n", mu,
        l.overall_dBA, l.overall_dBA_with_tones, l.seconds);
    return l.overall_dBA;
  };
  const double known_mu = 0.7;
  const double measured = level_at(known_mu);

  FrictionSearchOptions o;
  o.starts = {0.3};
  o.tolerance_dB = 0.5;
  o.max_evaluations_per_start = 6;
  const FrictionSearchResult r = FindFriction(level_at, measured, o);
  fmt::print(
      "known μ {:g}, {:.2f} dB(A); found μ = {:.4f}, {:.2f} dB(A) ({:+.2f} dB) in {} runs: {}\n",
      known_mu, measured, r.best.friction, r.best.level_dB, r.best.gap_dB, r.evaluations.size(),
      r.starts[0].stop_reason);
  ASSERT_TRUE(r.matched) << r.starts[0].stop_reason;
  EXPECT_LE(std::abs(r.best.gap_dB), o.tolerance_dB);  // the search's criterion: within 0.5 dB
  // On the branch above the jump, where μ = 0.7 lies (the jump is below μ = 0.01): the answer
  // is a friction of the same regime, not the frictionless one.
  EXPECT_GT(r.best.friction, 0.3);
  EXPECT_LE(r.evaluations.size(), 6U);
}

}  // namespace
}  // namespace tpn::calibrate
