// Newton's method with load stepping for the co-rotational shell; see nonlinear_static.hpp.
#include "structure/nonlinear_static.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include <fmt/format.h>
#include <Eigen/SparseCholesky>

#include "core/error.hpp"
#include "core/timing.hpp"
#include "structure/follower_pressure.hpp"

namespace tpn::structure {
namespace {

using core::Clock;
using core::SecondsSince;
using SparseMatrix = Eigen::SparseMatrix<double>;

// The residual cannot fall below the round-off of f_int = Jᵀ K0 d: d is formed from positions of
// size |X|, so its error is ~ε|X| and that of the force ~ε·max K_ii·|X| per DOF. A residual
// within a safety factor of 100 of it counts as zero (a tiny load would otherwise never meet a
// relative tolerance).
double RoundOffFloor(const SparseMatrix& tangent, const std::vector<Eigen::Vector3d>& nodes_m) {
  double extent_m = 0.0;
  for (const Eigen::Vector3d& x : nodes_m) extent_m = std::max(extent_m, x.norm());
  return 100.0 * std::numeric_limits<double>::epsilon() * tangent.diagonal().cwiseAbs().maxCoeff() *
         extent_m;
}

// Everything of one solve that the load steps share.
struct Solver {
  Solver(const CorotationalModel& corotational, const NewtonOptions& newton,
         const NewtonMonitor& newton_monitor)
      : model(*corotational.model), options(newton), monitor(newton_monitor), cr(corotational) {}

  const ShellModel& model;
  const NewtonOptions& options;
  const NewtonMonitor& monitor;
  const CorotationalModel& cr;
  Eigen::VectorXd prescribed;  // NaN on free DOFs
  FreeDofs free;
  std::vector<PressureLoad> follower;  // empty for dead pressures
  Eigen::VectorXd dead_load;           // nodal loads, tractions (and dead pressures) at λ = 1
  Eigen::SimplicialLDLT<SparseMatrix, Eigen::Lower, Eigen::AMDOrdering<int>> ldlt;
  bool analyzed = false;
  bool factored = false;  // ldlt holds a factorisation usable for the next iteration
  double noise_N = 0.0;   // round-off floor of the residual (RoundOffFloor), set at the first call
  NonlinearStaticReport report;

  // f_ext at λ = 1 for the state's positions.
  Eigen::VectorXd ExternalLoad(const ShellState& state) const {
    if (follower.empty()) return dead_load;
    return dead_load + AssembleFollowerPressure(model, state.Positions(model), follower);
  }

  // The increment that moves the prescribed DOFs from λ0 to λ1 (zero on free DOFs).
  Eigen::VectorXd PrescribedIncrement(double lambda0, double lambda1) const {
    Eigen::VectorXd inc = Eigen::VectorXd::Zero(prescribed.size());
    for (Eigen::Index d = 0; d < prescribed.size(); ++d)
      if (!std::isnan(prescribed(d))) inc(d) = (lambda1 - lambda0) * prescribed(d);
    return inc;
  }

  // Newton iterations of one load step from `state` (already carrying the prescribed increment).
  // True when converged; `state`, `forces`, `external` then hold the equilibrium.
  bool Step(int step, double lambda0_of_step, double lambda, ShellState* state,
            InternalForces* forces, Eigen::VectorXd* external) {
    double first_residual = 0.0, previous_residual = 0.0, last_relative_increment = 1.0;
    int growing = 0;    // successive iterations whose residual grew
    double rate = 1.0;  // r_k / r_(k−1), for the modified-Newton decision
    for (int it = 1; it <= options.max_iterations + 1; ++it) {
      Clock::time_point t0 = Clock::now();
      // The tangent is needed when this iteration refactors, or at the end (the caller's K_t):
      // computed whenever the previous rate was too slow to keep the factorisation.
      const bool refactor = !factored || it == 1 || !(rate < options.refactor_ratio);
      *forces = CorotationalInternalForces(cr, *state, refactor ? options.tangent : Tangent::kNone);
      *external = lambda * ExternalLoad(*state);
      const Eigen::VectorXd r = forces->force - *external;
      const Eigen::VectorXd r_free = RestrictToFree(r, free);
      double reaction2 = 0.0;
      for (Eigen::Index d = 0; d < r.size(); ++d)
        if (!std::isnan(prescribed(d))) reaction2 += r(d) * r(d);
      if (noise_N == 0.0) noise_N = RoundOffFloor(forces->tangent, model.nodes_m);
      const double reference =
          std::max(RestrictToFree(*external, free).norm(), std::sqrt(reaction2));
      const double residual = r_free.norm();
      const double relative = reference > 0 ? residual / reference : residual;
      report.assembly_s += SecondsSince(t0);
      if (!std::isfinite(residual)) return false;
      if (it == 1) first_residual = residual;
      growing = (it > 2 && residual > previous_residual) ? growing + 1 : 0;
      rate = it > 1 && previous_residual > 0 ? residual / previous_residual : 1.0;
      previous_residual = residual;
      const bool small = relative <= options.residual_tolerance || residual <= noise_N;
      const bool converged =
          small &&
          (it > 1 ? last_relative_increment <= options.increment_tolerance : residual <= noise_N);
      if (converged) {
        report.final_relative_residual = relative;
        if (!refactor) *forces = CorotationalInternalForces(cr, *state, options.tangent);
        return true;
      }
      if (it > options.max_iterations || growing >= 3 ||
          residual > options.divergence_ratio * first_residual) {
        return false;
      }

      if (refactor) {
        t0 = Clock::now();
        SparseMatrix a = forces->tangent;
        // At the unloaded state the tangent would carry the pressure's load stiffness but not yet
        // the initial stress that balances it at equilibrium (for a rigid rotation they cancel
        // exactly); the first predictor from rest therefore uses K alone, the linear solution.
        const bool from_rest = lambda0_of_step == 0.0 && it == 1;
        if (!follower.empty() && !from_rest)
          a -= lambda * AssemblePressureLoadStiffness(model, state->Positions(model), follower);
        const SparseMatrix a_ff = RestrictToFree(a, free);
        report.assembly_s += SecondsSince(t0);
        t0 = Clock::now();
        if (!analyzed) {
          ldlt.analyzePattern(a_ff);
          analyzed = true;
          report.analyze_s += SecondsSince(t0);
          t0 = Clock::now();
        }
        ldlt.factorize(a_ff);
        ++report.factorizations;
        report.factor_s += SecondsSince(t0);
        if (ldlt.info() != Eigen::Success) return false;
        factored = true;
      }
      t0 = Clock::now();
      const Eigen::VectorXd dq_free = ldlt.solve(-r_free);
      report.solve_s += SecondsSince(t0);
      if (!dq_free.allFinite()) return false;
      state->Apply(ExpandFromFree(dq_free, free));
      const double q_norm = RestrictToFree(state->AsVector(), free).norm();
      NewtonIteration row;
      row.step = step;
      row.load_factor = lambda;
      row.iteration = it;
      row.residual_N = residual;
      row.relative_residual = relative;
      row.increment = dq_free.norm();
      row.relative_increment = q_norm > 0 ? row.increment / q_norm : row.increment;
      last_relative_increment = row.relative_increment;
      report.iterations.push_back(row);
      if (monitor) monitor(row);
    }
    return false;
  }
};

}  // namespace

bool NewtonOptions::IsValid(std::string* why) const {
  auto fail = [why](std::string message) {
    if (why != nullptr) *why = std::move(message);
    return false;
  };
  if (load_steps < 1) return fail(fmt::format("load_steps = {}: must be at least 1", load_steps));
  if (max_iterations < 1)
    return fail(fmt::format("max_iterations = {}: must be at least 1", max_iterations));
  if (!(residual_tolerance > 0 && residual_tolerance < 1))
    return fail(fmt::format("residual_tolerance = {}: must be in (0, 1)", residual_tolerance));
  if (!(increment_tolerance > 0 && increment_tolerance < 1))
    return fail(fmt::format("increment_tolerance = {}: must be in (0, 1)", increment_tolerance));
  if (!(divergence_ratio > 1))
    return fail(fmt::format("divergence_ratio = {}: must be greater than 1", divergence_ratio));
  if (tangent == Tangent::kNone) return fail("tangent = none: Newton needs a tangent");
  if (!(refactor_ratio >= 0 && refactor_ratio < 1))
    return fail(fmt::format("refactor_ratio = {}: must be in [0, 1)", refactor_ratio));
  if (max_bisections < 0)
    return fail(fmt::format("max_bisections = {}: must be at least 0", max_bisections));
  return assembly.IsValid(why);
}

std::string NonlinearStaticReport::BriefReport() const {
  return fmt::format(
      "Newton: {} load step{}, {} iterations, {} bisection{}, {}; final relative residual "
      "{:.1e}; assembly {:.3f} s, analyze {:.3f} s, factor {:.3f} s, solve {:.3f} s, total "
      "{:.3f} s",
      steps, steps == 1 ? "" : "s", iterations.size(), bisections, bisections == 1 ? "" : "s",
      converged ? "converged" : fmt::format("NOT converged (λ = {})", load_factor),
      final_relative_residual, assembly_s, analyze_s, factor_s, solve_s, total_s);
}

std::string NonlinearStaticReport::Table() const {
  std::string t = fmt::format("{:>4} {:>8} {:>4} {:>12} {:>10} {:>12} {:>10}\n", "step", "lambda",
                              "it", "|r| N", "|r|/ref", "|dq|", "|dq|/|q|");
  for (const NewtonIteration& row : iterations) {
    t += fmt::format("{:>4} {:>8.4f} {:>4} {:>12.4e} {:>10.2e} {:>12.4e} {:>10.2e}\n", row.step,
                     row.load_factor, row.iteration, row.residual_N, row.relative_residual,
                     row.increment, row.relative_increment);
  }
  return t;
}

namespace {

void ThrowIfInvalid(const NewtonOptions& options) {
  std::string why;
  if (!options.IsValid(&why)) {
    core::InputErrorInfo info;
    info.problem = "Newton options: " + why;
    throw core::InputError(info);
  }
}

}  // namespace

NonlinearStaticResult SolveNonlinearStatic(const ShellModel& model,
                                           const LinearStaticProblem& problem,
                                           const NewtonOptions& options,
                                           const NewtonMonitor& monitor,
                                           NonlinearStaticResult* last_good) {
  ThrowIfInvalid(options);
  return SolveNonlinearStatic(MakeCorotationalModel(model, options.assembly), problem, options,
                              monitor, last_good);
}

NonlinearStaticResult SolveNonlinearStatic(const CorotationalModel& cr,
                                           const LinearStaticProblem& problem,
                                           const NewtonOptions& options,
                                           const NewtonMonitor& monitor,
                                           NonlinearStaticResult* last_good) {
  const Clock::time_point start = Clock::now();
  ThrowIfInvalid(options);
  const ShellModel& model = *cr.model;
  Solver s(cr, options, monitor);
  s.prescribed = PrescribedValues(model.DofCount(), problem.constraints);
  s.free = FreeDofsAfter(model.DofCount(), problem.constraints);
  LinearStaticProblem dead = problem;
  if (options.follower_pressure) {
    s.follower = problem.pressures;
    dead.pressures.clear();
    // Validates the follower pressures' element ids up front.
    (void)AssembleFollowerPressure(model, model.nodes_m, s.follower);
  }
  s.dead_load = AssembleLoadVector(model, dead);

  ShellState state = ShellState::AtRest(static_cast<int>(model.nodes_m.size()));
  NonlinearStaticResult result;
  double lambda0 = 0.0;
  double increment = 1.0 / options.load_steps;
  int bisections_left = options.max_bisections;
  int step = 0;
  auto keep_last_good = [&] {
    if (last_good == nullptr) return;
    last_good->state = state;
    last_good->report = s.report;
    last_good->report.total_s = SecondsSince(start);
  };
  while (lambda0 < 1.0) {
    const double lambda = std::min(1.0, lambda0 + increment);
    ShellState trial = state;
    trial.Apply(s.PrescribedIncrement(lambda0, lambda));
    InternalForces forces;
    Eigen::VectorXd external;
    bool ok = false;
    try {
      ok = s.Step(step + 1, lambda0, lambda, &trial, &forces, &external);
    } catch (const core::NumericalError&) {
      ok = false;  // an element turned inside out: treated as a diverged step, the increment cut
    }
    if (!ok) {
      if (bisections_left == 0) {
        keep_last_good();
        const double last =
            s.report.iterations.empty() ? 0.0 : s.report.iterations.back().residual_N;
        throw core::NumericalError(fmt::format(
            "static Newton solve: load step to λ = {:.6g} did not converge after {} halvings of "
            "the increment (last residual {:.3e} N, last converged λ = {:.6g}); the load is too "
            "large for the structure's stiffness or the structure has a mechanism (too few "
            "constraints)",
            lambda, options.max_bisections, last, lambda0));
      }
      --bisections_left;
      ++s.report.bisections;
      increment *= 0.5;
      continue;
    }
    state = std::move(trial);
    lambda0 = lambda;
    ++step;
    s.report.steps = step;
    s.report.load_factor = lambda0;
    if (lambda0 >= 1.0) {
      result.internal = std::move(forces);
      result.external = std::move(external);
    }
  }
  s.report.converged = true;
  s.report.total_s = SecondsSince(start);
  result.reactions = Eigen::VectorXd::Zero(model.DofCount());
  for (Eigen::Index d = 0; d < result.reactions.size(); ++d)
    if (!std::isnan(s.prescribed(d)))
      result.reactions(d) = result.internal.force(d) - result.external(d);
  result.state = std::move(state);
  result.report = std::move(s.report);
  return result;
}

}  // namespace tpn::structure
