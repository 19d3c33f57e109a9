#include "calibrate/friction_search.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <optional>

#include "core/error.hpp"

namespace tpn::calibrate {

bool FrictionSearchOptions::IsValid(std::string* why) const {
  auto fail = [&](std::string text) {
    if (why != nullptr) *why = std::move(text);
    return false;
  };
  if (!(lower >= 0.0 && upper > lower && upper <= 5.0)) {
    return fail(fmt::format("bounds [{:g}, {:g}]: 0 ≤ lower < upper ≤ 5", lower, upper));
  }
  if (starts.empty()) return fail("starts: at least one friction");
  for (const double s : starts) {
    if (!(s >= lower && s <= upper)) {
      return fail(fmt::format("start {:g}: within the bounds [{:g}, {:g}]", s, lower, upper));
    }
  }
  if (!(tolerance_dB > 0.0)) return fail("tolerance_dB: > 0 dB");
  if (!(first_step > 0.0 && first_step <= max_step && first_step <= upper - lower)) {
    return fail("0 < first_step ≤ max_step, and first_step ≤ upper − lower");
  }
  if (!(friction_resolution > 0.0 && friction_resolution < first_step)) {
    return fail("0 < friction_resolution < first_step");
  }
  if (max_evaluations_per_start < 1) return fail("max_evaluations_per_start: ≥ 1");
  return true;
}

namespace {

struct Point {
  double friction = 0;
  double gap_dB = 0;
  int step = 0;
};

bool Opposite(double a, double b) {
  return (a < 0.0) != (b < 0.0);
}

// The side of the first probe: friction makes the rolling tire louder (thesis §5.4: 91 dB(A)
// with μ = 0.7 against 87 without), so a level too loud is looked for at lower μ first.
bool PriorGoesUp(double gap_dB) {
  return gap_dB < 0.0;
}

// The next friction of a start whose points (sorted by friction) have no sign change, or nothing
// when both ends of the evaluated range are bounds (step 3 of the header).
std::optional<double> Extension(const std::vector<Point>& p, const FrictionSearchOptions& o) {
  const Point& lo = p.front();
  const Point& hi = p.back();
  const bool lo_open = lo.friction > o.lower, hi_open = hi.friction < o.upper;
  if (!lo_open && !hi_open) return std::nullopt;
  const auto beyond = [&](bool up, double step) {
    step = std::clamp(step, o.first_step, o.max_step);
    return up ? std::min(hi.friction + step, o.upper) : std::max(lo.friction - step, o.lower);
  };
  // The secant through the end with the smaller |gap| and its neighbour, when its root lies
  // beyond that end within one step.
  const bool hi_nearer = std::abs(hi.gap_dB) < std::abs(lo.gap_dB);
  const Point& end = hi_nearer ? hi : lo;
  const Point& next = hi_nearer ? p[p.size() - 2] : p[1];
  const double secant = -end.gap_dB * (end.friction - next.friction) / (end.gap_dB - next.gap_dB);
  if ((hi_nearer ? hi_open : lo_open) && std::isfinite(secant) && (secant > 0.0) == hi_nearer &&
      std::abs(secant) <= o.max_step) {
    return beyond(hi_nearer, std::abs(secant));
  }
  // A flat stretch: the longest step beyond that end, or the other when it is a bound.
  bool up = hi_nearer;
  if (up && !hi_open) up = false;
  if (!up && !lo_open) up = true;
  return beyond(up, o.max_step);
}

}  // namespace

FrictionSearchResult FindFriction(
    const LevelAtFriction& level, double measured_dB, const FrictionSearchOptions& options,
    const std::function<void(const FrictionEvaluation&)>& on_evaluation) {
  std::string why;
  if (!options.IsValid(&why)) {
    throw core::InputError(
        core::ValueError("friction search", "", why, "see calibrate/friction_search.hpp"));
  }
  if (!std::isfinite(measured_dB)) {
    throw core::InputError(
        core::ValueError("measured level", measured_dB, "not a number", "a level in dB"));
  }
  FrictionSearchResult result;
  std::map<double, double> computed;  // friction → level: a start may meet another's friction
  const auto evaluate = [&](int start, int step, double mu) {
    auto it = computed.find(mu);
    if (it == computed.end()) {
      const double l = level(mu);
      if (!std::isfinite(l)) {
        throw core::NumericalError(
            fmt::format("friction search: the simulated level at μ = {:g} is {}", mu, l));
      }
      it = computed.emplace(mu, l).first;
      const FrictionEvaluation e{start, step, mu, l, l - measured_dB};
      result.evaluations.push_back(e);
      if (on_evaluation) on_evaluation(e);
    }
    return Point{mu, it->second - measured_dB, step};
  };
  const double tol = options.tolerance_dB;

  for (std::size_t s = 0; s < options.starts.size(); ++s) {
    const int start = static_cast<int>(s);
    FrictionStartResult sr;
    sr.start = options.starts[s];
    std::vector<Point> points;  // sorted by friction
    Point best;
    const auto add = [&](double mu) {
      const Point p = evaluate(start, static_cast<int>(points.size()), mu);
      points.insert(
          std::upper_bound(points.begin(), points.end(), p,
                           [](const Point& a, const Point& b) { return a.friction < b.friction; }),
          p);
      if (points.size() == 1 || std::abs(p.gap_dB) < std::abs(best.gap_dB)) best = p;
      return std::abs(p.gap_dB) <= tol;
    };
    bool done = add(sr.start);
    if (done) sr.stop_reason = "within the tolerance at the start";
    while (!done) {
      if (static_cast<int>(points.size()) >= options.max_evaluations_per_start) {
        sr.stop_reason = fmt::format("{} evaluations, the limit", points.size());
        break;
      }
      std::optional<std::size_t> bracket;  // points[k], points[k + 1] of opposite sign
      for (std::size_t k = 0; k + 1 < points.size() && !bracket; ++k) {
        if (Opposite(points[k].gap_dB, points[k + 1].gap_dB)) bracket = k;
      }
      double next = 0;
      if (points.size() == 1) {
        const bool can_up = sr.start + options.first_step <= options.upper;
        const bool can_down = sr.start - options.first_step >= options.lower;
        const bool up = PriorGoesUp(best.gap_dB) ? can_up : !can_down;
        next =
            std::clamp(sr.start + (up ? 1 : -1) * options.first_step, options.lower, options.upper);
      } else if (bracket) {
        const Point& a = points[*bracket];
        const Point& b = points[*bracket + 1];
        const double width = b.friction - a.friction;
        if (width < options.friction_resolution) {
          sr.stop_reason = fmt::format(
              "bracket [{:.4f}, {:.4f}] narrower than {:g}: the level jumps across the measured "
              "one there",
              a.friction, b.friction, options.friction_resolution);
          break;
        }
        const double false_position =
            a.friction - a.gap_dB * width / (b.gap_dB - a.gap_dB);  // root of the chord
        next = std::clamp(false_position, a.friction + 0.25 * width, b.friction - 0.25 * width);
      } else if (const auto e = Extension(points, options)) {
        next = *e;
      } else {
        sr.stop_reason =
            fmt::format("the level stays {} the measured one over [{:g}, {:g}]",
                        best.gap_dB > 0 ? "above" : "below", options.lower, options.upper);
        break;
      }
      done = add(next);
      if (done) sr.stop_reason = "within the tolerance";
    }
    sr.evaluations = static_cast<int>(points.size());
    sr.best =
        FrictionEvaluation{start, best.step, best.friction, best.gap_dB + measured_dB, best.gap_dB};
    sr.matched = std::abs(best.gap_dB) <= tol;
    result.starts.push_back(sr);
  }

  result.best = result.starts.front().best;
  for (const auto& sr : result.starts) {
    if (std::abs(sr.best.gap_dB) < std::abs(result.best.gap_dB)) result.best = sr.best;
  }
  result.matched = std::abs(result.best.gap_dB) <= tol;
  result.matched_lower = std::numeric_limits<double>::quiet_NaN();
  result.matched_upper = std::numeric_limits<double>::quiet_NaN();
  for (const auto& [mu, l] : computed) {
    if (std::abs(l - measured_dB) > tol) continue;
    if (!(mu >= result.matched_lower)) result.matched_lower = mu;  // NaN compares false
    if (!(mu <= result.matched_upper)) result.matched_upper = mu;
  }
  return result;
}

}  // namespace tpn::calibrate
