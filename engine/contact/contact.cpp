// Penalty contact with elastic-stick Coulomb friction; see contact.hpp.
#include "contact/contact.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <fmt/format.h>
#include <Eigen/Geometry>

#include "core/error.hpp"

namespace tpn::contact {

bool ContactOptions::IsValid(std::string* why) const {
  auto fail = [why](std::string message) {
    if (why != nullptr) *why = std::move(message);
    return false;
  };
  if (!(penetration_ratio > 0.0 && penetration_ratio <= 0.1))
    return fail(fmt::format("penetration_ratio = {:g}: must be in (0, 0.1]", penetration_ratio));
  if (!(tangential_ratio > 0.0 && tangential_ratio <= 10.0))
    return fail(fmt::format("tangential_ratio = {:g}: must be in (0, 10]", tangential_ratio));
  if (!(friction >= 0.0 && friction <= 3.0))
    return fail(fmt::format("friction = {:g}: must be in [0, 3]", friction));
  return true;
}

ContactSurface BuildContactSurface(const tire::ShellMesh& mesh, double reference_pressure_Pa,
                                   const ContactOptions& options) {
  std::string why;
  if (!options.IsValid(&why)) {
    core::InputErrorInfo info;
    info.problem = "contact options: " + why;
    throw core::InputError(info);
  }
  if (!(reference_pressure_Pa > 0.0)) {
    throw core::InputError(
        core::ValueError("tire.inflation_kPa", reference_pressure_Pa * 1e-3,
                         "the contact penalty is scaled by the inflation pressure", "> 0 kPa"));
  }
  const int n = static_cast<int>(mesh.nodes_m.size());
  std::vector<double> area(n, 0.0);
  for (const auto& q : mesh.quads) {
    const Eigen::Vector3d& a = mesh.nodes_m[q[0]];
    const Eigen::Vector3d& b = mesh.nodes_m[q[1]];
    const Eigen::Vector3d& c = mesh.nodes_m[q[2]];
    const Eigen::Vector3d& d = mesh.nodes_m[q[3]];
    const double quad_area = 0.5 * (c - a).cross(d - b).norm();  // planar quad (mesh.hpp)
    for (int k : q) area[k] += 0.25 * quad_area;
  }
  std::vector<bool> bead(n, false);
  for (int r : mesh.rim_nodes) bead[r] = true;

  ContactSurface s;
  s.mesh_nodes = n;
  double tread_area = 0.0;
  int tread_nodes = 0;
  for (int i = 0; i < n; ++i) {
    if (bead[i]) continue;
    s.nodes.push_back(i);
    s.offset_m.push_back(0.5 * mesh.node_thickness_m[i]);
    s.normal.push_back(mesh.node_normals[i]);
    s.area_m2.push_back(area[i]);
  }
  // h from the nodes of the crown region: the quarter of the section nearest the centre line,
  // which is where the patch lies (the sidewall's spacing does not matter for contact).
  const int m = mesh.meridional_nodes;
  for (int j = 0; j < mesh.circumferential_divisions; ++j) {
    for (int i = m * 3 / 8; i <= (m - 1) - m * 3 / 8; ++i) {
      tread_area += area[mesh.NodeId(j, i)];
      ++tread_nodes;
    }
  }
  s.node_spacing_m = std::sqrt(tread_area / std::max(1, tread_nodes));
  s.reference_pressure_Pa = reference_pressure_Pa;
  s.normal_stiffness_Pa_m = reference_pressure_Pa / (options.penetration_ratio * s.node_spacing_m);
  s.tangential_stiffness_Pa_m = options.tangential_ratio * s.normal_stiffness_Pa_m;
  s.friction = options.friction;
  return s;
}

PatchGrid ContactPatchGrid(const tire::ShellMesh& mesh, const ContactSurface& contact,
                           const ContactEvaluation& evaluation) {
  PatchGrid grid;
  grid.stations = mesh.circumferential_divisions;
  grid.meridional = mesh.meridional_nodes;
  grid.position_m.assign(mesh.nodes_m.size(), Eigen::Vector2d::Zero());
  grid.gap_m.assign(mesh.nodes_m.size(), std::numeric_limits<double>::max());
  for (std::size_t k = 0; k < contact.nodes.size(); ++k) {
    grid.position_m[contact.nodes[k]] = evaluation.nodes[k].point_m.head<2>();
    grid.gap_m[contact.nodes[k]] = evaluation.nodes[k].gap_m;
  }
  for (int r : mesh.rim_nodes) grid.position_m[r] = mesh.nodes_m[r].head<2>();
  return grid;
}

ContactEvaluation EvaluateContact(const ContactSurface& contact, const structure::ShellModel& model,
                                  const structure::ShellState& state,
                                  const pavement::Surface& surface,
                                  const pavement::PavementPose& pose, const ContactHistory& history,
                                  bool with_tangent) {
  const int count = static_cast<int>(contact.nodes.size());
  if (state.NodeCount() != static_cast<int>(model.nodes_m.size()) ||
      (!history.empty() && static_cast<int>(history.size()) != count) ||
      static_cast<int>(model.nodes_m.size()) < contact.mesh_nodes) {
    throw std::invalid_argument("EvaluateContact: state, model, history and contact do not match");
  }
  ContactEvaluation ev;
  ev.nodes.resize(count);
  ev.history = history.empty() ? ContactHistory(count) : history;
  ev.force = Eigen::VectorXd::Zero(model.DofCount());
  if (with_tangent) ev.force_per_height = Eigen::VectorXd::Zero(model.DofCount());
  const Eigen::Matrix3d& rot = pose.rotation;  // pavement → axle axes
  const double mu = contact.friction;

  for (int k = 0; k < count; ++k) {
    const int node = contact.nodes[k];
    const Eigen::Index dof = 6 * static_cast<Eigen::Index>(node);  // first DOF of the node
    const double o = contact.offset_m[k];
    const double area = contact.area_m2[k];
    const Eigen::Vector3d d = state.rotation[node] * contact.normal[k];
    const Eigen::Vector3d x_c = model.nodes_m[node] + state.displacement_m[node] + o * d;
    const Eigen::Vector3d p = pavement::ToPavement(pose, x_c);
    NodeContact& out = ev.nodes[k];
    NodeHistory& h = ev.history[k];
    out.point_m = p;
    out.slip_m = h.slip_m;
    const pavement::HeightSample hs = surface.At(p.x(), p.y());
    const Eigen::Vector3d n =
        Eigen::Vector3d(-hs.gradient.x(), -hs.gradient.y(), 1.0).normalized();  // pavement frame
    const double g = (p.z() - hs.height_m) * n.z();
    out.gap_m = g;
    if (g >= 0.0) {
      // The stick point it will land on: the surface point below it (on a sloped texture its
      // own position would put the descent into the tangential offset).
      h.touching = false;
      h.placed = true;
      h.anchor_m = Eigen::Vector3d(p.x(), p.y(), hs.height_m);
      continue;
    }
    // Normal force (penalty, contact.hpp).
    const double k_n = contact.normal_stiffness_Pa_m * area;  // N/m
    const double normal_N = k_n * (-g);
    // Friction: elastic-stick return map from the accepted stick point.
    const Eigen::Matrix3d proj = Eigen::Matrix3d::Identity() - n * n.transpose();
    if (!h.placed) h.anchor_m = Eigen::Vector3d(p.x(), p.y(), hs.height_m);  // sticks here
    h.placed = true;
    const Eigen::Vector3d xi_trial = proj * (p - h.anchor_m);
    const double k_t = contact.tangential_stiffness_Pa_m * area;
    Eigen::Vector3d t_N = -k_t * xi_trial;  // force on the tire
    const double capacity_N = mu * normal_N;
    const double trial_N = t_N.norm();
    bool slipping = false;
    if (trial_N > capacity_N) {
      slipping = true;
      const Eigen::Vector3d dir = t_N / trial_N;
      t_N = capacity_N * dir;
      const Eigen::Vector3d xi = -t_N / k_t;  // |ξ| = μλ/ε_T
      h.slip_m += (xi_trial - xi).norm();
      h.anchor_m = p - xi;
    }
    h.touching = true;
    out.state = slipping ? NodeState::kSlip : NodeState::kStick;
    out.pressure_Pa = normal_N / area;
    out.traction_Pa = t_N / area;
    out.slip_m = h.slip_m;

    const Eigen::Vector3d f_pav = normal_N * n + t_N;
    const Eigen::Vector3d f = rot * f_pav;  // axle frame
    const Eigen::Vector3d moment = o * d.cross(f);
    ev.force.segment<3>(dof) += f;
    ev.force.segment<3>(dof + 3) += moment;
    ContactResultants& res = ev.resultants;
    res.force_N += f;
    res.moment_z_Nm += x_c.x() * f.y() - x_c.y() * f.x();
    res.area_in_contact_m2 += area;
    ++res.nodes_in_contact;
    res.nodes_slipping += slipping ? 1 : 0;

    if (!with_tangent) continue;
    Eigen::Matrix3d k_pav = k_n * n * n.transpose();
    if (!slipping) {
      k_pav += k_t * proj;
    } else if (trial_N > 0.0) {
      const Eigen::Vector3d dir = xi_trial.normalized();
      k_pav += capacity_N / xi_trial.norm() * (proj - dir * dir.transpose());
    }
    const Eigen::Matrix3d k3 = rot * k_pav * rot.transpose();  // axle frame
    Eigen::Matrix<double, 3, 6> g_map;
    g_map << Eigen::Matrix3d::Identity(), -o * structure::CrossProductMatrix(d);
    const Eigen::Matrix<double, 6, 6> k6 = g_map.transpose() * k3 * g_map;
    for (int a = 0; a < 6; ++a)
      for (int b = 0; b < 6; ++b)
        if (k6(a, b) != 0.0) ev.stiffness.emplace_back(6 * node + a, 6 * node + b, k6(a, b));
    // Raising the pavement by dz lowers p.z by dz: the normal force grows by k_n n_z dz.
    const Eigen::Vector3d df = rot * (k_n * n.z() * n);
    ev.force_per_height.segment<6>(dof) += g_map.transpose() * df;
    ev.force_z_per_height += df.z();
  }
  return ev;
}

}  // namespace tpn::contact
