// Pinched cylinder with rigid end diaphragms (MacNeal & Harder 1985, test 8; Belytschko et al.
// 1985; structure::PinchedCylinderDeflection, verification.hpp). Reference radial displacement
// under the load 1.8248e-5 (Flügge's series solution as quoted by MacNeal & Harder).
#include <gtest/gtest.h>

#include "shell_benchmark_meshes.hpp"
#include "structure/verification.hpp"

namespace tpn::structure {
namespace {

constexpr double kReference = 1.8248e-5;

TEST(ShellPinchedCylinder, DeflectionUnderLoadConvergesToReference) {
  std::vector<shell_test::ConvergenceRow> rows;
  for (int n : {4, 8, 16, 32}) {
    const StaticBenchmarkValue v = PinchedCylinderDeflection(n);
    EXPECT_LT(v.relative_residual, 1e-8);
    EXPECT_EQ(v.negative_pivots, 0);
    rows.push_back({fmt::format("{}x{}", n, n), v.value});
  }
  shell_test::CheckConvergence("Pinched cylinder, displacement under the load", kReference, rows,
                               0.02);
}

}  // namespace
}  // namespace tpn::structure
