// In-plane bending frequencies of a free thin ring (issue 3, "natural frequencies … of a free thin
// ring vs analytic within 1 %"). Inextensional thin-ring theory (Hoppe 1871, J. reine angew. Math.
// 73; Blevins, Formulas for Natural Frequency and Mode Shape, ch. 9, in-plane ring modes):
//   ω_n² = E I n² (n² − 1)² / (ρ A R⁴ (n² + 1)),   I = b h³/12, A = b h,   n = 2, 3, 4.
// The ring is a short cylindrical band of the shell element, free–free: R = 0.3 m, radial thickness
// h = 2 mm, axial width b = 20 mm, steel E = 210 GPa, ρ = 7850 kg/m³, and ν = 0: a band bends with
// the plate modulus E/(1 − ν²) when it is wide (b² ≫ R h) and with E when it is narrow; here
// b²/(R h) ≈ 0.7 lies in between, and ν = 0 makes both limits — and the ring formula — coincide.
// h/R = 1/150, so shear and rotary-inertia corrections are O((n h/R)²) < 0.1 %.
// Modes (structure::FreeRingInPlaneModes, verification.hpp): structure::LowestModes with the
// default −1 Hz shift (the 6 rigid-body modes come out at ≈ 0). Out-of-plane modes (axial bending +
// twist) interleave (by thin-ring estimates the out-of-plane n = 2 lies between the in-plane n = 3
// and 4), so every mode is classified by its shape: in-plane when the radial and tangential
// translations carry > 90 % of Σ|u|², and its n is the dominant circumferential harmonic of the
// width-averaged radial displacement. The degenerate sin/cos pair of each n is averaged.
#include <gtest/gtest.h>

#include <map>

#include "shell_benchmark_meshes.hpp"
#include "structure/verification.hpp"

namespace tpn::structure {
namespace {

using shell_test::kPi;

// Frequencies (Hz) of the in-plane modes n = 2, 3, 4 (mean of each degenerate pair), with the
// checks of the classification: six rigid modes and one sin/cos pair per n.
std::map<int, double> InPlaneRingFrequencies(const FreeRing& ring, int nc, int nw, bool print) {
  const FreeRingModes r = FreeRingInPlaneModes(ring, nc, nw);
  if (print) {
    std::printf("Free ring %dx%d, the %zu lowest modes by shape:\n", nc, nw, r.modes.size());
    for (std::size_t k = 0; k < r.modes.size(); ++k) {
      const RingMode& m = r.modes[k];
      std::printf("  mode %2zu  %10.4f Hz  %-12s n = %d\n", k, m.frequency_Hz,
                  m.kind == RingModeKind::kRigid
                      ? "rigid"
                      : (m.kind == RingModeKind::kInPlane ? "in-plane" : "out-of-plane"),
                  m.n);
    }
  }
  EXPECT_EQ(r.rigid_modes, 6) << "mesh " << nc << "x" << nw;
  for (int n : {2, 3, 4}) {
    const auto found = r.in_plane_found_Hz.find(n);
    EXPECT_EQ(found == r.in_plane_found_Hz.end() ? 0u : found->second.size(), 2u)
        << "in-plane n = " << n << " pair, mesh " << nc << "x" << nw;
  }
  return r.in_plane_Hz;
}

TEST(ShellRingFrequencies, FreeRingInPlaneBendingConvergesToRingTheory) {
  const FreeRing ring;
  const double ei = ring.E_Pa * ring.width_m * std::pow(ring.thickness_m, 3) / 12;
  const double rho_a = ring.density_kg_m3 * ring.width_m * ring.thickness_m;
  std::map<int, std::vector<shell_test::ConvergenceRow>> rows;
  for (int nc : {24, 48, 96, 192}) {
    const std::map<int, double> f = InPlaneRingFrequencies(ring, nc, 2, nc == 192);
    for (int n : {2, 3, 4}) rows[n].push_back({fmt::format("{}x2", nc), f.at(n)});
  }
  for (int n : {2, 3, 4}) {
    const double n2 = n * n;
    const double omega =
        std::sqrt(ei * n2 * (n2 - 1) * (n2 - 1) / (rho_a * std::pow(ring.radius_m, 4) * (n2 + 1)));
    shell_test::CheckConvergence(fmt::format("Free ring, in-plane n = {} [Hz]", n),
                                 omega / (2 * kPi), rows[n], 0.01);
  }
}

}  // namespace
}  // namespace tpn::structure
