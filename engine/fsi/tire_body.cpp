#include "fsi/tire_body.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>

namespace tpn::fsi {

fluid::BodySurface TireBody(const tire::ShellMesh& mesh, const structure::ShellState& state,
                            double axle_height_m) {
  const int n_nodes = static_cast<int>(mesh.nodes_m.size());
  const int N = mesh.circumferential_divisions;
  const int m = mesh.meridional_nodes;
  fluid::BodySurface body;
  body.vertices_m.resize(static_cast<std::size_t>(n_nodes) + 2);
  const Eigen::Vector3d up(0.0, 0.0, axle_height_m);
  for (int i = 0; i < n_nodes; ++i) {
    const auto k = static_cast<std::size_t>(i);
    const Eigen::Vector3d director = state.rotation[k] * mesh.node_normals[k];
    body.vertices_m[k] =
        mesh.nodes_m[k] + state.displacement_m[k] + 0.5 * mesh.node_thickness_m[k] * director + up;
  }
  // Disc centres on the axle at the mean lateral position of each bead ring.
  double y0 = 0.0, y1 = 0.0;
  for (int j = 0; j < N; ++j) {
    y0 += body.vertices_m[static_cast<std::size_t>(mesh.NodeId(j, 0))].y();
    y1 += body.vertices_m[static_cast<std::size_t>(mesh.NodeId(j, m - 1))].y();
  }
  const int c0 = n_nodes, c1 = n_nodes + 1;
  body.vertices_m[static_cast<std::size_t>(c0)] = Eigen::Vector3d(0.0, y0 / N, axle_height_m);
  body.vertices_m[static_cast<std::size_t>(c1)] = Eigen::Vector3d(0.0, y1 / N, axle_height_m);
  // Two triangles per quad as in tire/surface.hpp: (a, b, c), (a, c, d), counter-clockwise from
  // outside.
  for (const auto& q : mesh.quads) {
    body.triangles.push_back({q[0], q[1], q[2]});
    body.triangles.push_back({q[0], q[2], q[3]});
  }
  // The quads run the bead edge of ring 0 as (j+1, 0) → (j, 0) and that of ring m−1 as
  // (j, m−1) → (j+1, m−1); each disc takes the reverse so every edge is shared once each way.
  for (int j = 0; j < N; ++j) {
    const int jn = (j + 1) % N;
    body.triangles.push_back({c0, mesh.NodeId(j, 0), mesh.NodeId(jn, 0)});
    body.triangles.push_back({c1, mesh.NodeId(jn, m - 1), mesh.NodeId(j, m - 1)});
  }
  return body;
}

std::vector<Eigen::Vector3d> VertexNormals(const fluid::BodySurface& body) {
  std::vector<Eigen::Vector3d> n(body.vertices_m.size(), Eigen::Vector3d::Zero());
  for (const auto& t : body.triangles) {
    const auto& a = body.vertices_m[static_cast<std::size_t>(t[0])];
    const auto& b = body.vertices_m[static_cast<std::size_t>(t[1])];
    const auto& c = body.vertices_m[static_cast<std::size_t>(t[2])];
    const Eigen::Vector3d area2 = (b - a).cross(c - a);  // |·| = twice the area, outward
    for (int v : t) n[static_cast<std::size_t>(v)] += area2;
  }
  for (auto& v : n)
    if (v.norm() > 0) v.normalize();
  return n;
}

void SetRigidRolling(fluid::BodySurface& body, double axle_height_m, double omega_y_rad_s) {
  const auto normals = VertexNormals(body);
  const Eigen::Vector3d omega(0.0, omega_y_rad_s, 0.0);
  const Eigen::Vector3d axle(0.0, 0.0, axle_height_m);
  body.velocities_m_s.resize(body.vertices_m.size());
  body.accelerations_m_s2.resize(body.vertices_m.size());
  for (std::size_t v = 0; v < body.vertices_m.size(); ++v) {
    const Eigen::Vector3d r = body.vertices_m[v] - axle;
    Eigen::Vector3d u = omega.cross(r);
    u -= u.dot(normals[v]) * normals[v];
    body.velocities_m_s[v] = u;
    body.accelerations_m_s2[v] = omega.cross(omega.cross(r));
  }
}

acoustics::TireEnvelope TireEnvelopeOf(const fluid::BodySurface& body, double axle_height_m,
                                       double patch_half_length_m) {
  acoustics::TireEnvelope e;
  double r = 0.0, ylo = 1e9, yhi = -1e9;
  for (const auto& v : body.vertices_m) {
    r = std::max(r, std::hypot(v.x(), v.z() - axle_height_m));
    ylo = std::min(ylo, v.y());
    yhi = std::max(yhi, v.y());
  }
  e.outer_radius_m = r;
  e.section_width_m = yhi - ylo;
  e.centre_y_m = 0.5 * (ylo + yhi);
  e.axle_height_m = std::min(axle_height_m, r);
  e.patch_half_length_m = patch_half_length_m > 0 ? patch_half_length_m : 0.01;
  return e;
}

}  // namespace tpn::fsi
