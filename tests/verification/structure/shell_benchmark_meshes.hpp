// Helpers of the shell verification tests: the convergence table every test prints and checks,
// and the engine's structured meshes of mapped surfaces under their short test names.
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "structure/benchmark_mesh.hpp"
#include "structure/linear_static.hpp"
#include "structure/shell_model.hpp"

namespace tpn::structure::shell_test {

inline constexpr double kPi = 3.14159265358979323846;

// The meshes and grid-line constraints live in the engine (structure/benchmark_mesh.hpp), shared
// with the verification problems of structure/verification.hpp.
using structure::Deduplicate;
using structure::FixLineI;
using structure::FixLineJ;
using structure::GridMesh;
using structure::MapGrid;

struct ConvergenceRow {
  std::string mesh;
  double value = 0;
};

// Prints "mesh, value, ratio to reference, error %" and checks that the finest mesh is within
// `tolerance` (relative) of the reference and that the sequence converges monotonically: every
// refinement moves the value the same way, by less than the previous one. (|error| itself need not
// fall: the element's converged limit can differ from the reference by a fraction of the
// tolerance, e.g. Scordelis–Lo's 0.3024 versus ≈ 0.301 for converged flat-facet meshes.)
inline void CheckConvergence(const std::string& title, double reference,
                             const std::vector<ConvergenceRow>& rows, double tolerance) {
  std::string table = fmt::format("{} (reference {:.6g})\n  {:>8}  {:>13}  {:>8}  {:>8}\n", title,
                                  reference, "mesh", "value", "ratio", "error %");
  for (const ConvergenceRow& r : rows) {
    table += fmt::format("  {:>8}  {:>13.6e}  {:>8.4f}  {:>8.2f}\n", r.mesh, r.value,
                         r.value / reference, 100 * (r.value / reference - 1));
  }
  std::printf("%s", table.c_str());
  ASSERT_GE(rows.size(), 3u);
  EXPECT_LT(std::abs(rows.back().value / reference - 1), tolerance) << table;
  const double first_step = rows[1].value - rows[0].value;
  for (std::size_t k = 2; k < rows.size(); ++k) {
    const double step = rows[k].value - rows[k - 1].value;
    const double previous = rows[k - 1].value - rows[k - 2].value;
    EXPECT_GT(step * first_step, 0.0) << "not monotone at mesh " << rows[k].mesh << "\n" << table;
    EXPECT_LT(std::abs(step), std::abs(previous))
        << "not converging at mesh " << rows[k].mesh << "\n"
        << table;
  }
}

}  // namespace tpn::structure::shell_test
