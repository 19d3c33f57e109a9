// Natural frequencies of a simply supported square plate under a uniform in-plane tension N0 given
// as a pre-stress: K + K_σ with K_σ from structure::AssembleGeometricStiffness (issue 3, "geometric
// stiffness from the membrane pre-stress"). Reference: the tensioned Kirchhoff plate's Navier
// solution, w = sin(mπx/a) sin(nπy/a) solves D∇⁴w − N0∇²w = ρh ω² w exactly, so
//   ω_mn² = (D k⁴ + N0 k²) / (ρh),   k² = (mπ/a)² + (nπ/a)²
// (Leissa, Vibration of Plates, NASA SP-160, 1969, ch. 10, in-plane forces, all edges simply
// supported; the membrane limit D → 0 is the tensioned membrane f_mn = ½ √(N0/(ρh)) √((m/a)² +
// (n/a)²)). a = 1 m, h = 1 mm steel (E = 210 GPa, ν = 0.3, ρ = 7850 kg/m³), N0 = 1 kN/m: the
// membrane term N0 k² is 2.6× the bending term D k⁴ for (1,1) and 0.65× for (2,2), so both are
// exercised. Supports and reduction as shell_plate_frequencies_test.cpp (hard simple support,
// in-plane and drilling DOFs fixed; structure::SquarePlateFrequencies, verification.hpp). The
// in-plane part of K_σ then acts on fixed DOFs only.
// Three tests: the given N0 on a mesh sequence; its membrane limit (h = 0.1 mm); and the pre-stress
// recovered by ElementMembraneResultants from a static stretch (anisotropic Nx ≠ Ny).
#include <gtest/gtest.h>

#include <algorithm>

#include "shell_benchmark_meshes.hpp"
#include "structure/geometric_stiffness.hpp"
#include "structure/modal.hpp"
#include "structure/stress_resultants.hpp"
#include "structure/verification.hpp"

namespace tpn::structure {
namespace {

using shell_test::kPi;

// The plate of structure::SquarePlate: a = 1 m, steel (E = 210 GPa, ν = 0.3, ρ = 7850 kg/m³).
constexpr SquarePlate kPlate{};
constexpr double kSide = kPlate.side_m, kE = kPlate.E_Pa, kNu = kPlate.nu,
                 kRho = kPlate.density_kg_m3;
constexpr double kTension_N_m = 1000;

// The tensioned plate (structure::SquarePlateFrequencies with a given uniform N0).
std::vector<double> LowestPrestressedFrequencies(int n, int modes, double thickness_m) {
  SquarePlate plate;
  plate.thickness_m = thickness_m;
  plate.tension_N_m = kTension_N_m;
  return SquarePlateFrequencies(plate, n, modes);
}

TEST(ShellPrestressedMembrane, TensionedPlateFrequenciesConvergeToNavier) {
  const double thickness_m = 0.001;
  const double d = kE * std::pow(thickness_m, 3) / (12 * (1 - kNu * kNu));
  auto reference = [&](int m, int n) {
    const double k2 = std::pow(m * kPi / kSide, 2) + std::pow(n * kPi / kSide, 2);
    return std::sqrt((d * k2 * k2 + kTension_N_m * k2) / (kRho * thickness_m)) / (2 * kPi);
  };
  const std::vector<double> ref = {reference(1, 1), reference(1, 2), reference(2, 1),
                                   reference(2, 2)};
  const char* names[] = {"(1,1)", "(1,2)", "(2,1)", "(2,2)"};
  std::vector<std::vector<shell_test::ConvergenceRow>> rows(4);
  for (int n : {6, 12, 24, 48}) {
    const std::vector<double> f = LowestPrestressedFrequencies(n, 6, thickness_m);
    for (std::size_t k = 0; k < 4; ++k) rows[k].push_back({fmt::format("{}x{}", n, n), f[k]});
  }
  for (std::size_t k = 0; k < 4; ++k) {
    shell_test::CheckConvergence(
        fmt::format("Tensioned plate N0 = {:.0f} N/m, mode {} [Hz]", kTension_N_m, names[k]),
        ref[k], rows[k], 0.01);
  }
}

TEST(ShellPrestressedMembrane, ZeroBendingLimitIsTheMembraneFormula) {
  // The same plate 10× thinner, h = 0.1 mm: D k⁴ / (N0 k²) ≤ 1.6e-3 for these modes, so the
  // frequencies approach the membrane f_mn = ½ √(N0/(ρh)) √((m/a)² + (n/a)²) (bending adds
  // ≤ 0.08 %). Finest mesh of the test above, 1 %.
  const double h = 1e-4;
  auto membrane = [&](int m, int n) {
    return 0.5 * std::sqrt(kTension_N_m / (kRho * h)) * std::hypot(m / kSide, n / kSide);
  };
  const std::vector<double> ref = {membrane(1, 1), membrane(1, 2), membrane(2, 1), membrane(2, 2)};
  const std::vector<double> f = LowestPrestressedFrequencies(48, 6, h);
  std::printf("Tensioned membrane limit (h = 0.1 mm, 48x48): mode, FE Hz, membrane Hz, error %%\n");
  for (std::size_t k = 0; k < 4; ++k) {
    std::printf("  %zu  %.6f  %.6f  %+.3f\n", k, f[k], ref[k], 100 * (f[k] / ref[k] - 1));
    EXPECT_LT(std::abs(f[k] / ref[k] - 1), 0.01);
  }
}

// The pre-stress from a static solve instead of given resultants: the in-plane displacements are
// prescribed as the uniform stretch u = εx·x (v = 0), ElementMembraneResultants recovers
// N = A ε = Et/(1−ν²)·(εx, ν εx, 0) — an anisotropic tension Nx = 1385 N/m, Ny = 415 N/m — and
// AssembleGeometricStiffness uses it. The mesh is numbered with its 1→2 edges along y, so every
// element's local axes are (e1, e2) = (y, x) and its normal is −z: the resultants come out as
// (N_yy, N_xx, N_xy), which K_σ must use consistently. Reference (Leissa 1969, ch. 10, N_x ≠ N_y):
//   ω_mn² = (D k⁴ + Nx (mπ/a)² + Ny (nπ/a)²) / (ρh),   m along x, n along y,
// the four lowest (1,1), (1,2), (2,1), (2,2) — now all distinct.
TEST(ShellPrestressedMembrane, PrestressFromAStaticStretchGivesTheAnisotropicTensionedPlate) {
  const double h = 0.001, strain = 6e-6;
  const double a11 = kE * h / (1 - kNu * kNu);
  const double nx = a11 * strain, ny = a11 * kNu * strain;
  const double d = kE * h * h * h / (12 * (1 - kNu * kNu));
  std::vector<double> reference;
  for (int m = 1; m <= 4; ++m) {
    for (int n = 1; n <= 4; ++n) {
      const double kx2 = std::pow(m * kPi / kSide, 2), ky2 = std::pow(n * kPi / kSide, 2);
      const double k4 = (kx2 + ky2) * (kx2 + ky2);
      reference.push_back(std::sqrt((d * k4 + nx * kx2 + ny * ky2) / (kRho * h)) / (2 * kPi));
    }
  }
  std::sort(reference.begin(), reference.end());
  std::vector<std::vector<shell_test::ConvergenceRow>> rows(4);
  for (int n : {12, 24, 48}) {
    // Node (i, j) at x = a·j/n, y = a·i/n: the i direction (local e1) is y.
    const shell_test::GridMesh g = shell_test::MapGrid(
        n, n, [](double s, double t) { return Eigen::Vector3d(kSide * t, kSide * s, 0); },
        IsotropicSection(kE, kNu, h, kRho));
    LinearStaticProblem p;
    for (std::size_t node = 0; node < g.model.nodes_m.size(); ++node) {
      const int id = static_cast<int>(node);
      p.constraints.push_back({id, 0, strain * g.model.nodes_m[node].x()});
      p.constraints.push_back({id, 1, 0.0});
      p.constraints.push_back({id, 5, 0.0});
    }
    shell_test::FixLineI(g, 0, {2, 4}, &p);  // y = 0, a: w = 0, θy = 0
    shell_test::FixLineI(g, n, {2, 4}, &p);
    shell_test::FixLineJ(g, 0, {2, 3}, &p);  // x = 0, a: w = 0, θx = 0
    shell_test::FixLineJ(g, n, {2, 3}, &p);
    shell_test::Deduplicate(&p);
    const AssemblyOptions options;
    LinearStaticOptions static_options;
    static_options.assembly = options;
    LinearStaticSummary summary;
    const Eigen::VectorXd u = SolveLinearStatic(g.model, p, static_options, &summary);
    const std::vector<Eigen::Vector3d> prestress = ElementMembraneResultants(g.model, u);
    for (const Eigen::Vector3d& r : prestress) {
      ASSERT_LT((r - Eigen::Vector3d(ny, nx, 0)).norm(), 1e-9 * nx) << r.transpose();
    }
    const FreeDofs free = FreeDofsAfter(g.model.DofCount(), p.constraints);
    const Eigen::SparseMatrix<double> k = AssembleStiffness(g.model, options) +
                                          AssembleGeometricStiffness(g.model, prestress, options);
    ModalOptions modal;
    modal.modes = 6;
    const std::vector<double> f =
        LowestModes(RestrictToFree(k, free), RestrictToFree(AssembleMass(g.model, options), free),
                    modal)
            .frequencies_Hz;
    for (std::size_t m = 0; m < 4; ++m) rows[m].push_back({fmt::format("{}x{}", n, n), f[m]});
  }
  const char* names[] = {"(1,1)", "(1,2)", "(2,1)", "(2,2)"};
  for (std::size_t m = 0; m < 4; ++m) {
    shell_test::CheckConvergence(
        fmt::format("Plate stretched to Nx = {:.0f}, Ny = {:.0f} N/m, mode {} [Hz]", nx, ny,
                    names[m]),
        reference[m], rows[m], 0.01);
  }
}

}  // namespace
}  // namespace tpn::structure
