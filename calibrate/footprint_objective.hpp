// The footprint objective of the stiffness calibration (thesis §3.5, Eq 3.38): for a candidate of
// scaled constants, the tire of the case rebuilt with them, inflated and pressed onto the case's
// pavement at every measured load (contact/footprint.hpp), and the signed relative errors
//   e_√A = (√A_s − √A_e)/√A_e,  e_W = (W_s − W_e)/W_e,  e_L = (L_s − L_e)/L_e   per load,
// in that order, load by load. Eq 3.38 minimises their largest magnitude (minimax); the
// least-squares option minimises Σ e².
//
// A candidate whose inflation or load step does not converge (core::NumericalError) is not an
// error of the calibration: it gets `failure_error` for every residual, so a search moves away
// from it, and its message is kept.
#pragma once

#include <Eigen/Core>

#include <atomic>
#include <string>
#include <vector>

#include "calibrate/measured_footprints.hpp"
#include "calibrate/stiffness_parameters.hpp"
#include "contact/footprint.hpp"
#include "core/case.hpp"
#include "pavement/surface.hpp"

namespace tpn::calibrate {

enum class ObjectiveKind { kMinimax, kLeastSquares };

struct FootprintObjectiveOptions {
  // The footprint solver's options; the contact law is the case's (contact::ContactOptionsOf).
  contact::FootprintOptions footprint;
  // Residual given to each measure of a candidate whose footprint does not converge: 1 = 100 %.
  double failure_error = 1.0;
  // Forward-difference step of the Jacobian in scaled coordinates (1 = the expected value). The
  // patch measures are piecewise smooth (the interpolated edge moves smoothly until a node enters
  // or leaves the patch), so the step is not taken near round-off: 1 % of the expected value.
  double jacobian_step = 1e-2;
  // Added to the residuals (empty: nothing). The multi-fidelity search of the calibration
  // (stiffness_calibration.hpp) evaluates a coarse mesh and adds the fine mesh's residuals minus
  // the coarse mesh's at the starting point, so the coarse search aims at the fine mesh's answer.
  std::vector<double> residual_offset;
};

struct SimulatedFootprint {
  double load_N = 0.0;
  double length_m = 0.0, width_m = 0.0, area_m2 = 0.0;
  std::vector<Eigen::Vector2d> outline_m;  // the longest loop of the patch outline
};

struct Evaluation {
  std::vector<double> x;          // scaled constants (after the admissibility projection)
  std::vector<double> residuals;  // e_√A, e_W, e_L per load, loads ascending
  std::vector<SimulatedFootprint> footprints;  // empty if not converged
  bool converged = false;
  std::string failure;  // the solver's message when not converged
  double seconds = 0.0;

  [[nodiscard]] double Worst() const;       // max |e| (Eq 3.38's inner max)
  [[nodiscard]] double SumSquares() const;  // Σ e²
  [[nodiscard]] double Value(ObjectiveKind kind) const;
};

class FootprintObjective {
 public:
  // `base` gives the tire (its geometry and the constants that are not parameters), mesh,
  // inflation, friction and pavement. Throws core::InputError if the options are invalid.
  FootprintObjective(core::Case base, std::vector<MeasuredFootprint> measured,
                     std::vector<StiffnessParameter> parameters,
                     FootprintObjectiveOptions options = {});

  // One candidate; thread-safe (each call builds its own tire). x is projected first
  // (ProjectAdmissible), and the evaluation reports the projected x.
  [[nodiscard]] Evaluation Evaluate(const std::vector<double>& x) const;
  // Several candidates, evaluated in parallel (oneTBB); results in the order of xs.
  [[nodiscard]] std::vector<Evaluation> EvaluateAll(
      const std::vector<std::vector<double>>& xs) const;
  // ∂e/∂x by forward differences about `at` (an evaluation of this objective), the n columns
  // evaluated in parallel; rows as Evaluation::residuals. A step that would leave the upper bound
  // is taken backwards.
  [[nodiscard]] Eigen::MatrixXd Jacobian(const Evaluation& at) const;

  [[nodiscard]] const std::vector<StiffnessParameter>& parameters() const { return parameters_; }
  [[nodiscard]] const std::vector<MeasuredFootprint>& measured() const { return measured_; }
  [[nodiscard]] const core::Case& base() const { return base_; }
  [[nodiscard]] std::size_t ResidualCount() const { return 3 * measured_.size(); }
  // Footprint evaluations so far (each one inflation and one solve per load).
  [[nodiscard]] long evaluations() const { return evaluations_.load(); }

 private:
  core::Case base_;
  std::vector<MeasuredFootprint> measured_;
  std::vector<StiffnessParameter> parameters_;
  FootprintObjectiveOptions options_;
  pavement::Surface surface_;
  mutable std::atomic<long> evaluations_{0};
};

// The measured footprint's three measures and the simulated ones' relative errors, as printed in
// the Table 3.4-style comparison: e_√A, e_W, e_L of load k are residuals[3k..3k+2].
inline constexpr int kResidualsPerLoad = 3;

}  // namespace tpn::calibrate
