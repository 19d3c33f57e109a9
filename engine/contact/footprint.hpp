// The static footprint (issue 4, thesis §3.5: what calibration fits): the tire inflated on its
// fixed rim, then the pavement brought up under it until the axle load reaches each requested
// value, with friction, and the patch measured from the interpolated edge (patch.hpp).
//
// Load control. The unknowns are the tire's state q and the pavement height z; the equations are
// equilibrium and the load, r(q, z) = f_int − f_p − f_c = 0 and F_z(q, z) = W, with f_p the
// follower inflation pressure and f_c the contact forces (contact.hpp). Newton on the bordered
// system
//   [ K  −b ] [Δq]   [   −r   ]      K = K_t − L + K_c (co-rotational initial-stress tangent,
//   [−bᵀ  β ] [Δz] = [ W − F_z ]       pressure load stiffness, contact stiffness),
//                                     b = ∂f_c/∂z, β = ∂F_z/∂z,
// is solved by block elimination with one factorisation of K and two solves: Δq = a + cΔz with
// Ka = −r, Kc = b, and Δz = (W − F_z + bᵀa)/(β − bᵀc) (β − bᵀK⁻¹b > 0: the contact springs in
// series with the tire); a step that does not lower the merit ‖r‖/‖f_p‖ + |F_z − W|/W is halved
// (up to max_step_halvings). Before any node touches, β = 0 and z is raised by a fixed probe. |Δz|
// is capped at FootprintOptions::max_height_step_ratio × the node spacing per iteration (the
// linearisation about a small patch overestimates how far to go). The symbolic analysis of K is
// done once: the contact adds to the node blocks already in K's pattern.
//
// Load path. Loads are reached in ascending order, each from the previous footprint in
// `load_steps` equal increments; the friction history (stick points) is accepted at the end of
// each increment, so the tangential stresses are those of a tire pressed down onto the road, as
// in a measurement. A step converges when the relative residual ≤ residual_tolerance, |F_z − W| ≤
// load_tolerance·W and the set of nodes in contact did not change in the last iteration.
//
// Reported per load: the patch outline, length, width and area (patch.hpp), peak and mean
// (F_z/area) vertical stress, peak longitudinal and lateral tractions, resultants, the pavement
// height and the deflection (drop of the pavement from first touch).
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "contact/contact.hpp"
#include "contact/patch.hpp"
#include "pavement/surface.hpp"
#include "structure/nonlinear_static.hpp"
#include "structure/tire_structure.hpp"

namespace tpn::contact {

struct FootprintOptions {
  ContactOptions contact;
  // |F_z − W| ≤ load_tolerance · W at convergence. (0, 0.05]; the issue asks 0.5 %, the default
  // is ten times tighter so that the reported figures do not carry the tolerance.
  double load_tolerance = 5e-4;
  // Relative residual ‖r_free‖ / ‖f_p,free‖ at convergence, (0, 1). As the inflation's (1e-6).
  double residual_tolerance = 1e-6;
  // Newton iterations per load increment. ≥ 1.
  int max_iterations = 60;
  // Increments from the previous load (or from first touch) to each requested load. ≥ 1. One
  // suffices: on the standard mesh at 2920 N, two change length, width and area by < 0.1 %.
  int load_steps = 1;
  // An increment whose Newton iterations fail (no convergence in max_iterations, or an element
  // turned inside out) is taken again from the last converged state in two halves, each of them
  // likewise, up to this many times (3: down to an eighth of it); then the footprint fails.
  // [0, 10]. The stress study of issue 9 met one: the quick tire at 2400 N and 250 kPa, which
  // converges in two halves.
  int max_increment_cuts = 3;
  // Modified Newton: the factorisation is kept while the contact set is unchanged and the
  // residual falls by at least this factor per iteration. [0, 1); 0 refactors every iteration.
  double refactor_ratio = 0.25;
  // Cap of |Δz| per iteration in node spacings h (contact.hpp). > 0.
  double max_height_step_ratio = 0.5;
  // Backtracking: a Newton step that does not lower the merit ‖r‖/‖f_p‖ + |F_z − W|/W is halved
  // up to this many times (the last one taken anyway). ≥ 0; 0 takes full steps.
  int max_step_halvings = 4;
  // One progress line per Newton iteration and the time split per load (for diagnosis).
  bool report_iterations = false;
  // The footprint of the tire spinning at this ω (rad/s, about the axle, the y axis) as it is
  // about to roll: every node carries the centrifugal load m_i ω² r⊥ (m_i its lumped translational
  // mass, structure::LumpMass; r⊥ its offset from the axle in the wheel plane). The inflation
  // takes it at the rest positions (a dead load); each load step at the current positions, with
  // its tangent −ω² m_i P⊥ (spin softening) in K. A rolling run starts from this state
  // (rolling.hpp), so it does not meet the tire's centrifugal growth as a step at t = 0.
  // 0 (default): the tire at rest, as a footprint is measured. In [0, 2000).
  double spin_rad_s = 0.0;

  // False with "field = value: rule" in *why (if non-null).
  bool IsValid(std::string* why) const;
};

struct Footprint {
  double target_load_N = 0.0;
  double load_N = 0.0;             // F_z reached
  double pavement_height_m = 0.0;  // z of the pavement plane in the axle frame
  double deflection_m = 0.0;       // pavement rise from first touch of the inflated tire
  PatchOutline patch;
  double peak_pressure_Pa = 0.0;      // max λ
  double mean_pressure_Pa = 0.0;      // F_z / patch area
  double peak_longitudinal_Pa = 0.0;  // max |t_x|
  double peak_lateral_Pa = 0.0;       // max |t_y|
  ContactResultants resultants;
  std::vector<NodeContact> nodes;       // one per ContactSurface node
  ContactHistory history;               // the accepted friction state (stick points, slip)
  double vertical_stiffness_N_m = 0.0;  // k_v = β − bᵀK⁻¹b at the solution (tire + contact)
  structure::ShellState state;
  int iterations = 0;
  int increments = 0;  // load increments taken: load_steps, more where one had to be cut
  int factorizations = 0;
  double seconds = 0.0;
};

struct FootprintRun {
  ContactSurface contact;
  structure::NonlinearStaticReport inflation;
  double inflation_s = 0.0;
  double first_touch_height_m = 0.0;  // lowest outer point of the inflated tire
  std::vector<Footprint> footprints;  // in ascending load order
  double total_s = 0.0;
};

using FootprintProgress = std::function<void(const std::string&)>;

// Footprints of the tire at each load (N, > 0, any order; solved and returned ascending) on
// `surface` (smooth or textured; a plane in the pavement's rest frame). Throws core::InputError
// for invalid options or loads, core::NumericalError if the inflation or a load step does not
// converge (naming the load, iteration and residual).
FootprintRun SolveFootprints(const structure::TireStructure& tire, const pavement::Surface& surface,
                             std::vector<double> loads_N, const FootprintOptions& options,
                             const FootprintProgress& progress = {});

}  // namespace tpn::contact
