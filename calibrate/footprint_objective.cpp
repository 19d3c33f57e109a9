#include "calibrate/footprint_objective.hpp"

#include <fmt/format.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <chrono>
#include <cmath>

#include "contact/rolling.hpp"
#include "core/error.hpp"
#include "structure/tire_structure.hpp"

namespace tpn::calibrate {

double Evaluation::Worst() const {
  double w = 0.0;
  for (double e : residuals) w = std::max(w, std::abs(e));
  return w;
}

double Evaluation::SumSquares() const {
  double s = 0.0;
  for (double e : residuals) s += e * e;
  return s;
}

double Evaluation::Value(ObjectiveKind kind) const {
  return kind == ObjectiveKind::kMinimax ? Worst() : SumSquares();
}

FootprintObjective::FootprintObjective(core::Case base, std::vector<MeasuredFootprint> measured,
                                       std::vector<StiffnessParameter> parameters,
                                       FootprintObjectiveOptions options)
    : base_(std::move(base)),
      measured_(std::move(measured)),
      parameters_(std::move(parameters)),
      options_(std::move(options)),
      surface_(pavement::SurfaceFromCase(base_.pavement, base_.source_file.parent_path())) {
  std::string why;
  if (!options_.footprint.IsValid(&why)) {
    throw core::InputError(
        core::ValueError("footprint options", "", why, "see contact/footprint.hpp"));
  }
  if (!(options_.jacobian_step > 0.0 && options_.jacobian_step < 0.5)) {
    throw core::InputError(core::ValueError("jacobian_step", options_.jacobian_step, "out of range",
                                            "0 < step < 0.5 (scaled)"));
  }
  if (!options_.residual_offset.empty() && options_.residual_offset.size() != ResidualCount()) {
    throw core::InputError(
        core::ValueError("residual_offset", "", "wrong size",
                         fmt::format("{} values (3 per load)", ResidualCount())));
  }
  if (measured_.empty() || parameters_.empty()) {
    throw core::InputError(core::ValueError("footprints", "", "nothing to fit",
                                            "at least one measured footprint and one parameter"));
  }
}

Evaluation FootprintObjective::Evaluate(const std::vector<double>& x) const {
  const auto t0 = std::chrono::steady_clock::now();
  ++evaluations_;
  Evaluation e;
  e.x = ProjectAdmissible(parameters_, x);
  core::Case c = base_;
  c.tire_spec = WithParameters(c.tire_spec, parameters_, e.x);
  std::vector<double> loads;
  for (const MeasuredFootprint& m : measured_) loads.push_back(m.load_N);
  try {
    const structure::TireStructure tire = structure::BuildTireStructure(c);
    const contact::FootprintRun run =
        contact::SolveFootprints(tire, surface_, loads, options_.footprint);
    for (std::size_t k = 0; k < measured_.size(); ++k) {
      const contact::Footprint& f = run.footprints[k];
      const MeasuredFootprint& m = measured_[k];
      SimulatedFootprint s;
      s.load_N = m.load_N;
      s.length_m = f.patch.length_m;
      s.width_m = f.patch.width_m;
      s.area_m2 = f.patch.area_m2;
      for (const auto& loop : f.patch.loops_m) {
        if (loop.size() > s.outline_m.size()) s.outline_m = loop;
      }
      e.residuals.push_back((std::sqrt(s.area_m2) - std::sqrt(m.area_m2)) / std::sqrt(m.area_m2));
      e.residuals.push_back((s.width_m - m.width_m) / m.width_m);
      e.residuals.push_back((s.length_m - m.length_m) / m.length_m);
      e.footprints.push_back(std::move(s));
    }
    e.converged = true;
  } catch (const core::NumericalError& error) {
    e.failure = error.what();
  } catch (const core::InputError& error) {  // an inadmissible tire despite the projection
    e.failure = error.what();
  }
  if (!e.converged) {
    e.footprints.clear();
    e.residuals.assign(ResidualCount(), options_.failure_error);
  } else if (!options_.residual_offset.empty()) {
    for (std::size_t i = 0; i < e.residuals.size(); ++i)
      e.residuals[i] += options_.residual_offset[i];
  }
  e.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return e;
}

std::vector<Evaluation> FootprintObjective::EvaluateAll(
    const std::vector<std::vector<double>>& xs) const {
  std::vector<Evaluation> out(xs.size());
  tbb::parallel_for(std::size_t{0}, xs.size(), [&](std::size_t i) { out[i] = Evaluate(xs[i]); });
  return out;
}

Eigen::MatrixXd FootprintObjective::Jacobian(const Evaluation& at) const {
  const std::size_t n = parameters_.size();
  std::vector<std::vector<double>> xs(n, at.x);
  std::vector<double> h(n);
  for (std::size_t j = 0; j < n; ++j) {
    h[j] = at.x[j] + options_.jacobian_step <= parameters_[j].upper ? options_.jacobian_step
                                                                    : -options_.jacobian_step;
    xs[j][j] += h[j];
  }
  const std::vector<Evaluation> columns = EvaluateAll(xs);
  Eigen::MatrixXd J(ResidualCount(), n);
  for (std::size_t j = 0; j < n; ++j) {
    // The projection may have moved the step (ν onto its Eq 3.4 bound): use the step taken.
    const double step = columns[j].x[j] - at.x[j];
    for (std::size_t i = 0; i < ResidualCount(); ++i) {
      J(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) =
          step != 0.0 ? (columns[j].residuals[i] - at.residuals[i]) / step : 0.0;
    }
  }
  return J;
}

}  // namespace tpn::calibrate
