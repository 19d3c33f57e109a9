#include "structure/frequency_response.hpp"

#include <fmt/format.h>
#include <tbb/blocked_range.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

#include <Eigen/SparseLU>
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <mutex>
#include <numbers>
#include <utility>

#include "core/error.hpp"
#include "core/timing.hpp"

namespace tpn::structure {
namespace {

using core::SecondsSince;

bool Fail(std::string* why, std::string message) {
  if (why != nullptr) *why = std::move(message);
  return false;
}

[[noreturn]] void ThrowInput(std::string key, std::string value, std::string problem) {
  core::InputErrorInfo info;
  info.key = std::move(key);
  info.value = std::move(value);
  info.problem = std::move(problem);
  throw core::InputError(info);
}

using Complex = std::complex<double>;
using ComplexSparse = Eigen::SparseMatrix<Complex>;
// LU, not SimplicialLDLT (which factors L·D·Lᴴ, i.e. Hermitian): the dynamic stiffness
// (1 + iη)K − ω²M is complex symmetric, not Hermitian (frequency_response.hpp, DirectPointFrf).
using ComplexLu = Eigen::SparseLU<ComplexSparse, Eigen::COLAMDOrdering<int>>;

// The union pattern of K and M with both operators' values on it: setFromTriplets sums the
// duplicates K_ij + i·0 and 0 + i·M_ij exactly, so real(P) = K and imag(P) = M entry for entry,
// explicit zeros included (setFromTriplets does not prune).
ComplexSparse UnionPencil(const Eigen::SparseMatrix<double>& K,
                          const Eigen::SparseMatrix<double>& M) {
  std::vector<Eigen::Triplet<Complex>> triplets;
  triplets.reserve(static_cast<std::size_t>(K.nonZeros() + M.nonZeros()));
  for (int col = 0; col < K.outerSize(); ++col) {
    for (Eigen::SparseMatrix<double>::InnerIterator it(K, col); it; ++it)
      triplets.emplace_back(static_cast<int>(it.row()), col, Complex(it.value(), 0.0));
  }
  for (int col = 0; col < M.outerSize(); ++col) {
    for (Eigen::SparseMatrix<double>::InnerIterator it(M, col); it; ++it)
      triplets.emplace_back(static_cast<int>(it.row()), col, Complex(0.0, it.value()));
  }
  ComplexSparse P(K.rows(), K.cols());
  P.setFromTriplets(triplets.begin(), triplets.end());
  P.makeCompressed();
  return P;
}

// One thread's solver: the dynamic-stiffness matrix on the union pattern (values rewritten per
// frequency) and its LU, the pattern analysed (COLAMD) on first use.
struct SweepWorker {
  ComplexSparse A;
  ComplexLu lu;
  bool analysed = false;
};

void ValidateDirect(const Eigen::SparseMatrix<double>& K, const Eigen::SparseMatrix<double>& M,
                    int dof, const FrfOptions& options) {
  std::string why;
  if (!options.IsValid(&why)) ThrowInput("frf options", "", why);
  if (options.damping != FrfDamping::kHysteretic) {
    ThrowInput("frf options damping", ToString(options.damping),
               "the direct sweep models hysteretic damping only (a uniform modal viscous ζ has no "
               "sparse damping matrix); set FrfDamping::kHysteretic or use PointFrf");
  }
  if (K.rows() != K.cols() || K.rows() == 0) {
    ThrowInput("K", fmt::format("{} × {}", K.rows(), K.cols()),
               "the stiffness must be square and non-empty");
  }
  if (M.rows() != K.rows() || M.cols() != K.cols()) {
    ThrowInput("M", fmt::format("{} × {}", M.rows(), M.cols()),
               fmt::format("the mass must have the stiffness's size {} × {}", K.rows(), K.cols()));
  }
  if (dof < 0 || dof >= K.rows()) {
    ThrowInput("dof", std::to_string(dof),
               fmt::format("outside the {} DOFs of the operators", K.rows()));
  }
}

}  // namespace

std::string ToString(FrfDamping damping) {
  return damping == FrfDamping::kHysteretic ? "hysteretic" : "viscous";
}

bool FrfOptions::IsValid(std::string* why) const {
  if (!(std::isfinite(fmin_Hz) && fmin_Hz > 0.0))
    return Fail(why, fmt::format("fmin_Hz = {}: must be finite and > 0", fmin_Hz));
  if (!(std::isfinite(fmax_Hz) && fmax_Hz > fmin_Hz)) {
    return Fail(why,
                fmt::format("fmax_Hz = {}: must be finite and > fmin_Hz = {}", fmax_Hz, fmin_Hz));
  }
  if (points < 2) return Fail(why, fmt::format("points = {}: must be ≥ 2", points));
  if (!(zeta >= 0.0 && zeta < 1.0))
    return Fail(why, fmt::format("zeta = {}: must be in [0, 1)", zeta));
  if (damping != FrfDamping::kViscous && damping != FrfDamping::kHysteretic) {
    return Fail(
        why, fmt::format("damping = {}: must be viscous or hysteretic", static_cast<int>(damping)));
  }
  if (grain_points < 1)
    return Fail(why, fmt::format("grain_points = {}: must be ≥ 1", grain_points));
  return true;
}

std::vector<double> LogSpacedFrequencies(const FrfOptions& options) {
  std::vector<double> f(static_cast<std::size_t>(options.points));
  const double ratio = std::log(options.fmax_Hz / options.fmin_Hz);
  for (int k = 0; k < options.points; ++k) {
    f[static_cast<std::size_t>(k)] =
        options.fmin_Hz * std::exp(ratio * k / static_cast<double>(options.points - 1));
  }
  f.front() = options.fmin_Hz;  // exact ends, free of rounding in exp/log
  f.back() = options.fmax_Hz;
  return f;
}

FrfResult PointFrf(const Eigen::MatrixXd& shapes, const std::vector<double>& frequencies_Hz,
                   int dof, const FrfOptions& options) {
  std::string why;
  if (!options.IsValid(&why)) ThrowInput("frf options", "", why);
  if (dof < 0 || dof >= shapes.rows()) {
    ThrowInput("dof", std::to_string(dof),
               fmt::format("outside the {} DOFs of the mode shapes", shapes.rows()));
  }
  if (static_cast<Eigen::Index>(frequencies_Hz.size()) != shapes.cols()) {
    ThrowInput(
        "frequencies_Hz", std::to_string(frequencies_Hz.size()),
        fmt::format("one natural frequency per shape column wanted ({} columns)", shapes.cols()));
  }
  // Modal constants φᵢ(d)² and ωᵢ of the modes with f > 0.
  std::vector<std::pair<double, double>> modes;  // (φᵢ(d)², ωᵢ)
  FrfResult result;
  for (std::size_t i = 0; i < frequencies_Hz.size(); ++i) {
    if (!(frequencies_Hz[i] > 0.0)) continue;
    const double phi = shapes(dof, static_cast<Eigen::Index>(i));
    modes.emplace_back(phi * phi, 2.0 * std::numbers::pi * frequencies_Hz[i]);
    result.highest_mode_Hz = std::max(result.highest_mode_Hz, frequencies_Hz[i]);
  }
  result.modes_used = static_cast<int>(modes.size());
  result.damping = options.damping;
  result.f_Hz = LogSpacedFrequencies(options);
  const auto start = std::chrono::steady_clock::now();
  const bool hysteretic = options.damping == FrfDamping::kHysteretic;
  const double eta = 2.0 * options.zeta;
  result.receptance_m_N.reserve(result.f_Hz.size());
  result.mobility_m_s_N.reserve(result.f_Hz.size());
  const std::complex<double> i_unit(0.0, 1.0);
  for (const double f : result.f_Hz) {
    const double w = 2.0 * std::numbers::pi * f;
    std::complex<double> H = 0.0;
    for (const auto& [constant, wi] : modes) {
      const double damping_term = hysteretic ? eta * wi * wi : 2.0 * options.zeta * wi * w;
      H += constant / std::complex<double>(wi * wi - w * w, damping_term);
    }
    result.receptance_m_N.push_back(H);
    result.mobility_m_s_N.push_back(i_unit * w * H);
  }
  result.sweep_s = SecondsSince(start);
  return result;
}

FrfResult DirectPointFrf(const Eigen::SparseMatrix<double>& K, const Eigen::SparseMatrix<double>& M,
                         int dof, const FrfOptions& options, const FrfProgressFn& progress) {
  ValidateDirect(K, M, dof, options);
  const auto start = std::chrono::steady_clock::now();
  const ComplexSparse pencil = UnionPencil(K, M);
  const Eigen::Index nnz = pencil.nonZeros();
  const Complex stiffness_factor(1.0, 2.0 * options.zeta);  // 1 + iη, η = 2ζ

  FrfResult result;
  result.damping = FrfDamping::kHysteretic;
  result.direct = true;
  result.f_Hz = LogSpacedFrequencies(options);
  const int points = options.points;
  result.receptance_m_N.assign(result.f_Hz.size(), Complex(0.0, 0.0));
  result.mobility_m_s_N.assign(result.f_Hz.size(), Complex(0.0, 0.0));

  // Progress after every 10 % of the points; the mutex serialises the callback and keeps the
  // reported counts increasing.
  const int report_every = std::max(1, (points + 9) / 10);
  std::atomic<int> done{0};
  std::mutex progress_mutex;
  int reported = 0;

  tbb::enumerable_thread_specific<SweepWorker> workers;
  const auto solve_range = [&](const tbb::blocked_range<int>& range) {
    SweepWorker& worker = workers.local();
    if (!worker.analysed) {
      worker.A = pencil;
      worker.lu.analyzePattern(worker.A);
      worker.analysed = true;
    }
    Eigen::VectorXcd rhs = Eigen::VectorXcd::Zero(K.rows());
    rhs(dof) = 1.0;
    for (int k = range.begin(); k != range.end(); ++k) {
      const double f = result.f_Hz[static_cast<std::size_t>(k)];
      const double w = 2.0 * std::numbers::pi * f;
      const Complex* kv_mv = pencil.valuePtr();  // real: K_ij, imaginary: M_ij
      Complex* a = worker.A.valuePtr();
      for (Eigen::Index p = 0; p < nnz; ++p)
        a[p] = stiffness_factor * kv_mv[p].real() - w * w * kv_mv[p].imag();
      worker.lu.factorize(worker.A);
      if (worker.lu.info() != Eigen::Success) {
        throw core::NumericalError(fmt::format(
            "direct FRF: (1 + iη)K − ω²M is singular at f = {:.6g} Hz (η = {:g}): {}; with η = 0 "
            "the frequency may coincide with a natural frequency, otherwise K is singular "
            "(unconstrained rigid-body motion)",
            f, 2.0 * options.zeta, worker.lu.lastErrorMessage()));
      }
      const Eigen::VectorXcd x = worker.lu.solve(rhs);
      const Complex H = x(dof);
      if (!std::isfinite(H.real()) || !std::isfinite(H.imag())) {
        throw core::NumericalError(fmt::format(
            "direct FRF: the receptance at f = {:.6g} Hz is not finite ({}, {}): the dynamic "
            "stiffness is numerically singular (K singular, or η = 0 on a natural frequency)",
            f, H.real(), H.imag()));
      }
      result.receptance_m_N[static_cast<std::size_t>(k)] = H;
      result.mobility_m_s_N[static_cast<std::size_t>(k)] = Complex(0.0, w) * H;
      const int now_done = ++done;
      if (progress && (now_done % report_every == 0 || now_done == points)) {
        const std::scoped_lock lock(progress_mutex);
        if (now_done > reported) {
          reported = now_done;
          progress(now_done, points, SecondsSince(start));
        }
      }
    }
  };
  tbb::parallel_for(
      tbb::blocked_range<int>(0, points, static_cast<std::size_t>(options.grain_points)),
      solve_range);
  result.sweep_s = SecondsSince(start);
  return result;
}

std::vector<int> MobilityPeaks(const FrfResult& result) {
  std::vector<int> peaks;
  const auto& Y = result.mobility_m_s_N;
  for (std::size_t k = 1; k + 1 < Y.size(); ++k) {
    const double a = std::abs(Y[k]);
    if (a > std::abs(Y[k - 1]) && a > std::abs(Y[k + 1])) peaks.push_back(static_cast<int>(k));
  }
  return peaks;
}

double MobilityLevel_dB(std::complex<double> mobility_m_s_N) {
  return 20.0 * std::log10(std::abs(mobility_m_s_N));
}

}  // namespace tpn::structure
