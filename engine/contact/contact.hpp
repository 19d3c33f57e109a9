// Node-to-surface contact of the tire's outer surface with the rigid pavement (issue 4, thesis
// §3.4.3 Eq 3.28–3.31 and §5.2 Eq 5.1–5.4).
//
// Contact points. Each tire node i (beads excepted) carries a point of the OUTER surface,
//   x_c = x_i + o_i d_i,   d_i = R_i n_i,
// with o_i half the shell thickness, n_i the rest outward normal and R_i the node's rotation
// (corotational.hpp): the tread's face, not its mid-surface, touches the road (15 mm tread). A
// force F at x_c acts on the node as F and the moment o_i d_i × F (virtual work of δx_c = δu −
// o_i [d_i]× δθ).
//
// Gap (Eq 5.3–5.4). In the pavement frame (pavement/motion.hpp) the point is p = (x, y, z); with h
// the surface height and n its upward normal there, g = (z − h(x, y)) n_z: the distance to the
// surface along its normal to first order in the slope (exact on a plane, where x_t is the foot
// of the perpendicular). g > 0 open, g < 0 penetration.
//
// Normal law. The thesis's constraint function (Eq 5.1, ADINA) enforces g ≥ 0, λ ≥ 0, gλ = 0 with
// a Lagrange multiplier per node. tpn uses the equivalent penalty regularisation
//   λ = ε_N · max(−g, 0)        (pressure, Pa)
// which needs no extra unknowns in the explicit rolling run and keeps the static system symmetric.
// ε_N is not a free number: ContactOptions::penetration_ratio fixes the penetration at a pressure
// equal to the reference (the inflation pressure, about what a membrane tire's patch carries) as a
// fraction of the node spacing h = √(mean tributary area of the tread nodes):
//   ε_N = p_ref / (penetration_ratio · h).
// At 1 % (default) the standard mesh penetrates 0.15 mm at 190 kPa, two orders below the ~20 mm
// deflection; halving the ratio moves the footprint by less than its mesh error
// (tests/validation/footprint_test.cpp). It is stiff enough for the static solve and, being a
// spring of ε_N·A per node, far softer than the explicit step's bound (ω = √(ε_N A/m) ≈ 10⁴ rad/s
// against 2/Δt = 10⁵ rad/s).
//
// Friction (Eq 3.29, 5.2). Regularised Coulomb friction as an elastic-stick return map (Wriggers,
// "Computational Contact Mechanics", 2006, §5.2 and §10.3): each node in contact remembers its
// stick point a on the pavement (pavement frame, so it moves with the road); the trial traction
//   t_tr = −ε_T ξ,   ξ = P_T (p − a)  (the tangential offset from the stick point)
// sticks if |t_tr| ≤ μλ, otherwise slides: t = μλ t_tr/|t_tr| and a is moved along ξ so that
// |ξ| = μλ/ε_T. ε_T = tangential_ratio · ε_N (same spring scale: a stuck node lags 0.15 mm at
// the reference traction). This is Eq 5.2's regularisation: |τ| = |t|/(μλ) < 1 sticks with a
// small elastic slip, |τ| = 1 slides. A node entering contact sticks at the point of the road
// below where it was at the last accepted state (it comes down onto the road; in the explicit run
// that is one step earlier, in a static load increment the increment's start — and the stick
// spring then is the same in the force and in the tangent, which keeps Newton quadratic). The
// history (stick point, accumulated slip) is that of the last accepted state; EvaluateContact
// returns the trial history, the caller accepts it when the step converges.
//
// Tangent (for Newton): per node the 6×6 Gᵀ K G with G = [I, −o[d]×] and K = ε_N A n nᵀ + K_T,
// K_T = ε_T A P_T (stick) or μλA/|ξ_tr| (P_T − ξ̂ξ̂ᵀ) (slip); the non-symmetric coupling of the
// slip force to λ and the change of the director are left out (Newton then converges linearly).
//
// Where the law is applied (ContactOptions::face_points). At the nodes (face_points = 0, the
// classic node-to-surface contact), each node carries its tributary area A_i. On a rolling tire
// that makes the patch grow and shrink by one station's row of springs at a time: the total
// contact stiffness steps N times a revolution and the faceted tread hammers the road at the
// element-passing frequency N ω/2π (DESIGN.md §5 (e); 43 % F_z swing on the standard mesh). With
// face_points = n ≥ 1 the law is integrated over every tread face instead (segment-to-surface
// contact, Wriggers 2006 §9.2): the
// face's outer surface is the bilinear interpolation of its corners' outer points,
//   x_q = Σ_a N_a(ξ_q, η_q) x_c,a,
// sampled at the midpoints of an n × n split of the parent square, each with weight
// |J(ξ_q, η_q)| (2/n)² of the rest mid-surface (exact for the planar quads of mesh.hpp). Each
// point has its own friction history; its force F acts on corner a as N_a F and the moment
// N_a o_a d_a × F, and its tangent is Gᵀ K G with G = [N_a I, −N_a o_a [d_a]×]_a (3 × 24). A
// point enters the patch at a time of its own, n per element length: the stiffness then steps n
// times as often and 1/n as much (standard case, 0.25 + 0.25 revolution: F_z rms 281 → 116 N,
// CPX rear 115.3 → 103.1 dB(A); README). Faces whose corners are all more than h above the road are
// skipped (a point's gap on a plane is the N-weighted mean of its corners': never below theirs);
// their points' histories are cleared, and set again on the way down.
//
// Normal damping (dynamics only). The penalty spring and the tread's mass make an oscillator the
// constraint of Eq 5.1 does not have: on the standard mesh the tread bounces on it at ≈ 1.5 kHz,
// where the element passing's second harmonic (1 488 Hz at 70 km/h) drives it, and a stiffer
// penalty only moves it up to other harmonics (0.1 % penetration: to 4.5 kHz, F_z rms 118 →
// 269 N). The constraint's contact is inelastic (a point that lands stays on the road); the
// penalty comes near it by damping that oscillator critically: λ = ε_N (−g) + c_N (−ġ),
// c_N = 2 ζ_N √(ε_N μ) with μ the tread's mass per area (the lumped node mass over A_i,
// interpolated to the face points), ζ_N = 1 by default (SetNormalDamping), and λ ≥ 0 (a receding
// point is let go, never pulled). A landing point then rebounds with e⁻² = 0.14 of its speed (98 %
// of its energy gone; Schwager & Pöschel, Granular Matter 9, 2007), against 1 undamped. ġ is the
// change of the point's gap since the accepted history over the step (EvaluateContact's step_s), so
// a moving texture and the pavement's heave are in it; the static solve (step_s = 0) has none. It
// costs the explicit step nothing measurable: ω_c Δt ≈ 0.1 against the damped bound 2(√(1+ζ²) − ζ)
// = 0.83 at ζ = 1.
//
// Stresses: λ and t per node are forces per tributary area A (a quarter of each adjacent rest
// mid-surface quad), so Σ λ A = the normal resultant exactly. With face integration they are
// the points' forces lumped to the nodes by N_a (the same identity holds); a node's state is
// slip if any of its points slips, stick if any touches.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/SparseCore>

#include "contact/patch.hpp"
#include "pavement/motion.hpp"
#include "pavement/surface.hpp"
#include "structure/corotational.hpp"
#include "structure/shell_model.hpp"
#include "tire/mesh.hpp"

namespace tpn::contact {

struct ContactOptions {
  // Penetration at the reference pressure as a fraction of the node spacing h (file comment).
  // (0, 0.1]. 1 % keeps the patch's geometry error from the penalty below 1 % of its size.
  double penetration_ratio = 0.01;
  // ε_T / ε_N. (0, 10]. 1: the stick spring is as stiff as the normal one.
  double tangential_ratio = 1.0;
  // Dynamic Coulomb coefficient μ (case: operating.friction). [0, 3]; 0 is frictionless.
  double friction = 0.7;
  // Contact points per face side (file comment): 0 = at the nodes; n ∈ [1, 8] = n × n points on
  // every face. 4: the element-passing step of the patch's stiffness falls to a quarter and moves
  // to 4 N ω/2π.
  int face_points = 4;

  // False with "field = value: rule" in *why (if non-null).
  bool IsValid(std::string* why) const;
};

// The tire nodes that may touch and what the contact law needs of each.
struct ContactSurface {
  std::vector<int> nodes;                  // tire node ids (every node but the beads)
  std::vector<double> offset_m;            // o_i: half the shell thickness
  std::vector<Eigen::Vector3d> normal;     // n_i: rest outward unit normal
  std::vector<double> area_m2;             // A_i: tributary rest mid-surface area
  double node_spacing_m = 0.0;             // h (file comment)
  double reference_pressure_Pa = 0.0;      // p_ref
  double normal_stiffness_Pa_m = 0.0;      // ε_N
  double tangential_stiffness_Pa_m = 0.0;  // ε_T
  double friction = 0.0;                   // μ
  int mesh_nodes = 0;                      // node count of the tire mesh (the model may have more)
  // c_N per node (Pa·s/m; file comment, SetNormalDamping); empty: undamped.
  std::vector<double> normal_damping_Pa_s_m;

  // Face integration (file comment); empty faces: the law is applied at the nodes.
  struct Face {
    std::array<int, 4> corner{};        // indices into `nodes` (mesh.hpp order)
    std::vector<double> point_area_m2;  // |J| (2/n)² at each point
  };
  std::vector<Face> faces;                         // the quads without a bead node
  std::vector<std::array<double, 4>> point_shape;  // N_a at each of a face's n² points
  // The length of a ContactHistory: one per point (faces) or per node.
  [[nodiscard]] std::size_t HistorySize() const {
    return faces.empty() ? nodes.size() : faces.size() * point_shape.size();
  }
};

// The contact surface of a tire mesh (tire/mesh.hpp) with p_ref = reference_pressure_Pa (the
// inflation pressure). Throws core::InputError for invalid options or p_ref ≤ 0.
ContactSurface BuildContactSurface(const tire::ShellMesh& mesh, double reference_pressure_Pa,
                                   const ContactOptions& options);

// Damps the normal law critically times `ratio` (file comment): c_N,i = 2 ratio √(ε_N m_i/A_i)
// from the mass m_i of each contact node (indexed by tire node id, as structure::LumpedMass).
// ratio ∈ [0, 2]; 0 removes the damping. Throws std::invalid_argument for a short mass list.
void SetNormalDamping(ContactSurface& contact, const std::vector<double>& node_mass_kg,
                      double ratio);

enum class NodeState : std::uint8_t { kOpen, kStick, kSlip };

// What the friction law remembers of a node between accepted states.
struct NodeHistory {
  bool touching = false;  // in contact at the last accepted state
  bool placed = false;    // anchor_m is set (false in an empty history)
  // Stick point a (pavement frame); for an open node, the surface point below its outer point
  // at the last accepted state.
  Eigen::Vector3d anchor_m = Eigen::Vector3d::Zero();
  double slip_m = 0.0;  // accumulated slip path
  double gap_m = 0.0;   // g at the last accepted state (with placed), for ġ of the damping
};
// One per contact point: ContactSurface::HistorySize() (per face point, or per node).
using ContactHistory = std::vector<NodeHistory>;

// One contact node now.
struct NodeContact {
  NodeState state = NodeState::kOpen;
  double gap_m = 0.0;                                     // g of its outer point (< 0 penetrating)
  double pressure_Pa = 0.0;                               // λ
  Eigen::Vector3d traction_Pa = Eigen::Vector3d::Zero();  // t on the tire, pavement frame
  Eigen::Vector3d point_m = Eigen::Vector3d::Zero();      // outer point p, pavement frame
  double slip_m = 0.0;                                    // accumulated slip path
};

// Forces of the pavement on the tire, axle frame; moment_z about the vertical through the axle
// centre (the aligning moment Mz).
struct ContactResultants {
  Eigen::Vector3d force_N = Eigen::Vector3d::Zero();
  double moment_z_Nm = 0.0;
  double area_in_contact_m2 = 0.0;  // Σ A over the points (or nodes) in contact, not the patch
  int nodes_in_contact = 0;         // nodes with a force on them
  int nodes_slipping = 0;           // of which slipping
};

struct ContactEvaluation {
  std::vector<NodeContact> nodes;  // one per ContactSurface node
  ContactHistory history;          // the trial history (accept it with the state)
  Eigen::VectorXd force;           // 6 per model node: forces and moments on the tire, axle frame
  ContactResultants resultants;
  // With_tangent only: −∂force/∂q (6×6 per node, triplets on the model's DOFs) and
  // ∂force/∂(pavement height): raising the pavement by dz presses every node in contact.
  std::vector<Eigen::Triplet<double>> stiffness;
  Eigen::VectorXd force_per_height;
  double force_z_per_height = 0.0;  // ∂F_z/∂(pavement height), N/m
};

// The contact of the tire in `state` (model = the tire's ShellModel, nodes numbered as the mesh)
// with the pavement `surface` at `pose` (pavement/motion.hpp), from the accepted `history` (empty:
// nothing touched before). step_s > 0: the time since the history's state, for the normal
// damping (file comment; the tangent leaves it out); 0: static, undamped. Throws
// std::invalid_argument for mismatched sizes.
ContactEvaluation EvaluateContact(const ContactSurface& contact, const structure::ShellModel& model,
                                  const structure::ShellState& state,
                                  const pavement::Surface& surface,
                                  const pavement::PavementPose& pose, const ContactHistory& history,
                                  bool with_tangent, double step_s = 0.0);

// The node that has gone deepest into the road relative to its bound. A node's outer point more
// than its offset o_i (half the shell thickness) below the road puts the shell's mid-surface
// through it: the penalty no longer carries the load (a load or a penetration_ratio the mesh
// cannot take, or a step that lets the tread pass through). Normal contact penetrates about
// penetration_ratio·h·λ/p_ref (1 % of h at the reference pressure), two orders below this bound.
struct DeepestPenetration {
  int node = -1;         // tire node id; −1 when no node penetrates
  double depth_m = 0.0;  // −g of that node (> 0)
  double bound_m = 0.0;  // its o_i

  [[nodiscard]] bool Exceeded() const { return node >= 0 && depth_m > bound_m; }
};
DeepestPenetration DeepestPenetrationOf(const ContactSurface& contact,
                                        const ContactEvaluation& evaluation);

// The patch grid (patch.hpp) of an evaluation: each mesh node's outer point on the pavement plane
// (pavement frame) and its gap; the beads, which never touch, as far away.
PatchGrid ContactPatchGrid(const tire::ShellMesh& mesh, const ContactSurface& contact,
                           const ContactEvaluation& evaluation);

}  // namespace tpn::contact
