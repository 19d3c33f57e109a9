// The co-rotational (large-rotation, small-strain) form of the shell element (issue 3: "a
// co-rotational … formulation so that the rolling tire's rigid rotation is exact").
//
// Choice: the element-independent co-rotational (EICR) idea of Rankin & Nour-Omid (1988) and
// Felippa & Haugen (2005, Comput. Methods Appl. Mech. Engrg 194, 2285–2335): each element carries
// a frame that follows its nodes; what the frame does not follow is the deformation, small even
// when the rotation is not (a rolling tire turns by many revolutions while its strains stay at a
// few per cent), and the linear element of shell_element.hpp is applied to it unchanged.
//
// State. Node i has its position x_i = X_i + u_i and a rotation matrix R_i (the orientation of its
// director triad, I at rest), updated multiplicatively: R_i ← exp([Δθ_i]×) R_i for a spin
// increment Δθ_i in global axes (Simo & Vu-Quoc 1986). The Newton DOFs are the 6 increments
// (Δu_i, Δθ_i) per node, so a nodal moment is conjugate to a spin as in the linear element.
//
// Deformation of an element (nodes X at rest, x now). Its frame T (columns e1, e2, e3) is that of
// ComputeElementFrame — e3 along the cross product of the diagonals, e1 the mean ξ-direction
// projected — evaluated on X (T0) and on x (T). Q = T0 Tᵀ turns the current element back to its
// rest orientation; the deformational DOFs, in the global axes of the rest configuration, are
//   d_u,i = Q (x_i − c) − (X_i − c0),   d_θ,i = log(Q R_i)          (c, c0 the centroids),
// and the element's strain energy is E = ½ dᵀ K0 d with K0 = ShellStiffness(X) (the linear element
// at rest, 24 × 24). E is invariant under any rigid motion of the element by construction (a rigid
// rotation S gives T = S T0, R_i = S R_i0 … d unchanged), so rigid rotations, however large, cost
// no energy and produce no force: the property the rolling tire needs.
//
// Internal force and tangent. With J = ∂d/∂q (24 × 24, q the element's nodal increments) the
// internal force is the exact gradient f = Jᵀ K0 d; for the tangents J is computed by forward
// automatic differentiation of d(q) at q = 0 (Eigen's AutoDiffScalar), so it is exact to round-off
// and no hand-derived spin-fitter/projector matrices are needed (the force alone takes the adjoint
// pass below). Two tangents are offered:
//   kConsistent     K_t = Jᵀ K0 J + G,  G = Σ_k (K0 d)_k ∂²d_k/∂q², the exact linearisation of f.
//                   G is formed per element by one-sided differences of the exact Jᵀ λ with
//                   λ = K0 d frozen (24 extra Jacobians per element, steps 1e-7 of the element
//                   size and 1e-7 rad): only the small geometric part carries the O(h) difference
//                   error (~1e-7 of it), the material part stays exact. Symmetrised per element
//                   (the antisymmetric part of a spin Hessian vanishes at equilibrium). This is
//                   the tangent that natural modes about a pre-stressed state need: on the quick
//                   tire mesh the initial-stress tangent below puts the inflated (n, 0) modes
//                   3–5 % too high, this one matches the finite-difference Hessian of the whole
//                   model (tests/unit/structure/corotational_test.cpp).
//   kInitialStress  K_t = Jᵀ K0 J + K_σ(N), the classical initial-stress matrix of the element's
//                   membrane resultants N(d) (geometric_stiffness.hpp) in place of G: cheaper
//                   (no extra Jacobians) and enough for Newton iterations, which then converge at a
//                   fast linear rate instead of quadratically; the equilibrium found is the same
//                   because the force is exact.
// Force alone (Tangent::kNone, every explicit time step) without J. Forming J by forward AD
// carries 24 derivative directions through every operation (≈ 15 µs per element); the force needs
// only the one product Jᵀλ, λ = K0 d, which is the gradient of the scalar λᵀd(q) with λ frozen.
// Choice: reverse-mode differentiation written by hand (Griewank & Walther, Evaluating
// Derivatives, 2nd ed., SIAM 2008, ch. 3: the gradient of a scalar in one backward sweep at a
// small multiple of the cost of evaluating it), through exactly the operations of d(q) above. The
// alternative, the EICR projector form f = Pᵀ Hᵀ K0 d (Felippa & Haugen 2005), needs the
// spin-lever matrix of the frame, which depends on how the frame is defined (they derive it for
// their own frames, not for this diagonal-cross-product / projected-mean-ξ one), and the H(θ) of
// this d_θ; the adjoint of this file's own d(q) carries both implicitly, so it equals the AD force
// to round-off by construction, with nothing separately derived to get wrong. The backward pass
// (CorotationalElementForce), with ·̄ the adjoint of a quantity (∂(λᵀd)/∂·):
//   translations   d_u,i = Q (x_i − c) − (X_i − c0): x̄_j += Qᵀλ_u,j − ¼ Σ_i Qᵀλ_u,i (c the mean
//                  of the x_i), Q̄ += λ_u,i (x_i − c)ᵀ;
//   rotations      d_θ,i = log M_i, M_i = Q (I + [δω_i]×) R_i: θ = g v, v = ½ vee(M − Mᵀ),
//                  c = ½(tr M − 1), g = atan2(s, c)/s (s = |v|; its series near 0), so
//                  v̄ = g λ_θ,i + 2 (λ_θ,i·v) ∂g/∂s² v, c̄ = (λ_θ,i·v) ∂g/∂c, M̄ = ½[v̄]× + ½c̄ I;
//                  then Q̄ += M̄ R_iᵀ and the nodal moment ω̄_i = −2 axial(R_i M̄ᵀ Q) (the spin
//                  enters as tr(M̄ᵀ Q [δω]× R_i));
//   frame          Q = T0 Tᵀ: T̄ = Q̄ᵀ T0; through e2 = e3 × e1, e1 = p/|p| (p = g1 − e3 (g1·e3),
//                  g1 the mean ξ-direction), e3 = n/|n| (n = d1 × d2, the diagonals) back to x̄_i.
// f = (x̄_i, ω̄_i) per node. Cost ≈ 0.5 µs per element, the same order as λ = K0 d itself, so the
// 24 × 24 product and the stream of the K0 (18 MB on the standard tire) now matter; the membrane
// resultants use a 3 × 24 matrix per element stored with K0 (CorotationalModel) in place of
// rebuilding the 24 × 24 rotation of ElementMembraneResultants. Equality with the AD force
// (tests/unit/structure/corotational_test.cpp): ≤ 1e-15 relative for the same d, ≤ 4e-13 against
// the AD path's own d under rotations of up to π (the round-off of d itself), 6e-14 of max |f| on
// the inflated quick tire. The tangents keep the AD Jacobian.
// Valid for: small strains and local rotations (|d_θ| ≲ 0.1 rad per element) with arbitrary rigid
// motion. Not included: the warping links of the element (ShellStiffness includes them in K0, the
// frame here uses the projected mean plane), the change of thickness, follower loads (those are in
// follower_pressure.hpp).
#pragma once

#include <array>
#include <vector>

#include <Eigen/Core>
#include <Eigen/SparseCore>

#include "structure/shell_model.hpp"

namespace tpn::structure {

// The configuration of a ShellModel: per node the displacement from the rest position and the
// rotation of its triad.
struct ShellState {
  std::vector<Eigen::Vector3d> displacement_m;  // u_i = x_i − X_i
  std::vector<Eigen::Matrix3d> rotation;        // R_i, orthogonal, I at rest

  // The undeformed state of `nodes` nodes.
  static ShellState AtRest(int nodes);
  [[nodiscard]] int NodeCount() const { return static_cast<int>(displacement_m.size()); }
  // Adds an increment over all 6·nodes DOFs: u_i += Δu_i, R_i ← exp([Δθ_i]×) R_i.
  void Apply(const Eigen::VectorXd& increment);
  // Current positions X_i + u_i of the model's nodes.
  [[nodiscard]] std::vector<Eigen::Vector3d> Positions(const ShellModel& model) const;
  // The 6·nodes vector [u_i, rotation vector log(R_i)] (for output and for comparison with a
  // linear solution; the rotation vectors are only additive for small rotations).
  [[nodiscard]] Eigen::VectorXd AsVector() const;
};

// Rotation vector θ of a rotation matrix (|θ| ≤ π), R = exp([θ]×).
Eigen::Vector3d RotationVector(const Eigen::Matrix3d& rotation);
// exp([θ]×) by Rodrigues' formula.
Eigen::Matrix3d RotationMatrix(const Eigen::Vector3d& rotation_vector);

// The cross-product matrix [v]×, [v]× w = v × w.
Eigen::Matrix3d CrossProductMatrix(const Eigen::Vector3d& v);

// The per-element data the co-rotational form reuses at every evaluation: K0 = ShellStiffness of
// the rest geometry, and the membrane resultants N = ElementMembraneResultants(X, section, d) as
// the 3 × 24 matrix of that linear map (its columns are the resultants of the unit vectors).
struct CorotationalModel {
  const ShellModel* model = nullptr;
  std::vector<ElementMatrix> rest_stiffness;  // K0 per element, global axes of the rest geometry
  // Per element, N/m per unit d; empty: ElementMembraneResultants is called at every evaluation.
  std::vector<Eigen::Matrix<double, 3, kElementDofs>> membrane_resultant;
};

// K0 of every element (parallel, oneTBB). Throws core::InputError for an invalid model or
// options, core::NumericalError for a degenerate element.
CorotationalModel MakeCorotationalModel(const ShellModel& model, const AssemblyOptions& options);

// One element's deformational DOFs d (24, see the file comment) and J = ∂d/∂q at the current state.
struct ElementDeformation {
  ElementVector d = ElementVector::Zero();
  ElementMatrix jacobian = ElementMatrix::Zero();
};
ElementDeformation CorotationalDeformation(const ElementNodes& rest, const ElementNodes& current,
                                           const std::array<Eigen::Matrix3d, 4>& rotations);

// d, E = ½ dᵀ K0 d and f = Jᵀ K0 d of one element without forming J: one backward (adjoint)
// pass through d(q) (file comment). Equal to CorotationalDeformation's Jᵀ K0 d to round-off.
struct ElementForce {
  ElementVector d = ElementVector::Zero();
  ElementVector force = ElementVector::Zero();
  double energy_J = 0.0;
};
ElementForce CorotationalElementForce(const ElementNodes& rest, const ElementNodes& current,
                                      const std::array<Eigen::Matrix3d, 4>& rotations,
                                      const ElementMatrix& k0);

struct InternalForces {
  Eigen::VectorXd force;                    // f_int = Σ_e Jᵀ K0 d, 6 per node, global
  Eigen::SparseMatrix<double> tangent;      // K_t (empty unless asked), pattern of K
  std::vector<Eigen::Vector3d> resultants;  // membrane (N11, N22, N12) per element, N/m
  double strain_energy_J = 0.0;             // Σ_e ½ dᵀ K0 d
};

enum class Tangent { kNone, kInitialStress, kConsistent };

// Internal force (and the tangent asked for, see the file comment) of the whole model at `state`;
// with Tangent::kNone by the adjoint pass (CorotationalElementForce), with a tangent from the AD
// Jacobian (the forces of the two agree to round-off).
// Elements in parallel into per-element slots, summed in element order: bit-identical for any
// thread count. Throws core::InputError if the state does not match the model, core::NumericalError
// for an element that degenerates (a node crossing a diagonal) or a non-finite result.
InternalForces CorotationalInternalForces(const CorotationalModel& cr, const ShellState& state,
                                          Tangent tangent);

}  // namespace tpn::structure
