// The tire as the air sees it: a closed body made of the shell's outer face (mid-surface moved
// by half the local thickness along the rotated director, as the contact sees it) and two flat
// wheel discs that close it at the beads (the rim and wheel are solid to the air). Vertex ids
// 0 … n−1 are the shell's node ids, n and n + 1 the disc centres on the axle.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "acoustics/microphones.hpp"
#include "fluid/immersed.hpp"
#include "structure/corotational.hpp"
#include "tire/mesh.hpp"

namespace tpn::fsi {

// The closed body in the air frame: the axle frame (tire/mesh.hpp) shifted up by axle_height_m,
// so the road is z = 0. `state` is the shell's (displacements and rotations per mesh node; extra
// model nodes such as the hub are ignored).
fluid::BodySurface TireBody(const tire::ShellMesh& mesh, const structure::ShellState& state,
                            double axle_height_m);

// Area-weighted vertex normals of a surface (outward).
std::vector<Eigen::Vector3d> VertexNormals(const fluid::BodySurface& body);

// Rigid rolling about the axle at (0, 0, axle_height_m) with angular velocity ω = (0, ω_y, 0)
// (ω_y = V/r_e > 0 rolls forward, the patch moving at −V with the road): each vertex gets the
// tangential part of ω × r (the normal part is dropped, so a steadily rolling deformed shape
// stays put in the axle frame while its surface slides along itself) and the centripetal
// acceleration ω × (ω × r) of the air carried with it (its normal part is the pressure gradient
// ρ v²/r across the layer the tire drags round, the moving-wall condition of fluid/immersed.hpp).
void SetRigidRolling(fluid::BodySurface& body, double axle_height_m, double omega_y_rad_s);

// The envelope of the body for placing microphones (acoustics/microphones.hpp): the largest
// radius about the axle, the width and centre across, the axle height (at most the radius) and
// the patch half-length (0: 10 mm).
acoustics::TireEnvelope TireEnvelopeOf(const fluid::BodySurface& body, double axle_height_m,
                                       double patch_half_length_m);

}  // namespace tpn::fsi
