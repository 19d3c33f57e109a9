// The effective-friction search of calibrate/friction_search.hpp on analytic levels: a linear
// level, one with the shape of the quick preset's (a jump of ≈ 7 dB between μ = 0.005 and 0.01,
// then falling slowly: 88.3 dB(A) at 0.01, 86.3 at 1.0; measured for issue 7), levels out of
// reach, and the bookkeeping (shared frictions, limits, bad options).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "calibrate/friction_search.hpp"
#include "core/error.hpp"

namespace tpn::calibrate {
namespace {

FrictionSearchOptions Options(std::vector<double> starts, double tolerance_dB) {
  FrictionSearchOptions o;
  o.starts = std::move(starts);
  o.tolerance_dB = tolerance_dB;
  return o;
}

// The quick preset's shape: ≈ 82 dB(A) without friction, 88.5 − 2.2 μ above the jump.
double QuickLikeLevel(double mu) {
  return mu < 0.0075 ? 82.0 : 88.5 - 2.2 * mu;
}

TEST(FrictionSearch, FindsTheRootOfALinearLevel) {
  int calls = 0;
  const auto level = [&](double mu) {
    ++calls;
    return 80.0 + 10.0 * mu;  // 10 dB per unit of μ: 86 dB at μ = 0.6
  };
  const auto r = FindFriction(level, 86.0, Options({1.0}, 0.05));
  ASSERT_TRUE(r.matched);
  EXPECT_NEAR(r.best.friction, 0.6, 0.005);  // analytic root 0.6; tolerance 0.05 dB / 10 dB
  EXPECT_LE(std::abs(r.best.gap_dB), 0.05);
  // The start, the probe and the secant's root: exact on a line.
  EXPECT_EQ(r.starts[0].evaluations, 3);
  EXPECT_EQ(calls, 3);
}

TEST(FrictionSearch, AStartWithinTheToleranceEndsAtOnce) {
  const auto r = FindFriction([](double mu) { return 80.0 + 10.0 * mu; }, 88.0,
                              Options({0.75}, 3.0));  // 87.5 at the start: −0.5 dB
  ASSERT_TRUE(r.matched);
  EXPECT_EQ(r.evaluations.size(), 1U);
  EXPECT_DOUBLE_EQ(r.best.friction, 0.75);
  EXPECT_EQ(r.starts[0].stop_reason, "within the tolerance at the start");
}

TEST(FrictionSearch, EachStartFollowsItsOwnBranchOfALevelThatIsNotMonotonic) {
  // 86.4 dB is met at μ = 0.955 on the falling branch and inside the jump; started on the
  // falling branch the search stays on it.
  const auto r = FindFriction(QuickLikeLevel, 86.4, Options({0.3}, 0.25));
  ASSERT_TRUE(r.matched);
  EXPECT_GT(r.best.friction, 0.3);  // the falling branch's root is 0.955 ± 0.11 (0.25 dB)
  EXPECT_NEAR(r.best.friction, 0.955, 0.25 / 2.2);
  EXPECT_LE(std::abs(r.best.gap_dB), 0.25);
}

TEST(FrictionSearch, ALevelBetweenTheBranchesIsBracketedInTheJump) {
  // 84 dB is met nowhere on the falling branch (85.2 at the upper bound): the search follows the
  // branch down in level to the bound, then goes the other way, brackets the jump and narrows
  // the bracket to the resolution.
  FrictionSearchOptions o = Options({0.55}, 0.5);
  o.max_evaluations_per_start = 20;
  const auto r = FindFriction(QuickLikeLevel, 84.0, o);
  EXPECT_FALSE(r.matched);
  ASSERT_EQ(r.starts.size(), 1U);
  EXPECT_NE(r.starts[0].stop_reason.find("narrower than"), std::string::npos)
      << r.starts[0].stop_reason;
  // The last evaluation lies at the jump (0.0075) within the resolution; the closest level is
  // still the upper bound's (+1.2 dB), the jump's two sides being −2 and +4.5 dB away.
  EXPECT_NEAR(r.evaluations.back().friction, 0.0075, 0.005);
  EXPECT_DOUBLE_EQ(r.best.friction, 1.5);
  // The first probe went down (too loud: a frictionless tire is quieter, thesis §5.4).
  ASSERT_GE(r.evaluations.size(), 2U);
  EXPECT_LT(r.evaluations[1].friction, 0.55);
}

TEST(FrictionSearch, ALevelOutOfReachEndsAtBothBounds) {
  const auto r = FindFriction(QuickLikeLevel, 95.0, Options({0.55}, 3.0));
  EXPECT_FALSE(r.matched);
  EXPECT_NE(r.starts[0].stop_reason.find("stays below"), std::string::npos)
      << r.starts[0].stop_reason;
  double lowest = 1e9, highest = -1e9;
  for (const auto& e : r.evaluations) {
    lowest = std::min(lowest, e.friction);
    highest = std::max(highest, e.friction);
  }
  EXPECT_DOUBLE_EQ(lowest, 0.0);  // the bounds, both reached
  EXPECT_DOUBLE_EQ(highest, 1.5);
  double loudest = -1e9;
  for (const auto& e : r.evaluations) loudest = std::max(loudest, e.level_dB);
  EXPECT_DOUBLE_EQ(r.best.gap_dB, loudest - 95.0);  // the closest is the loudest evaluated
}

TEST(FrictionSearch, KeepsTheEvaluationLimitAndComputesASharedFrictionOnce) {
  int calls = 0;
  const auto level = [&](double mu) {
    ++calls;
    return 80.0 + 0.01 * mu;  // nearly flat: never within 0.1 dB of 90
  };
  FrictionSearchOptions o = Options({0.5, 0.6}, 0.1);
  o.max_evaluations_per_start = 4;
  const auto r = FindFriction(level, 90.0, o);
  EXPECT_FALSE(r.matched);
  EXPECT_EQ(r.starts[0].evaluations, 4);
  EXPECT_EQ(r.starts[1].evaluations, 4);
  // Too quiet: start 0.5 probes 0.6, the other start, which is then not computed again.
  EXPECT_EQ(calls, static_cast<int>(r.evaluations.size()));
  EXPECT_LT(calls, 8);
}

TEST(FrictionSearch, ReportsTheRangeOfMatchedFrictions) {
  // Flat within 0.2 dB: every start matches, and the range shows how little μ is pinned down.
  const auto r = FindFriction([](double mu) { return 86.0 + 0.2 * mu; }, 86.1,
                              Options({1.0, 0.75, 0.55}, 3.0));
  ASSERT_TRUE(r.matched);
  EXPECT_DOUBLE_EQ(r.matched_lower, 0.55);
  EXPECT_DOUBLE_EQ(r.matched_upper, 1.0);
}

TEST(FrictionSearch, RefusesBadOptionsAndANonFiniteLevel) {
  const auto line = [](double mu) { return 80.0 + mu; };
  EXPECT_THROW(FindFriction(line, 80.0, Options({2.0}, 3.0)), core::InputError);  // outside
  EXPECT_THROW(FindFriction(line, 80.0, Options({}, 3.0)), core::InputError);
  EXPECT_THROW(FindFriction(line, 80.0, Options({0.5}, 0.0)), core::InputError);
  EXPECT_THROW(FindFriction(line, std::nan(""), Options({0.5}, 3.0)), core::InputError);
  EXPECT_THROW(FindFriction([](double) { return std::nan(""); }, 80.0, Options({0.5}, 3.0)),
               core::NumericalError);
}

}  // namespace
}  // namespace tpn::calibrate
