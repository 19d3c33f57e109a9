#include "tire/mesh.hpp"

#include <Eigen/Geometry>
#include <cassert>
#include <cmath>
#include <numbers>

#include "core/error.hpp"

namespace tpn::tire {
namespace {

constexpr int kQuickDivisions = 24;
constexpr int kQuickNodes = 21;

// The node count for `nodes` nodes' segments times `refinement`, rounded to an even number of
// segments (an odd count: a node on the crown line; core::MeshSpec::meridional_refinement).
int RefinedNodeCount(int nodes, double refinement) {
  const long half_segments = std::lround(0.5 * refinement * (nodes - 1));
  return 2 * static_cast<int>(half_segments) + 1;
}

}  // namespace

MeshSize MeshSizeFor(const core::MeshSpec& mesh, const core::TireGeometrySpec& geometry,
                     double width_m) {
  MeshSize base;
  switch (mesh.preset) {
    case core::MeshPreset::kQuick:
      base = {kQuickDivisions, kQuickNodes};
      break;
    case core::MeshPreset::kStandard:
      base = {geometry.circumferential_divisions, geometry.meridional_nodes};
      break;
    case core::MeshPreset::kFine:
      base = {2 * geometry.circumferential_divisions,
              RefinedNodeCount(geometry.meridional_nodes, 2.0)};
      break;
  }
  MeshSize size = base;
  size.meridional_nodes =
      WidenedNodeCount(RefinedNodeCount(base.meridional_nodes, mesh.meridional_refinement),
                       geometry.section_width_m, width_m);
  if (mesh.circumferential_divisions)
    size.circumferential_divisions = *mesh.circumferential_divisions;
  if (mesh.meridional_nodes) size.meridional_nodes = *mesh.meridional_nodes;
  return size;
}

ShellMesh RevolveProfile(const Profile& profile, int circumferential_divisions,
                         double patch_grading) {
  assert(circumferential_divisions >= 3);
  assert(patch_grading >= 0.0 && patch_grading < 1.0);
  const int N = circumferential_divisions;
  const int n = static_cast<int>(profile.nodes.size());
  ShellMesh mesh;
  mesh.circumferential_divisions = N;
  mesh.meridional_nodes = n;
  mesh.patch_grading = patch_grading;
  mesh.nodes_m.reserve(static_cast<std::size_t>(N) * n);
  mesh.node_normals.reserve(mesh.nodes_m.capacity());
  mesh.node_thickness_m.reserve(mesh.nodes_m.capacity());

  for (int j = 0; j < N; ++j) {
    const double u = 2.0 * std::numbers::pi * j / N;
    const double phi = u - patch_grading * std::sin(u);  // dφ/du = 1 − c cos u > 0
    const double s = std::sin(phi), c = std::cos(phi);
    for (int i = 0; i < n; ++i) {
      const ProfileNode& p = profile.nodes[i];
      mesh.nodes_m.emplace_back(p.r_m * s, p.y_m, -p.r_m * c);
      mesh.node_normals.emplace_back(p.normal_r * s, p.normal_y, -p.normal_r * c);
      mesh.node_thickness_m.push_back(p.thickness_m);
    }
  }
  mesh.quads.reserve(static_cast<std::size_t>(N) * (n - 1));
  for (int j = 0; j < N; ++j) {
    const int next = (j + 1) % N;
    for (int i = 0; i + 1 < n; ++i) {
      mesh.quads.push_back({mesh.NodeId(j, i), mesh.NodeId(j, i + 1), mesh.NodeId(next, i + 1),
                            mesh.NodeId(next, i)});
      mesh.groups.push_back(profile.segment_groups[i]);
      mesh.element_thickness_m.push_back(profile.segment_thickness_m[i]);
    }
  }
  for (int j = 0; j < N; ++j) {
    mesh.rim_nodes.push_back(mesh.NodeId(j, 0));
    mesh.rim_nodes.push_back(mesh.NodeId(j, n - 1));
  }
  return mesh;
}

ShellMesh BuildShellMesh(const core::MeshSpec& spec, const core::TireGeometrySpec& geometry,
                         double width_m, const ProfileOptions& options) {
  const MeshSize size = MeshSizeFor(spec, geometry, width_m);
  if (size.circumferential_divisions < 3) {
    core::InputErrorInfo info;
    info.key = "mesh.circumferential_divisions";
    info.value = std::to_string(size.circumferential_divisions);
    info.problem = "too few divisions";
    info.accepted = "at least 3";
    throw core::InputError(std::move(info));
  }
  return RevolveProfile(BuildProfile(geometry, width_m, size.meridional_nodes, options),
                        size.circumferential_divisions, spec.patch_grading);
}

double MeshArea(const ShellMesh& mesh) {
  double area = 0.0;
  for (const auto& q : mesh.quads) {
    const Eigen::Vector3d& a = mesh.nodes_m[q[0]];
    const Eigen::Vector3d& b = mesh.nodes_m[q[1]];
    const Eigen::Vector3d& c = mesh.nodes_m[q[2]];
    const Eigen::Vector3d& d = mesh.nodes_m[q[3]];
    // Planar quad: half the norm of the diagonals' cross product is exact.
    area += 0.5 * (c - a).cross(d - b).norm();
  }
  return area;
}

Eigen::Vector3d QuadNormal(const ShellMesh& mesh, int q) {
  const auto& quad = mesh.quads[q];
  const Eigen::Vector3d diagonal_1 = mesh.nodes_m[quad[2]] - mesh.nodes_m[quad[0]];
  const Eigen::Vector3d diagonal_2 = mesh.nodes_m[quad[3]] - mesh.nodes_m[quad[1]];
  return diagonal_1.cross(diagonal_2).normalized();
}

}  // namespace tpn::tire
