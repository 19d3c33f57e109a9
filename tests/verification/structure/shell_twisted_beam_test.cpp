// Twisted beam (MacNeal & Harder 1985, test 5; structure::TwistedBeamTipDisplacement,
// verification.hpp). References (beam theory, as quoted by MacNeal & Harder): tip displacement
// along the load 5.424e-3 for the load in the tip's width direction ("in-plane") and 1.754e-3 for
// the load normal to the tip ("out-of-plane"). Every quad is warped (7.5° of twist per element on
// the 2×12 mesh), so this checks the warping correction and — above all — the drilling penalty's
// coupling of in-plane rotation and bending (shell_element.hpp); it is the test that ruled out a
// G·t-scaled drilling stiffness.
#include <gtest/gtest.h>

#include "shell_benchmark_meshes.hpp"
#include "structure/verification.hpp"

namespace tpn::structure {
namespace {

std::vector<shell_test::ConvergenceRow> TipDisplacements(TwistedBeamLoad load) {
  std::vector<shell_test::ConvergenceRow> rows;
  for (int k : {1, 2, 4}) {
    const StaticBenchmarkValue v = TwistedBeamTipDisplacement(k, load);
    EXPECT_LT(v.relative_residual, 1e-8);
    EXPECT_EQ(v.negative_pivots, 0);
    rows.push_back({fmt::format("{}x{}", 2 * k, 12 * k), v.value});
  }
  return rows;
}

TEST(ShellTwistedBeam, InPlaneTipLoadConvergesToReference) {
  shell_test::CheckConvergence("Twisted beam, in-plane tip load", 5.424e-3,
                               TipDisplacements(TwistedBeamLoad::kInPlane), 0.02);
}

TEST(ShellTwistedBeam, OutOfPlaneTipLoadConvergesToReference) {
  shell_test::CheckConvergence("Twisted beam, out-of-plane tip load", 1.754e-3,
                               TipDisplacements(TwistedBeamLoad::kOutOfPlane), 0.02);
}

}  // namespace
}  // namespace tpn::structure
