// Tam & Webb's Gaussian pulse (DESIGN.md §6) against its analytic solution: amplitude after
// 0.3 m of travel at 10 cells per wavelength, and the observed order of the scheme.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include "fluid/verification.hpp"

namespace tpn::fluid {
namespace {

TEST(TamPulse, AnalyticSolutionIsContinuousAtTheCentreAndConservesTheInitialShape) {
  // At t = 0 the formula gives A e^{−α r²} (both terms equal); at r → 0 the limit branch joins.
  const double b = 0.03, c = 343.0;
  EXPECT_NEAR(TamPulsePressure_Pa(1.0, b, c, b, 0.0), 0.5, 1e-12);  // half width: A/2 exactly
  EXPECT_NEAR(TamPulsePressure_Pa(1.0, b, c, 1e-7, 1e-4), TamPulsePressure_Pa(1.0, b, c, 0.0, 1e-4),
              1e-6);
}

TEST(TamPulse, AmplitudeAfterTravelAndObservedOrder) {
  // Issue 5: amplitude error ≤ 2 % after 0.3 m at 10 cells per wavelength; observed order of the
  // design order 4 (assert order + 0.3 > 4). Levels 10 and 20 cells per wavelength.
  const PulseConvergence conv = RunTamPulseConvergence(PulseCase{}, {10.0, 20.0});
  fmt::print("Tam pulse, b = 30 mm, 0.3 m of travel\n{:>8} {:>9} {:>9} {:>6} {:>11} {:>11} {:>8}\n",
             "ppw", "h (mm)", "cells", "steps", "peak err", "L2 err", "s");
  for (const auto& l : conv.levels)
    fmt::print("{:8.1f} {:9.3f} {:9} {:6} {:+11.3e} {:11.3e} {:8.2f}\n", l.cells_per_wavelength,
               1e3 * l.spacing_m, l.cells, l.steps, l.peak_error, l.l2_error, l.seconds);
  fmt::print("observed order {:.2f}\n", conv.observed_order);
  EXPECT_LE(std::abs(conv.levels.front().peak_error), 0.02);  // issue 5: 2 %
  EXPECT_GT(conv.observed_order + 0.3, 4.0);                  // design order 4
}

}  // namespace
}  // namespace tpn::fluid
