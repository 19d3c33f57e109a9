// The air domain of a case (thesis §4.2, Fig 4.3): the half space above the road around the
// tire, cut to a box, with an absorbing sponge Ω_e outside it, and the grid that carries it.
//
// Regions, in the air frame (the axle frame shifted up so the road is z = 0):
//  - Ω_i, the wave region: the lower part of the tire up to the axle height, the patch, every
//    microphone, widened by air.margin_mm. Cells there are at most λ/10 at run.fmax_Hz (the
//    thesis's rule, §4.5); a case whose band the cell budget cannot carry is refused.
//  - the tire box: the whole tire and Ω_i, widened by the margin; cells ≤ 3·λ/10 (the upper tire
//    radiates to the microphones at the lower frequencies only).
//  - Ω_e: the sponge, air.sponge_thickness_mm outside the tire box on every face but the road;
//    cells grow to 3·λ/10.
// The road (z = 0) is a no-slip wall moving with the pavement (pavement/motion.hpp). Texture and
// grooves are smaller than the air cells (≥ 10 mm at the standard preset) and are not resolved
// by the air: they act through the contact.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "acoustics/microphones.hpp"
#include "core/case.hpp"
#include "fluid/solver.hpp"
#include "pavement/motion.hpp"
#include "remesh/criterion.hpp"

namespace tpn::fsi {

struct AirDomain {
  Eigen::Vector3d wave_lo_m, wave_hi_m;  // Ω_i
  Eigen::Vector3d tire_lo_m, tire_hi_m;  // the tire box
  Eigen::Vector3d lo_m, hi_m;            // the whole grid, sponge included
  double wave_spacing_m = 0;             // λ/10 at fmax
  double fmax_Hz = 0;
  double h_min_m = 0;  // Eq 4.21
  double tire_box_h_max_m = 0;
  double sponge_h_max_m = 0;
  double sponge_thickness_m = 0;
  double max_growth_ratio = 1.2;
  std::int64_t target_cells = 0;
  double axle_height_m = 0;
};

// The air cell target of a mesh: mesh.fluid_cells, else the preset's (DESIGN.md §7: quick
// 30 000, standard 200 000, fine 1 600 000).
std::int64_t FluidCellTarget(const core::MeshSpec& mesh);

// The domain around the tire envelope (loaded or lifted) and the probes.
AirDomain AirDomainFor(const core::Case& c, const acoustics::TireEnvelope& tire,
                       const std::vector<acoustics::Probe>& probes);

// The spacing caps (Ω_i at λ/10, the tire box at 3λ/10) and bounds shared by every grid of the
// domain.
remesh::AxisRefinementOptions RefinementOptions(const AirDomain& domain);

// How far the first grid may exceed the cell target before the band is refused. The target's
// ±10 % (DESIGN.md §7) is what the adaptation aims at (remesh/search.hpp); the band's caps alone
// can need more on a taller or wider tire, and the thesis's own matrix must run on the standard
// preset: at 90 km/h and 3000 N the spinning tire (contact/rolling.hpp) needs 221 840 cells,
// 10.9 % over 200 000. Above 10 % the air's first progress line says by how much.
inline constexpr double kInitialCellSlack = 1.25;

// The first grid, before any flow: the caps alone (Ω_i at λ/10, growth-limited outside).
// Throws core::InputError if it exceeds the cell target by more than kInitialCellSlack, naming
// run.fmax_Hz and mesh.fluid_cells, the cell size the band needs and the band the target can
// carry.
fluid::Grid InitialAirGrid(const AirDomain& domain, const std::string& case_file);

// The solver options of the case: air properties, the moving road, open faces with sponges,
// the far air at rest with the axle (hood) or at −V (wind).
fluid::SolverOptions AirSolverOptions(const core::Case& c, const AirDomain& domain,
                                      const pavement::PavementMotion& motion);

// Conversions between the solver's grid and remesh's plain tensor grid.
remesh::TensorGrid ToTensorGrid(const fluid::Grid& grid);
fluid::Grid ToFluidGrid(const remesh::TensorGrid& grid);

// One adaptation (Eq 4.21–4.25) from the current flow: indicator on the fluid cells of Ω_i and
// the tire box (zero in the body and the sponge), preferred sizes, the caps, and the secant
// search for the cell target.
struct RegridReport {
  double time_s = 0;
  std::int64_t cells_before = 0;
  std::int64_t cells_after = 0;
  int iterations = 0;
  double h_ep_m = 0;
  bool converged = false;
  std::string message;  // why not, if not converged
  double seconds = 0;
};
fluid::Grid AdaptAirGrid(const fluid::Solver& solver, const AirDomain& domain,
                         core::AirIndicator indicator, RegridReport* report);

// Moves the state of `from` onto `to` by the conservative transfer of ρ and ρU (remesh) over the
// fluid cells of `from`: without a body, mass and momentum over the grid box are conserved to
// round-off; a new cell across the old body's surface takes the average of its fluid part.
void TransferAirState(const fluid::Solver& from, fluid::Solver& to);

}  // namespace tpn::fsi
