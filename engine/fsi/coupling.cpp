#include "fsi/coupling.hpp"

#include <fmt/format.h>

#include <Eigen/QR>
#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>
#include <vector>

#include "io/archive.hpp"

namespace tpn::fsi {

namespace {

bool Fail(std::string* why, std::string message) {
  if (why) *why = std::move(message);
  return false;
}

// Relative size below which a secant pair's pivot counts as dependent on the others.
constexpr double kSecantFilter = 1e-8;
// Secant pairs given to the least-squares model at most (the newest). More than the interface
// size is fine: the pivoting keeps the best-conditioned ones.
constexpr Eigen::Index kMaxSecantPairs = 100;

// ‖a − b‖ / ‖a‖, 0 when both vanish (nothing moved and nothing pushes).
double RelativeChange(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  const double change = (a - b).norm();
  const double size = a.norm();
  if (size > 0) return change / size;
  return change > 0 ? std::numeric_limits<double>::infinity() : 0.0;
}

// The columns of the blocks side by side, at most max_columns of them.
Eigen::MatrixXd Columns(const std::vector<Eigen::MatrixXd>& blocks, Eigen::Index rows,
                        Eigen::Index max_columns) {
  Eigen::Index n = 0;
  for (const auto& b : blocks) n += b.cols();
  n = std::min(n, max_columns);
  Eigen::MatrixXd m(rows, n);
  Eigen::Index c = 0;
  for (const auto& b : blocks)
    for (Eigen::Index j = 0; j < b.cols() && c < n; ++j) m.col(c++) = b.col(j);
  return m;
}

// Secant pairs of one step's iterates, newest first: ΔR = r_(i+1) − r_i and ΔH = H_(i+1) − H_i.
std::pair<Eigen::MatrixXd, Eigen::MatrixXd> SecantPairs(const std::vector<Eigen::VectorXd>& r,
                                                        const std::vector<Eigen::VectorXd>& h,
                                                        Eigen::Index rows) {
  const std::size_t m = r.size();
  const auto cols = static_cast<Eigen::Index>(m > 0 ? m - 1 : 0);
  Eigen::MatrixXd V(rows, cols), W(rows, cols);
  for (std::size_t i = 0; i + 1 < m; ++i) {
    V.col(static_cast<Eigen::Index>(i)) = r[m - 1 - i] - r[m - 2 - i];
    W.col(static_cast<Eigen::Index>(i)) = h[m - 1 - i] - h[m - 2 - i];
  }
  return {std::move(V), std::move(W)};
}

}  // namespace

bool CouplingOptions::IsValid(std::string* why) const {
  if (!(stress_tolerance > 0 && stress_tolerance < 1))
    return Fail(why, fmt::format("stress_tolerance = {}: accepted 0 < ε_τ < 1", stress_tolerance));
  if (!(displacement_tolerance > 0 && displacement_tolerance < 1))
    return Fail(why, fmt::format("displacement_tolerance = {}: accepted 0 < ε_d < 1",
                                 displacement_tolerance));
  if (max_iterations < 1 || max_iterations > 1000)
    return Fail(why, fmt::format("max_iterations = {}: accepted 1 to 1000", max_iterations));
  if (!(initial_relaxation > 0 && initial_relaxation <= 1))
    return Fail(why,
                fmt::format("initial_relaxation = {}: accepted 0 < ω ≤ 1", initial_relaxation));
  if (reuse_steps < 0 || reuse_steps > 100)
    return Fail(why, fmt::format("reuse_steps = {}: accepted 0 to 100", reuse_steps));
  return true;
}

InterfaceCoupling::InterfaceCoupling(CouplingOptions options) : options_(std::move(options)) {}

CouplingStepReport InterfaceCoupling::Step(const FluidSolve& fluid, const StructureSolve& structure,
                                           Eigen::VectorXd& displacement,
                                           Eigen::VectorXd& traction) {
  const Eigen::Index n = displacement.size();
  CouplingStepReport report;
  Eigen::VectorXd d = displacement;
  Eigen::VectorXd previous_traction = last_traction_;
  // This step's iterates for the accelerations: residuals r = S(F(d)) − d and outputs S(F(d)).
  std::vector<Eigen::VectorXd> residuals, outputs;
  double omega = options_.initial_relaxation;
  Eigen::VectorXd output;
  for (int k = 1; k <= options_.max_iterations; ++k) {
    traction = fluid(d);           // Eq 4.17
    output = structure(traction);  // Eq 4.18
    const Eigen::VectorXd residual = output - d;
    report.iterations = k;
    // Eq 4.19 against the last traction (the previous step's on the first iteration).
    report.stress_residual = previous_traction.size() == traction.size()
                                 ? RelativeChange(traction, previous_traction)
                                 : std::numeric_limits<double>::infinity();
    report.displacement_residual = RelativeChange(output, d);  // Eq 4.20
    previous_traction = traction;
    if (report.stress_residual <= options_.stress_tolerance &&
        report.displacement_residual <= options_.displacement_tolerance) {
      report.converged = true;
      break;
    }
    if (k == options_.max_iterations) break;
    residuals.push_back(residual);
    outputs.push_back(output);
    switch (options_.acceleration) {
      case Acceleration::kNone:
        d = output;
        break;
      case Acceleration::kAitken: {
        if (residuals.size() >= 2) {
          const Eigen::VectorXd& r0 = residuals[residuals.size() - 2];
          const Eigen::VectorXd dr = residual - r0;
          const double dr2 = dr.squaredNorm();
          if (dr2 > 0) omega = -omega * r0.dot(dr) / dr2;
        }
        d += omega * residual;
        break;
      }
      case Acceleration::kIqnIls: {
        // Secant pairs of this step (consecutive differences, newest first), then the older
        // steps'; α minimises ‖V α + r‖ and the new iterate is S(F(d)) + W α.
        auto [V_now, W_now] = SecantPairs(residuals, outputs, n);
        std::vector<Eigen::MatrixXd> vb = {std::move(V_now)}, wb = {std::move(W_now)};
        for (std::size_t s = 0; s < old_residual_differences_.size(); ++s) {
          vb.push_back(old_residual_differences_[s]);
          wb.push_back(old_output_differences_[s]);
        }
        const Eigen::MatrixXd V = Columns(vb, n, kMaxSecantPairs);
        const Eigen::MatrixXd W = Columns(wb, n, kMaxSecantPairs);
        if (V.cols() == 0) {
          d += options_.initial_relaxation * residual;
          break;
        }
        // Column-pivoted QR with a relative threshold drops the pairs that are (nearly) linear
        // combinations of others (the filtering of IQN-ILS): pairs from iterates that differ
        // only by round-off would otherwise give an arbitrary step.
        Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(V);
        qr.setThreshold(kSecantFilter);
        if (qr.rank() == 0) {
          d += options_.initial_relaxation * residual;
          break;
        }
        const Eigen::VectorXd alpha = qr.solve(-residual);
        if (!alpha.allFinite()) {
          d += options_.initial_relaxation * residual;
          break;
        }
        d = output + W * alpha;
        break;
      }
    }
  }
  if (options_.acceleration == Acceleration::kIqnIls && options_.reuse_steps > 0 &&
      !residuals.empty()) {
    // Keep this step's pairs, the last iterate's included, for the next steps.
    residuals.push_back(output - d);
    outputs.push_back(output);
    auto [V, W] = SecantPairs(residuals, outputs, n);
    old_residual_differences_.push_front(std::move(V));
    old_output_differences_.push_front(std::move(W));
    while (old_residual_differences_.size() > static_cast<std::size_t>(options_.reuse_steps)) {
      old_residual_differences_.pop_back();
      old_output_differences_.pop_back();
    }
  }
  displacement = output;
  last_traction_ = traction;
  ++statistics_.steps;
  statistics_.iterations += report.iterations;
  statistics_.most_iterations = std::max(statistics_.most_iterations, report.iterations);
  if (!report.converged) ++statistics_.not_converged;
  return report;
}

void InterfaceCoupling::Save(io::ArchiveWriter& out) const {
  out.PutInts("coupling.statistics",
              std::vector<std::int64_t>{statistics_.steps, statistics_.iterations,
                                        statistics_.not_converged, statistics_.most_iterations});
  out.PutVector("coupling.last_traction", last_traction_);
  out.PutInt("coupling.secant_steps", static_cast<std::int64_t>(old_residual_differences_.size()));
  for (std::size_t s = 0; s < old_residual_differences_.size(); ++s) {
    out.PutMatrix(fmt::format("coupling.residual_differences{}", s), old_residual_differences_[s]);
    out.PutMatrix(fmt::format("coupling.output_differences{}", s), old_output_differences_[s]);
  }
}

void InterfaceCoupling::Load(io::ArchiveReader& in) {
  const std::vector<std::int64_t> s = in.GetInts("coupling.statistics");
  if (s.size() != 4)
    in.Fail("coupling.statistics", "not 4 counts", "steps, iterations, not converged, most");
  statistics_ = {s[0], s[1], s[2], static_cast<int>(s[3])};
  last_traction_ = in.GetVector("coupling.last_traction");
  const std::int64_t steps = in.GetInt("coupling.secant_steps");
  if (steps < 0 || steps > options_.reuse_steps)
    in.Fail("coupling.secant_steps", fmt::format("{}", steps),
            fmt::format("0 to the reuse_steps of the coupling options ({})", options_.reuse_steps));
  old_residual_differences_.clear();
  old_output_differences_.clear();
  for (std::int64_t k = 0; k < steps; ++k) {
    old_residual_differences_.push_back(
        in.GetMatrix(fmt::format("coupling.residual_differences{}", k)));
    old_output_differences_.push_back(
        in.GetMatrix(fmt::format("coupling.output_differences{}", k)));
  }
}

void InterfaceCoupling::Forget(const CouplingStatistics& statistics) {
  statistics_ = statistics;
  last_traction_.resize(0);
  old_residual_differences_.clear();
  old_output_differences_.clear();
}

}  // namespace tpn::fsi
