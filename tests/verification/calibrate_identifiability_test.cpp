// Identifiability of the stiffness calibration (issue 7): footprints made by the model itself
// (quick mesh graded to the patch as `tpn calibrate stiffness` does, the Table 3.4 loads) with
// known constants — Table 3.1's with the tread's G −40 % and E_cross +30 %, the sidewall's G
// +40 % — are fitted from Table 3.1 by the least-squares refinement (Ipopt on ½Σe²:
// the refinement every build has; Ceres needs TPN_WITH_CERES). The Jacobian of
// the nine errors at the truth says which constants footprints determine (its right singular
// vectors with σ ≥ 10 % of the largest: a constant with at least half its weight there is
// "determined"); those must come back within 5 %, and the fit must reproduce its own footprints.
// The singular values and the recovery of every constant are printed for the note.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <filesystem>

#include "calibrate/footprint_objective.hpp"
#include "calibrate/refine.hpp"
#include "contact/rolling.hpp"
#include "core/case.hpp"
#include "core/tire_file.hpp"
#include "support/sanitizers.hpp"

namespace tpn::calibrate {
namespace {

namespace fs = std::filesystem;

TEST(CalibrationIdentifiability, FootprintsOfKnownConstantsGiveBackTheConstantsTheyDetermine) {
  if (tpn::testing::kSanitizedBuild) {
    GTEST_SKIP() << "85 s in Release; GeneticSearch.OneAndTwoThreads* runs the same footprint "
                    "objective under the sanitizers";
  }
  core::Case c = core::LoadCase(fs::path(TPN_SOURCE_DIR) / "data/cases/standard_70kmh.toml");
  c.mesh.preset = core::MeshPreset::kQuick;
  c.mesh.patch_grading = 0.6;
  const core::TireSpec expected =
      core::LoadTireFile(fs::path(TPN_SOURCE_DIR) / "data/tires/piarc_smooth_table_3_1.toml");
  c.tire_spec = expected;
  const auto parameters = StiffnessParameters(expected, {});
  const std::vector<double> truth{1.0, 1.3, 0.6, 1.0, 1.0, 1.0, 1.4, 1.0};

  FootprintObjectiveOptions o;
  o.footprint.contact = contact::ContactOptionsOf(c);
  std::vector<MeasuredFootprint> loads{
      {1980, 0.1, 0.1, 0.005}, {2920, 0.1, 0.1, 0.005}, {3980, 0.1, 0.1, 0.005}};
  const Evaluation made = FootprintObjective(c, loads, parameters, o).Evaluate(truth);
  ASSERT_TRUE(made.converged) << made.failure;
  std::vector<MeasuredFootprint> measured;
  for (const auto& f : made.footprints)
    measured.push_back({f.load_N, f.length_m, f.width_m, f.area_m2});
  const FootprintObjective objective(c, measured, parameters, o);

  // Which constants the footprints determine: the Jacobian at the truth.
  const Evaluation at_truth = objective.Evaluate(truth);
  ASSERT_LT(at_truth.Worst(), 1e-12);  // the model reproduces itself
  const Eigen::MatrixXd J = objective.Jacobian(at_truth);
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(J, Eigen::ComputeThinV);
  const Eigen::VectorXd sv = svd.singularValues();
  std::vector<double> share(parameters.size(), 0.0);
  for (Eigen::Index k = 0; k < sv.size(); ++k) {
    if (sv(k) < 0.1 * sv(0)) continue;
    for (Eigen::Index i = 0; i < J.cols(); ++i) {
      share[static_cast<std::size_t>(i)] += svd.matrixV()(i, k) * svd.matrixV()(i, k);
    }
  }
  fmt::print("singular values of the 9 × 8 Jacobian at the truth: {:.3g}\n",
             fmt::join(std::vector<double>(sv.data(), sv.data() + sv.size()), ", "));

  RefineOptions refine;
  refine.max_iterations = 25;
  refine.tolerance = 1e-8;
  refine.ipopt_objective = ObjectiveKind::kLeastSquares;
  const RefineResult r =
      RefineIpopt(objective, std::vector<double>(parameters.size(), 1.0), refine);
  fmt::print("{}; {} evaluations; worst error {:.3g} %\n", r.stop_reason, objective.evaluations(),
             100.0 * r.best.Worst());
  // A constant is determined by the footprints when half its variation lies in the Jacobian's
  // resolved directions (share, above).
  const auto determined = [&](std::size_t i) { return share[i] >= 0.5; };
  const auto relative_error = [&](const std::vector<double>& x, std::size_t i) {
    return (x[i] - truth[i]) / truth[i];
  };
  // How the fit got there: the footprints' worst error and the determined constants' worst error.
  for (const RefineIteration& it : r.history) {
    double determined_error = 0.0;
    for (std::size_t i = 0; i < parameters.size(); ++i) {
      if (determined(i))
        determined_error = std::max(determined_error, std::abs(relative_error(it.x, i)));
    }
    fmt::print(
        "  iteration {:2d}: {:4d} evaluations, worst footprint error {:.3g} %, "
        "determined constants within {:.2f} %\n",
        it.iteration, it.evaluations, 100.0 * it.worst, 100.0 * determined_error);
  }
  fmt::print("  {:<30} {:>10} {:>10} {:>9} {:>8}\n", "constant", "truth", "recovered", "error",
             "share");
  int determined_count = 0;
  for (std::size_t i = 0; i < parameters.size(); ++i) {
    const double error = relative_error(r.best.x, i);
    fmt::print("  {:<30} {:10.4g} {:10.4g} {:+8.2f} % {:8.3f}\n", parameters[i].Name(),
               parameters[i].FileValue(truth[i]), parameters[i].FileValue(r.best.x[i]),
               100.0 * error, share[i]);
    if (determined(i)) {
      ++determined_count;
      // Issue 7: recovered within 5 % for the constants the footprints determine.
      EXPECT_LE(std::abs(error), 0.05) << parameters[i].Name();
    }
  }
  EXPECT_GE(determined_count, 2);  // measured here: the tread's E_circumferential and G
  // The fit reproduces its own footprints to 0.1 % (length, width, √area), from errors of
  // several per cent at Table 3.1.
  EXPECT_GT(objective.Evaluate(std::vector<double>(parameters.size(), 1.0)).Worst(), 0.03);
  EXPECT_LT(r.best.Worst(), 1e-3);
}

}  // namespace
}  // namespace tpn::calibrate
