#include "structure/rigid_tie.hpp"

#include "structure/corotational.hpp"

#include <cstddef>
#include <string>
#include <utility>

#include <fmt/format.h>
#include <Eigen/Geometry>

#include "core/error.hpp"

namespace tpn::structure {
namespace {

[[noreturn]] void ThrowInput(std::string key, std::string value, std::string problem,
                             std::string accepted) {
  throw core::InputError(
      core::ValueError(std::move(key), std::move(value), std::move(problem), std::move(accepted)));
}

std::size_t At(int i) {
  return static_cast<std::size_t>(i);
}

// Checks every tie against `nodes` nodes and returns, per node, the reference node it is tied to
// (−1 if untied). Two passes: a reference node may be tied by a later tie.
std::vector<int> CheckTies(int nodes, const std::vector<RigidTie>& ties) {
  const std::string range = fmt::format("0 to {}", nodes - 1);
  std::vector<int> reference_of(At(nodes), -1);
  std::vector<int> tie_of(At(nodes), -1);  // which tie ties the node, for the messages
  for (std::size_t t = 0; t < ties.size(); ++t) {
    const int r = ties[t].reference_node;
    if (r < 0 || r >= nodes) {
      ThrowInput(fmt::format("ties[{}].reference_node", t), fmt::format("node {}", r),
                 "node out of range", range);
    }
    for (std::size_t k = 0; k < ties[t].tied_nodes.size(); ++k) {
      const int s = ties[t].tied_nodes[k];
      const std::string key = fmt::format("ties[{}].tied_nodes[{}]", t, k);
      if (s < 0 || s >= nodes)
        ThrowInput(key, fmt::format("node {}", s), "node out of range", range);
      if (s == r) {
        ThrowInput(key, fmt::format("node {}", s),
                   "node tied to itself (it is the tie's reference)",
                   "tied nodes other than the reference node");
      }
      if (tie_of[At(s)] >= 0) {
        ThrowInput(key, fmt::format("node {}", s),
                   fmt::format("node tied twice (also in ties[{}])", tie_of[At(s)]),
                   "each node tied at most once");
      }
      tie_of[At(s)] = static_cast<int>(t);
      reference_of[At(s)] = r;
    }
  }
  for (std::size_t t = 0; t < ties.size(); ++t) {
    const int r = ties[t].reference_node;
    if (tie_of[At(r)] >= 0) {
      ThrowInput(fmt::format("ties[{}].reference_node", t), fmt::format("node {}", r),
                 fmt::format("reference node is itself tied (in ties[{}])", tie_of[At(r)]),
                 "an untied reference node (tie the nodes to the root of the chain)");
    }
  }
  return reference_of;
}

void CheckSize(const char* what, Eigen::Index size, Eigen::Index expected) {
  if (size != expected) {
    ThrowInput(what, std::to_string(size), "wrong size", fmt::format("{} entries", expected));
  }
}

}  // namespace

int TieTransformation::ReducedDof(int full_dof) const {
  const int node = reduced_node[At(full_dof / kDofsPerNode)];
  return node < 0 ? -1 : GlobalDof(node, full_dof % kDofsPerNode);
}

int TieTransformation::FullDof(int reduced_dof) const {
  return GlobalDof(full_node[At(reduced_dof / kDofsPerNode)], reduced_dof % kDofsPerNode);
}

TieTransformation BuildTieTransformation(int dofs, const std::vector<Eigen::Vector3d>& positions_m,
                                         const std::vector<RigidTie>& ties) {
  const auto nodes = static_cast<int>(positions_m.size());
  CheckSize("dofs (6 per node of positions_m)", dofs, Eigen::Index{kDofsPerNode} * nodes);
  TieTransformation tie;
  tie.full_dofs = dofs;
  tie.reference_of = CheckTies(nodes, ties);
  tie.reduced_node.assign(At(nodes), -1);
  for (int n = 0; n < nodes; ++n) {
    if (tie.reference_of[At(n)] >= 0) continue;
    tie.reduced_node[At(n)] = static_cast<int>(tie.full_node.size());
    tie.full_node.push_back(n);
  }
  tie.reduced_dofs = kDofsPerNode * static_cast<int>(tie.full_node.size());

  // Rows of T: identity for an untied DOF; for a tied node s of reference r, with d = x_s − x_r,
  // u_s = u_r − [d]× θ_r and θ_s = θ_r (θ × d = −d × θ).
  std::vector<Eigen::Triplet<double>> triplets;
  triplets.reserve(At(dofs) * 2);
  for (int n = 0; n < nodes; ++n) {
    const int r = tie.reference_of[At(n)];
    const int own = r < 0 ? tie.reduced_node[At(n)] : tie.reduced_node[At(r)];
    for (int c = 0; c < kDofsPerNode; ++c)
      triplets.emplace_back(GlobalDof(n, c), GlobalDof(own, c), 1.0);
    if (r < 0) continue;
    const Eigen::Matrix3d minus_skew = -CrossProductMatrix(positions_m[At(n)] - positions_m[At(r)]);
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) {
        if (minus_skew(i, j) != 0.0)
          triplets.emplace_back(GlobalDof(n, i), GlobalDof(own, 3 + j), minus_skew(i, j));
      }
    }
  }
  tie.T.resize(dofs, tie.reduced_dofs);
  tie.T.setFromTriplets(triplets.begin(), triplets.end());
  return tie;
}

Eigen::SparseMatrix<double> ReduceMatrix(const TieTransformation& tie,
                                         const Eigen::SparseMatrix<double>& a,
                                         ReducedSymmetry symmetry) {
  CheckSize("matrix rows", a.rows(), tie.full_dofs);
  CheckSize("matrix columns", a.cols(), tie.full_dofs);
  const Eigen::SparseMatrix<double> tt = tie.T.transpose();
  Eigen::SparseMatrix<double> b = tt * (a * tie.T);
  if (symmetry == ReducedSymmetry::kAsComputed) return b;
  const Eigen::SparseMatrix<double> bt = b.transpose();
  // x + y == y + x in IEEE arithmetic, so the average is exactly symmetric.
  return 0.5 * (b + bt);
}

Eigen::VectorXd ReduceVector(const TieTransformation& tie, const Eigen::VectorXd& f) {
  CheckSize("force vector", f.size(), tie.full_dofs);
  return tie.T.transpose() * f;
}

Eigen::VectorXd ExpandVector(const TieTransformation& tie, const Eigen::VectorXd& u_reduced) {
  CheckSize("reduced vector", u_reduced.size(), tie.reduced_dofs);
  return tie.T * u_reduced;
}

std::vector<DofConstraint> ReduceConstraints(const TieTransformation& tie,
                                             const std::vector<DofConstraint>& constraints) {
  const auto nodes = static_cast<int>(tie.reduced_node.size());
  std::vector<DofConstraint> reduced;
  reduced.reserve(constraints.size());
  for (std::size_t k = 0; k < constraints.size(); ++k) {
    const DofConstraint& c = constraints[k];
    const std::string key = fmt::format("constraints[{}]", k);
    const std::string value = fmt::format("node {} component {}", c.node, c.component);
    if (c.node < 0 || c.node >= nodes || c.component < 0 || c.component >= kDofsPerNode) {
      ThrowInput(key, value, "DOF out of range",
                 fmt::format("node 0 to {}, component 0 to 5", nodes - 1));
    }
    if (tie.reduced_node[At(c.node)] < 0) {
      ThrowInput(
          key, value,
          fmt::format("DOF of a node tied to reference node {}", tie.reference_of[At(c.node)]),
          "constraints on untied nodes (prescribe the reference node instead)");
    }
    reduced.push_back({tie.reduced_node[At(c.node)], c.component, c.value});
  }
  return reduced;
}

Eigen::VectorXd SolveWithTies(const Eigen::SparseMatrix<double>& stiffness,
                              const Eigen::VectorXd& load, const TieTransformation& tie,
                              const std::vector<DofConstraint>& constraints,
                              LinearStaticSummary* summary) {
  const Eigen::VectorXd u_reduced =
      SolveWithConstraints(ReduceMatrix(tie, stiffness), ReduceVector(tie, load),
                           ReduceConstraints(tie, constraints), summary);
  return ExpandVector(tie, u_reduced);
}

void PlaceTiedNodes(const std::vector<RigidTie>& ties,
                    const std::vector<Eigen::Vector3d>& initial_positions_m,
                    const std::vector<Eigen::Matrix3d>& initial_rotations,
                    std::vector<Eigen::Vector3d>* positions_m,
                    std::vector<Eigen::Matrix3d>* rotations) {
  const auto nodes = static_cast<Eigen::Index>(initial_positions_m.size());
  CheckSize("initial_rotations", static_cast<Eigen::Index>(initial_rotations.size()), nodes);
  CheckSize("positions_m", static_cast<Eigen::Index>(positions_m->size()), nodes);
  CheckSize("rotations", static_cast<Eigen::Index>(rotations->size()), nodes);
  CheckTies(static_cast<int>(nodes), ties);
  for (const RigidTie& t : ties) {
    const auto r = At(t.reference_node);
    // The hub's rotation since the tie was made; it maps every tied node's arm and triad.
    const Eigen::Matrix3d delta = (*rotations)[r] * initial_rotations[r].transpose();
    for (const int s : t.tied_nodes) {
      (*positions_m)[At(s)] =
          (*positions_m)[r] + delta * (initial_positions_m[At(s)] - initial_positions_m[r]);
      (*rotations)[At(s)] = delta * initial_rotations[At(s)];
    }
  }
}

Eigen::Matrix<double, 6, 1> ReferenceReaction(int reference_node, const std::vector<RigidTie>& ties,
                                              const std::vector<Eigen::Vector3d>& positions_m,
                                              const Eigen::VectorXd& force) {
  const auto nodes = static_cast<int>(positions_m.size());
  CheckSize("force vector", force.size(), Eigen::Index{kDofsPerNode} * nodes);
  CheckTies(nodes, ties);
  bool is_reference = false;
  for (const RigidTie& t : ties) is_reference = is_reference || t.reference_node == reference_node;
  if (!is_reference) {
    ThrowInput("reference_node", fmt::format("node {}", reference_node),
               "not the reference node of any tie", "a reference_node of the ties");
  }
  Eigen::Matrix<double, 6, 1> reaction = force.segment<kDofsPerNode>(GlobalDof(reference_node, 0));
  const Eigen::Vector3d& xr = positions_m[At(reference_node)];
  for (const RigidTie& t : ties) {
    if (t.reference_node != reference_node) continue;
    for (const int s : t.tied_nodes) {
      const Eigen::Vector3d f = force.segment<3>(GlobalDof(s, 0));
      reaction.head<3>() += f;
      reaction.tail<3>() += (positions_m[At(s)] - xr).cross(f) + force.segment<3>(GlobalDof(s, 3));
    }
  }
  return reaction;
}

}  // namespace tpn::structure
