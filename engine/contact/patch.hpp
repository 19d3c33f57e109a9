// The contact patch as a region with an interpolated edge (issue 4: "Length and width come from
// the interpolated edge of the contact region, not from counting nodes").
//
// Input: the tire's structured surface grid (tire::ShellMesh: station j around the circumference,
// periodic; meridional node i across the section) with, per node, its position projected on the
// pavement plane and its gap g to the pavement (g ≤ 0 in contact, > 0 open).
//
// Edge. Between a node A in contact and a grid neighbour B that is open, the edge crosses the grid
// line A–B. A smooth tire surface leaves a flat road tangentially, so just outside the edge the gap
// grows quadratically with the distance s from the edge, g ≈ a·s² (a = 1/(2ρ), ρ the surface's
// radius of curvature there); √g is then linear in s. With C the next node beyond B on the same
// grid line (open too, √g_C > √g_B), the line through (B, √g_B) and (C, √g_C) meets √g = 0 at
//   s_B = √g_B · |C − B| / (√g_C − √g_B)   before B,
// the crossing placed there. If that point lies beyond A, the surface is not leaving the road
// tangentially but cutting it at a slope (a stiff or coarse surface, or a rigid body pressed
// in: g ≈ c0 + c1 s + c2 s² through zero); the crossing is then the root in A–B of the quadratic
// through A, B and C. Without C (B on the last meridional node) it is the linear interpolation of
// g between A and B. Both models are exact for their kind of surface; tests/unit/contact/
// patch_test.cpp checks each, and that counting nodes errs by up to a spacing.
//
// Region. Marching squares on the grid cells: each cell's part in contact is the polygon of its
// corners in contact and the crossings on its edges (a saddle cell is taken as connected). The
// area is the sum of those polygons' areas; the outline is the chain of crossing-to-crossing
// edges, closed into loops; length and width are the extents of the outline along the pavement's
// x (travel) and y (lateral) axes — the bounding box of an ink print.
#pragma once

#include <vector>

#include <Eigen/Core>

namespace tpn::contact {

// Values on the tire's structured grid (tire/mesh.hpp numbering: node id j·meridional + i).
struct PatchGrid {
  int stations = 0;                         // circumferential divisions N (periodic)
  int meridional = 0;                       // meridional nodes n
  std::vector<Eigen::Vector2d> position_m;  // per node: (x, y) on the pavement plane
  std::vector<double> gap_m;                // per node: ≤ 0 in contact, > 0 open
};

struct PatchOutline {
  std::vector<std::vector<Eigen::Vector2d>> loops_m;  // closed polylines (last ≠ first)
  double area_m2 = 0.0;
  double length_m = 0.0;                            // extent along x
  double width_m = 0.0;                             // extent along y
  Eigen::Vector2d min_m = Eigen::Vector2d::Zero();  // bounding box of the outline
  Eigen::Vector2d max_m = Eigen::Vector2d::Zero();
  int nodes_in_contact = 0;

  [[nodiscard]] bool Empty() const { return nodes_in_contact == 0; }
};

// The patch of the grid's contact region (file comment). Throws std::invalid_argument if the
// sizes do not match (a programming error).
PatchOutline TracePatch(const PatchGrid& grid);

}  // namespace tpn::contact
