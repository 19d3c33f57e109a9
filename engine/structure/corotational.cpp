// Co-rotational shell kinematics, forces and tangent; the formulation is in corotational.hpp.
#include "structure/corotational.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <Eigen/Geometry>
#include <unsupported/Eigen/AutoDiff>

#include "core/error.hpp"
#include "structure/geometric_stiffness.hpp"
#include "structure/stress_resultants.hpp"

namespace tpn::structure {
namespace {

// Forward-mode AD over the 24 nodal increments of an element.
using Ad = Eigen::AutoDiffScalar<Eigen::Matrix<double, kElementDofs, 1>>;
template <typename T>
using Vec3 = Eigen::Matrix<T, 3, 1>;
template <typename T>
using Mat3 = Eigen::Matrix<T, 3, 3>;

double Value(double x) {
  return x;
}
double Value(const Ad& x) {
  return x.value();
}

// The element frame of ComputeElementFrame (columns e1, e2, e3), for any scalar.
template <typename T>
Mat3<T> FrameOf(const std::array<Vec3<T>, 4>& x) {
  using std::sqrt;
  const Vec3<T> d1 = x[2] - x[0];
  const Vec3<T> d2 = x[3] - x[1];
  const Vec3<T> n = d1.cross(d2);
  const T n2 = n.squaredNorm();
  if (!(Value(n2) > 1e-24 * Value(d1.squaredNorm()) * Value(d2.squaredNorm()))) {
    throw core::NumericalError(
        "co-rotational shell: an element degenerated (its diagonals became parallel)");
  }
  const Vec3<T> e3 = n / sqrt(n2);
  const Vec3<T> g1 = (x[1] + x[2] - x[0] - x[3]) * T(0.25);
  const Vec3<T> p = g1 - e3 * g1.dot(e3);
  const Vec3<T> e1 = p / sqrt(p.squaredNorm());
  Mat3<T> t;
  t.col(0) = e1;
  t.col(1) = e3.cross(e1);
  t.col(2) = e3;
  return t;
}

// θ = log(R) for a rotation of less than 90° (the deformational rotation of a node against its
// element), differentiable through θ = 0: with v = ½ vee(R − Rᵀ) = sin φ · axis and
// c = ½(tr R − 1) = cos φ, θ = (φ / sin φ) v, φ = atan2(|v|, c); near 0 the series
// φ/sin φ = asin(s)/s = 1 + s²/6 + 3s⁴/40 (s = sin φ) keeps the derivative exact.
template <typename T>
Vec3<T> SmallRotationLog(const Mat3<T>& r) {
  using std::atan2;
  using std::sqrt;
  const Vec3<T> v(T(0.5) * (r(2, 1) - r(1, 2)), T(0.5) * (r(0, 2) - r(2, 0)),
                  T(0.5) * (r(1, 0) - r(0, 1)));
  const T c = T(0.5) * (r.trace() - T(1));
  if (!(Value(c) > 0)) {
    throw core::NumericalError(
        "co-rotational shell: a node rotated by more than 90° against its element (the mesh is "
        "far too coarse for the deformation, or the solution diverged)");
  }
  const T s2 = v.squaredNorm();
  if (Value(s2) < 1e-8) return v * (T(1) + s2 / T(6) + s2 * s2 * T(3.0 / 40.0));
  const T s = sqrt(s2);
  return v * (atan2(s, c) / s);
}

// Adjoint of SmallRotationLog: M̄ = ∂(θ̄ · log M)/∂M for a given θ̄ (same two branches).
// θ = g v with g(s², c) = φ/s (series 1 + s²/6 + 3s⁴/40 near 0); v̄ = g θ̄ + 2 (θ̄·v) ∂g/∂s² v,
// c̄ = (θ̄·v) ∂g/∂c, and v = ½ vee(M − Mᵀ), c = ½(tr M − 1) give M̄ = ½ [v̄]× + ½ c̄ I.
Mat3<double> SmallRotationLogAdjoint(const Mat3<double>& r, const Vec3<double>& theta_bar) {
  const Vec3<double> v(0.5 * (r(2, 1) - r(1, 2)), 0.5 * (r(0, 2) - r(2, 0)),
                       0.5 * (r(1, 0) - r(0, 1)));
  const double c = 0.5 * (r.trace() - 1.0);
  const double s2 = v.squaredNorm();
  double g = 0, dg_ds2 = 0, dg_dc = 0;
  if (s2 < 1e-8) {
    g = 1.0 + s2 / 6.0 + s2 * s2 * (3.0 / 40.0);
    dg_ds2 = 1.0 / 6.0 + s2 * (3.0 / 20.0);
  } else {
    // φ = atan2(s, c): ∂φ/∂s = c/h, ∂φ/∂c = −s/h, h = s² + c² (1 for an exact rotation).
    const double s = std::sqrt(s2);
    const double h = s2 + c * c;
    g = std::atan2(s, c) / s;
    dg_ds2 = (c / h - g) / (2.0 * s2);
    dg_dc = -1.0 / h;
  }
  const double g_bar = theta_bar.dot(v);
  const Vec3<double> v_bar = g * theta_bar + (2.0 * g_bar * dg_ds2) * v;
  const double c_bar = g_bar * dg_dc;
  Mat3<double> m_bar;
  m_bar << c_bar, -v_bar(2), v_bar(1), v_bar(2), c_bar, -v_bar(0), -v_bar(1), v_bar(0), c_bar;
  return 0.5 * m_bar;
}

// Adjoint of FrameOf: adds ∂(tr(T̄ᵀ T))/∂x_i to x_bar[i] for the frame T = FrameOf(x).
void FrameAdjoint(const std::array<Vec3<double>, 4>& x, const Mat3<double>& t,
                  const Mat3<double>& t_bar, std::array<Vec3<double>, 4>& x_bar) {
  const Vec3<double> d1 = x[2] - x[0];
  const Vec3<double> d2 = x[3] - x[1];
  const Vec3<double> n = d1.cross(d2);
  const Vec3<double> g1 = (x[1] + x[2] - x[0] - x[3]) * 0.25;
  const Vec3<double> e1 = t.col(0), e3 = t.col(2);
  const double p_norm = (g1 - e3 * g1.dot(e3)).norm();
  // e2 = e3 × e1.
  const Vec3<double> e1_bar = t_bar.col(0) + t_bar.col(1).cross(e3);
  Vec3<double> e3_bar = t_bar.col(2) + e1.cross(t_bar.col(1));
  // e1 = p/|p|, p = g1 − e3 (g1·e3).
  const Vec3<double> p_bar = (e1_bar - e1 * e1.dot(e1_bar)) / p_norm;
  const Vec3<double> g1_bar = p_bar - e3 * e3.dot(p_bar);
  e3_bar -= g1.dot(e3) * p_bar + e3.dot(p_bar) * g1;
  // e3 = n/|n|, n = d1 × d2.
  const Vec3<double> n_bar = (e3_bar - e3 * e3.dot(e3_bar)) / n.norm();
  const Vec3<double> d1_bar = d2.cross(n_bar);
  const Vec3<double> d2_bar = n_bar.cross(d1);
  x_bar[0] -= d1_bar + 0.25 * g1_bar;
  x_bar[1] += 0.25 * g1_bar - d2_bar;
  x_bar[2] += d1_bar + 0.25 * g1_bar;
  x_bar[3] += d2_bar - 0.25 * g1_bar;
}

Mat3<Ad> Skew(const Vec3<Ad>& w) {
  Mat3<Ad> m;
  m << Ad(0), -w(2), w(1), w(2), Ad(0), -w(0), -w(1), w(0), Ad(0);
  return m;
}

void ThrowStateMismatch(const ShellModel& model, const ShellState& state) {
  core::InputErrorInfo info;
  info.key = "shell state";
  info.value = fmt::format("{} displacements, {} rotations", state.displacement_m.size(),
                           state.rotation.size());
  info.problem = "the state does not match the model";
  info.accepted = fmt::format("{} of each (one per node)", model.nodes_m.size());
  throw core::InputError(info);
}

}  // namespace

ShellState ShellState::AtRest(int nodes) {
  ShellState s;
  s.displacement_m.assign(static_cast<std::size_t>(nodes), Eigen::Vector3d::Zero());
  s.rotation.assign(static_cast<std::size_t>(nodes), Eigen::Matrix3d::Identity());
  return s;
}

void ShellState::Apply(const Eigen::VectorXd& increment) {
  for (std::size_t i = 0; i < displacement_m.size(); ++i) {
    const auto k = static_cast<Eigen::Index>(kDofsPerNode * i);
    displacement_m[i] += increment.segment<3>(k);
    rotation[i] = RotationMatrix(increment.segment<3>(k + 3)) * rotation[i];
  }
}

std::vector<Eigen::Vector3d> ShellState::Positions(const ShellModel& model) const {
  std::vector<Eigen::Vector3d> x(model.nodes_m.size());
  for (std::size_t i = 0; i < x.size(); ++i) x[i] = model.nodes_m[i] + displacement_m[i];
  return x;
}

Eigen::VectorXd ShellState::AsVector() const {
  Eigen::VectorXd v(kDofsPerNode * static_cast<Eigen::Index>(displacement_m.size()));
  for (std::size_t i = 0; i < displacement_m.size(); ++i) {
    const auto k = static_cast<Eigen::Index>(kDofsPerNode * i);
    v.segment<3>(k) = displacement_m[i];
    v.segment<3>(k + 3) = RotationVector(rotation[i]);
  }
  return v;
}

Eigen::Vector3d RotationVector(const Eigen::Matrix3d& rotation) {
  const Eigen::AngleAxisd aa(rotation);
  return aa.angle() * aa.axis();
}

Eigen::Matrix3d CrossProductMatrix(const Eigen::Vector3d& v) {
  Eigen::Matrix3d m;
  m << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return m;
}

Eigen::Matrix3d RotationMatrix(const Eigen::Vector3d& rotation_vector) {
  const double angle = rotation_vector.norm();
  if (angle == 0.0) return Eigen::Matrix3d::Identity();
  return Eigen::AngleAxisd(angle, rotation_vector / angle).toRotationMatrix();
}

CorotationalModel MakeCorotationalModel(const ShellModel& model, const AssemblyOptions& options) {
  std::string why;
  if (!options.IsValid(&why) || !model.IsValid(&why)) {
    core::InputErrorInfo info;
    info.problem = why;
    throw core::InputError(info);
  }
  CorotationalModel cr;
  cr.model = &model;
  const int ne = static_cast<int>(model.quads.size());
  cr.rest_stiffness.resize(static_cast<std::size_t>(ne));
  cr.membrane_resultant.resize(static_cast<std::size_t>(ne));
  tbb::parallel_for(
      tbb::blocked_range<int>(0, ne, static_cast<std::size_t>(options.grain_size)),
      [&](const tbb::blocked_range<int>& r) {
        for (int e = r.begin(); e != r.end(); ++e) {
          const auto slot = static_cast<std::size_t>(e);
          const ElementNodes x = model.ElementCoordinates(e);
          const auto& section =
              model.sections[static_cast<std::size_t>(model.section_of_element[slot])];
          cr.rest_stiffness[slot] = ShellStiffness(x, section, options.element);
          for (int k = 0; k < kElementDofs; ++k) {
            cr.membrane_resultant[slot].col(k) =
                ElementMembraneResultants(x, section, ElementVector::Unit(k));
          }
        }
      });
  return cr;
}

ElementDeformation CorotationalDeformation(const ElementNodes& rest, const ElementNodes& current,
                                           const std::array<Eigen::Matrix3d, 4>& rotations) {
  std::array<Vec3<double>, 4> x0{};
  std::array<Vec3<Ad>, 4> x{};
  Vec3<double> c0 = Vec3<double>::Zero();
  Vec3<Ad> c = Vec3<Ad>::Zero();
  for (int i = 0; i < 4; ++i) {
    x0[i] = rest[i];
    c0 += 0.25 * rest[i];
    for (int k = 0; k < 3; ++k) x[i](k) = Ad(current[i](k), kElementDofs, kDofsPerNode * i + k);
    c += x[i] * Ad(0.25);
  }
  const Mat3<Ad> q = FrameOf(x0).cast<Ad>() * FrameOf(x).transpose();  // Q = T0 Tᵀ
  ElementDeformation out;
  for (int i = 0; i < 4; ++i) {
    const Vec3<Ad> du = q * (x[i] - c) - (x0[i] - c0).cast<Ad>();
    // R_i(δω) = exp([δω]×) R_i; to first order (all J needs) exp([δω]×) = I + [δω]×.
    Vec3<Ad> spin;
    for (int k = 0; k < 3; ++k) spin(k) = Ad(0.0, kElementDofs, kDofsPerNode * i + 3 + k);
    const Mat3<Ad> r = (Mat3<Ad>::Identity() + Skew(spin)) * rotations[i].cast<Ad>();
    const Vec3<Ad> dtheta = SmallRotationLog<Ad>(q * r);
    for (int k = 0; k < 3; ++k) {
      out.d(kDofsPerNode * i + k) = du(k).value();
      out.jacobian.row(kDofsPerNode * i + k) = du(k).derivatives().transpose();
      out.d(kDofsPerNode * i + 3 + k) = dtheta(k).value();
      out.jacobian.row(kDofsPerNode * i + 3 + k) = dtheta(k).derivatives().transpose();
    }
  }
  return out;
}

ElementForce CorotationalElementForce(const ElementNodes& rest, const ElementNodes& current,
                                      const std::array<Eigen::Matrix3d, 4>& rotations,
                                      const ElementMatrix& k0) {
  // Forward: d exactly as CorotationalDeformation computes its value.
  std::array<Vec3<double>, 4> x0{}, x{}, arm{};
  Vec3<double> c0 = Vec3<double>::Zero(), c = Vec3<double>::Zero();
  for (int i = 0; i < 4; ++i) {
    x0[i] = rest[i];
    x[i] = current[i];
    c0 += 0.25 * rest[i];
    c += x[i] * 0.25;
  }
  const Mat3<double> t0 = FrameOf(x0), t = FrameOf(x);
  const Mat3<double> q = t0 * t.transpose();
  std::array<Mat3<double>, 4> m{};
  ElementForce out;
  for (int i = 0; i < 4; ++i) {
    arm[i] = x[i] - c;
    m[i] = q * rotations[i];
    out.d.segment<3>(kDofsPerNode * i) = q * arm[i] - (x0[i] - c0);
    out.d.segment<3>(kDofsPerNode * i + 3) = SmallRotationLog<double>(m[i]);
  }
  const ElementVector lambda = k0 * out.d;
  out.energy_J = 0.5 * out.d.dot(lambda);

  // Backward with λ = K0 d: f = Jᵀ λ = ∂(λᵀ d)/∂q at q = 0 (file comment).
  Mat3<double> q_bar = Mat3<double>::Zero();
  std::array<Vec3<double>, 4> x_bar{};
  Vec3<double> c_bar = Vec3<double>::Zero();
  for (int i = 0; i < 4; ++i) {
    const Vec3<double> lambda_u = lambda.segment<3>(kDofsPerNode * i);
    // d_u,i = Q (x_i − c) − (X_i − c0).
    x_bar[i] = q.transpose() * lambda_u;
    c_bar -= x_bar[i];
    q_bar += lambda_u * arm[i].transpose();
    // d_θ,i = log(M_i), M_i = Q (I + [δω_i]×) R_i: M̄ reaches Q as M̄ Rᵢᵀ and the spin through
    // tr(M̄ᵀ Q [δω]× R_i) = tr(A [δω]×), A = R_i M̄ᵀ Q, i.e. ω̄ = (A12 − A21, A20 − A02, A01 − A10).
    const Mat3<double> m_bar =
        SmallRotationLogAdjoint(m[i], lambda.segment<3>(kDofsPerNode * i + 3));
    q_bar += m_bar * rotations[i].transpose();
    const Mat3<double> a = rotations[i] * m_bar.transpose() * q;
    out.force.segment<3>(kDofsPerNode * i + 3) =
        Vec3<double>(a(1, 2) - a(2, 1), a(2, 0) - a(0, 2), a(0, 1) - a(1, 0));
  }
  for (int i = 0; i < 4; ++i) x_bar[i] += 0.25 * c_bar;
  // Q = T0 Tᵀ: T̄ = Q̄ᵀ T0.
  FrameAdjoint(x, t, q_bar.transpose() * t0, x_bar);
  for (int i = 0; i < 4; ++i) out.force.segment<3>(kDofsPerNode * i) = x_bar[i];
  return out;
}

namespace {

// G = Σ_k λ_k ∂²d_k/∂q² of one element by one-sided differences of Jᵀλ (file comment).
ElementMatrix ConsistentGeometricPart(const ElementNodes& rest, const ElementNodes& current,
                                      const std::array<Eigen::Matrix3d, 4>& rotations,
                                      const ElementMatrix& jacobian, const ElementVector& lambda) {
  const ElementVector base = jacobian.transpose() * lambda;
  const double size_m =
      std::max((current[2] - current[0]).norm(), (current[3] - current[1]).norm());
  const double h_translation_m = 1e-7 * size_m, h_rotation_rad = 1e-7;
  ElementMatrix g;
  for (int j = 0; j < kElementDofs; ++j) {
    const int node = j / kDofsPerNode, component = j % kDofsPerNode;
    ElementNodes x = current;
    std::array<Eigen::Matrix3d, 4> r = rotations;
    double h = h_translation_m;
    if (component < 3) {
      x[node](component) += h;
    } else {
      h = h_rotation_rad;
      r[node] = RotationMatrix(h * Eigen::Vector3d::Unit(component - 3)) * r[node];
    }
    const ElementDeformation moved = CorotationalDeformation(rest, x, r);
    g.col(j) = (moved.jacobian.transpose() * lambda - base) / h;
  }
  return 0.5 * (g + g.transpose());
}

// K_t of one element from its AD Jacobian (file comment), λ = K0 d and its resultants N.
ElementMatrix ElementTangent(const ElementNodes& rest, const ElementNodes& current,
                             const std::array<Eigen::Matrix3d, 4>& rotations,
                             const ElementMatrix& k0, const ElementDeformation& def,
                             const ElementVector& lambda, const Eigen::Vector3d& resultants,
                             Tangent tangent) {
  ElementMatrix kt = def.jacobian.transpose() * k0 * def.jacobian;
  if (tangent == Tangent::kConsistent) {
    kt += ConsistentGeometricPart(rest, current, rotations, def.jacobian, lambda);
    return kt;
  }
  const Eigen::Matrix4d g = ElementGeometricStiffness(current, resultants);
  for (int a = 0; a < 4; ++a) {
    for (int b = 0; b < 4; ++b) {
      kt.block<3, 3>(kDofsPerNode * a, kDofsPerNode * b) += g(a, b) * Eigen::Matrix3d::Identity();
    }
  }
  return kt;
}

}  // namespace

InternalForces CorotationalInternalForces(const CorotationalModel& cr, const ShellState& state,
                                          Tangent tangent) {
  const bool want_tangent = tangent != Tangent::kNone;
  const ShellModel& model = *cr.model;
  if (state.displacement_m.size() != model.nodes_m.size() ||
      state.rotation.size() != model.nodes_m.size()) {
    ThrowStateMismatch(model, state);
  }
  const int ne = static_cast<int>(model.quads.size());
  InternalForces result;
  result.resultants.resize(static_cast<std::size_t>(ne));
  // Per-element slots, allocated per call: ≈ 15 µs of the ≈ 2.5 ms on the standard tire, so not
  // worth a pool kept across calls and the guard it would need against concurrent or nested ones.
  std::vector<ElementVector> forces(static_cast<std::size_t>(ne));
  std::vector<double> energies_J(static_cast<std::size_t>(ne));
  std::vector<ElementMatrix> tangents(want_tangent ? static_cast<std::size_t>(ne) : 0);
  tbb::parallel_for(tbb::blocked_range<int>(0, ne, 64), [&](const tbb::blocked_range<int>& r) {
    for (int e = r.begin(); e != r.end(); ++e) {
      const auto slot = static_cast<std::size_t>(e);
      const auto& quad = model.quads[slot];
      const ElementNodes rest = model.ElementCoordinates(e);
      ElementNodes current;
      std::array<Eigen::Matrix3d, 4> rotations;
      for (int a = 0; a < 4; ++a) {
        const auto n = static_cast<std::size_t>(quad[a]);
        current[a] = rest[a] + state.displacement_m[n];
        rotations[a] = state.rotation[n];
      }
      const ElementMatrix& k0 = cr.rest_stiffness[slot];
      const auto& section =
          model.sections[static_cast<std::size_t>(model.section_of_element[slot])];
      if (!want_tangent) {
        // Force only: the adjoint pass, no Jacobian.
        const ElementForce ef = CorotationalElementForce(rest, current, rotations, k0);
        forces[slot] = ef.force;
        energies_J[slot] = ef.energy_J;
        result.resultants[slot] = cr.membrane_resultant.empty()
                                      ? ElementMembraneResultants(rest, section, ef.d)
                                      : Eigen::Vector3d(cr.membrane_resultant[slot] * ef.d);
        continue;
      }
      const ElementDeformation def = CorotationalDeformation(rest, current, rotations);
      const ElementVector kd = k0 * def.d;
      forces[slot] = def.jacobian.transpose() * kd;
      energies_J[slot] = 0.5 * def.d.dot(kd);
      result.resultants[slot] = ElementMembraneResultants(rest, section, def.d);
      tangents[slot] =
          ElementTangent(rest, current, rotations, k0, def, kd, result.resultants[slot], tangent);
    }
  });

  result.force = Eigen::VectorXd::Zero(model.DofCount());
  for (int e = 0; e < ne; ++e) {
    const auto slot = static_cast<std::size_t>(e);
    const auto& quad = model.quads[slot];
    for (int a = 0; a < 4; ++a) {
      result.force.segment<kDofsPerNode>(GlobalDof(quad[a], 0)) +=
          forces[slot].segment<kDofsPerNode>(kDofsPerNode * a);
    }
    result.strain_energy_J += energies_J[slot];
  }
  if (!result.force.allFinite()) {
    throw core::NumericalError(
        "co-rotational shell: the internal force is not finite (NaN or Inf in the state)");
  }
  if (want_tangent) result.tangent = ScatterElementMatrices(model, tangents);
  return result;
}

}  // namespace tpn::structure
