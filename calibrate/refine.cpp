#include "calibrate/refine.hpp"

#if TPN_WITH_CERES
#include <ceres/ceres.h>
#endif
#include <fmt/format.h>
#include <IpIpoptApplication.hpp>
#include <IpTNLP.hpp>

#include <chrono>
#include <cmath>
#include <optional>

#include "core/error.hpp"

namespace tpn::calibrate {
namespace {

using Clock = std::chrono::steady_clock;

// The objective at the last point asked for, its Jacobian when asked, and the best point seen:
// Ceres and Ipopt ask for the residuals and their derivatives at the same point several times.
class Probe {
 public:
  Probe(const FootprintObjective& objective, ObjectiveKind kind)
      : objective_(objective), kind_(kind), t0_(Clock::now()) {}

  const Evaluation& At(const std::vector<double>& x) {
    if (!last_ || last_->x != ObjectiveX(x)) {
      last_ = objective_.Evaluate(x);
      jacobian_.reset();
      if (last_->converged && (!best_ || last_->Value(kind_) < best_->Value(kind_))) best_ = *last_;
    }
    return *last_;
  }
  const Eigen::MatrixXd& JacobianAt(const std::vector<double>& x) {
    const Evaluation& e = At(x);
    if (!jacobian_) jacobian_ = objective_.Jacobian(e);
    return *jacobian_;
  }
  [[nodiscard]] bool HasBest() const { return best_.has_value(); }
  [[nodiscard]] std::vector<double> LastX() const {
    return last_ ? last_->x : std::vector<double>{};
  }
  [[nodiscard]] const Evaluation& Best() const { return *best_; }
  [[nodiscard]] double Seconds() const {
    return std::chrono::duration<double>(Clock::now() - t0_).count();
  }
  RefineIteration Iteration(int k, const std::vector<double>& x) {
    const Evaluation& e = At(x);
    return {k, objective_.evaluations(), e.Worst(), e.SumSquares(), e.x, Seconds()};
  }

 private:
  // The evaluation reports the projected x; compare like with like.
  [[nodiscard]] std::vector<double> ObjectiveX(const std::vector<double>& x) const {
    return ProjectAdmissible(objective_.parameters(), x);
  }

  const FootprintObjective& objective_;
  ObjectiveKind kind_;
  Clock::time_point t0_;
  std::optional<Evaluation> last_;
  std::optional<Eigen::MatrixXd> jacobian_;
  std::optional<Evaluation> best_;
};

void RequireStart(const FootprintObjective& objective, Probe& probe, const std::vector<double>& x) {
  if (x.size() != objective.parameters().size()) {
    throw core::InputError(
        core::ValueError("start", fmt::format("{} values", x.size()), "wrong size",
                         fmt::format("{} parameters", objective.parameters().size())));
  }
  const Evaluation& e = probe.At(x);
  if (!e.converged) {
    throw core::NumericalError(
        "calibration refinement: the footprint at the starting point does "
        "not converge: " +
        e.failure);
  }
}

#if TPN_WITH_CERES
// ---- Ceres ----

class FootprintCost : public ceres::CostFunction {
 public:
  FootprintCost(const FootprintObjective& objective, Probe& probe)
      : objective_(objective), probe_(probe) {
    set_num_residuals(static_cast<int>(objective.ResidualCount()));
    mutable_parameter_block_sizes()->push_back(static_cast<int>(objective.parameters().size()));
  }
  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override {
    const std::size_t n = objective_.parameters().size();
    const std::vector<double> x(parameters[0], parameters[0] + n);
    const Evaluation& e = probe_.At(x);
    if (!e.converged) return false;  // Ceres shrinks its trust region
    for (std::size_t i = 0; i < e.residuals.size(); ++i) residuals[i] = e.residuals[i];
    if (jacobians != nullptr && jacobians[0] != nullptr) {
      const Eigen::MatrixXd& J = probe_.JacobianAt(x);
      Eigen::Map<Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(
          jacobians[0], J.rows(), J.cols()) = J;
    }
    return true;
  }

 private:
  const FootprintObjective& objective_;
  Probe& probe_;
};

class CeresProgress : public ceres::IterationCallback {
 public:
  CeresProgress(Probe& probe, const double* x, std::size_t n, std::vector<RefineIteration>& history,
                const calibrate::IterationCallback& callback)
      : probe_(probe), x_(x), n_(n), history_(history), callback_(callback) {}
  ceres::CallbackReturnType operator()(const ceres::IterationSummary& summary) override {
    if (summary.step_is_successful || summary.iteration == 0) {
      history_.push_back(probe_.Iteration(summary.iteration, std::vector<double>(x_, x_ + n_)));
      if (callback_) callback_(history_.back());
    }
    return ceres::SOLVER_CONTINUE;
  }

 private:
  Probe& probe_;
  const double* x_;
  std::size_t n_;
  std::vector<RefineIteration>& history_;
  const calibrate::IterationCallback& callback_;
};

#endif  // TPN_WITH_CERES

// ---- Ipopt ----

// Over (x, t) for the minimax's epigraph, over x alone for ½Σe²; Eq 3.4's two rows either way.
class FootprintNlp : public Ipopt::TNLP {
 public:
  FootprintNlp(const FootprintObjective& objective, Probe& probe, std::vector<double> start,
               const RefineOptions& options, std::vector<RefineIteration>& history,
               const IterationCallback& callback)
      : objective_(objective),
        probe_(probe),
        start_(std::move(start)),
        options_(options),
        history_(history),
        callback_(callback) {}

  bool get_nlp_info(Ipopt::Index& n, Ipopt::Index& m, Ipopt::Index& nnz_jac_g,
                    Ipopt::Index& nnz_h_lag, IndexStyleEnum& index_style) override {
    n = static_cast<Ipopt::Index>(N() + T());
    m = static_cast<Ipopt::Index>(E() + 2);
    nnz_jac_g = static_cast<Ipopt::Index>(E() * (N() + 1) + 2 * N());
    nnz_h_lag = 0;
    index_style = C_STYLE;
    return true;
  }

  bool get_bounds_info(Ipopt::Index, Ipopt::Number* x_l, Ipopt::Number* x_u, Ipopt::Index,
                       Ipopt::Number* g_l, Ipopt::Number* g_u) override {
    for (std::size_t j = 0; j < N(); ++j) {
      x_l[j] = objective_.parameters()[j].lower;
      x_u[j] = objective_.parameters()[j].upper;
    }
    if (T() == 1) {
      x_l[N()] = 0.0;  // t ≥ 0
      x_u[N()] = 1e19;
    }
    for (std::size_t i = 0; i < E(); ++i) {
      g_l[i] = -1e19;  // e_i − t ≤ 0 and −e_i − t ≤ 0
      g_u[i] = 0.0;
    }
    for (std::size_t k = 0; k < 2; ++k) {
      g_l[E() + k] = 0.0;  // Eq 3.4: 0 ≤ ν²E2/E1 ≤ margin²
      g_u[E() + k] = options_.poisson_margin * options_.poisson_margin;
    }
    return true;
  }

  bool get_starting_point(Ipopt::Index, bool init_x, Ipopt::Number* x, bool, Ipopt::Number*,
                          Ipopt::Number*, Ipopt::Index, bool, Ipopt::Number*) override {
    if (!init_x) return false;
    const Evaluation& e = probe_.At(start_);
    for (std::size_t j = 0; j < N(); ++j) x[j] = e.x[j];
    if (T() == 1) x[N()] = 1.05 * e.Worst();  // strictly feasible in t
    return true;
  }

  bool eval_f(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Number& f) override {
    if (T() == 1) {
      f = x[N()];
      return true;
    }
    const Evaluation& e = probe_.At(std::vector<double>(x, x + N()));
    if (!e.converged) return false;
    f = 0.5 * e.SumSquares();
    return true;
  }
  bool eval_grad_f(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Number* grad) override {
    if (T() == 1) {
      for (std::size_t j = 0; j < N(); ++j) grad[j] = 0.0;
      grad[N()] = 1.0;
      return true;
    }
    const std::vector<double> p(x, x + N());
    const Evaluation& e = probe_.At(p);
    if (!e.converged) return false;
    const Eigen::VectorXd g =
        probe_.JacobianAt(p).transpose() *
        Eigen::Map<const Eigen::VectorXd>(e.residuals.data(), static_cast<Eigen::Index>(R()));
    for (std::size_t j = 0; j < N(); ++j) grad[j] = g(static_cast<Eigen::Index>(j));
    return true;
  }

  bool eval_g(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Index, Ipopt::Number* g) override {
    const std::vector<double> k(x, x + N());
    const Evaluation& e = probe_.At(k);
    if (!e.converged) return false;  // Ipopt cuts its step
    if (T() == 1) {
      const double t = x[N()];
      for (std::size_t i = 0; i < R(); ++i) {
        g[2 * i] = e.residuals[i] - t;
        g[2 * i + 1] = -e.residuals[i] - t;
      }
    }
    const std::vector<double> nu = PoissonConstraints(objective_.parameters(), k);
    g[E()] = nu[0];
    g[E() + 1] = nu[1];
    return true;
  }

  bool eval_jac_g(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Index, Ipopt::Index,
                  Ipopt::Index* rows, Ipopt::Index* cols, Ipopt::Number* values) override {
    Ipopt::Index k = 0;
    if (values == nullptr) {  // the structure: residual rows dense in (x, t); Eq 3.4 rows in x
      for (std::size_t i = 0; i < E(); ++i) {
        for (std::size_t j = 0; j <= N(); ++j) {
          rows[k] = static_cast<Ipopt::Index>(i);
          cols[k++] = static_cast<Ipopt::Index>(j);
        }
      }
      for (std::size_t c = 0; c < 2; ++c) {
        for (std::size_t j = 0; j < N(); ++j) {
          rows[k] = static_cast<Ipopt::Index>(E() + c);
          cols[k++] = static_cast<Ipopt::Index>(j);
        }
      }
      return true;
    }
    const std::vector<double> p(x, x + N());
    if (!probe_.At(p).converged) return false;
    const Eigen::MatrixXd& J = probe_.JacobianAt(p);
    for (std::size_t i = 0; i < E() / 2; ++i) {
      for (int sign : {1, -1}) {
        for (std::size_t j = 0; j < N(); ++j) {
          values[k++] = sign * J(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j));
        }
        values[k++] = -1.0;
      }
    }
    std::vector<std::vector<double>> dnu;
    (void)PoissonConstraints(objective_.parameters(), p, &dnu);
    for (const auto& row : dnu) {
      for (double v : row) values[k++] = v;
    }
    return true;
  }

  bool intermediate_callback(Ipopt::AlgorithmMode, Ipopt::Index iter, Ipopt::Number, Ipopt::Number,
                             Ipopt::Number, Ipopt::Number, Ipopt::Number, Ipopt::Number,
                             Ipopt::Number, Ipopt::Number, Ipopt::Index, const Ipopt::IpoptData*,
                             Ipopt::IpoptCalculatedQuantities*) override {
    // Ipopt 3.11 (Debian 12) cannot hand out the iterate here; the last point evaluated is the
    // accepted trial point of the line search.
    history_.push_back(probe_.Iteration(iter, probe_.LastX()));
    if (callback_) callback_(history_.back());
    return true;
  }

  void finalize_solution(Ipopt::SolverReturn status, Ipopt::Index, const Ipopt::Number*,
                         const Ipopt::Number*, const Ipopt::Number*, Ipopt::Index,
                         const Ipopt::Number*, const Ipopt::Number*, Ipopt::Number,
                         const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) override {
    status_ = status;
  }

  [[nodiscard]] Ipopt::SolverReturn status() const { return status_; }

 private:
  [[nodiscard]] std::size_t N() const { return objective_.parameters().size(); }
  [[nodiscard]] std::size_t R() const { return objective_.ResidualCount(); }
  // 1 if t is a variable (the epigraph), else 0.
  [[nodiscard]] std::size_t T() const {
    return options_.ipopt_objective == ObjectiveKind::kMinimax ? 1 : 0;
  }
  // Rows of the epigraph's ±e_i − t ≤ 0 (none for least squares).
  [[nodiscard]] std::size_t E() const { return 2 * R() * T(); }

  const FootprintObjective& objective_;
  Probe& probe_;
  std::vector<double> start_;
  const RefineOptions& options_;
  std::vector<RefineIteration>& history_;
  const IterationCallback& callback_;
  Ipopt::SolverReturn status_ = Ipopt::UNASSIGNED;
};

std::string IpoptStatusText(Ipopt::ApplicationReturnStatus status) {
  switch (status) {
    case Ipopt::Solve_Succeeded:
      return "solved";
    case Ipopt::Solved_To_Acceptable_Level:
      return "solved to the acceptable level";
    case Ipopt::Infeasible_Problem_Detected:
      return "infeasible problem";
    case Ipopt::Search_Direction_Becomes_Too_Small:
      return "search direction too small";
    case Ipopt::Diverging_Iterates:
      return "diverging iterates";
    case Ipopt::Feasible_Point_Found:
      return "feasible point found";
    case Ipopt::Maximum_Iterations_Exceeded:
      return "iteration limit (--max-iterations)";
    case Ipopt::Restoration_Failed:
      return "restoration phase failed";
    case Ipopt::Error_In_Step_Computation:
      return "error in the step computation";
    case Ipopt::Maximum_CpuTime_Exceeded:
      return "CPU-time limit";
    default:
      return fmt::format("status {}", static_cast<int>(status));
  }
}

void RequireValid(const RefineOptions& options) {
  std::string why;
  if (!options.IsValid(&why)) {
    throw core::InputError(core::ValueError("refine options", "", why, "see calibrate/refine.hpp"));
  }
}

}  // namespace

bool RefineOptions::IsValid(std::string* why) const {
  auto fail = [&](std::string text) {
    if (why != nullptr) *why = std::move(text);
    return false;
  };
  if (max_iterations < 1) return fail("max_iterations: ≥ 1");
  if (!(function_tolerance > 0.0 && function_tolerance < 1.0))
    return fail("function_tolerance: in (0, 1)");
  if (!(parameter_tolerance > 0.0 && parameter_tolerance < 1.0))
    return fail("parameter_tolerance: in (0, 1)");
  if (!(tolerance > 0.0 && tolerance < 1.0)) return fail("tolerance: in (0, 1)");
  if (!(poisson_margin > 0.0 && poisson_margin < 1.0)) return fail("poisson_margin: in (0, 1)");
  return true;
}

bool CeresAvailable() {
#if TPN_WITH_CERES
  return true;
#else
  return false;
#endif
}

RefineResult RefineCeres(const FootprintObjective& objective, const std::vector<double>& start,
                         const RefineOptions& options, const IterationCallback& on_iteration) {
#if !TPN_WITH_CERES
  (void)objective;
  (void)start;
  (void)options;
  (void)on_iteration;
  throw core::InputError(core::ValueError(
      "method", "ceres", "this tpn was built without Ceres",
      "ga, ipopt or ga+ipopt; or rebuild with -DTPN_WITH_CERES=ON against a Ceres built without "
      "SuiteSparse (Debian 12's libceres links the GPL-2+ libspqr and libcholmod's GPL Supernodal "
      "module, which the Apache-2.0 tpn does not link)"));
#else
  RequireValid(options);
  Probe probe(objective, ObjectiveKind::kLeastSquares);
  RequireStart(objective, probe, start);
  RefineResult result;
  std::vector<double> x = probe.At(start).x;
  ceres::Problem problem;
  problem.AddResidualBlock(new FootprintCost(objective, probe), nullptr, x.data());
  for (std::size_t j = 0; j < x.size(); ++j) {
    problem.SetParameterLowerBound(x.data(), static_cast<int>(j), objective.parameters()[j].lower);
    problem.SetParameterUpperBound(x.data(), static_cast<int>(j), objective.parameters()[j].upper);
  }
  ceres::Solver::Options solver;
  solver.linear_solver_type = ceres::DENSE_QR;
  solver.max_num_iterations = options.max_iterations;
  solver.function_tolerance = options.function_tolerance;
  solver.parameter_tolerance = options.parameter_tolerance;
  solver.gradient_tolerance = 1e-10;
  solver.num_threads = 1;  // the Jacobian's columns are evaluated in parallel already
  solver.logging_type = ceres::SILENT;
  solver.update_state_every_iteration = true;
  CeresProgress progress(probe, x.data(), x.size(), result.history, on_iteration);
  solver.callbacks.push_back(&progress);
  ceres::Solver::Summary summary;
  ceres::Solve(solver, &problem, &summary);
  result.stop_reason = fmt::format(
      "Ceres: {} ({})", ceres::TerminationTypeToString(summary.termination_type), summary.message);
  result.best = probe.Best();
  return result;
#endif
}

RefineResult RefineIpopt(const FootprintObjective& objective, const std::vector<double>& start,
                         const RefineOptions& options, const IterationCallback& on_iteration) {
  RequireValid(options);
  Probe probe(objective, options.ipopt_objective);
  RequireStart(objective, probe, start);
  RefineResult result;
  Ipopt::SmartPtr<FootprintNlp> nlp =
      new FootprintNlp(objective, probe, start, options, result.history, on_iteration);
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
  app->Options()->SetIntegerValue("print_level", 0);
  app->Options()->SetStringValue("sb", "yes");  // no banner
  app->Options()->SetStringValue("hessian_approximation", "limited-memory");
  app->Options()->SetIntegerValue("max_iter", options.max_iterations);
  app->Options()->SetNumericValue("tol", options.tolerance);
  app->Options()->SetNumericValue("acceptable_tol", 10.0 * options.tolerance);
  app->Options()->SetStringValue("mu_strategy", "adaptive");
  if (app->Initialize() != Ipopt::Solve_Succeeded) {
    throw core::NumericalError("calibration refinement: Ipopt could not be initialised");
  }
  const Ipopt::ApplicationReturnStatus status = app->OptimizeTNLP(nlp);
  result.stop_reason = fmt::format("Ipopt: {}", IpoptStatusText(status));
  result.best = probe.Best();
  return result;
}

}  // namespace tpn::calibrate
