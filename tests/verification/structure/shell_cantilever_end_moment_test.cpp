// Large rotations: a cantilever strip rolled up by an end moment (Sze, Liu & Lo 2004, "Popular
// benchmark problems for geometric nonlinear analysis of shells", Finite Elem. Anal. Des. 40,
// 1551–1569, problem 1; structure::CantileverEndMomentTip, verification.hpp). L = 12, b = 1,
// t = 0.1, E = 1.2·10⁶, ν = 0; the moment M = λ·M_max,
// M_max = 2π EI/L, bends the strip into an arc of angle θ = 2πλ and radius L/θ (Euler–Bernoulli,
// exact for inextensible bending), with the tip at
//   u = L (sin θ / θ − 1),   w = L (1 − cos θ) / θ.
// The co-rotational form must reproduce it on refinement; a linear element cannot (its tip
// would not move back along x at all). The moment is a nodal moment about the fixed y axis,
// conjugate to the spin (a conservative load in this planar problem).
#include <gtest/gtest.h>

#include <cmath>

#include <fmt/format.h>

#include "shell_benchmark_meshes.hpp"
#include "structure/verification.hpp"

namespace tpn::structure {
namespace {

using shell_test::kPi;

// L = 12, b = 1, t = 0.1, E = 1.2·10⁶, ν = 0 (structure::EndMomentStrip's defaults).
const EndMomentStrip kStrip;
const double kLength = kStrip.length;

// The tip displacement under λ·M_max with `elements` × 1 quads and `steps` load steps.
EndMomentTip Solve(int elements, double lambda, int steps) {
  return CantileverEndMomentTip(kStrip, elements, lambda, steps);
}

TEST(ShellCantileverEndMoment, QuarterAndHalfCircleConverge) {
  for (const double lambda : {0.25, 0.5}) {
    const double theta = 2 * kPi * lambda;
    const double u_ref = kLength * (std::sin(theta) / theta - 1);
    const double w_ref = kLength * (1 - std::cos(theta)) / theta;
    std::vector<shell_test::ConvergenceRow> u_rows, w_rows;
    for (int elements : {4, 8, 16}) {
      const EndMomentTip tip = Solve(elements, lambda, static_cast<int>(std::ceil(16 * lambda)));
      u_rows.push_back({fmt::format("{}x1", elements), tip.u});
      w_rows.push_back({fmt::format("{}x1", elements), tip.w});
      std::printf("  λ = %.2f, %2d elements: %d Newton iterations\n", lambda, elements,
                  tip.iterations);
    }
    // Reference: the closed-form arc above; tolerance 2 % on the finest (16-element) mesh. At
    // λ = 0.5 the chord polygon of a half circle ends exactly at u = −L on every mesh (no
    // convergence sequence to check), so only the value is compared there.
    if (lambda == 0.5) {
      for (const auto& row : u_rows) EXPECT_NEAR(row.value, u_ref, 1e-6 * kLength) << row.mesh;
    } else {
      shell_test::CheckConvergence(fmt::format("tip u, λ = {}", lambda), u_ref, u_rows, 0.02);
    }
    shell_test::CheckConvergence(fmt::format("tip w, λ = {}", lambda), w_ref, w_rows, 0.02);
  }
}

}  // namespace
}  // namespace tpn::structure
