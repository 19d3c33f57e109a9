// Explicit central-difference dynamics of the co-rotational shell; the method is in
// explicit_dynamics.hpp.
#include "structure/explicit_dynamics.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <numbers>
#include <utility>

#include <Spectra/MatOp/SparseSymMatProd.h>
#include <Spectra/SymEigsSolver.h>
#include <fmt/format.h>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <Eigen/Geometry>

#include "core/error.hpp"
#include "structure/follower_pressure.hpp"

namespace tpn::structure {
namespace {

using Clock = std::chrono::steady_clock;
constexpr double kGauss = 0.57735026918962576;  // 1/√3
// Nodes per oneTBB task of the O(nodes) loops: a node costs ~50–100 ns (one Rodrigues rotation),
// so 512 keeps the task overhead below a few per cent and the 4000-node tire on both cores.
constexpr std::size_t kNodeGrain = 512;

bool Reject(std::string* why, std::string message) {
  if (why != nullptr) *why = std::move(message);
  return false;
}

[[noreturn]] void ThrowInput(std::string key, std::string value, std::string problem,
                             std::string accepted) {
  throw core::InputError(
      core::ValueError(std::move(key), std::move(value), std::move(problem), std::move(accepted)));
}

double Seconds(Clock::time_point since) {
  return std::chrono::duration<double>(Clock::now() - since).count();
}

Eigen::Matrix3d RotationY(double angle_rad) {
  return RotationMatrix(angle_rad * Eigen::Vector3d::UnitY());
}

template <typename F>
void ForEachNode(const std::vector<int>& nodes, const F& f) {
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, nodes.size(), kNodeGrain),
                    [&](const tbb::blocked_range<std::size_t>& r) {
                      for (std::size_t k = r.begin(); k != r.end(); ++k) {
                        f(static_cast<std::size_t>(nodes[k]));
                      }
                    });
}

}  // namespace

bool ExplicitOptions::IsValid(std::string* why) const {
  if (!(std::isfinite(rotary_inertia_factor) && rotary_inertia_factor >= 0.0)) {
    return Reject(why, fmt::format("rotary_inertia_factor = {}: must be finite and ≥ 0",
                                   rotary_inertia_factor));
  }
  if (!(safety_factor > 0.0 && safety_factor <= 1.0)) {
    return Reject(why, fmt::format("safety_factor = {}: must be in (0, 1]", safety_factor));
  }
  if (!(std::isfinite(time_step_s) && time_step_s >= 0.0)) {
    return Reject(
        why, fmt::format("time_step_s = {}: must be finite and ≥ 0 (0 = automatic)", time_step_s));
  }
  if (!(std::isfinite(mass_damping_per_s) && mass_damping_per_s >= 0.0)) {
    return Reject(
        why, fmt::format("mass_damping_per_s = {}: must be finite and ≥ 0", mass_damping_per_s));
  }
  if (!(std::isfinite(stiffness_damping_s) && stiffness_damping_s >= 0.0)) {
    return Reject(
        why, fmt::format("stiffness_damping_s = {}: must be finite and ≥ 0", stiffness_damping_s));
  }
  if (!(eigen_tolerance > 0.0 && eigen_tolerance <= 1e-2)) {
    return Reject(why, fmt::format("eigen_tolerance = {}: must be in (0, 1e-2]", eigen_tolerance));
  }
  return true;
}

namespace {

void CheckOptions(const ExplicitOptions& options) {
  std::string why;
  if (!options.IsValid(&why)) {
    core::InputErrorInfo info;
    info.key = "explicit options";
    info.problem = why;
    throw core::InputError(info);
  }
}

}  // namespace

LumpedMass LumpMass(const ShellModel& model, const ExplicitOptions& options) {
  CheckOptions(options);
  std::string why;
  if (!model.IsValid(&why)) {
    core::InputErrorInfo info;
    info.key = "shell model";
    info.problem = why;
    throw core::InputError(info);
  }
  const std::size_t nn = model.nodes_m.size(), ne = model.quads.size();
  // Per element: HRZ shares of ∫ N_i N_i dA, area and shortest edge (parallel into slots).
  struct ElementShare {
    Eigen::Vector4d share = Eigen::Vector4d::Zero();  // diag_i / Σ diag, Σ = 1
    double area_m2 = 0.0, shortest_edge_m = 0.0;
  };
  std::vector<ElementShare> per(ne);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, ne, 64),
                    [&](const tbb::blocked_range<std::size_t>& r) {
                      for (std::size_t e = r.begin(); e != r.end(); ++e) {
                        const ElementNodes x = model.ElementCoordinates(static_cast<int>(e));
                        const ElementFrame frame = ComputeElementFrame(x);
                        Eigen::Vector4d diag = Eigen::Vector4d::Zero();
                        double area = 0.0;
                        for (double xi : {-kGauss, kGauss}) {
                          for (double eta : {-kGauss, kGauss}) {
                            const ShapeGradients s = ShapeGradientsAt(frame, xi, eta);
                            diag += s.det_j * s.n.cwiseProduct(s.n);
                            area += s.det_j;  // Gauss weights are 1
                          }
                        }
                        double edge = std::numeric_limits<double>::infinity();
                        for (int a = 0; a < 4; ++a)
                          edge = std::min(edge, (x[(a + 1) % 4] - x[a]).norm());
                        per[e] = {diag / diag.sum(), area, edge};
                      }
                    });
  LumpedMass m;
  m.translational_kg.assign(nn, 0.0);
  m.rotary_kg_m2.assign(nn, 0.0);
  m.physical_rotary_kg_m2.assign(nn, 0.0);
  m.shortest_edge_m.assign(nn, 0.0);
  std::vector<double> edge(nn, std::numeric_limits<double>::infinity());
  for (std::size_t e = 0; e < ne; ++e) {  // serial, element order: thread-count independent
    const ShellSection& section =
        model.sections[static_cast<std::size_t>(model.section_of_element[e])];
    const double mass = section.mass_per_area_kg_m2 * per[e].area_m2;
    const double rotary = section.rotary_inertia_kg * per[e].area_m2;
    m.total_kg += mass;
    for (int a = 0; a < 4; ++a) {
      const auto n = static_cast<std::size_t>(model.quads[e][a]);
      m.translational_kg[n] += mass * per[e].share(a);
      m.physical_rotary_kg_m2[n] += rotary * per[e].share(a);
      edge[n] = std::min(edge[n], per[e].shortest_edge_m);
    }
  }
  for (std::size_t n = 0; n < nn; ++n) {
    if (!std::isfinite(edge[n])) continue;  // a node of no element (the hub)
    m.shortest_edge_m[n] = edge[n];
    const double scaled =
        options.rotary_inertia_factor * m.translational_kg[n] * edge[n] * edge[n] / 12.0;
    m.rotary_kg_m2[n] = std::max(m.physical_rotary_kg_m2[n], scaled);
    if (scaled > m.physical_rotary_kg_m2[n]) ++m.scaled_nodes;
  }
  return m;
}

Eigen::SparseMatrix<double> LumpedMassMatrix(const LumpedMass& mass) {
  const auto nn = static_cast<Eigen::Index>(mass.translational_kg.size());
  Eigen::VectorXd d(kDofsPerNode * nn);
  for (Eigen::Index n = 0; n < nn; ++n) {
    d.segment<3>(kDofsPerNode * n).setConstant(mass.translational_kg[static_cast<std::size_t>(n)]);
    d.segment<3>(kDofsPerNode * n + 3).setConstant(mass.rotary_kg_m2[static_cast<std::size_t>(n)]);
  }
  Eigen::SparseMatrix<double> m(d.size(), d.size());
  m.reserve(Eigen::VectorXi::Constant(d.size(), 1));
  for (Eigen::Index k = 0; k < d.size(); ++k) m.insert(k, k) = d(k);
  m.makeCompressed();
  return m;
}

std::string StableStep::BriefReport() const {
  return fmt::format(
      "stable step: ω_max = {:.6g} rad/s ({:.6g} Hz), Δt_crit = {:.4g} s, Δt = {:.4g} s"
      " ({:.3f} Δt_crit); limited by {}",
      omega_max_rad_s, omega_max_rad_s / (2.0 * std::numbers::pi), critical_s, chosen_s,
      chosen_s / critical_s, limited_by);
}

std::vector<int> HeldNodes(const ExplicitProblem& problem) {
  std::vector<int> held = problem.fixed_nodes;
  if (problem.hub.mode != HubMode::kNone) {
    held.push_back(problem.hub.tie.reference_node);
    held.insert(held.end(), problem.hub.tie.tied_nodes.begin(), problem.hub.tie.tied_nodes.end());
  }
  std::sort(held.begin(), held.end());
  held.erase(std::unique(held.begin(), held.end()), held.end());
  return held;
}

namespace {

// Per node: 1 if its DOFs are integrated (not in `held`). InputError for an id out of range.
std::vector<char> FreeMask(int nodes, const std::vector<int>& held, const char* what) {
  std::vector<char> free(static_cast<std::size_t>(nodes), 1);
  for (int n : held) {
    if (n < 0 || n >= nodes) {
      ThrowInput(what, std::to_string(n), "node id out of range", fmt::format("0 … {}", nodes - 1));
    }
    free[static_cast<std::size_t>(n)] = 0;
  }
  return free;
}

void CheckFreeMass(const LumpedMass& mass, const std::vector<char>& free) {
  for (std::size_t n = 0; n < free.size(); ++n) {
    if (free[n] && !(mass.translational_kg[n] > 0.0 && mass.rotary_kg_m2[n] > 0.0)) {
      ThrowInput("node", std::to_string(n),
                 "a free node has no mass (no element with mass uses it)",
                 "hold it (fixed_nodes) or tie it to the hub");
    }
  }
}

}  // namespace

StableStep EstimateStableStep(const Eigen::SparseMatrix<double>& stiffness, const LumpedMass& mass,
                              const std::vector<int>& held_nodes, const ExplicitOptions& options) {
  CheckOptions(options);
  const int nodes = static_cast<int>(mass.translational_kg.size());
  if (stiffness.rows() != kDofsPerNode * nodes || stiffness.cols() != stiffness.rows()) {
    ThrowInput("stiffness", fmt::format("{} × {}", stiffness.rows(), stiffness.cols()),
               "does not match the lumped mass", fmt::format("{0} × {0}", kDofsPerNode * nodes));
  }
  const std::vector<char> free = FreeMask(nodes, held_nodes, "held node");
  CheckFreeMass(mass, free);
  // Free numbering and D = M^(−½) on it; S = D K_ff D has the eigenvalues ω² of M⁻¹K.
  std::vector<int> index(static_cast<std::size_t>(kDofsPerNode * nodes), -1);
  std::vector<double> scale;
  for (int n = 0; n < nodes; ++n) {
    if (!free[static_cast<std::size_t>(n)]) continue;
    for (int c = 0; c < kDofsPerNode; ++c) {
      index[static_cast<std::size_t>(GlobalDof(n, c))] = static_cast<int>(scale.size());
      const double m = c < 3 ? mass.translational_kg[static_cast<std::size_t>(n)]
                             : mass.rotary_kg_m2[static_cast<std::size_t>(n)];
      scale.push_back(1.0 / std::sqrt(m));
    }
  }
  const int nf = static_cast<int>(scale.size());
  if (nf < 2) ThrowInput("held nodes", std::to_string(held_nodes.size()), "no free DOFs left", "");
  std::vector<Eigen::Triplet<double>> triplets;
  triplets.reserve(static_cast<std::size_t>(stiffness.nonZeros()));
  for (int col = 0; col < stiffness.outerSize(); ++col) {
    for (Eigen::SparseMatrix<double>::InnerIterator it(stiffness, col); it; ++it) {
      const int i = index[static_cast<std::size_t>(it.row())];
      const int j = index[static_cast<std::size_t>(it.col())];
      if (i >= 0 && j >= 0) {
        triplets.emplace_back(
            i, j,
            scale[static_cast<std::size_t>(i)] * it.value() * scale[static_cast<std::size_t>(j)]);
      }
    }
  }
  Eigen::SparseMatrix<double> s(nf, nf);
  s.setFromTriplets(triplets.begin(), triplets.end());
  // Lanczos for the largest eigenvalue: the top of a shell's spectrum is clustered (many
  // element-scale modes near ω_max), where power iteration converges slowly; Lanczos on the same
  // matrix-vector products converges in a few dozen.
  Spectra::SparseSymMatProd<double> op(s);
  Spectra::SymEigsSolver<Spectra::SparseSymMatProd<double>> eigs(op, 1, std::min(nf, 24));
  eigs.init();
  eigs.compute(Spectra::SortRule::LargestAlge, 2000, options.eigen_tolerance);
  if (eigs.info() != Spectra::CompInfo::Successful) {
    throw core::NumericalError(
        "stable step: the Lanczos estimate of ω_max did not converge (raise eigen_tolerance)");
  }
  const double lambda = eigs.eigenvalues()(0);
  if (!(lambda > 0.0)) {
    throw core::NumericalError(fmt::format(
        "stable step: the largest eigenvalue of M⁻¹K is {} (not positive): check the stiffness",
        lambda));
  }
  const Eigen::VectorXd x = eigs.eigenvectors().col(0);
  StableStep out;
  out.omega_max_rad_s = std::sqrt(lambda);
  // Stiffness damping is explicit: Δt_crit = (2/ω)(√(1+ζ²) − ζ), ζ = βω/2.
  const double zeta = 0.5 * options.stiffness_damping_s * out.omega_max_rad_s;
  out.critical_s = 2.0 / out.omega_max_rad_s * (std::sqrt(1.0 + zeta * zeta) - zeta);
  // Kinetic-energy shares of the top mode: in the scaled coordinates they are the squares.
  double rotation = 0.0, best = -1.0;
  for (int n = 0; n < nodes; ++n) {
    double node_share = 0.0;
    for (int c = 0; c < kDofsPerNode; ++c) {
      const int i = index[static_cast<std::size_t>(GlobalDof(n, c))];
      if (i < 0) continue;
      node_share += x(i) * x(i);
      if (c >= 3) rotation += x(i) * x(i);
    }
    if (node_share > best) best = node_share, out.dominant_node = n;
  }
  out.rotation_share = rotation / x.squaredNorm();
  out.limited_by =
      fmt::format("{} at node {} (rotation share of the top mode {:.3f})",
                  out.rotation_share > 0.5
                      ? "rotations (thickness shear, drilling: raise rotary_inertia_factor)"
                      : "translations (membrane/bending waves of the smallest elements)",
                  out.dominant_node, out.rotation_share);
  if (options.time_step_s > out.critical_s) {
    ThrowInput("time_step_s", fmt::format("{:g}", options.time_step_s),
               fmt::format("above the critical step Δt_crit = 2/ω_max = {:.6g} s (ω_max = {:.6g} "
                           "rad/s, limited by {})",
                           out.critical_s, out.omega_max_rad_s, out.limited_by),
               fmt::format("0 (automatic: {} × Δt_crit) or ≤ {:.6g} s", options.safety_factor,
                           out.critical_s));
  }
  out.chosen_s =
      options.time_step_s > 0.0 ? options.time_step_s : options.safety_factor * out.critical_s;
  return out;
}

std::vector<Eigen::Vector3d> RigidSpinVelocities(const ShellModel& model, const ShellState& state,
                                                 double spin_rad_s, const Eigen::Vector3d& axle_m) {
  std::vector<Eigen::Vector3d> v(model.nodes_m.size());
  const Eigen::Vector3d w = spin_rad_s * Eigen::Vector3d::UnitY();
  for (std::size_t i = 0; i < v.size(); ++i) {
    v[i] = w.cross(model.nodes_m[i] + state.displacement_m[i] - axle_m);
  }
  return v;
}

std::string ExplicitSummary::BriefReport() const {
  return fmt::format(
      "explicit: {} steps of {:.4g} s, {:.3f} s ({:.4g} s/step: internal force {:.3f} s, pressure "
      "{:.3f} s, callback {:.3f} s, update {:.3f} s); max energy balance error {:.2e}",
      steps, time_step_s, total_s, steps > 0 ? total_s / steps : 0.0, internal_force_s, pressure_s,
      callback_s, update_s, max_balance_error);
}

namespace {

// Sizes, node ids and the hub's data of an integrator's setup (InputError naming the field).
void CheckSetup(int nodes, const LumpedMass& mass, const ExplicitProblem& problem,
                double time_step_s, const InitialConditions& initial) {
  if (!(std::isfinite(time_step_s) && time_step_s > 0.0)) {
    ThrowInput("time_step_s", fmt::format("{:g}", time_step_s), "must be finite and > 0",
               "StableStep::chosen_s of EstimateStableStep");
  }
  if (static_cast<int>(mass.translational_kg.size()) != nodes) {
    ThrowInput("lumped mass", std::to_string(mass.translational_kg.size()) + " nodes",
               "does not match the model", std::to_string(nodes) + " nodes");
  }
  if (initial.state.NodeCount() != nodes ||
      static_cast<int>(initial.state.rotation.size()) != nodes) {
    ThrowInput("initial state", std::to_string(initial.state.NodeCount()) + " nodes",
               "does not match the model", std::to_string(nodes) + " nodes");
  }
  for (const auto* given : {&initial.velocity_m_s, &initial.angular_velocity_rad_s}) {
    if (!given->empty() && static_cast<int>(given->size()) != nodes) {
      ThrowInput("initial velocities", std::to_string(given->size()), "one per node or none",
                 std::to_string(nodes));
    }
  }
  const HubMotion& hub = problem.hub;
  if (hub.mode == HubMode::kNone) return;
  const int hub_node = hub.tie.reference_node;
  if (hub_node < 0 || hub_node >= nodes) {
    ThrowInput("hub.tie.reference_node", std::to_string(hub_node), "node id out of range",
               fmt::format("0 … {}", nodes - 1));
  }
  if (hub.mode == HubMode::kPrescribed && !hub.angular_velocity_rad_s) {
    ThrowInput("hub.angular_velocity_rad_s", "empty", "a prescribed hub needs ω(t)",
               "a function of time, rad/s about +y");
  }
  if (!(std::isfinite(hub.rotary_inertia_kg_m2) && hub.rotary_inertia_kg_m2 >= 0.0) ||
      (hub.mode == HubMode::kFree && hub.rotary_inertia_kg_m2 == 0.0)) {
    ThrowInput("hub.rotary_inertia_kg_m2", fmt::format("{:g}", hub.rotary_inertia_kg_m2),
               "must be finite, > 0 for a free hub and ≥ 0 for a prescribed one", "kg·m²");
  }
  std::vector<int> tied = hub.tie.tied_nodes;
  std::sort(tied.begin(), tied.end());
  for (int f : problem.fixed_nodes) {
    if (f == hub_node || std::binary_search(tied.begin(), tied.end(), f)) {
      ThrowInput("fixed_nodes", std::to_string(f), "a node cannot be both fixed and on the hub",
                 "fixed nodes not in the hub tie");
    }
  }
  for (std::size_t k = 0; k < tied.size(); ++k) {
    if (tied[k] < 0 || tied[k] >= nodes || tied[k] == hub_node ||
        (k > 0 && tied[k] == tied[k - 1])) {
      ThrowInput("hub.tie.tied_nodes", std::to_string(tied[k]),
                 "node id out of range, the hub itself, or listed twice",
                 fmt::format("distinct nodes 0 … {} except the hub {}", nodes - 1, hub_node));
    }
  }
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// ExplicitIntegrator

ExplicitIntegrator::ExplicitIntegrator(const CorotationalModel& cr, const LumpedMass& mass,
                                       ExplicitProblem problem, const ExplicitOptions& options,
                                       double time_step_s, const InitialConditions& initial)
    : cr_(&cr), mass_(&mass), problem_(std::move(problem)), options_(options), dt_s_(time_step_s) {
  CheckOptions(options_);
  if (cr.model == nullptr) ThrowInput("corotational model", "null", "has no shell model", "");
  const ShellModel& model = *cr.model;
  nodes_ = static_cast<int>(model.nodes_m.size());
  CheckSetup(nodes_, mass, problem_, dt_s_, initial);
  const HubMotion& hub = problem_.hub;
  if (hub.mode != HubMode::kNone) {
    hub_node_ = hub.tie.reference_node;
    slaved_nodes_.push_back(hub_node_);
    slaved_nodes_.insert(slaved_nodes_.end(), hub.tie.tied_nodes.begin(), hub.tie.tied_nodes.end());
  }
  free_ = FreeMask(nodes_, HeldNodes(problem_), "fixed node");
  slaved_.assign(static_cast<std::size_t>(nodes_), 0);
  for (int n : slaved_nodes_) slaved_[static_cast<std::size_t>(n)] = 1;
  CheckFreeMass(mass, free_);
  for (int n = 0; n < nodes_; ++n) {
    if (free_[static_cast<std::size_t>(n)]) free_nodes_.push_back(n);
  }
  double min_edge = std::numeric_limits<double>::infinity();
  for (double h : mass.shortest_edge_m) {
    if (h > 0.0) min_edge = std::min(min_edge, h);
  }
  min_edge_m_ = std::isfinite(min_edge) ? min_edge : 1.0;

  state_ = initial.state;
  trial_ = state_;
  perturbed_ = state_;
  if (hub_node_ >= 0) {
    axle_m_ = model.nodes_m[static_cast<std::size_t>(hub_node_)] +
              state_.displacement_m[static_cast<std::size_t>(hub_node_)];
    hub_.rotary_inertia_kg_m2 = hub.rotary_inertia_kg_m2;
    for (int n : slaved_nodes_) {
      const auto i = static_cast<std::size_t>(n);
      const Eigen::Vector3d r = model.nodes_m[i] + state_.displacement_m[i] - axle_m_;
      slaved_initial_m_.push_back(r);
      slaved_initial_rotation_.push_back(state_.rotation[i]);
      hub_.rotary_inertia_kg_m2 +=
          mass.translational_kg[i] * (r.x() * r.x() + r.z() * r.z()) + mass.rotary_kg_m2[i];
    }
  }
  const std::size_t nn = model.nodes_m.size();
  const Eigen::Vector3d zero = Eigen::Vector3d::Zero();
  for (auto* v : {&v_, &w_, &a_, &alpha_, &v_half_, &w_half_, &v_new_, &w_new_, &a_new_,
                  &alpha_new_, &positions_}) {
    v->assign(nn, zero);
  }
  for (auto* f :
       {&force_, &pressure_, &callback_, &force_new_, &pressure_new_, &callback_new_, &kv_}) {
    *f = Eigen::VectorXd::Zero(model.DofCount());
  }
  summary_.time_step_s = dt_s_;
  Start(initial);
}

void ExplicitIntegrator::Start(const InitialConditions& initial) {
  const ShellModel& model = *cr_->model;
  const HubMotion& hub = problem_.hub;
  // Initial velocities: the spin about the axle plus the given ones, on the free nodes.
  const Eigen::Vector3d spin = initial.spin_rad_s * Eigen::Vector3d::UnitY();
  for (int n : free_nodes_) {
    const auto i = static_cast<std::size_t>(n);
    v_half_[i] = spin.cross(model.nodes_m[i] + state_.displacement_m[i] - axle_m_);
    w_half_[i] = spin;
    if (!initial.velocity_m_s.empty()) v_half_[i] += initial.velocity_m_s[i];
    if (!initial.angular_velocity_rad_s.empty()) w_half_[i] += initial.angular_velocity_rad_s[i];
  }
  double omega0 = 0.0, rate0 = 0.0;
  if (hub.mode == HubMode::kPrescribed) {
    omega0 = hub.angular_velocity_rad_s(0.0);
    rate0 = (hub.angular_velocity_rad_s(0.5 * dt_s_) - omega0) / (0.5 * dt_s_);
  } else if (hub.mode == HubMode::kFree) {
    omega0 = std::isfinite(hub.initial_angular_velocity_rad_s) ? hub.initial_angular_velocity_rad_s
                                                               : initial.spin_rad_s;
  }
  SlavedVelocities(state_, omega0, &v_half_, &w_half_);
  const double strain_J = EvaluateForces(state_, v_half_, w_half_, omega0, 0.0, 0);
  const double bead_moment = BeadMoment(state_);
  const double damping_moment = DampingMoment(state_, omega0);
  double torque0 = 0.0;
  if (hub.mode == HubMode::kFree) {
    torque0 = hub.torque_N_m ? hub.torque_N_m(0.0) : 0.0;
    rate0 = (torque0 + bead_moment + damping_moment) / hub_.rotary_inertia_kg_m2;
  } else if (hub.mode == HubMode::kPrescribed) {
    torque0 = hub_.rotary_inertia_kg_m2 * rate0 - bead_moment - damping_moment;
  }
  Kick(state_, 0.0, omega0, rate0);
  double kinetic_J = 0.0, power_W = 0.0;
  Tally(state_, omega0, &kinetic_J, &power_W);
  if (!std::isfinite(kinetic_J + power_W + strain_J + torque0)) {
    Fail(0, 0.0, "the initial velocities, forces or hub torque are not finite");
  }
  CommitNewKinematics();
  hub_.angle_rad = 0.0;
  hub_.angular_velocity_rad_s = omega0;
  hub_.angular_acceleration_rad_s2 = rate0;
  hub_.torque_N_m = torque0;
  hub_.bead_moment_N_m = bead_moment;
  hub_.damping_moment_N_m = damping_moment;
  energies_.kinetic_J = kinetic_J;
  energies_.strain_J = strain_J;
  initial_energy_J_ = kinetic_J + strain_J;
  max_energy_J_ = initial_energy_J_;
  damping_power_W_ = power_W;
}

void ExplicitIntegrator::Fail(int step, double time_s, const std::string& what) const {
  throw core::NumericalError(fmt::format(
      "explicit dynamics: step {} (t = {:.6g} s): {}; the integrator keeps the last good state "
      "(step {}, t = {:.6g} s). Likely causes: a time step above the stable one for the current "
      "stiffness (contact penalty, pre-stress), or loads that tear the mesh",
      step, time_s, what, step_, time_s_));
}

void ExplicitIntegrator::PlaceHub(double angle_rad, ShellState* state) const {
  const ShellModel& model = *cr_->model;
  const Eigen::Matrix3d turn = RotationY(angle_rad);
  for (std::size_t k = 0; k < slaved_nodes_.size(); ++k) {
    const auto i = static_cast<std::size_t>(slaved_nodes_[k]);
    state->displacement_m[i] = axle_m_ + turn * slaved_initial_m_[k] - model.nodes_m[i];
    state->rotation[i] = turn * slaved_initial_rotation_[k];
  }
}

void ExplicitIntegrator::SlavedVelocities(const ShellState& state, double omega_rad_s,
                                          std::vector<Eigen::Vector3d>* v,
                                          std::vector<Eigen::Vector3d>* w) const {
  const ShellModel& model = *cr_->model;
  const Eigen::Vector3d spin = omega_rad_s * Eigen::Vector3d::UnitY();
  for (int n : slaved_nodes_) {
    const auto i = static_cast<std::size_t>(n);
    (*v)[i] = spin.cross(model.nodes_m[i] + state.displacement_m[i] - axle_m_);
    (*w)[i] = spin;
  }
}

double ExplicitIntegrator::BeadMoment(const ShellState& state) const {
  const ShellModel& model = *cr_->model;
  double moment = 0.0;
  for (int n : slaved_nodes_) {  // serial, fixed order: thread-count independent
    const auto i = static_cast<std::size_t>(n);
    const Eigen::Vector3d r = model.nodes_m[i] + state.displacement_m[i] - axle_m_;
    const auto k = static_cast<Eigen::Index>(GlobalDof(n, 0));
    moment += r.cross(Eigen::Vector3d(force_new_.segment<3>(k))).y() + force_new_(k + 4);
  }
  return moment;
}

double ExplicitIntegrator::DampingMoment(const ShellState& state, double omega_hub) const {
  if (hub_node_ < 0 || options_.mass_damping_per_s == 0.0) return 0.0;
  const ShellModel& model = *cr_->model;
  const Eigen::Vector3d spin = omega_hub * Eigen::Vector3d::UnitY();
  double moment = 0.0;
  for (int n : free_nodes_) {  // serial, node order: thread-count independent
    const auto i = static_cast<std::size_t>(n);
    const Eigen::Vector3d r = model.nodes_m[i] + state.displacement_m[i] - axle_m_;
    moment += mass_->translational_kg[i] * r.cross(v_half_[i] - spin.cross(r)).y() +
              mass_->rotary_kg_m2[i] * (w_half_[i].y() - omega_hub);
  }
  return options_.mass_damping_per_s * moment;
}

double ExplicitIntegrator::EvaluateForces(const ShellState& state,
                                          const std::vector<Eigen::Vector3d>& v,
                                          const std::vector<Eigen::Vector3d>& w, double omega_hub,
                                          double time_s, int step) {
  const ShellModel& model = *cr_->model;
  Clock::time_point start = Clock::now();
  InternalForces internal;
  try {
    internal = CorotationalInternalForces(*cr_, state, Tangent::kNone);
  } catch (const core::NumericalError& e) {
    Fail(step, time_s, e.what());
  }
  force_new_.noalias() = -internal.force;
  const double beta = options_.stiffness_damping_s;
  kv_.setZero();
  if (beta > 0.0) {
    // K_t v_rel as the directional difference of f_int along the relative velocity, with a step
    // that moves a node by 1e-6 of the shortest edge or turns it by 1e-6 rad at most.
    const Eigen::Vector3d spin = omega_hub * Eigen::Vector3d::UnitY();
    double vmax = 0.0, wmax = 0.0;
    for (int n : free_nodes_) {
      const auto i = static_cast<std::size_t>(n);
      vmax = std::max(
          vmax, (v[i] - spin.cross(model.nodes_m[i] + state.displacement_m[i] - axle_m_)).norm());
      wmax = std::max(wmax, (w[i] - spin).norm());
    }
    if (vmax > 0.0 || wmax > 0.0) {
      const double eps = std::min(vmax > 0.0 ? 1e-6 * min_edge_m_ / vmax : 1e300,
                                  wmax > 0.0 ? 1e-6 / wmax : 1e300);
      perturbed_.displacement_m = state.displacement_m;
      perturbed_.rotation = state.rotation;
      ForEachNode(free_nodes_, [&](std::size_t i) {
        const Eigen::Vector3d x = model.nodes_m[i] + state.displacement_m[i] - axle_m_;
        perturbed_.displacement_m[i] += eps * (v[i] - spin.cross(x));
        perturbed_.rotation[i] = RotationMatrix(eps * (w[i] - spin)) * state.rotation[i];
      });
      try {
        const InternalForces moved = CorotationalInternalForces(*cr_, perturbed_, Tangent::kNone);
        kv_ = (moved.force - internal.force) / eps;
      } catch (const core::NumericalError& e) {
        Fail(step, time_s, std::string("stiffness damping: ") + e.what());
      }
      force_new_ -= beta * kv_;
    }
  }
  summary_.internal_force_s += Seconds(start);
  if (!problem_.pressures.empty()) {
    start = Clock::now();
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, positions_.size(), kNodeGrain),
                      [&](const tbb::blocked_range<std::size_t>& r) {
                        for (std::size_t i = r.begin(); i != r.end(); ++i) {
                          positions_[i] = model.nodes_m[i] + state.displacement_m[i];
                        }
                      });
    pressure_new_ = AssembleFollowerPressure(model, positions_, problem_.pressures);
    force_new_ += pressure_new_;
    summary_.pressure_s += Seconds(start);
  }
  if (problem_.contact) {
    start = Clock::now();
    callback_new_.setZero();
    problem_.contact(time_s, state, v, &callback_new_);
    if (callback_new_.size() != model.DofCount()) {
      ThrowInput("contact callback", std::to_string(callback_new_.size()) + " entries",
                 "resized the force vector", std::to_string(model.DofCount()));
    }
    if (!callback_new_.allFinite()) Fail(step, time_s, "the contact callback returned NaN/Inf");
    force_new_ += callback_new_;
    summary_.callback_s += Seconds(start);
  }
  if (!force_new_.allFinite()) Fail(step, time_s, "the nodal force is not finite");
  return internal.strain_energy_J;
}

void ExplicitIntegrator::Kick(const ShellState& state, double half_step_s, double omega_hub,
                              double rate_hub) {
  const ShellModel& model = *cr_->model;
  const double alpha = options_.mass_damping_per_s;
  const double c = alpha * half_step_s;  // the damping of the half kick, taken at its end
  const Eigen::Vector3d spin = omega_hub * Eigen::Vector3d::UnitY();
  ForEachNode(free_nodes_, [&](std::size_t i) {
    const auto k = static_cast<Eigen::Index>(kDofsPerNode * i);
    const double inv_m = 1.0 / mass_->translational_kg[i];
    const double inv_i = 1.0 / mass_->rotary_kg_m2[i];
    const Eigen::Vector3d v_rig = spin.cross(model.nodes_m[i] + state.displacement_m[i] - axle_m_);
    const Eigen::Vector3d f_m = inv_m * force_new_.segment<3>(k);
    const Eigen::Vector3d m_i = inv_i * force_new_.segment<3>(k + 3);
    // v_(n+1) = v_(n+½) + ½Δt (M⁻¹f − α(v_(n+1) − v_rig)), solved for v_(n+1).
    v_new_[i] = (v_half_[i] + half_step_s * f_m + c * v_rig) / (1.0 + c);
    w_new_[i] = (w_half_[i] + half_step_s * m_i + c * spin) / (1.0 + c);
    a_new_[i] = f_m - alpha * (v_new_[i] - v_rig);
    alpha_new_[i] = m_i - alpha * (w_new_[i] - spin);
  });
  const Eigen::Vector3d rate = rate_hub * Eigen::Vector3d::UnitY();
  for (int n : slaved_nodes_) {
    const auto i = static_cast<std::size_t>(n);
    const Eigen::Vector3d r = model.nodes_m[i] + state.displacement_m[i] - axle_m_;
    v_new_[i] = spin.cross(r);
    w_new_[i] = spin;
    a_new_[i] = rate.cross(r) + spin.cross(spin.cross(r));
    alpha_new_[i] = rate;
  }
}

void ExplicitIntegrator::Tally(const ShellState& state, double omega_hub, double* kinetic_J,
                               double* power_W) const {
  const ShellModel& model = *cr_->model;
  const double alpha = options_.mass_damping_per_s, beta = options_.stiffness_damping_s;
  const Eigen::Vector3d spin = omega_hub * Eigen::Vector3d::UnitY();
  double kinetic = 0.5 * hub_.rotary_inertia_kg_m2 * omega_hub * omega_hub, power = 0.0;
  for (int n : free_nodes_) {  // serial, node order: thread-count independent
    const auto i = static_cast<std::size_t>(n);
    const double m = mass_->translational_kg[i], inertia = mass_->rotary_kg_m2[i];
    kinetic += 0.5 * (m * v_new_[i].squaredNorm() + inertia * w_new_[i].squaredNorm());
    if (alpha > 0.0) {  // the hub takes the reaction, so only the relative motion dissipates
      const Eigen::Vector3d v_rig =
          spin.cross(model.nodes_m[i] + state.displacement_m[i] - axle_m_);
      power += alpha *
               (m * (v_new_[i] - v_rig).squaredNorm() + inertia * (w_new_[i] - spin).squaredNorm());
    }
  }
  if (beta > 0.0) {
    for (std::size_t i = 0; i < v_new_.size(); ++i) {
      const auto k = static_cast<Eigen::Index>(kDofsPerNode * i);
      power += beta * (kv_.segment<3>(k).dot(v_new_[i]) + kv_.segment<3>(k + 3).dot(w_new_[i]));
    }
  }
  *kinetic_J = kinetic;
  *power_W = power;
}

void ExplicitIntegrator::CommitNewKinematics() {
  std::swap(v_, v_new_);
  std::swap(w_, w_new_);
  std::swap(a_, a_new_);
  std::swap(alpha_, alpha_new_);
  std::swap(force_, force_new_);
  std::swap(pressure_, pressure_new_);
  std::swap(callback_, callback_new_);
}

void ExplicitIntegrator::Step() {
  const Clock::time_point start = Clock::now();
  const double h = dt_s_;
  const int step = step_ + 1;
  const double t1 = step * h;
  const HubMotion& hub = problem_.hub;
  // Hub: ω at n + ½ and the new angle (midpoint rule for a prescribed ω(t)).
  double omega_half = 0.0;
  if (hub.mode == HubMode::kPrescribed) {
    omega_half = hub.angular_velocity_rad_s(time_s_ + 0.5 * h);
  } else if (hub.mode == HubMode::kFree) {
    omega_half = hub_.angular_velocity_rad_s + 0.5 * h * hub_.angular_acceleration_rad_s2;
  }
  const double angle1 = hub_.angle_rad + h * omega_half;
  // Half kick and drift of the free nodes; the hub and the beads placed exactly.
  ForEachNode(free_nodes_, [&](std::size_t i) {
    v_half_[i] = v_[i] + 0.5 * h * a_[i];
    w_half_[i] = w_[i] + 0.5 * h * alpha_[i];
    trial_.displacement_m[i] = state_.displacement_m[i] + h * v_half_[i];
    trial_.rotation[i] = RotationMatrix(h * w_half_[i]) * state_.rotation[i];
  });
  PlaceHub(angle1, &trial_);
  SlavedVelocities(trial_, omega_half, &v_half_, &w_half_);
  double update_s = Seconds(start);

  const double strain_J = EvaluateForces(trial_, v_half_, w_half_, omega_half, t1, step);

  Clock::time_point tail = Clock::now();
  const double bead_moment = BeadMoment(trial_);
  // The reaction of the mass damping on the hub, from the half-step velocities (explicit).
  const double damping_moment = DampingMoment(trial_, omega_half);
  double omega1 = 0.0, rate1 = 0.0, torque1 = 0.0;
  if (hub.mode == HubMode::kFree) {
    torque1 = hub.torque_N_m ? hub.torque_N_m(t1) : 0.0;
    rate1 = (torque1 + bead_moment + damping_moment) / hub_.rotary_inertia_kg_m2;
    omega1 = omega_half + 0.5 * h * rate1;
  } else if (hub.mode == HubMode::kPrescribed) {
    omega1 = hub.angular_velocity_rad_s(t1);
    rate1 =
        (hub.angular_velocity_rad_s(t1 + 0.5 * h) - hub.angular_velocity_rad_s(t1 - 0.5 * h)) / h;
    torque1 = hub_.rotary_inertia_kg_m2 * rate1 - bead_moment - damping_moment;
  }
  Kick(trial_, 0.5 * h, omega1, rate1);
  double kinetic_J = 0.0, power_W = 0.0;
  Tally(trial_, omega1, &kinetic_J, &power_W);
  if (!std::isfinite(kinetic_J + power_W + torque1)) {
    Fail(step, t1, "the velocities or the hub torque are not finite");
  }
  // Trapezoidal work of the pressure and callback forces over the step's increments.
  double pressure_work = 0.0, callback_work = 0.0;
  const Eigen::Vector3d turn = (angle1 - hub_.angle_rad) * Eigen::Vector3d::UnitY();
  const bool has_callback = static_cast<bool>(problem_.contact);
  for (int n = 0; n < nodes_; ++n) {
    const auto i = static_cast<std::size_t>(n);
    const auto k = static_cast<Eigen::Index>(kDofsPerNode * i);
    const Eigen::Vector3d du = trial_.displacement_m[i] - state_.displacement_m[i];
    if (!problem_.pressures.empty()) {
      pressure_work += 0.5 * (pressure_.segment<3>(k) + pressure_new_.segment<3>(k)).dot(du);
    }
    if (has_callback) {
      Eigen::Vector3d dtheta = Eigen::Vector3d::Zero();  // fixed nodes
      if (free_[i]) dtheta = h * w_half_[i];
      if (slaved_[i]) dtheta = turn;
      callback_work +=
          0.5 * ((callback_.segment<3>(k) + callback_new_.segment<3>(k)).dot(du) +
                 (callback_.segment<3>(k + 3) + callback_new_.segment<3>(k + 3)).dot(dtheta));
    }
  }
  // Commit.
  std::swap(state_, trial_);
  CommitNewKinematics();
  energies_.hub_work_J += 0.5 * (hub_.torque_N_m + torque1) * (angle1 - hub_.angle_rad);
  energies_.pressure_work_J += pressure_work;
  energies_.callback_work_J += callback_work;
  energies_.damping_J += 0.5 * h * (damping_power_W_ + power_W);
  energies_.kinetic_J = kinetic_J;
  energies_.strain_J = strain_J;
  damping_power_W_ = power_W;
  hub_.angle_rad = angle1;
  hub_.angular_velocity_rad_s = omega1;
  hub_.angular_acceleration_rad_s2 = rate1;
  hub_.torque_N_m = torque1;
  hub_.bead_moment_N_m = bead_moment;
  hub_.damping_moment_N_m = damping_moment;
  time_s_ = t1;
  step_ = step;
  const double total = kinetic_J + strain_J;
  max_energy_J_ = std::max(max_energy_J_, total);
  const double imbalance = total - initial_energy_J_ - energies_.pressure_work_J -
                           energies_.callback_work_J - energies_.hub_work_J + energies_.damping_J;
  max_imbalance_J_ = std::max(max_imbalance_J_, std::abs(imbalance));
  energies_.balance_error = max_energy_J_ > 0.0 ? std::abs(imbalance) / max_energy_J_ : 0.0;
  summary_.max_balance_error = max_energy_J_ > 0.0 ? max_imbalance_J_ / max_energy_J_ : 0.0;
  summary_.steps = step_;
  update_s += Seconds(tail);
  summary_.update_s += update_s;
  summary_.total_s += Seconds(start);
}

void ExplicitIntegrator::Run(int steps, const Observer& observer) {
  for (int k = 0; k < steps; ++k) {
    Step();
    if (observer) observer(*this);
  }
}

double ExplicitIntegrator::AngularMomentumY() const {
  const ShellModel& model = *cr_->model;
  double l = hub_.rotary_inertia_kg_m2 * hub_.angular_velocity_rad_s;
  for (int n : free_nodes_) {
    const auto i = static_cast<std::size_t>(n);
    const Eigen::Vector3d r = model.nodes_m[i] + state_.displacement_m[i] - axle_m_;
    l += mass_->translational_kg[i] * r.cross(v_[i]).y() + mass_->rotary_kg_m2[i] * w_[i].y();
  }
  return l;
}

}  // namespace tpn::structure
