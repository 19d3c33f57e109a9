// The shell element's verification problems (issue 3: the MacNeal–Harder set, the large-rotation
// cantilever, pressurised and vibrating shells), each built and solved on one mesh and returning
// what the benchmark measures. tests/verification/structure and `tpn verify structure` call the
// same functions, so the suite a user runs is the one the tests check.
//
// The references (published values, closed forms) and the tolerances are NOT here: they stay with
// the callers, which cite their sources. The problem data (geometry, material, loads) are part of
// each problem's definition and documented where it is; the problems with closed-form references
// take them as a struct, so that a caller evaluates the formula from the same numbers.
//
// Units: the MacNeal–Harder problems (patch, Scordelis–Lo, pinched cylinder and hemisphere,
// twisted beam) and the cantilever of Sze et al. are stated in consistent but unnamed units in
// their papers (E = 4.32e8, R = 25, …); they are solved in those units, as published. The others
// are in SI.
#pragma once

#include <map>
#include <vector>

#include "structure/shell_element.hpp"
#include "structure/shell_section.hpp"

namespace tpn::structure {

// The value a static benchmark measures, with the linear solve's health.
struct StaticBenchmarkValue {
  double value = 0;              // the benchmark's displacement (see each function)
  double relative_residual = 0;  // LinearStaticSummary::relative_residual
  int negative_pivots = 0;       // 0 for a properly supported structure
};

// ---- MacNeal & Harder (1985), "A proposed standard set of problems to test finite element
// accuracy", Finite Elem. Anal. Des. 1, 3–20 ------------------------------------------------------

// Patch test (their Fig. 2): the irregular five-element patch 0.24 × 0.12, interior nodes
// (0.04, 0.02), (0.18, 0.03), (0.16, 0.08), (0.08, 0.08), E = 1e6, ν = 0.25, t = 0.001. The exact
// field is imposed on the four corner nodes (all six DOFs):
//   membrane: u = 1e-3 (x + y/2), v = 1e-3 (y + x/2)  (constant strain, θz = 0),
//   bending:  w = 1e-3 (x² + xy + y²)/2, θx = w,y, θy = −w,x  (constant curvature, no shear),
// or both at once on an unsymmetric section (kMembraneAndBending: B = −1e-4·A, the isotropic plate
// referred to a surface offset by t/10, where constant strain and curvature couple; in-plane
// isotropic on purpose — the material axes follow each element's local x axis, which differs
// between the five elements, and only an isotropic law has one constant-stress solution in all).
enum class PatchState { kMembrane, kBending, kMembraneAndBending };
ShellSection PatchTestSection(PatchState state);
// Largest interior-node DOF error relative to the largest exact DOF (translations and rotations
// together), in the xy plane or (rotated) turned by 1.1 rad about (0.3, −0.8, 0.5) and shifted by
// (2, −1, 0.5). An element that passes reproduces the field to round-off.
double PatchTestError(PatchState state, bool rotated);

// Scordelis–Lo roof (test 6): cylindrical roof R = 25, L = 50, t = 0.25, 40° half-angle,
// E = 4.32e8, ν = 0, self-weight 90 per unit area, ends on rigid diaphragms, long edges free; one
// quarter on divisions × divisions quads. Value: the vertical displacement (downwards positive)
// at the midside of the free edge.
StaticBenchmarkValue ScordelisLoMidsideDeflection(int divisions,
                                                  const ShellElementOptions& element = {});

// Pinched cylinder with rigid end diaphragms (test 8): R = 300, L = 600, t = 3, E = 3e6, ν = 0.3,
// two opposite unit loads at midspan; one eighth on divisions × divisions quads. Value: the
// radial displacement (inwards positive) under the load.
StaticBenchmarkValue PinchedCylinderDeflection(int divisions);

// Pinched hemisphere with an 18° hole (test 9): R = 10, t = 0.04, E = 6.825e7, ν = 0.3, four
// radial loads ±2 alternating at 90° on the equator; one quarter on divisions × divisions quads
// (azimuth × polar angle), u_z = 0 at one equator node. Value: the radial displacement (outwards)
// at the outward load.
StaticBenchmarkValue PinchedHemisphereDeflection(int divisions);

// Twisted beam (test 5): length 12, width 1.1, thickness 0.32, twisted 90° root to tip, E = 29e6,
// ν = 0.22, root clamped, unit tip shear spread over the tip edge; (2·multiplier) × (12·multiplier)
// quads, every one warped. kInPlane loads along the tip's width direction (global z), kOutOfPlane
// normal to the tip (global y). Value: the tip midline displacement along the load.
enum class TwistedBeamLoad { kInPlane, kOutOfPlane };
StaticBenchmarkValue TwistedBeamTipDisplacement(int multiplier, TwistedBeamLoad load);

// ---- Large rotations: Sze, Liu & Lo (2004), "Popular benchmark problems for geometric nonlinear
// analysis of shells", Finite Elem. Anal. Des. 40, 1551–1569, problem 1
// -----------------------------

// A cantilever strip rolled up by an end moment M = λ·2πEI/L (E·b·t³/12 = EI), clamped at x = 0.
struct EndMomentStrip {
  double length = 12.0, width = 1.0, thickness = 0.1, E = 1.2e6;  // ν = 0
  [[nodiscard]] double BendingStiffness() const {
    return E * width * thickness * thickness * thickness / 12.0;
  }
};
struct EndMomentTip {
  double u = 0, w = 0;  // tip displacement along x (the strip) and z (the curl)
  int iterations = 0;   // Newton iterations over all load steps
};
// The tip under λ·M_max on elements × 1 quads, co-rotational shell, full Newton with the
// consistent tangent in `load_steps` equal steps; the moment is a nodal moment about the fixed y
// axis (conservative in this planar problem).
EndMomentTip CantileverEndMomentTip(const EndMomentStrip& strip, int elements, double lambda,
                                    int load_steps);

// ---- Pressure and pre-stress
// ---------------------------------------------------------------------

// A thin cylinder under internal pressure (Timoshenko & Woinowsky-Krieger 1959, ch. 15; Roark,
// 7th ed., Table 13.1 case 1 have the membrane solution). One eighth: x ∈ [0, L/2] from the
// symmetry plane, φ ∈ [0°, 90°], symmetry on x = 0, y = 0, z = 0; the end x = L/2 free (open
// ends) or loaded by the axial resultant pR/2 as consistent nodal forces (closed ends).
struct PressurisedCylinder {
  double radius_m = 1.0, half_length_m = 1.0, thickness_m = 0.01;  // R/t = 100
  double E_Pa = 200e9, nu = 0.3, pressure_Pa = 1e5;
};
struct PressurisedCylinderResult {
  double hoop_N_m = 0, axial_N_m = 0;  // N_θθ, N_xx at the mid-length element next to φ = 45°
  double radial_growth_m = 0;          // at the mid-length node on φ = 45° (a polygon vertex)
  double relative_residual = 0;
};
// 4 × circumferential quads (circumferential over the quarter circle).
PressurisedCylinderResult SolvePressurisedCylinder(const PressurisedCylinder& c,
                                                   int circumferential, bool closed_ends);

// A simply supported square plate, optionally under a uniform isotropic in-plane tension given as
// a pre-stress (K + K_σ, geometric_stiffness.hpp). Hard simple support (w = 0 and the
// edge-tangential rotation fixed: Navier's conditions); the in-plane DOFs and the drilling
// rotation fixed everywhere (they decouple from bending in a flat symmetric plate). Consistent
// mass. Defaults: steel, a = 1 m, h = 2 mm (a/h = 500: Mindlin corrections below 0.01 %).
struct SquarePlate {
  double side_m = 1.0, thickness_m = 0.002;
  double E_Pa = 210e9, nu = 0.3, density_kg_m3 = 7850.0;
  double tension_N_m = 0.0;  // N0 = N_xx = N_yy; 0: no geometric stiffness at all
};
// The lowest `modes` frequencies (Hz, ascending) on divisions × divisions quads.
std::vector<double> SquarePlateFrequencies(const SquarePlate& plate, int divisions, int modes);

// ---- A free thin ring
// ----------------------------------------------------------------------------

// A short cylindrical band, free–free: radius R, radial thickness h, axial width b, ν = 0 (so the
// band's plate modulus and the ring's E coincide whatever b²/(R h)).
struct FreeRing {
  double radius_m = 0.3, thickness_m = 0.002, width_m = 0.02;
  double E_Pa = 210e9, density_kg_m3 = 7850.0;
};
enum class RingModeKind { kRigid, kInPlane, kOutOfPlane };
struct RingMode {
  double frequency_Hz = 0;
  RingModeKind kind = RingModeKind::kRigid;
  int n = 0;  // dominant circumferential harmonic (radial for in-plane, axial for out-of-plane)
};
struct FreeRingModes {
  std::vector<RingMode> modes;  // the lowest 20, ascending
  int rigid_modes = 0;          // |f| < 0.1 Hz (the lowest elastic mode is ≈ 14 Hz)
  // Per in-plane n = 2, 3, 4: the frequencies found (a degenerate sin/cos pair is expected) and
  // their mean (0 when none was found).
  std::map<int, std::vector<double>> in_plane_found_Hz;
  std::map<int, double> in_plane_Hz;
};
// circumferential × width quads; modes by LowestModes (−1 Hz shift), classified by shape:
// in-plane when the radial and tangential translations carry > 90 % of Σ|u|².
FreeRingModes FreeRingInPlaneModes(const FreeRing& ring, int circumferential, int width_elements);

}  // namespace tpn::structure
