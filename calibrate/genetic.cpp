#include "calibrate/genetic.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <map>
#include <memory>
#include <pagmo/algorithms/sga.hpp>
#include <pagmo/population.hpp>
#include <pagmo/problem.hpp>
#include <random>

#include "core/error.hpp"

namespace tpn::calibrate {
namespace {

using Bounds = std::pair<pagmo::vector_double, pagmo::vector_double>;

// First pass: records the offspring sga makes, fitness 0 (not used before they are evaluated).
struct RecordingProblem {
  Bounds bounds;
  std::shared_ptr<std::vector<pagmo::vector_double>> recorded;
  pagmo::vector_double fitness(const pagmo::vector_double& x) const {
    recorded->push_back(x);
    return {0.0};
  }
  Bounds get_bounds() const { return bounds; }
};

// Second pass: the offspring's fitness from the parallel evaluation.
struct LookupProblem {
  Bounds bounds;
  std::shared_ptr<const std::map<pagmo::vector_double, double>> known;
  std::shared_ptr<std::vector<Evaluation>> missed;  // evaluated here, serially
  const FootprintObjective* objective = nullptr;
  ObjectiveKind kind = ObjectiveKind::kMinimax;
  pagmo::vector_double fitness(const pagmo::vector_double& x) const {
    if (auto it = known->find(x); it != known->end()) return {it->second};
    missed->push_back(objective->Evaluate(x));
    return {missed->back().Value(kind)};
  }
  Bounds get_bounds() const { return bounds; }
};

pagmo::sga Algorithm(const GeneticOptions& o, int generation) {
  return pagmo::sga(1u, o.crossover, o.sbx_distribution_index, o.mutation,
                    o.mutation_distribution_index, o.tournament_size, "sbx", "polynomial",
                    "tournament", o.seed + static_cast<unsigned>(generation));
}

template <typename Problem>
pagmo::population PopulationOf(const Problem& udp, const GeneticState& state) {
  pagmo::population pop{pagmo::problem{udp}, 0u, 0u};
  for (std::size_t i = 0; i < state.x.size(); ++i) pop.push_back(state.x[i], {state.f[i]});
  return pop;
}

double Median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 == 1 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

}  // namespace

bool GeneticOptions::IsValid(std::string* why) const {
  auto fail = [&](std::string text) {
    if (why != nullptr) *why = std::move(text);
    return false;
  };
  if (population < 4 || population % 2 != 0) {
    return fail(fmt::format("population = {}: an even number ≥ 4 (sbx makes pairs)", population));
  }
  if (!(crossover >= 0.0 && crossover <= 1.0)) return fail("crossover: a probability in [0, 1]");
  if (!(mutation >= 0.0 && mutation <= 1.0)) return fail("mutation: a probability in [0, 1]");
  if (max_generations < 1) return fail("max_generations: ≥ 1");
  if (!(initial_spread > 0.0 && initial_spread < 1.0)) return fail("initial_spread: in (0, 1)");
  if (!(fluctuation >= 0.0)) return fail("fluctuation: ≥ 0");
  if (window < 1) return fail("window: ≥ 1 generation");
  if (max_evaluations < 0) return fail("max_evaluations: ≥ 0");
  if (!(sbx_distribution_index >= 1.0 && sbx_distribution_index <= 100.0)) {
    return fail("sbx_distribution_index: 1 to 100");
  }
  if (!(mutation_distribution_index >= 1.0 && mutation_distribution_index <= 100.0)) {
    return fail("mutation_distribution_index: 1 to 100");
  }
  if (tournament_size < 1 || static_cast<int>(tournament_size) > population) {
    return fail("tournament_size: 1 to the population");
  }
  return true;
}

GeneticResult RunGenetic(const FootprintObjective& objective, const GeneticOptions& options,
                         const GeneticState* resume, std::vector<GenerationRecord> history,
                         const GenerationCallback& on_generation) {
  std::string why;
  if (!options.IsValid(&why)) {
    throw core::InputError(
        core::ValueError("genetic options", "", why, "see calibrate/genetic.hpp"));
  }
  const std::vector<StiffnessParameter>& parameters = objective.parameters();
  const std::size_t n = parameters.size();
  Bounds bounds;
  for (const StiffnessParameter& p : parameters) {
    bounds.first.push_back(p.lower);
    bounds.second.push_back(p.upper);
  }
  GeneticResult result;
  bool have_best = false;
  auto consider = [&](const Evaluation& e) {
    if (!have_best || e.Value(options.objective) < result.best.Value(options.objective)) {
      result.best = e;
      have_best = true;
    }
  };

  GeneticState state;
  auto t0 = std::chrono::steady_clock::now();
  if (resume != nullptr) {
    state = *resume;
    const bool shape_ok =
        static_cast<int>(state.x.size()) == options.population &&
        state.f.size() == state.x.size() &&
        std::all_of(state.x.begin(), state.x.end(), [&](const auto& x) { return x.size() == n; });
    if (!shape_ok) {
      throw core::InputError(
          core::ValueError("resume state", fmt::format("{} individuals", state.x.size()),
                           "does not match the search",
                           fmt::format("{} individuals of {} parameters", options.population, n)));
    }
  } else {
    // §3.5: the initial population uniform within ±initial_spread of the expected values.
    std::mt19937 engine(options.seed);
    std::uniform_real_distribution<double> u(1.0 - options.initial_spread,
                                             1.0 + options.initial_spread);
    for (int i = 0; i < options.population; ++i) {
      std::vector<double> x(n);
      for (std::size_t j = 0; j < n; ++j) {
        x[j] = std::clamp(u(engine), parameters[j].lower, parameters[j].upper);
      }
      state.x.push_back(std::move(x));
    }
    const std::vector<Evaluation> evaluated = objective.EvaluateAll(state.x);
    GenerationRecord record;
    for (const Evaluation& e : evaluated) {
      state.f.push_back(e.Value(options.objective));
      record.failures += e.converged ? 0 : 1;
      consider(e);
    }
    state.evaluations = static_cast<long>(evaluated.size());
    record.generation = 0;
    record.evaluations = state.evaluations;
    record.best = result.best.Value(options.objective);
    record.best_x = result.best.x;
    record.median = Median(state.f);
    record.fluctuation = std::numeric_limits<double>::infinity();
    record.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    history.push_back(record);
    if (on_generation) on_generation(record, state);
  }

  result.stop_reason = fmt::format("{} generations (the limit)", options.max_generations);
  while (state.generation < options.max_generations) {
    const auto best_f = *std::min_element(state.f.begin(), state.f.end());
    if (best_f == 0.0) {
      result.stop_reason = "exact fit";
      break;
    }
    if (options.max_evaluations > 0 && state.evaluations >= options.max_evaluations) {
      result.stop_reason = fmt::format("{} footprint evaluations (the limit)", state.evaluations);
      break;
    }
    t0 = std::chrono::steady_clock::now();
    const int g = state.generation + 1;
    // Pass 1: the offspring of generation g.
    auto recorded = std::make_shared<std::vector<pagmo::vector_double>>();
    (void)Algorithm(options, g).evolve(PopulationOf(RecordingProblem{bounds, recorded}, state));
    const std::vector<Evaluation> evaluated = objective.EvaluateAll(*recorded);
    auto known = std::make_shared<std::map<pagmo::vector_double, double>>();
    GenerationRecord record;
    for (std::size_t i = 0; i < evaluated.size(); ++i) {
      (*known)[(*recorded)[i]] = evaluated[i].Value(options.objective);
      record.failures += evaluated[i].converged ? 0 : 1;
      consider(evaluated[i]);
    }
    // Pass 2: the same offspring with their fitness, and sga's reinsertion.
    auto missed = std::make_shared<std::vector<Evaluation>>();
    const pagmo::population next =
        Algorithm(options, g)
            .evolve(PopulationOf(
                LookupProblem{bounds, known, missed, &objective, options.objective}, state));
    for (const Evaluation& e : *missed) consider(e);
    state.generation = g;
    state.x = next.get_x();
    state.f.clear();
    for (const auto& f : next.get_f()) state.f.push_back(f[0]);
    state.evaluations += static_cast<long>(evaluated.size() + missed->size());

    record.generation = g;
    record.evaluations = state.evaluations;
    record.lookup_misses = static_cast<int>(missed->size());
    const auto best_it = std::min_element(state.f.begin(), state.f.end());
    record.best = *best_it;
    record.best_x = state.x[static_cast<std::size_t>(best_it - state.f.begin())];
    record.median = Median(state.f);
    record.fluctuation = std::numeric_limits<double>::infinity();
    const int w = options.window;
    if (static_cast<int>(history.size()) >= w) {
      const double before = history[history.size() - static_cast<std::size_t>(w)].best;
      record.fluctuation = record.best > 0.0 ? (before - record.best) / record.best : 0.0;
    }
    record.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    history.push_back(record);
    if (on_generation) on_generation(record, state);
    if (record.fluctuation < options.fluctuation) {
      result.stop_reason =
          fmt::format("best improved by {:.1f} % over the last {} generations (< {:.0f} %)",
                      100.0 * record.fluctuation, w, 100.0 * options.fluctuation);
      break;
    }
  }
  // A resumed search that found nothing better than its starting population: the best of it.
  const auto best_it = std::min_element(state.f.begin(), state.f.end());
  if (!have_best || *best_it < result.best.Value(options.objective)) {
    result.best = objective.Evaluate(state.x[static_cast<std::size_t>(best_it - state.f.begin())]);
  }
  result.history = std::move(history);
  result.state = std::move(state);
  return result;
}

}  // namespace tpn::calibrate
