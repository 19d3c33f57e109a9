// The vibration problems of verification.hpp: the simply supported (and tensioned) square plate
// and the free thin ring. Their definitions (and sources) are in the header.
#include <cmath>
#include <complex>
#include <cstddef>
#include <numbers>
#include <vector>

#include "structure/benchmark_mesh.hpp"
#include "structure/geometric_stiffness.hpp"
#include "structure/linear_static.hpp"
#include "structure/modal.hpp"
#include "structure/verification.hpp"

namespace tpn::structure {
namespace {

constexpr double kPi = std::numbers::pi;

// The ring's band: nc × nw quads on x ∈ [0, b], (y, z) = R (cos φ, sin φ), closed in φ.
struct RingBand {
  ShellModel model;
  int nc = 0, nw = 0;
  [[nodiscard]] int Node(int i, int j) const { return j * nc + (i % nc); }
};

RingBand MakeRingBand(const FreeRing& ring, int nc, int nw) {
  RingBand r;
  r.nc = nc;
  r.nw = nw;
  for (int j = 0; j <= nw; ++j) {
    for (int i = 0; i < nc; ++i) {
      const double phi = 2 * kPi * i / nc;
      r.model.nodes_m.emplace_back(ring.width_m * j / nw, ring.radius_m * std::cos(phi),
                                   ring.radius_m * std::sin(phi));
    }
  }
  for (int j = 0; j < nw; ++j) {
    for (int i = 0; i < nc; ++i) {
      r.model.quads.push_back(
          {r.Node(i, j), r.Node(i + 1, j), r.Node(i + 1, j + 1), r.Node(i, j + 1)});
      r.model.section_of_element.push_back(0);
    }
  }
  r.model.sections.push_back(
      IsotropicSection(ring.E_Pa, 0.0, ring.thickness_m, ring.density_kg_m3));
  return r;
}

// Kind and dominant harmonic of one ring mode shape (header: in-plane when the radial and
// tangential translations carry > 90 % of Σ|u|²; n from the width-averaged radial displacement
// for in-plane modes, the axial one for out-of-plane modes).
RingMode ClassifyRingMode(const RingBand& band, const Eigen::VectorXd& phi, double f_Hz) {
  constexpr int kHarmonics = 9;
  double in_plane = 0, total = 0;
  std::vector<std::complex<double>> radial(kHarmonics), axial(kHarmonics);
  for (int i = 0; i < band.nc; ++i) {
    const double angle = 2 * kPi * i / band.nc;
    double mean_radial = 0, mean_axial = 0;
    for (int j = 0; j <= band.nw; ++j) {
      const Eigen::Vector3d u = phi.segment<3>(GlobalDof(band.Node(i, j), 0));
      const double ur = u.y() * std::cos(angle) + u.z() * std::sin(angle);
      const double ut = -u.y() * std::sin(angle) + u.z() * std::cos(angle);
      in_plane += ur * ur + ut * ut;
      total += u.squaredNorm();
      mean_radial += ur / (band.nw + 1);
      mean_axial += u.x() / (band.nw + 1);
    }
    for (int n = 0; n < kHarmonics; ++n) {
      radial[static_cast<std::size_t>(n)] += mean_radial * std::polar(1.0, -n * angle);
      axial[static_cast<std::size_t>(n)] += mean_axial * std::polar(1.0, -n * angle);
    }
  }
  RingMode mode;
  mode.frequency_Hz = f_Hz;
  const bool rigid = std::abs(f_Hz) < 0.1;  // the lowest elastic mode is ≈ 14 Hz
  mode.kind = rigid ? RingModeKind::kRigid
                    : (in_plane > 0.9 * total ? RingModeKind::kInPlane : RingModeKind::kOutOfPlane);
  const auto& harmonic = mode.kind == RingModeKind::kInPlane ? radial : axial;
  for (int n = 1; n < kHarmonics; ++n) {
    if (std::abs(harmonic[static_cast<std::size_t>(n)]) >
        std::abs(harmonic[static_cast<std::size_t>(mode.n)]))
      mode.n = n;
  }
  return mode;
}

}  // namespace

std::vector<double> SquarePlateFrequencies(const SquarePlate& plate, int n, int modes) {
  const GridMesh g = MapGrid(
      n, n,
      [&](double s, double t) { return Eigen::Vector3d(plate.side_m * s, plate.side_m * t, 0); },
      IsotropicSection(plate.E_Pa, plate.nu, plate.thickness_m, plate.density_kg_m3));
  LinearStaticProblem p;
  for (std::size_t node = 0; node < g.model.nodes_m.size(); ++node) {
    for (int c : {0, 1, 5}) p.constraints.push_back({static_cast<int>(node), c, 0.0});
  }
  FixLineI(g, 0, {2, 3}, &p);  // x = 0, a: w = 0, θx = 0 (w,y = 0 along the edge)
  FixLineI(g, n, {2, 3}, &p);
  FixLineJ(g, 0, {2, 4}, &p);  // y = 0, a: w = 0, θy = 0
  FixLineJ(g, n, {2, 4}, &p);
  const FreeDofs free = FreeDofsAfter(g.model.DofCount(), p.constraints);
  const AssemblyOptions options;
  Eigen::SparseMatrix<double> k = AssembleStiffness(g.model, options);
  if (plate.tension_N_m != 0.0) {
    // The in-plane part of K_σ acts on fixed DOFs only; the bending part is the membrane term.
    const std::vector<Eigen::Vector3d> prestress(
        g.model.quads.size(), Eigen::Vector3d(plate.tension_N_m, plate.tension_N_m, 0));
    k += AssembleGeometricStiffness(g.model, prestress, options);
  }
  ModalOptions modal;
  modal.modes = modes;
  return LowestModes(RestrictToFree(k, free), RestrictToFree(AssembleMass(g.model, options), free),
                     modal)
      .frequencies_Hz;
}

FreeRingModes FreeRingInPlaneModes(const FreeRing& ring, int nc, int nw) {
  const RingBand band = MakeRingBand(ring, nc, nw);
  const AssemblyOptions options;
  ModalOptions modal;
  // Out-of-plane modes interleave with the in-plane ones (by thin-ring estimates the out-of-plane
  // n = 2 lies between the in-plane n = 3 and 4): 20 modes hold the 6 rigid ones and both
  // families up to the in-plane n = 4 pair.
  modal.modes = 20;
  const ModalResult r =
      LowestModes(AssembleStiffness(band.model, options), AssembleMass(band.model, options), modal);
  FreeRingModes out;
  for (int k = 0; k < modal.modes; ++k) {
    const RingMode mode =
        ClassifyRingMode(band, r.shapes.col(k), r.frequencies_Hz[static_cast<std::size_t>(k)]);
    out.modes.push_back(mode);
    if (mode.kind == RingModeKind::kRigid) ++out.rigid_modes;
    if (mode.kind == RingModeKind::kInPlane)
      out.in_plane_found_Hz[mode.n].push_back(mode.frequency_Hz);
  }
  for (int n : {2, 3, 4}) {
    const std::vector<double>& found = out.in_plane_found_Hz[n];
    double sum = 0;
    for (double v : found) sum += v;
    out.in_plane_Hz[n] = found.empty() ? 0.0 : sum / static_cast<double>(found.size());
  }
  return out;
}

}  // namespace tpn::structure
