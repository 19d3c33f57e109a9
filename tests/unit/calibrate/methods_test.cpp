// Every calibration method on one small footprint problem (quick mesh, two loads): footprints
// made by the model itself at known constants, searched from the expected ones (Table 3.1). One
// helper runs each method the same way; the genetic search is also checked for its parallel
// two-pass evaluation (no lookup misses), elitism and an exact resume.
#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <filesystem>

#include "calibrate/genetic.hpp"
#include "calibrate/refine.hpp"
#include "calibrate/stiffness_calibration.hpp"
#include "contact/rolling.hpp"
#include "core/case.hpp"
#include "core/tire_file.hpp"
#include "support/sanitizers.hpp"
#include "tire/material.hpp"

namespace tpn::calibrate {
namespace {

namespace fs = std::filesystem;

// The small problem: the standard case's tire on the quick mesh graded to the patch, loads 2000
// and 3500 N.
struct SmallProblem {
  core::Case c;
  core::TireSpec expected;
  std::vector<StiffnessParameter> parameters;
  std::vector<double> truth;  // scaled
  std::vector<MeasuredFootprint> measured;
};

// The objective's options for a case: its contact law (as `tpn calibrate stiffness` sets them).
FootprintObjectiveOptions OptionsFor(const core::Case& c) {
  FootprintObjectiveOptions o;
  o.footprint.contact = contact::ContactOptionsOf(c);
  return o;
}

const SmallProblem& Problem() {
  static const SmallProblem p = [] {
    SmallProblem s;
    s.c = core::LoadCase(fs::path(TPN_SOURCE_DIR) / "data/cases/standard_70kmh.toml");
    s.c.mesh.preset = core::MeshPreset::kQuick;
    s.c.mesh.patch_grading = 0.6;  // as `tpn calibrate stiffness`
    s.expected =
        core::LoadTireFile(fs::path(TPN_SOURCE_DIR) / "data/tires/piarc_smooth_table_3_1.toml");
    s.c.tire_spec = s.expected;
    s.parameters = StiffnessParameters(s.expected, {});
    // Known constants: the tread softer in shear and across, the sidewall stiffer in shear.
    s.truth = {1.0, 1.3, 0.6, 1.0, 1.0, 1.0, 1.4, 1.0};
    // "Measured" = the model's own footprints at the truth; only the loads of `loads_only` are
    // used (its sizes just have to be valid).
    const std::vector<MeasuredFootprint> loads_only{{2000.0, 0.1, 0.1, 0.005},
                                                    {3500.0, 0.1, 0.1, 0.005}};
    const FootprintObjective model(s.c, loads_only, s.parameters, OptionsFor(s.c));
    const Evaluation at_truth = model.Evaluate(s.truth);
    EXPECT_TRUE(at_truth.converged) << at_truth.failure;
    for (const SimulatedFootprint& f : at_truth.footprints) {
      s.measured.push_back({f.load_N, f.length_m, f.width_m, f.area_m2});
    }
    return s;
  }();
  return p;
}

StiffnessCalibrationOptions SmallOptions(Method method) {
  StiffnessCalibrationOptions o;
  o.method = method;
  o.genetic.population = 12;
  o.genetic.max_generations = 3;
  o.genetic.window = 10;  // no early stop: every method spends a fixed budget
  o.genetic.seed = 3;
  o.refine.max_iterations = 6;
  return o;
}

// The shared helper: one method on the small problem, and what every method must deliver.
StiffnessCalibrationResult RunAndCheck(Method method) {
  const SmallProblem& p = Problem();
  const StiffnessCalibrationResult r =
      CalibrateStiffness(p.c, p.expected, p.measured, SmallOptions(method));
  EXPECT_TRUE(r.best.converged);
  // The start is off by a few per cent (measured: 2.9 %; the truth is 30–40 % away in three
  // constants).
  EXPECT_GT(r.start.Worst(), 0.02);
  // Every method at least halves the worst error within its small budget.
  EXPECT_LT(r.best.Worst(), 0.5 * r.start.Worst())
      << MethodName(method) << ": start " << r.start.Worst() << ", best " << r.best.Worst();
  // The answer is an admissible tire (Eq 3.3–3.5) within the bounds.
  EXPECT_FALSE(tire::CheckGroupMaterial(r.tire.tread, "tread").has_value());
  EXPECT_FALSE(tire::CheckGroupMaterial(r.tire.sidewall, "sidewall").has_value());
  for (std::size_t i = 0; i < r.parameters.size(); ++i) {
    EXPECT_GE(r.best.x[i], r.parameters[i].lower);
    EXPECT_LE(r.best.x[i], r.parameters[i].upper);
  }
  EXPECT_EQ(r.history.front().stage, "start");
  EXPECT_EQ(r.stop_reasons.size(), method == Method::kGaIpopt ? 2u : 1u);
  return r;
}

class EveryMethod : public ::testing::TestWithParam<Method> {};

TEST_P(EveryMethod, HalvesTheWorstErrorOnTheSmallProblem) {
  if (GetParam() == Method::kCeres && !CeresAvailable()) {
    GTEST_SKIP() << "built without Ceres (TPN_WITH_CERES=OFF: Debian's libceres links GPL-2+ "
                    "SuiteSparse modules)";
  }
  if (tpn::testing::kSanitizedBuild) {
    GTEST_SKIP() << "11 to 31 s in Release; GeneticSearch.OneAndTwoThreadsGiveTheSameSearch "
                    "runs the search's evaluation of footprints under the sanitizers";
  }
  const StiffnessCalibrationResult r = RunAndCheck(GetParam());
  const std::string expected_stage = GetParam() == Method::kCeres ? "ceres"
                                     : GetParam() == Method::kGa  ? "ga"
                                                                  : "ipopt";
  EXPECT_EQ(r.history.back().stage, expected_stage);
}

INSTANTIATE_TEST_SUITE_P(Calibration, EveryMethod,
                         ::testing::Values(Method::kGa, Method::kCeres, Method::kIpopt,
                                           Method::kGaIpopt),
                         [](const auto& info) {
                           std::string n = MethodName(info.param);
                           for (char& ch : n) ch = ch == '+' ? '_' : ch;
                           return n;
                         });

TEST(GeneticSearch, ParallelPassesFindEveryOffspringKeepTheBestAndResumeExactly) {
  if (tpn::testing::kSanitizedBuild) {
    GTEST_SKIP() << "22 s in Release; GeneticSearch.OneAndTwoThreadsGiveTheSameSearch runs the "
                    "parallel passes under the sanitizers";
  }
  const SmallProblem& p = Problem();
  const FootprintObjective objective(p.c, p.measured, p.parameters, OptionsFor(p.c));
  GeneticOptions o = SmallOptions(Method::kGa).genetic;
  o.max_generations = 3;
  GeneticState after_one;
  std::vector<GenerationRecord> records_after_one;
  std::vector<GenerationRecord> seen;
  const GeneticResult whole =
      RunGenetic(objective, o, nullptr, {}, [&](const GenerationRecord& g, const GeneticState& s) {
        seen.push_back(g);
        if (g.generation == 1) {
          after_one = s;
          records_after_one = seen;
        }
      });
  ASSERT_EQ(whole.history.size(), 4u);  // generation 0 (initial) to 3
  for (std::size_t k = 0; k < whole.history.size(); ++k) {
    EXPECT_EQ(whole.history[k].lookup_misses, 0) << "generation " << k;
    if (k > 0) {
      EXPECT_LE(whole.history[k].best, whole.history[k - 1].best);  // pure elitism
    }
  }
  EXPECT_EQ(whole.state.evaluations, 12 * 4);
  // Resumed after generation 1: the same generations 2 and 3, to the bit.
  const GeneticResult resumed = RunGenetic(objective, o, &after_one, records_after_one);
  ASSERT_EQ(resumed.history.size(), whole.history.size());
  EXPECT_EQ(resumed.state.x, whole.state.x);
  EXPECT_EQ(resumed.state.f, whole.state.f);
  EXPECT_EQ(resumed.best.x, whole.best.x);
}

TEST(GeneticSearch, OneAndTwoThreadsGiveTheSameSearch) {
  // The standard: results do not depend on the thread count beyond round-off. Each candidate's
  // footprint is solved on one thread and the search's randomness does not see the threads, so
  // one generation of 12 gives the same population either way (to 1e-12 relative).
  const SmallProblem& p = Problem();
  const FootprintObjective objective(p.c, p.measured, p.parameters, OptionsFor(p.c));
  GeneticOptions o = SmallOptions(Method::kGa).genetic;
  o.max_generations = 1;
  // Under the sanitizers (`make test-sanitize`, 10 to 60 times slower) a generation of 4: the
  // same parallel passes over a third of the footprints.
  if (tpn::testing::kSanitizedBuild) o.population = 4;
  auto run = [&](int threads) {
    const tbb::global_control limit(tbb::global_control::max_allowed_parallelism, threads);
    return RunGenetic(objective, o);
  };
  const GeneticResult one = run(1);
  const GeneticResult two = run(2);
  ASSERT_EQ(one.state.f.size(), two.state.f.size());
  for (std::size_t i = 0; i < one.state.f.size(); ++i) {
    EXPECT_NEAR(two.state.f[i], one.state.f[i], 1e-12 * std::abs(one.state.f[i])) << i;
    for (std::size_t j = 0; j < one.state.x[i].size(); ++j) {
      EXPECT_NEAR(two.state.x[i][j], one.state.x[i][j], 1e-12) << i << ", " << j;
    }
  }
}

}  // namespace
}  // namespace tpn::calibrate
