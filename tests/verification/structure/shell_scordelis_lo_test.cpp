// Scordelis–Lo roof (MacNeal & Harder 1985, Finite Elem. Anal. Des. 1, 3–20, test 6;
// structure::ScordelisLoMidsideDeflection, verification.hpp). Reference vertical displacement at
// the midside of the free edge: 0.3024 (MacNeal & Harder's value, also used by Belytschko et al.
// 1985 for the same problem).
#include <gtest/gtest.h>

#include "shell_benchmark_meshes.hpp"
#include "structure/verification.hpp"

namespace tpn::structure {
namespace {

constexpr double kReference = 0.3024;

double Deflection(int n, const ShellElementOptions& element) {
  const StaticBenchmarkValue v = ScordelisLoMidsideDeflection(n, element);
  EXPECT_LT(v.relative_residual, 1e-8);
  EXPECT_EQ(v.negative_pivots, 0);
  return v.value;
}

TEST(ShellScordelisLo, RoofConvergesToReference) {
  std::vector<shell_test::ConvergenceRow> rows;
  for (int n : {4, 8, 16, 24}) rows.push_back({fmt::format("{}x{}", n, n), Deflection(n, {})});
  shell_test::CheckConvergence("Scordelis-Lo roof, midside vertical displacement", kReference, rows,
                               0.02);
}

// The drilling penalty (shell_element.hpp): β = 1 … 10 moves the 24×24 roof by < 0.5 %.
TEST(ShellScordelisLo, ResultIsInsensitiveToTheDrillingRatio) {
  const double base = Deflection(24, {});
  ShellElementOptions o;
  o.drilling_ratio = 10;
  const double v = Deflection(24, o);
  std::printf("Scordelis-Lo 24x24: drilling ratio 10 -> %.6f, default 1 -> %.6f\n", v, base);
  EXPECT_NEAR(v / base, 1.0, 0.005);
}

}  // namespace
}  // namespace tpn::structure
