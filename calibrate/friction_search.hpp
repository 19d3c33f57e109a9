// The effective friction coefficient from a measured noise level (thesis §6.3, Fig 6.5–6.6): the
// μ at which the simulated overall level matches the measured one within a tolerance (3 dB, after
// Sandberg and Ejsmont 1986), searched from several starts (1.0, 0.75 and 0.55: "to avoid local
// optima") so that a level that is not monotonic in μ is still met.
//
// Each start runs its own bracketing search on the gap g(μ) = L(μ) − L_measured:
//  1. evaluate the start; a gap within the tolerance ends the search (the thesis's rule);
//  2. probe `first_step` away from it, on the prior's side: friction makes the rolling tire
//     louder (thesis §5.4: 91 dB(A) with μ = 0.7 against 87 without), so a level too loud is
//     looked for at lower μ and one too quiet at higher μ (the other side at a bound);
//  3. while no two evaluated frictions of this start have gaps of opposite sign, extend the
//     evaluated range: to the root of the secant through the end with the smaller |g| and its
//     neighbour when that root lies beyond the end within `max_step` (at least `first_step`);
//     otherwise (a flat stretch, where the secant says little) by `max_step` beyond that end,
//     or beyond the other end when that one is a bound. When both ends are bounds the level is
//     out of the model's reach and the start ends. So a start follows its own branch of a
//     level that is not monotonic, and other starts may find other branches;
//  4. once bracketed, false position in the bracket, kept a quarter of the bracket from its
//     ends (so it shrinks to at most 3/4 every step), until the gap is within the tolerance or
//     the bracket is narrower than `friction_resolution`.
// A friction met twice (by two starts) is computed once. The answer is the evaluation with the
// smallest |gap| over all starts. The search only calls the level function, so it is tested on
// analytic levels and used on coupled runs (noise_level.hpp).
#pragma once

#include <functional>
#include <string>
#include <vector>

namespace tpn::calibrate {

struct FrictionSearchOptions {
  std::vector<double> starts{1.0, 0.75, 0.55};  // thesis §6.3
  double tolerance_dB = 3.0;                    // thesis §6.3 (Sandberg and Ejsmont 1986)
  double lower = 0.0;                           // bounds of μ
  double upper = 1.5;
  double first_step = 0.1;             // the probe's distance from the start, and the least step
  double max_step = 0.4;               // the most an extension moves
  double friction_resolution = 0.005;  // a bracket this narrow ends a start's search
  int max_evaluations_per_start = 8;   // including the start

  bool IsValid(std::string* why) const;
};

// One level computed (friction_calibration.csv).
struct FrictionEvaluation {
  int start = 0;  // index into FrictionSearchOptions::starts
  int step = 0;   // 0 for the start itself
  double friction = 0;
  double level_dB = 0;
  double gap_dB = 0;  // level − measured
};

struct FrictionStartResult {
  double start = 0;
  FrictionEvaluation best;  // the smallest |gap| of this start
  bool matched = false;     // |best.gap_dB| ≤ tolerance_dB
  int evaluations = 0;
  std::string stop_reason;
};

struct FrictionSearchResult {
  std::vector<FrictionEvaluation> evaluations;  // in the order computed
  std::vector<FrictionStartResult> starts;
  FrictionEvaluation best;  // the effective friction: the smallest |gap| of all
  bool matched = false;
  // The frictions evaluated with |gap| ≤ tolerance span [matched_lower, matched_upper]: how
  // loosely the level pins μ down (NaN when none matched).
  double matched_lower = 0;
  double matched_upper = 0;
};

// The simulated level (dB) at friction μ. May throw; the search lets the exception through.
using LevelAtFriction = std::function<double(double friction)>;

// Throws core::InputError for invalid options. `on_evaluation` (optional) sees each evaluation
// as it is made (progress, checkpoints).
FrictionSearchResult FindFriction(
    const LevelAtFriction& level, double measured_dB, const FrictionSearchOptions& options,
    const std::function<void(const FrictionEvaluation&)>& on_evaluation = {});

}  // namespace tpn::calibrate
