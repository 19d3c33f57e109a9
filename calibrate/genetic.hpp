// The genetic search of the stiffness calibration (thesis §3.5, Fig 3.10, Table 3.2): pagmo's
// simple genetic algorithm (sga: selection, crossover, mutation, pure elitism) on the scaled
// constants within their bounds, one generation at a time so that each generation is reported,
// checkpointed and checked against the stop rule.
//
// Parallel evaluation. pagmo 2.18's sga evaluates its offspring one after the other. Within one
// generation the offspring depend only on the parents (with their fitness) and the random
// engine, not on their own fitness, so each generation runs sga twice from the same seed: first
// on a problem that only records the offspring (fitness 0), then — after the recorded offspring
// have been evaluated in parallel with oneTBB (FootprintObjective::EvaluateAll) — on a problem
// that looks them up. The second pass makes exactly the offspring of the first and applies sga's
// reinsertion to their true fitness; an offspring it does not find (which would mean pagmo
// changed) is evaluated there, and counted in GenerationRecord::lookup_misses.
//
// Determinism: generation g's seed is seed + g, so a run resumed from the state after generation
// g (GeneticState) continues exactly as the uninterrupted run, and nothing depends on the number
// of threads beyond the round-off of each footprint solve.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "calibrate/footprint_objective.hpp"

namespace tpn::calibrate {

struct GeneticOptions {
  int population = 80;          // Table 3.2; even (sbx crossover makes pairs), ≥ 4
  double crossover = 0.8;       // Table 3.2, probability
  double mutation = 0.1;        // Table 3.2, probability per gene
  int max_generations = 1000;   // Table 3.2
  double initial_spread = 0.2;  // initial population uniform within ±20 % of 1 (§3.5), (0, 1)
  // Stop rule (§3.5: "terminated when the maximum fluctuation of computed results is less than
  // 10 %"): stop when, over the last `window` generations, the best objective improved by less
  // than `fluctuation` of its value: (best_{g−window} − best_g)/best_g < fluctuation.
  double fluctuation = 0.10;
  int window = 5;            // generations, ≥ 1
  long max_evaluations = 0;  // stop after this many footprint evaluations; 0 = no limit
  unsigned seed = 1;
  ObjectiveKind objective = ObjectiveKind::kMinimax;
  // sga's operators: simulated binary crossover (real-coded, distribution index 10), polynomial
  // mutation (distribution index 20), tournament selection of 2. The thesis names none.
  double sbx_distribution_index = 10.0;
  double mutation_distribution_index = 20.0;
  unsigned tournament_size = 2;

  bool IsValid(std::string* why) const;
};

// The population after a completed generation: what a resumed search starts from.
struct GeneticState {
  int generation = 0;  // generations completed (0: the initial population only)
  std::vector<std::vector<double>> x;
  std::vector<double> f;  // objective of each, as x
  long evaluations = 0;   // footprint evaluations so far
};

struct GenerationRecord {
  int generation = 0;
  long evaluations = 0;
  double best = 0.0;    // objective of the best individual
  double median = 0.0;  // of the population
  std::vector<double> best_x;
  double fluctuation = 0.0;  // the stop rule's relative improvement over the window (inf early)
  int failures = 0;          // offspring whose footprint did not converge
  int lookup_misses = 0;     // offspring the second pass did not find (0 expected)
  double seconds = 0.0;      // of this generation
};

struct GeneticResult {
  Evaluation best;
  std::vector<GenerationRecord> history;
  GeneticState state;
  std::string stop_reason;
};

// Called after every generation (and after the initial population, generation 0): progress, and
// the checkpoint of `state`.
using GenerationCallback = std::function<void(const GenerationRecord&, const GeneticState&)>;

// The search. `resume` (optional) is a state from an earlier call with the same objective and
// options; `history` the records up to it. Throws core::InputError for invalid options or a
// resume state of the wrong shape.
GeneticResult RunGenetic(const FootprintObjective& objective, const GeneticOptions& options,
                         const GeneticState* resume = nullptr,
                         std::vector<GenerationRecord> history = {},
                         const GenerationCallback& on_generation = {});

}  // namespace tpn::calibrate
