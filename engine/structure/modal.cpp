#include "structure/modal.hpp"

#include <fmt/format.h>

#include <Spectra/MatOp/SparseSymMatProd.h>
#include <Spectra/SymGEigsShiftSolver.h>
#include <Eigen/Eigenvalues>
#include <Eigen/SparseCholesky>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>
#include <numeric>

#include "core/error.hpp"
#include "core/timing.hpp"

namespace tpn::structure {
namespace {

using SparseMatrix = Eigen::SparseMatrix<double>;
using core::Clock;
using core::SecondsSince;

// y = (K − σM)⁻¹ x over a sparse LDLᵀ factor (Eigen SimplicialLDLT, AMD ordering): the operator
// Spectra's SymGEigsShiftSolver<…, GEigsMode::ShiftInvert> needs (typedef Scalar, rows(), cols(),
// set_shift(), perform_op()). The solver calls set_shift(σ) once from its constructor; that is
// where the factorisation happens and is timed.
class LdltShiftInvert {
 public:
  using Scalar = double;

  LdltShiftInvert(const SparseMatrix& K, const SparseMatrix& M) : K_(K), M_(M) {}

  [[nodiscard]] Eigen::Index rows() const { return K_.rows(); }
  [[nodiscard]] Eigen::Index cols() const { return K_.cols(); }

  void set_shift(double sigma) {
    const Clock::time_point start = Clock::now();
    const SparseMatrix shifted = K_ - sigma * M_;
    ldlt_.compute(shifted);
    factor_s_ = SecondsSince(start);
    if (ldlt_.info() != Eigen::Success) {
      throw core::NumericalError(fmt::format(
          "modal analysis: K − σM (σ = {:.6g} s⁻²) is singular: the shift coincides with an "
          "eigenvalue, or σ ≥ 0 on a structure with a rigid-body mode; use a negative "
          "ModalOptions::shift_Hz (default −1 Hz)",
          sigma));
    }
    const Eigen::VectorXd& d = ldlt_.vectorD();
    negative_pivots_ = static_cast<int>((d.array() < 0.0).count());
  }

  void perform_op(const double* x_in, double* y_out) const {
    const Eigen::Map<const Eigen::VectorXd> x(x_in, rows());
    Eigen::Map<Eigen::VectorXd> y(y_out, rows());
    y = ldlt_.solve(x);
  }

  [[nodiscard]] double factor_s() const { return factor_s_; }
  [[nodiscard]] int negative_pivots() const { return negative_pivots_; }

 private:
  const SparseMatrix& K_;
  const SparseMatrix& M_;
  Eigen::SimplicialLDLT<SparseMatrix, Eigen::Lower, Eigen::AMDOrdering<int>> ldlt_;
  double factor_s_ = 0.0;
  int negative_pivots_ = 0;
};

double SignedFrequency(double lambda) {
  return std::copysign(std::sqrt(std::abs(lambda)), lambda) / (2.0 * std::numbers::pi);
}

// Sorts the pairs ascending by eigenvalue, rescales each shape to φᵀMφ = 1 and fills the
// frequencies. `mass_product(v)` returns M v.
template <typename MassProduct>
void SortAndNormalise(const Eigen::VectorXd& lambda, const Eigen::MatrixXd& vectors,
                      MassProduct mass_product, ModalResult& result) {
  const auto count = static_cast<int>(lambda.size());
  std::vector<int> order(static_cast<std::size_t>(count));
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](int a, int b) { return lambda(a) < lambda(b); });
  result.shapes.resize(vectors.rows(), count);
  result.frequencies_Hz.clear();
  result.eigenvalues_rad2_s2.clear();
  for (int k = 0; k < count; ++k) {
    const int src = order[static_cast<std::size_t>(k)];
    Eigen::VectorXd phi = vectors.col(src);
    const double modal_mass = phi.dot(mass_product(phi));
    phi /= std::sqrt(modal_mass);
    result.shapes.col(k) = phi;
    result.eigenvalues_rad2_s2.push_back(lambda(src));
    result.frequencies_Hz.push_back(SignedFrequency(lambda(src)));
  }
}

[[noreturn]] void ThrowInvalid(const std::string& why) {
  core::InputErrorInfo info;
  info.problem = "modal options: " + why;
  throw core::InputError(info);
}

}  // namespace

double ShiftFromFrequency(double shift_Hz) {
  const double omega = 2.0 * std::numbers::pi * shift_Hz;
  return std::copysign(omega * omega, shift_Hz);
}

bool ModalOptions::IsValid(std::string* why) const {
  auto fail = [why](std::string message) {
    if (why != nullptr) *why = std::move(message);
    return false;
  };
  if (modes < 1) return fail(fmt::format("modes = {}: must be ≥ 1", modes));
  if (!std::isfinite(shift_Hz)) return fail(fmt::format("shift_Hz = {}: must be finite", shift_Hz));
  if (ncv != 0 && ncv <= modes) {
    return fail(fmt::format("ncv = {}: must be 0 (automatic) or > modes = {}", ncv, modes));
  }
  if (max_iterations < 1) {
    return fail(fmt::format("max_iterations = {}: must be ≥ 1", max_iterations));
  }
  if (!(tolerance > 0.0 && tolerance < 1.0)) {
    return fail(fmt::format("tolerance = {}: must be in (0, 1)", tolerance));
  }
  return true;
}

std::string ModalResult::Summary::BriefReport() const {
  return fmt::format(
      "modal: {} modes converged, {} DOFs, ncv {}, {} restarts, {} solves, {} "
      "below the shift; factor {:.3f} s, eigensolve {:.3f} s",
      converged, dofs, ncv, iterations, operations, modes_below_shift, factor_s, solve_s);
}

ModalResult LowestModes(const SparseMatrix& K, const SparseMatrix& M, const ModalOptions& options) {
  std::string why;
  if (!options.IsValid(&why)) ThrowInvalid(why);
  const auto n = static_cast<int>(K.rows());
  if (K.cols() != n || M.rows() != n || M.cols() != n) {
    ThrowInvalid(fmt::format("K is {} × {} and M is {} × {}: both must be square and the same size",
                             K.rows(), K.cols(), M.rows(), M.cols()));
  }
  if (options.modes >= n) {
    ThrowInvalid(fmt::format("modes = {}: must be < the {} DOFs of the problem", options.modes, n));
  }
  if (options.ncv > n) {
    ThrowInvalid(fmt::format("ncv = {}: must be ≤ the {} DOFs of the problem", options.ncv, n));
  }
  const int ncv = options.ncv > 0 ? options.ncv : std::min(n, std::max(2 * options.modes + 1, 20));
  const double sigma = ShiftFromFrequency(options.shift_Hz);

  ModalResult result;
  result.summary.dofs = n;
  result.summary.ncv = ncv;
  result.summary.shift_rad2_s2 = sigma;

  LdltShiftInvert op(K, M);
  Spectra::SparseSymMatProd<double> mass_op(M);
  // The constructor calls op.set_shift(σ): the factorisation.
  Spectra::SymGEigsShiftSolver<LdltShiftInvert, Spectra::SparseSymMatProd<double>,
                               Spectra::GEigsMode::ShiftInvert>
      solver(op, mass_op, options.modes, ncv, sigma);
  result.summary.factor_s = op.factor_s();
  result.summary.modes_below_shift = op.negative_pivots();

  const Clock::time_point start = Clock::now();
  solver.init();
  // Selection by the largest |ν| = 1/|λ − σ|: the eigenvalues nearest the shift.
  const auto converged =
      static_cast<int>(solver.compute(Spectra::SortRule::LargestMagn, options.max_iterations,
                                      options.tolerance, Spectra::SortRule::SmallestAlge));
  result.summary.solve_s = SecondsSince(start);
  result.summary.converged = converged;
  result.summary.iterations = static_cast<int>(solver.num_iterations());
  result.summary.operations = static_cast<int>(solver.num_operations());
  if (solver.info() != Spectra::CompInfo::Successful) {
    throw core::NumericalError(fmt::format(
        "modal analysis: only {} of {} modes converged after {} restarts (ncv = {}, tolerance = "
        "{:g}, {} DOFs); raise ModalOptions::ncv (e.g. to {}) or max_iterations, or loosen the "
        "tolerance",
        converged, options.modes, result.summary.iterations, ncv, options.tolerance, n,
        std::min(n, 2 * ncv)));
  }
  SortAndNormalise(
      solver.eigenvalues(), solver.eigenvectors(),
      [&M](const Eigen::VectorXd& v) -> Eigen::VectorXd {
        return M.selfadjointView<Eigen::Lower>() * v;
      },
      result);
  return result;
}

ModalResult LowestModesDense(const Eigen::MatrixXd& K, const Eigen::MatrixXd& M, int modes) {
  const auto n = static_cast<int>(K.rows());
  if (K.cols() != n || M.rows() != n || M.cols() != n) {
    ThrowInvalid(fmt::format("K is {} × {} and M is {} × {}: both must be square and the same size",
                             K.rows(), K.cols(), M.rows(), M.cols()));
  }
  if (modes < 1 || modes > n) {
    ThrowInvalid(fmt::format("modes = {}: must be in [1, {}] (the DOFs of the problem)", modes, n));
  }
  ModalResult result;
  result.summary.dofs = n;
  const Clock::time_point start = Clock::now();
  const Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> solver(
      K, M, Eigen::ComputeEigenvectors | Eigen::Ax_lBx);
  result.summary.solve_s = SecondsSince(start);
  if (solver.info() != Eigen::Success) {
    throw core::NumericalError(
        "modal analysis (dense): the generalised eigen-decomposition failed; M must be symmetric "
        "positive definite");
  }
  result.summary.converged = modes;
  SortAndNormalise(
      solver.eigenvalues().head(modes), solver.eigenvectors().leftCols(modes),
      [&M](const Eigen::VectorXd& v) -> Eigen::VectorXd { return M * v; }, result);
  return result;
}

}  // namespace tpn::structure
