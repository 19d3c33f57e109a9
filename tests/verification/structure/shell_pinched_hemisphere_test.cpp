// Pinched hemisphere with an 18° hole (MacNeal & Harder 1985, test 9;
// structure::PinchedHemisphereDeflection, verification.hpp). Reference radial displacement at the
// loads 0.094 (MacNeal & Harder; 0.093 is also quoted as the converged value — issue 3 states
// 0.094).
#include <gtest/gtest.h>

#include "shell_benchmark_meshes.hpp"
#include "structure/verification.hpp"

namespace tpn::structure {
namespace {

constexpr double kReference = 0.094;

TEST(ShellPinchedHemisphere, RadialDisplacementConvergesToReference) {
  // From 8×8 (11° facets) on; the 4×4 mesh (22.5° facets) is pre-asymptotic: 0.0933, above 8×8.
  std::vector<shell_test::ConvergenceRow> rows;
  for (int n : {8, 16, 24, 32}) {
    const StaticBenchmarkValue v = PinchedHemisphereDeflection(n);
    EXPECT_LT(v.relative_residual, 1e-8);
    EXPECT_EQ(v.negative_pivots, 0);
    rows.push_back({fmt::format("{}x{}", n, n), v.value});
  }
  shell_test::CheckConvergence("Pinched hemisphere (18 deg hole), radial displacement at the load",
                               kReference, rows, 0.02);
}

}  // namespace
}  // namespace tpn::structure
