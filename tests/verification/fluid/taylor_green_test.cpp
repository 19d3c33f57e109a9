// The low-Reynolds Taylor–Green vortex: kinetic-energy decay against e^{−4νt/L²}.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include "fluid/verification.hpp"

namespace tpn::fluid {
namespace {

TEST(TaylorGreen, KineticEnergyDecayMatchesTheAnalyticSolution) {
  // Issue 5: within 2 % (Re = 10, Mach 0.05, 32 cells per 2πL, Smagorinsky C = 0.10 on).
  const TaylorGreenResult r = RunTaylorGreen(TaylorGreenCase{});
  fmt::print(
      "Taylor-Green: E/E0 = {:.5f} computed, {:.5f} analytic ({:+.3f} %), {} steps, {:.2f} s\n",
      r.energy_ratio_computed, r.energy_ratio_analytic, 100 * r.relative_error, r.steps, r.seconds);
  EXPECT_LE(std::abs(r.relative_error), 0.02);
}

}  // namespace
}  // namespace tpn::fluid
