// The gradient refinement of the stiffness calibration (DESIGN.md §4 "calibrate"), after or instead
// of the genetic search, both on the scaled constants within their bounds with the Jacobian of
// the footprint errors by forward differences (FootprintObjective::Jacobian, columns in
// parallel):
//   - Ceres: bounded nonlinear least squares, min Σ e² (Levenberg–Marquardt, dense QR). Eq 3.4 is
//     kept by the objective's projection (ProjectAdmissible): a step past it is evaluated on it.
//   - Ipopt, ObjectiveKind::kLeastSquares: min ½Σe² over x, Eq 3.4 as constraints (the
//     least-squares refinement of a build without Ceres);
//   - Ipopt, ObjectiveKind::kMinimax (default): the epigraph form of Eq 3.38's minimax, over (x,
//   t):
//       min t   s.t.  −t ≤ e_i(x) ≤ t for every residual,  ν²E2/E1 ≤ margin² per group (Eq 3.4),
//                     bounds on x,
//     interior point with a limited-memory Hessian (the residuals' second derivatives are not
//     available). A footprint that does not converge is an evaluation error: Ipopt shortens its
//     step, Ceres its trust region.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "calibrate/footprint_objective.hpp"

namespace tpn::calibrate {

struct RefineOptions {
  int max_iterations = 15;  // Ceres: trust-region steps; Ipopt: interior-point iterations. ≥ 1
  // Ceres: stop when Σ e² changes by less than this fraction in a step.
  double function_tolerance = 1e-4;
  // Ceres: stop when the step is smaller than this fraction of ‖x‖.
  double parameter_tolerance = 1e-4;
  // Ipopt: the convergence tolerance (its `tol`) on the scaled problem.
  double tolerance = 1e-4;
  // Eq 3.4 with a margin: ν²E2/E1 ≤ margin², as ProjectAdmissible.
  double poisson_margin = 0.98;
  // What Ipopt minimises: the minimax's epigraph (Eq 3.38) or ½Σe².
  ObjectiveKind ipopt_objective = ObjectiveKind::kMinimax;

  bool IsValid(std::string* why) const;
};

struct RefineIteration {
  int iteration = 0;
  long evaluations = 0;  // footprint evaluations so far (the objective's counter)
  double worst = 0.0;    // max |e| at the iterate
  double sum_squares = 0.0;
  std::vector<double> x;
  double seconds = 0.0;  // since the refinement began
};

struct RefineResult {
  Evaluation best;  // the best evaluation seen (by the method's own objective)
  std::vector<RefineIteration> history;
  std::string stop_reason;
};

using IterationCallback = std::function<void(const RefineIteration&)>;

// Whether this build has the Ceres refinement (CMake option TPN_WITH_CERES, off by default:
// Debian 12's libceres needs the GPL-2+ libspqr and libcholmod's GPL Supernodal module, and tpn
// links nothing GPL-only). Without it RefineCeres throws core::InputError saying so.
bool CeresAvailable();

// Throw core::InputError for invalid options; core::NumericalError if the footprint at `start`
// does not converge.
RefineResult RefineCeres(const FootprintObjective& objective, const std::vector<double>& start,
                         const RefineOptions& options, const IterationCallback& on_iteration = {});
RefineResult RefineIpopt(const FootprintObjective& objective, const std::vector<double>& start,
                         const RefineOptions& options, const IterationCallback& on_iteration = {});

}  // namespace tpn::calibrate
