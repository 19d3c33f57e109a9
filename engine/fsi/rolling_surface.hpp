// The rolling tire's surface as the air of the coupled run sees it: a fixed triangulation in the
// air frame carrying the moving material's velocity (thesis §4.4, Eq 4.14 in rate form).
//
// In the axle frame the tread runs through a shape that hardly changes while rolling steadily:
// the loaded footprint. Its vibration is micrometres against cells of millimetres. So the air
// keeps the body of the shape at the start of rolling (TireBody). Each step, every vertex takes
// the velocity and acceleration of the material now passing through it, with no rebuild of the
// immersed body: the linearised moving-wall condition of vibro-acoustics.
//
// Finding that material: the rim has turned by Δθ since the start, so the material at the vertex
// of station j is that of station j − Δθ/Δφ (Δφ = 2π/N, stations equally spaced). It is found by
// linear interpolation between the two stations around it. For a rigid rotation the speed
// interpolated between stations Δφ apart is low by at most 1 − cos(Δφ/2): 0.9 % on the quick
// mesh (N = 24), 0.08 % on the standard one (N = 80). The material drifts against the rim by the
// circumferential deformation, a few millimetres, which this ignores.
//
// The velocity is at the outer face: the node's v + ω × (t/2 · director). The acceleration is
// the node's, at the mid-surface: the offset's centripetal part, ω²t/2, is 1.5 % of v²/r and is
// left out.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "fluid/immersed.hpp"
#include "structure/corotational.hpp"
#include "tire/mesh.hpp"

namespace tpn::io {
class ArchiveWriter;
class ArchiveReader;
}  // namespace tpn::io

namespace tpn::fsi {

class RollingSurface {
 public:
  // The surface of `state` (the start of rolling, the hub at hub_angle_rad) in the air frame.
  // The mesh needs equal angular steps (patch_grading = 0). Throws core::InputError otherwise.
  RollingSurface(const tire::ShellMesh& mesh, const structure::ShellState& state,
                 double axle_height_m, double hub_angle_rad);

  // Sets the vertices' velocities and accelerations from the shell now. `velocities`,
  // `angular_velocities` and `accelerations` are per model node (mesh nodes first), `state`
  // the shell's, and the hub is at hub_angle_rad.
  void Sample(const structure::ShellState& state, const std::vector<Eigen::Vector3d>& velocities,
              const std::vector<Eigen::Vector3d>& angular_velocities,
              const std::vector<Eigen::Vector3d>& accelerations, double hub_angle_rad);

  // Loads on the vertices (N) carried to the shell's nodes for the hub at hub_angle_rad: the
  // transpose of Sample's interpolation, so that the loads do the same work on the nodes'
  // velocities as on the vertices'. The moment of a load about the mid-surface (half the
  // thickness times a few pascals) is left out, as is the load on the disc centres (the rim's).
  // Returns `model_nodes` entries, zero but for the mesh nodes.
  [[nodiscard]] std::vector<Eigen::Vector3d> NodeLoads(
      const std::vector<Eigen::Vector3d>& vertex_forces_N, double hub_angle_rad,
      int model_nodes) const;

  // The vertices' velocities replaced (the coupling's iterate), accelerations kept.
  void SetVelocities(const std::vector<Eigen::Vector3d>& velocities_m_s);

  [[nodiscard]] const fluid::BodySurface& Body() const { return body_; }

  // Checkpoints: the body (the fixed shape, taken from the state at the start of rolling, and
  // the last sample's motion), the start angle and the direction. Load() gives the surface the
  // saved run had on the same mesh; core::InputError (naming the key) for another vertex count.
  void Save(io::ArchiveWriter& out) const;
  static RollingSurface Load(const tire::ShellMesh& mesh, io::ArchiveReader& in);

 private:
  RollingSurface(const tire::ShellMesh& mesh, fluid::BodySurface body, double start_angle_rad,
                 double direction);
  // Stations the material has moved since the start (fractional) with the hub at hub_angle_rad.
  [[nodiscard]] double Shift(double hub_angle_rad) const;
  // The material under the vertices of station j: stations j0 = ⌊s⌋ mod N and j1 = j0 + 1 with
  // weights 1 − f and f, s = j − shift.
  struct Stations {
    int j0 = 0, j1 = 0;
    double f = 0;
  };
  [[nodiscard]] Stations Material(int j, double shift) const;

  const tire::ShellMesh& mesh_;
  fluid::BodySurface body_;
  double start_angle_rad_;
  // +1 if a positive hub rotation carries station j towards station j + 1, else −1.
  double direction_ = 1.0;
};

}  // namespace tpn::fsi
