// The contact module's verification problems with analytic answers, each set up and run here and
// returning what it measures. tests/unit/contact, tests/verification/rolling_test.cpp and
// `tpn verify contact` call the same functions, so the suite a user runs is the one the tests
// check. The references (closed forms, conservation laws, bounds) and the tolerances stay with the
// callers, which cite them.
//
//   - one node pressed into the road and slid along it: the penalty law and the Coulomb return map
//     of contact.hpp, step by step (SlideOneNode);
//   - the patch tracer of patch.hpp on gap fields whose contact region is known exactly: an
//     ellipse left tangentially, a rigid cylinder cut by the plane (EllipticPatchGrid,
//     CylinderCutGrid);
//   - the rolling tire of rolling.hpp in the set-ups whose mean forces or energy are known: no
//     friction and no damping (energy conserved), free rolling (no longitudinal force), braking,
//     driving and a slip angle (forces of the right sign, bounded by Coulomb)
//     (RollingVerificationOptions).
#pragma once

#include <functional>

#include "contact/contact.hpp"
#include "contact/patch.hpp"
#include "contact/rolling.hpp"

namespace tpn::contact {

// ---- One node on the road
// ------------------------------------------------------------------------

// A single free node (no elements: contact needs only positions) with a downward normal, no
// thickness offset, on the smooth road. Defaults: the figures of
// tests/unit/contact/contact_test.cpp (a crown-like node: 2 cm² tributary area, ε_N = ε_T = 1e9
// Pa/m, μ = 0.5), chosen so that the first slide sticks (ε_T A ξ = 40 N < μλA = 100 N) and the
// second slips (200 N > 100 N).
struct SlidingNode {
  double area_m2 = 2e-4;
  double normal_stiffness_Pa_m = 1e9;      // ε_N
  double tangential_stiffness_Pa_m = 1e9;  // ε_T
  double friction = 0.5;                   // μ
  double penetration_m = 1e-3;             // of the landing
  double stick_slide_m = 2e-4;             // first slide along x, from the landed history
  double slip_slide_m = 1e-3;              // second slide along x, from the landed history
  double return_slide_m = 0.7e-3;          // back to here along x, from the slipped history
};

// The evaluations of the sequence: landed (no history), slid by stick_slide_m and by slip_slide_m
// (each from the landed history), returned to return_slide_m (from the slipped history), and the
// slip slide again with μ = 0 (from the landed history).
struct SlidingNodeRun {
  ContactEvaluation landed, stick, slip, back, frictionless;
};
SlidingNodeRun SlideOneNode(const SlidingNode& problem);

// ---- The patch tracer
// ----------------------------------------------------------------------------

// A tire-like grid: `stations` at spacing station_spacing_m with station 0 at x = 0 and stations
// N/2 … N−1 at negative x (the grid wraps between them, as a tire's circumference does),
// `meridional` nodes at meridional_spacing_m centred on y = 0, and the gap gap(x, y) at each node.
PatchGrid TireLikeGrid(int stations, int meridional, double station_spacing_m,
                       double meridional_spacing_m,
                       const std::function<double(double, double)>& gap);

// An elliptical patch with semi-axes (a, b) that the surface leaves tangentially: the gap is
// −0.1 mm inside and grows as 0.05·s² outside, s = √((x/a)² + (y/b)²) − 1. Along the axes the
// gap is exactly quadratic in the distance from the edge, so the √g rule of patch.hpp finds the
// extents 2a, 2b to round-off; the area is the polygon through the edge points (chords of the
// ellipse). Defaults: the edges fall between nodes on both axes. The grid; TracePatch traces it.
struct EllipticPatch {
  double semi_length_m = 0.062, semi_width_m = 0.041;
  int stations = 80, meridional = 41;
  double station_spacing_m = 0.025, meridional_spacing_m = 0.009;
};
PatchGrid EllipticPatchGrid(const EllipticPatch& patch);

// A rigid cylinder of radius R (axis along y, 100 mm wide) pressed by δ into the plane: the gap
// x²/(2R) − δ crosses zero at a slope (the √g rule does not apply; patch.hpp fits the quadratic
// through three nodes, exact here). The exact half-length is √(2Rδ). The grid; TracePatch traces
// it.
struct CylinderCut {
  double radius_m = 0.3, depth_m = 0.012;
  int stations = 80, meridional = 21;
  double station_spacing_m = 0.025, meridional_spacing_m = 0.01;
};
PatchGrid CylinderCutGrid(const CylinderCut& cut);

// ---- The rolling tire
// ----------------------------------------------------------------------------

// The options of the rolling checks: Coulomb friction μ (0: frictionless, and then no damping
// either, so that nothing dissipates and the energy balance of explicit_dynamics.hpp must close),
// `settle_revolutions` rolled first, `revolutions` recorded; everything else RollingOptions'
// defaults (ζ = 0.04 at 100 Hz with friction).
RollingOptions RollingVerificationOptions(double friction, double revolutions,
                                          double settle_revolutions);

}  // namespace tpn::contact
