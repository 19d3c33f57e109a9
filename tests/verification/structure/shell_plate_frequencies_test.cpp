// Natural frequencies of a simply supported square plate (issue 3, "natural frequencies of a simply
// supported plate … vs analytic within 1 %"; structure::SquarePlateFrequencies, verification.hpp:
// steel, a = 1 m, h = 2 mm, hard simple support, consistent mass). Kirchhoff plate, Navier
// solution (Leissa, Vibration of Plates, NASA SP-160, 1969, ch. 4, all edges simply supported):
//   ω_mn = π² ((m/a)² + (n/a)²) √(D/(ρh)),   D = E h³ / (12 (1 − ν²)).
// a/h = 500: the Mindlin shear and rotary-inertia corrections, O((kh)²), stay below 0.01 % for the
// modes checked. The lowest four are (1,1), (1,2)/(2,1) (degenerate, compared sorted), (2,2):
// ω/ω11 = 1, 2.5, 2.5, 4.
#include <gtest/gtest.h>

#include "shell_benchmark_meshes.hpp"
#include "structure/verification.hpp"

namespace tpn::structure {
namespace {

using shell_test::kPi;

TEST(ShellPlateFrequencies, SimplySupportedSquarePlateConvergesToNavier) {
  const SquarePlate plate;
  const double h = plate.thickness_m, a = plate.side_m;
  const double d = plate.E_Pa * std::pow(h, 3) / (12 * (1 - plate.nu * plate.nu));
  const double f11 = kPi * kPi * 2 / (a * a) * std::sqrt(d / (plate.density_kg_m3 * h)) / (2 * kPi);
  const std::vector<double> reference = {f11, 2.5 * f11, 2.5 * f11, 4 * f11};
  const char* names[] = {"(1,1)", "(1,2)", "(2,1)", "(2,2)"};
  std::vector<std::vector<shell_test::ConvergenceRow>> rows(4);
  for (int n : {6, 12, 24, 48}) {
    const std::vector<double> f = SquarePlateFrequencies(plate, n, 6);
    for (std::size_t k = 0; k < 4; ++k) rows[k].push_back({fmt::format("{}x{}", n, n), f[k]});
  }
  for (std::size_t k = 0; k < 4; ++k) {
    shell_test::CheckConvergence(fmt::format("Simply supported plate, mode {} [Hz]", names[k]),
                                 reference[k], rows[k], 0.01);
  }
}

}  // namespace
}  // namespace tpn::structure
