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
  if (face_points < 0 || face_points > 8)
    return fail(fmt::format("face_points = {}: must be 0 (at the nodes) or 1 … 8", face_points));
  return true;
}

namespace {

// The faces of the face integration and their points (contact.hpp).
void BuildFaces(const tire::ShellMesh& mesh, const std::vector<bool>& bead, int n,
                ContactSurface& s) {
  std::vector<int> index(mesh.nodes_m.size(), -1);  // mesh node → index into s.nodes
  for (std::size_t k = 0; k < s.nodes.size(); ++k) index[s.nodes[k]] = static_cast<int>(k);
  std::vector<Eigen::Vector2d> parent;  // midpoints of the n × n split of [−1, 1]²
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      parent.emplace_back(-1.0 + (2.0 * i + 1.0) / n, -1.0 + (2.0 * j + 1.0) / n);
  s.point_shape.clear();
  for (const Eigen::Vector2d& r : parent) {
    const double xi = r.x();
    const double eta = r.y();
    s.point_shape.push_back({0.25 * (1 - xi) * (1 - eta), 0.25 * (1 + xi) * (1 - eta),
                             0.25 * (1 + xi) * (1 + eta), 0.25 * (1 - xi) * (1 + eta)});
  }
  const double cell = (2.0 / n) * (2.0 / n);
  for (const auto& q : mesh.quads) {
    if (bead[q[0]] || bead[q[1]] || bead[q[2]] || bead[q[3]]) continue;
    ContactSurface::Face f;
    for (int a = 0; a < 4; ++a) f.corner[a] = index[q[a]];
    const Eigen::Vector3d& x0 = mesh.nodes_m[q[0]];
    const Eigen::Vector3d& x1 = mesh.nodes_m[q[1]];
    const Eigen::Vector3d& x2 = mesh.nodes_m[q[2]];
    const Eigen::Vector3d& x3 = mesh.nodes_m[q[3]];
    for (const Eigen::Vector2d& r : parent) {
      // ∂x/∂ξ and ∂x/∂η of the bilinear map at the point.
      const Eigen::Vector3d dxi = 0.25 * ((1 - r.y()) * (x1 - x0) + (1 + r.y()) * (x2 - x3));
      const Eigen::Vector3d deta = 0.25 * ((1 - r.x()) * (x3 - x0) + (1 + r.x()) * (x2 - x1));
      f.point_area_m2.push_back(dxi.cross(deta).norm() * cell);
    }
    s.faces.push_back(std::move(f));
  }
}

// The penalty–friction law at one contact point (contact.hpp): the point p (pavement frame) of
// tributary area `area`, from its accepted history h, which it updates to the trial one.
struct PointLaw {
  bool touching = false;
  bool slipping = false;
  double gap_m = 0.0;
  double normal_N = 0.0;
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();  // the surface's, pavement frame
  Eigen::Vector3d force_N = Eigen::Vector3d::Zero();  // on the tire, pavement frame
  Eigen::Vector3d tangential_N = Eigen::Vector3d::Zero();
  double normal_stiffness_N_m = 0.0;                    // k_n = ε_N A
  Eigen::Matrix3d stiffness = Eigen::Matrix3d::Zero();  // −∂force/∂p (with_tangent only)
};

// The gap g of Eq 5.3–5.4 at p (pavement frame), the surface below and its upward normal.
struct Gap {
  double gap_m = 0.0;
  pavement::HeightSample below;
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
};

Gap GapAt(const pavement::Surface& surface, const Eigen::Vector3d& p) {
  Gap g;
  g.below = surface.At(p.x(), p.y());
  g.normal = Eigen::Vector3d(-g.below.gradient.x(), -g.below.gradient.y(), 1.0).normalized();
  g.gap_m = (p.z() - g.below.height_m) * g.normal.z();
  return g;
}

// The normal damping of a point: c_N (Pa·s/m) and the step it is applied over (contact.hpp).
struct PointDamping {
  double coefficient_Pa_s_m = 0.0;
  double step_s = 0.0;  // 0: none
};

PointLaw ApplyLaw(const ContactSurface& contact, const pavement::Surface& surface,
                  const Eigen::Vector3d& p, double area, NodeHistory& h, bool with_tangent,
                  const PointDamping& damping) {
  PointLaw law;
  const Gap gap = GapAt(surface, p);
  const pavement::HeightSample& hs = gap.below;
  const Eigen::Vector3d& n = gap.normal;
  law.normal = n;
  law.gap_m = gap.gap_m;
  // ġ over the step, if the last accepted state had a gap.
  const double gap_rate_m_s =
      damping.step_s > 0.0 && h.placed ? (law.gap_m - h.gap_m) / damping.step_s : 0.0;
  h.gap_m = law.gap_m;
  if (law.gap_m >= 0.0) {
    // The stick point it will land on: the surface point below it (on a sloped texture its
    // own position would put the descent into the tangential offset).
    h.touching = false;
    h.placed = true;
    h.anchor_m = Eigen::Vector3d(p.x(), p.y(), hs.height_m);
    return law;
  }
  // Normal force (penalty, contact.hpp), damped in dynamics and never pulling.
  const double k_n = contact.normal_stiffness_Pa_m * area;  // N/m
  law.normal_stiffness_N_m = k_n;
  law.normal_N =
      std::max(0.0, k_n * (-law.gap_m) - damping.coefficient_Pa_s_m * area * gap_rate_m_s);
  // Friction: elastic-stick return map from the accepted stick point.
  const Eigen::Matrix3d proj = Eigen::Matrix3d::Identity() - n * n.transpose();
  if (!h.placed) h.anchor_m = Eigen::Vector3d(p.x(), p.y(), hs.height_m);  // sticks here
  h.placed = true;
  const Eigen::Vector3d xi_trial = proj * (p - h.anchor_m);
  const double k_t = contact.tangential_stiffness_Pa_m * area;
  Eigen::Vector3d t_N = -k_t * xi_trial;  // force on the tire
  const double capacity_N = contact.friction * law.normal_N;
  const double trial_N = t_N.norm();
  if (trial_N > capacity_N) {
    law.slipping = true;
    t_N *= capacity_N / trial_N;
    const Eigen::Vector3d xi = -t_N / k_t;  // |ξ| = μλ/ε_T
    h.slip_m += (xi_trial - xi).norm();
    h.anchor_m = p - xi;
  }
  h.touching = true;
  law.touching = true;
  law.tangential_N = t_N;
  law.force_N = law.normal_N * n + t_N;
  if (with_tangent) {
    law.stiffness = k_n * n * n.transpose();
    if (!law.slipping) {
      law.stiffness += k_t * proj;
    } else if (trial_N > 0.0) {
      const Eigen::Vector3d dir = xi_trial.normalized();
      law.stiffness += capacity_N / xi_trial.norm() * (proj - dir * dir.transpose());
    }
  }
  return law;
}

}  // namespace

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
  if (options.face_points > 0) BuildFaces(mesh, bead, options.face_points, s);
  return s;
}

void SetNormalDamping(ContactSurface& contact, const std::vector<double>& node_mass_kg,
                      double ratio) {
  if (!(ratio >= 0.0 && ratio <= 2.0))
    throw std::invalid_argument(
        fmt::format("SetNormalDamping: ratio = {:g}: not in [0, 2]", ratio));
  if (ratio == 0.0) {
    contact.normal_damping_Pa_s_m.clear();
    return;
  }
  contact.normal_damping_Pa_s_m.assign(contact.nodes.size(), 0.0);
  for (std::size_t k = 0; k < contact.nodes.size(); ++k) {
    const auto node = static_cast<std::size_t>(contact.nodes[k]);
    if (node >= node_mass_kg.size())
      throw std::invalid_argument("SetNormalDamping: no mass for a contact node");
    const double mass_per_area = node_mass_kg[node] / contact.area_m2[k];  // μ, kg/m²
    contact.normal_damping_Pa_s_m[k] =
        2.0 * ratio * std::sqrt(contact.normal_stiffness_Pa_m * mass_per_area);
  }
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

DeepestPenetration DeepestPenetrationOf(const ContactSurface& contact,
                                        const ContactEvaluation& evaluation) {
  DeepestPenetration deepest;
  double worst_ratio = 0.0;
  for (std::size_t k = 0; k < evaluation.nodes.size() && k < contact.nodes.size(); ++k) {
    const double depth_m = -evaluation.nodes[k].gap_m;
    if (!(depth_m > 0.0)) continue;
    const double ratio = depth_m / contact.offset_m[k];
    if (ratio > worst_ratio) {
      worst_ratio = ratio;
      deepest = {contact.nodes[k], depth_m, contact.offset_m[k]};
    }
  }
  return deepest;
}

ContactEvaluation EvaluateContact(const ContactSurface& contact, const structure::ShellModel& model,
                                  const structure::ShellState& state,
                                  const pavement::Surface& surface,
                                  const pavement::PavementPose& pose, const ContactHistory& history,
                                  bool with_tangent, double step_s) {
  const int count = static_cast<int>(contact.nodes.size());
  if (state.NodeCount() != static_cast<int>(model.nodes_m.size()) ||
      (!history.empty() && history.size() != contact.HistorySize()) ||
      (!contact.normal_damping_Pa_s_m.empty() &&
       contact.normal_damping_Pa_s_m.size() != contact.nodes.size()) ||
      static_cast<int>(model.nodes_m.size()) < contact.mesh_nodes) {
    throw std::invalid_argument("EvaluateContact: state, model, history and contact do not match");
  }
  ContactEvaluation ev;
  ev.nodes.resize(count);
  ev.history = history.empty() ? ContactHistory(contact.HistorySize()) : history;
  ev.force = Eigen::VectorXd::Zero(model.DofCount());
  if (with_tangent) ev.force_per_height = Eigen::VectorXd::Zero(model.DofCount());
  const Eigen::Matrix3d& rot = pose.rotation;  // pavement → axle axes
  ContactResultants& res = ev.resultants;

  // Each node's director and outer point (contact.hpp), and its own gap.
  std::vector<Eigen::Vector3d> director(count);
  std::vector<Eigen::Vector3d> outer(count);  // x_c, axle frame
  for (int k = 0; k < count; ++k) {
    const int node = contact.nodes[k];
    director[k] = state.rotation[node] * contact.normal[k];
    outer[k] = model.nodes_m[node] + state.displacement_m[node] + contact.offset_m[k] * director[k];
    ev.nodes[k].point_m = pavement::ToPavement(pose, outer[k]);
  }

  if (contact.faces.empty()) {
    // At the nodes.
    for (int k = 0; k < count; ++k) {
      const int node = contact.nodes[k];
      const Eigen::Index dof = 6 * static_cast<Eigen::Index>(node);  // first DOF of the node
      const double o = contact.offset_m[k];
      const double area = contact.area_m2[k];
      NodeContact& out = ev.nodes[k];
      NodeHistory& h = ev.history[k];
      const PointDamping damping{
          contact.normal_damping_Pa_s_m.empty() ? 0.0 : contact.normal_damping_Pa_s_m[k], step_s};
      const PointLaw law = ApplyLaw(contact, surface, out.point_m, area, h, with_tangent, damping);
      out.gap_m = law.gap_m;
      out.slip_m = h.slip_m;
      if (!law.touching) continue;
      out.state = law.slipping ? NodeState::kSlip : NodeState::kStick;
      out.pressure_Pa = law.normal_N / area;
      out.traction_Pa = law.tangential_N / area;

      const Eigen::Vector3d f = rot * law.force_N;  // axle frame
      ev.force.segment<3>(dof) += f;
      ev.force.segment<3>(dof + 3) += o * director[k].cross(f);
      res.force_N += f;
      res.moment_z_Nm += outer[k].x() * f.y() - outer[k].y() * f.x();
      res.area_in_contact_m2 += area;
      ++res.nodes_in_contact;
      res.nodes_slipping += law.slipping ? 1 : 0;

      if (!with_tangent) continue;
      const Eigen::Matrix3d k3 = rot * law.stiffness * rot.transpose();  // axle frame
      Eigen::Matrix<double, 3, 6> g_map;
      g_map << Eigen::Matrix3d::Identity(), -o * structure::CrossProductMatrix(director[k]);
      const Eigen::Matrix<double, 6, 6> k6 = g_map.transpose() * k3 * g_map;
      for (int a = 0; a < 6; ++a)
        for (int b = 0; b < 6; ++b)
          if (k6(a, b) != 0.0) ev.stiffness.emplace_back(6 * node + a, 6 * node + b, k6(a, b));
      // Raising the pavement by dz lowers p.z by dz: the normal force grows by k_n n_z dz.
      const Eigen::Vector3d df = rot * (law.normal_stiffness_N_m * law.normal.z() * law.normal);
      ev.force_per_height.segment<6>(dof) += g_map.transpose() * df;
      ev.force_z_per_height += df.z();
    }
    return ev;
  }

  // Over the faces (contact.hpp).
  for (int k = 0; k < count; ++k) ev.nodes[k].gap_m = GapAt(surface, ev.nodes[k].point_m).gap_m;
  const std::size_t per_face = contact.point_shape.size();
  std::vector<double> normal_N(count, 0.0);
  std::vector<Eigen::Vector3d> tangential_N(count, Eigen::Vector3d::Zero());
  for (std::size_t f = 0; f < contact.faces.size(); ++f) {
    const ContactSurface::Face& face = contact.faces[f];
    NodeHistory* h = &ev.history[f * per_face];
    double lowest = std::numeric_limits<double>::max();
    for (int c : face.corner) lowest = std::min(lowest, ev.nodes[c].gap_m);
    if (lowest > contact.node_spacing_m) {
      for (std::size_t q = 0; q < per_face; ++q) h[q] = NodeHistory{};
      continue;
    }
    Eigen::Matrix<double, 24, 24> k_face = Eigen::Matrix<double, 24, 24>::Zero();
    bool touched = false;
    for (std::size_t q = 0; q < per_face; ++q) {
      const std::array<double, 4>& shape = contact.point_shape[q];
      Eigen::Vector3d x_q = Eigen::Vector3d::Zero();
      PointDamping damping{0.0, step_s};
      for (int a = 0; a < 4; ++a) {
        x_q += shape[a] * outer[face.corner[a]];
        if (!contact.normal_damping_Pa_s_m.empty())
          damping.coefficient_Pa_s_m += shape[a] * contact.normal_damping_Pa_s_m[face.corner[a]];
      }
      const PointLaw law = ApplyLaw(contact, surface, pavement::ToPavement(pose, x_q),
                                    face.point_area_m2[q], h[q], with_tangent, damping);
      if (!law.touching) continue;
      touched = true;
      const Eigen::Vector3d force = rot * law.force_N;  // axle frame
      Eigen::Matrix<double, 3, 24> g_map;
      for (int a = 0; a < 4; ++a) {
        const int k = face.corner[a];
        const Eigen::Index dof = 6 * static_cast<Eigen::Index>(contact.nodes[k]);
        const Eigen::Vector3d share = shape[a] * force;
        ev.force.segment<3>(dof) += share;
        ev.force.segment<3>(dof + 3) += contact.offset_m[k] * director[k].cross(share);
        normal_N[k] += shape[a] * law.normal_N;
        tangential_N[k] += shape[a] * law.tangential_N;
        NodeContact& out = ev.nodes[k];
        if (out.state != NodeState::kSlip)
          out.state = law.slipping ? NodeState::kSlip : NodeState::kStick;
        out.slip_m = std::max(out.slip_m, h[q].slip_m);
        if (with_tangent) {
          g_map.block<3, 3>(0, 6 * a) = shape[a] * Eigen::Matrix3d::Identity();
          g_map.block<3, 3>(0, 6 * a + 3) =
              -shape[a] * contact.offset_m[k] * structure::CrossProductMatrix(director[k]);
        }
      }
      res.force_N += force;
      res.moment_z_Nm += x_q.x() * force.y() - x_q.y() * force.x();
      res.area_in_contact_m2 += face.point_area_m2[q];
      if (!with_tangent) continue;
      const Eigen::Matrix3d k3 = rot * law.stiffness * rot.transpose();
      k_face.noalias() += g_map.transpose() * k3 * g_map;
      const Eigen::Vector3d df = rot * (law.normal_stiffness_N_m * law.normal.z() * law.normal);
      const Eigen::Matrix<double, 24, 1> dface = g_map.transpose() * df;
      for (int a = 0; a < 4; ++a)
        ev.force_per_height.segment<6>(6 *
                                       static_cast<Eigen::Index>(contact.nodes[face.corner[a]])) +=
            dface.segment<6>(6 * a);
      ev.force_z_per_height += df.z();
    }
    if (!with_tangent || !touched) continue;
    for (int a = 0; a < 4; ++a)
      for (int b = 0; b < 4; ++b) {
        const int row = 6 * contact.nodes[face.corner[a]];
        const int col = 6 * contact.nodes[face.corner[b]];
        for (int i = 0; i < 6; ++i)
          for (int j = 0; j < 6; ++j)
            if (const double v = k_face(6 * a + i, 6 * b + j); v != 0.0)
              ev.stiffness.emplace_back(row + i, col + j, v);
      }
  }
  for (int k = 0; k < count; ++k) {
    NodeContact& out = ev.nodes[k];
    if (out.state == NodeState::kOpen) continue;
    out.pressure_Pa = normal_N[k] / contact.area_m2[k];
    out.traction_Pa = tangential_N[k] / contact.area_m2[k];
    ++res.nodes_in_contact;
    res.nodes_slipping += out.state == NodeState::kSlip ? 1 : 0;
  }
  return ev;
}

}  // namespace tpn::contact
