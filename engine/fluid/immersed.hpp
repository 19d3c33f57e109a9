// The tire as a moving boundary of the air: a ghost-cell immersed boundary driven by the
// triangulated outer surface (positions, velocities and accelerations from the structure, or a
// prescribed motion).
//
// Each build classifies the cells by ray parity along z (a cell is solid when an odd number of
// surface crossings lies below its centre in its column), marks as ghosts the solid cells the
// fluid stencils reach (within kGhost cells along an axis, or 2 in every direction for the
// viscous stress), and finds for each ghost G its closest surface point B, the outward direction
// n = (B − G)/|B − G| and the image point I = 2B − G in the air. Every right-hand side then sets
//   U_G = 2 U_B − U_I                     (no slip at B, linear in the normal direction)
//   p_G = p_I + 2|B − G| ρ0 (a_B·n)        (∂p/∂n = −ρ0 a·n at a moving wall)
// with U_I, p_I interpolated trilinearly from the fluid cells around I (non-fluid corners are
// dropped and the weights renormalised; where the contact wedge leaves no fluid corner, the
// nearest fluid cells within two cells are used). Because the tire moves through the grid, no
// cell is distorted in the wedge: the gap simply holds fewer fluid cells as it closes (the ALE
// failure of thesis §4.5 cannot occur).
//
// A build costs a pass over the cells within kGhost + 1 of each triangle (about 0.5 s for the
// standard tire); between builds only the velocities and accelerations change. Update() rebuilds
// when a vertex has moved by more than rebuild_fraction of the smallest cell.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "fluid/solver.hpp"

namespace tpn::fluid {

// A closed, consistently oriented triangulated surface (counter-clockwise seen from outside).
struct BodySurface {
  std::vector<Eigen::Vector3d> vertices_m;
  std::vector<Eigen::Vector3d> velocities_m_s;      // per vertex; empty = at rest
  std::vector<Eigen::Vector3d> accelerations_m_s2;  // per vertex; empty = zero
  std::vector<std::array<int, 3>> triangles;
};

// Checkpoints (solver_archive.cpp): a body's arrays under keys "<prefix>.…". LoadBody throws
// core::InputError (naming the key) for per-vertex arrays of the wrong size or a vertex id out
// of range.
void SaveBody(const BodySurface& body, const std::string& prefix, io::ArchiveWriter& out);
BodySurface LoadBody(const std::string& prefix, io::ArchiveReader& in);

struct ImmersedOptions {
  // Rebuild the classification when a vertex has moved by more than this fraction of the
  // smallest cell since the last build.
  double rebuild_fraction = 0.05;
  // The air traction is read this many local cell sizes outside each triangle's centroid.
  double traction_probe_cells = 1.5;
};

struct ImmersedStatistics {
  std::int64_t solid_cells = 0;  // including ghosts
  std::int64_t ghost_cells = 0;
  std::int64_t isolated_ghosts = 0;  // image point without fluid corners (nearest-cell fallback)
  int builds = 0;
  double last_build_s = 0;
};

class ImmersedBody {
 public:
  // Attaches to the solver: sets its cell kinds, its ghost fill and the wall distance used by
  // the Smagorinsky limit. The body must outlive the solver's use of it. Throws
  // core::InputError if the surface is not closed (a column with an odd number of crossings),
  // has an out-of-range vertex id, or the per-vertex arrays have the wrong size.
  ImmersedBody(Solver& solver, BodySurface surface, ImmersedOptions options = {});
  ImmersedBody(const ImmersedBody&) = delete;
  ImmersedBody& operator=(const ImmersedBody&) = delete;
  ~ImmersedBody();

  // New positions, velocities and accelerations (same triangles). Rebuilds if needed.
  void Update(const BodySurface& surface);

  // The traction σ·n the air exerts on each triangle (Pa; n outward into the air, σ = −pI + τ):
  // pressure corrected to the wall by the normal acceleration, viscous part μ0·ΔU_t/δ.
  [[nodiscard]] std::vector<Eigen::Vector3d> Traction_Pa() const;
  // Σ traction·area (N) and the surface's triangle areas.
  [[nodiscard]] Eigen::Vector3d Force_N() const;
  [[nodiscard]] std::vector<double> TriangleAreas_m2() const;

  [[nodiscard]] const ImmersedStatistics& statistics() const { return stats_; }
  [[nodiscard]] const BodySurface& surface() const { return surface_; }

 private:
  struct Ghost {
    std::size_t cell = 0;
    int triangle = 0;
    std::array<double, 3> barycentric{};  // of B on its triangle
    Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
    double distance_m = 0;  // |B − G|
    std::array<std::size_t, 8> corners{};
    std::array<double, 8> weights{};
    int corner_count = 0;
    // The wall's motion at B, refreshed by Update() (the fill then reads no triangle data).
    Eigen::Vector3d wall_velocity_m_s = Eigen::Vector3d::Zero();
    double wall_pressure_jump_Pa = 0;  // 2|B − G| ρ0 (a_B·n)
  };

  void Build();
  void UpdateWallMotion();
  void Fill(FlowState& q) const;
  [[nodiscard]] Eigen::Vector3d VertexField(const std::vector<Eigen::Vector3d>& field, int triangle,
                                            const std::array<double, 3>& bary) const;

  Solver& solver_;
  BodySurface surface_;
  ImmersedOptions options_;
  std::vector<Eigen::Vector3d> built_vertices_m_;
  std::vector<double> domain_wall_distance_m_;  // the solver's, before the body
  std::vector<Ghost> ghosts_;
  ImmersedStatistics stats_;
};

}  // namespace tpn::fluid
