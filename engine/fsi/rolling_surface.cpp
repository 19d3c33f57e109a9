#include "fsi/rolling_surface.hpp"

#include <fmt/format.h>

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>
#include <utility>

#include "core/error.hpp"
#include "fsi/tire_body.hpp"
#include "io/archive.hpp"

namespace tpn::fsi {

RollingSurface::RollingSurface(const tire::ShellMesh& mesh, const structure::ShellState& state,
                               double axle_height_m, double hub_angle_rad)
    : mesh_(mesh), body_(TireBody(mesh, state, axle_height_m)), start_angle_rad_(hub_angle_rad) {
  if (mesh.patch_grading != 0.0)
    throw core::InputError(core::ValueError("mesh.patch_grading", mesh.patch_grading,
                                            "the coupled air needs equal angular steps",
                                            "0 (graded meshes are for static footprints)"));
  // A positive rotation about y moves a point at r with ω × r ∝ (z, 0, −x).
  const int centre = mesh.meridional_nodes / 2;
  const Eigen::Vector3d& a = mesh.nodes_m[static_cast<std::size_t>(mesh.NodeId(0, centre))];
  const Eigen::Vector3d& b = mesh.nodes_m[static_cast<std::size_t>(mesh.NodeId(1, centre))];
  direction_ = Eigen::Vector3d(a.z(), 0.0, -a.x()).dot(b - a) >= 0 ? 1.0 : -1.0;
  const std::size_t n = body_.vertices_m.size();
  body_.velocities_m_s.assign(n, Eigen::Vector3d::Zero());
  body_.accelerations_m_s2.assign(n, Eigen::Vector3d::Zero());
}

void RollingSurface::Sample(const structure::ShellState& state,
                            const std::vector<Eigen::Vector3d>& velocities,
                            const std::vector<Eigen::Vector3d>& angular_velocities,
                            const std::vector<Eigen::Vector3d>& accelerations,
                            double hub_angle_rad) {
  const int N = mesh_.circumferential_divisions, M = mesh_.meridional_nodes;
  const double shift = Shift(hub_angle_rad);
  const auto outer_velocity = [&](int id) {
    const auto k = static_cast<std::size_t>(id);
    const Eigen::Vector3d offset =
        0.5 * mesh_.node_thickness_m[k] * (state.rotation[k] * mesh_.node_normals[k]);
    return Eigen::Vector3d(velocities[k] + angular_velocities[k].cross(offset));
  };
  for (int j = 0; j < N; ++j) {
    const auto [j0, j1, f] = Material(j, shift);
    for (int m = 0; m < M; ++m) {
      const int a = mesh_.NodeId(j0, m), b = mesh_.NodeId(j1, m);
      const auto v = static_cast<std::size_t>(mesh_.NodeId(j, m));
      body_.velocities_m_s[v] = (1.0 - f) * outer_velocity(a) + f * outer_velocity(b);
      body_.accelerations_m_s2[v] = (1.0 - f) * accelerations[static_cast<std::size_t>(a)] +
                                    f * accelerations[static_cast<std::size_t>(b)];
    }
  }
  // The disc centres are on the axle: at rest.
}

RollingSurface::Stations RollingSurface::Material(int j, double shift) const {
  const int N = mesh_.circumferential_divisions;
  const double s = j - shift;
  const double lo = std::floor(s);
  const int j0 = ((static_cast<int>(lo) % N) + N) % N;
  return {j0, (j0 + 1) % N, s - lo};
}

double RollingSurface::Shift(double hub_angle_rad) const {
  // Stations the material has moved since the start (fractional).
  const double step_rad = 2.0 * std::numbers::pi / mesh_.circumferential_divisions;
  return direction_ * (hub_angle_rad - start_angle_rad_) / step_rad;
}

std::vector<Eigen::Vector3d> RollingSurface::NodeLoads(
    const std::vector<Eigen::Vector3d>& vertex_forces_N, double hub_angle_rad,
    int model_nodes) const {
  std::vector<Eigen::Vector3d> loads(static_cast<std::size_t>(model_nodes),
                                     Eigen::Vector3d::Zero());
  const int N = mesh_.circumferential_divisions, M = mesh_.meridional_nodes;
  const double shift = Shift(hub_angle_rad);
  for (int j = 0; j < N; ++j) {
    const auto [j0, j1, f] = Material(j, shift);
    for (int m = 0; m < M; ++m) {
      const Eigen::Vector3d& load = vertex_forces_N[static_cast<std::size_t>(mesh_.NodeId(j, m))];
      loads[static_cast<std::size_t>(mesh_.NodeId(j0, m))] += (1.0 - f) * load;
      loads[static_cast<std::size_t>(mesh_.NodeId(j1, m))] += f * load;
    }
  }
  return loads;
}

void RollingSurface::SetVelocities(const std::vector<Eigen::Vector3d>& velocities_m_s) {
  body_.velocities_m_s = velocities_m_s;
}

RollingSurface::RollingSurface(const tire::ShellMesh& mesh, fluid::BodySurface body,
                               double start_angle_rad, double direction)
    : mesh_(mesh),
      body_(std::move(body)),
      start_angle_rad_(start_angle_rad),
      direction_(direction) {}

void RollingSurface::Save(io::ArchiveWriter& out) const {
  fluid::SaveBody(body_, "surface", out);
  out.PutDoubles("surface.angles", std::vector<double>{start_angle_rad_, direction_});
}

RollingSurface RollingSurface::Load(const tire::ShellMesh& mesh, io::ArchiveReader& in) {
  fluid::BodySurface body = fluid::LoadBody("surface", in);
  if (body.vertices_m.size() != mesh.nodes_m.size() + 2)  // the mesh nodes and two disc centres
    in.Fail("surface.vertices_m", fmt::format("{} vertices", body.vertices_m.size()),
            fmt::format("the {} nodes of this mesh and 2 disc centres", mesh.nodes_m.size()));
  const std::vector<double> angles = in.GetDoubles("surface.angles", 2);
  return {mesh, std::move(body), angles[0], angles[1]};
}

}  // namespace tpn::fsi
