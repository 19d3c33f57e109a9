#include "calibrate/stiffness_calibration.hpp"

#include <chrono>

#include "contact/rolling.hpp"
#include "core/error.hpp"

namespace tpn::calibrate {

std::string MethodName(Method method) {
  switch (method) {
    case Method::kGa:
      return "ga";
    case Method::kCeres:
      return "ceres";
    case Method::kIpopt:
      return "ipopt";
    case Method::kGaIpopt:
      return "ga+ipopt";
  }
  return {};
}

std::optional<Method> ParseMethod(std::string_view name) {
  for (Method m : {Method::kGa, Method::kCeres, Method::kIpopt, Method::kGaIpopt}) {
    if (MethodName(m) == name) return m;
  }
  return std::nullopt;
}

StiffnessCalibrationResult CalibrateStiffness(const core::Case& c, const core::TireSpec& expected,
                                              const std::vector<MeasuredFootprint>& measured,
                                              const StiffnessCalibrationOptions& options,
                                              const CalibrationHooks& hooks) {
  const auto t0 = std::chrono::steady_clock::now();
  auto seconds = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  };
  StiffnessCalibrationResult result;
  result.parameters = StiffnessParameters(expected, options.parameters);
  result.measured = measured;
  FootprintObjectiveOptions footprint = options.footprint;
  footprint.footprint.contact = contact::ContactOptionsOf(c);
  footprint.residual_offset.clear();
  const FootprintObjective fine(c, measured, result.parameters, footprint);

  long coarse_evaluations = 0;
  // A resumed search on the case's own mesh: the evaluations its state counts were made by the
  // process that was killed, not by `fine`, yet they are the search's (as in an uninterrupted run).
  long restored_evaluations = 0;
  const auto evaluations = [&] {
    return fine.evaluations() + coarse_evaluations + restored_evaluations;
  };
  auto record = [&](std::string stage, int iteration, double worst, double sum_squares,
                    std::vector<double> x) {
    CalibrationRecord r{std::move(stage), iteration, evaluations(), worst,
                        sum_squares,      seconds(), std::move(x)};
    result.history.push_back(r);
    if (hooks.on_record) hooks.on_record(r);
  };

  const std::vector<double> x0(result.parameters.size(), 1.0);
  result.start = fine.Evaluate(x0);
  if (!result.start.converged) {
    throw core::NumericalError(
        "stiffness calibration: the footprint at the expected constants "
        "does not converge: " +
        result.start.failure);
  }
  record("start", 0, result.start.Worst(), result.start.SumSquares(), result.start.x);
  Evaluation best = result.start;
  auto keep = [&](const Evaluation& e, ObjectiveKind kind) {
    if (e.converged && e.Value(kind) < best.Value(kind)) best = e;
  };

  if (options.method == Method::kGa || options.method == Method::kGaIpopt) {
    GeneticOptions genetic = options.genetic;
    genetic.objective = options.objective;
    std::optional<FootprintObjective> coarse;
    if (options.search_mesh) {
      core::Case cc = c;
      cc.mesh = *options.search_mesh;
      FootprintObjectiveOptions shifted = footprint;
      shifted.residual_offset.clear();
      const FootprintObjective unshifted(cc, measured, result.parameters, shifted);
      const Evaluation at_start = unshifted.Evaluate(x0);
      coarse_evaluations += unshifted.evaluations();
      if (at_start.converged) {
        for (std::size_t i = 0; i < at_start.residuals.size(); ++i) {
          shifted.residual_offset.push_back(result.start.residuals[i] - at_start.residuals[i]);
        }
        coarse.emplace(cc, measured, result.parameters, shifted);
      }
    }
    const FootprintObjective& search = coarse ? *coarse : fine;
    if (!coarse && hooks.resume != nullptr) restored_evaluations = hooks.resume->evaluations;
    const GeneticResult ga = RunGenetic(search, genetic, hooks.resume, hooks.resume_history,
                                        [&](const GenerationRecord& g, const GeneticState& state) {
                                          if (coarse) coarse_evaluations = state.evaluations + 1;
                                          record("ga", g.generation, g.best, 0.0, g.best_x);
                                          if (hooks.on_generation) hooks.on_generation(g, state);
                                        });
    result.stop_reasons.push_back("genetic search: " + ga.stop_reason);
    // The genetic search's best, on the case's mesh.
    const Evaluation ga_best = coarse ? fine.Evaluate(ga.best.x) : ga.best;
    if (coarse) record("ga", ga.state.generation, ga_best.Worst(), ga_best.SumSquares(), ga_best.x);
    keep(ga_best, ObjectiveKind::kMinimax);
    if (options.method == Method::kGaIpopt) best = ga_best.converged ? ga_best : best;
  }
  if (options.method == Method::kCeres) {
    const RefineResult r =
        RefineCeres(fine, best.x, options.refine, [&](const RefineIteration& it) {
          record("ceres", it.iteration, it.worst, it.sum_squares, it.x);
        });
    result.stop_reasons.push_back(r.stop_reason);
    best = r.best;
  }
  if (options.method == Method::kIpopt || options.method == Method::kGaIpopt) {
    const RefineResult r =
        RefineIpopt(fine, best.x, options.refine, [&](const RefineIteration& it) {
          record("ipopt", it.iteration, it.worst, it.sum_squares, it.x);
        });
    result.stop_reasons.push_back(r.stop_reason);
    keep(r.best, ObjectiveKind::kMinimax);
  }
  result.best = best;
  result.tire = WithParameters(c.tire_spec, result.parameters, best.x);
  result.evaluations = evaluations();
  result.seconds = seconds();
  return result;
}

}  // namespace tpn::calibrate
