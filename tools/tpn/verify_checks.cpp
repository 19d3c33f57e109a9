#include "verify_checks.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <utility>

namespace tpn::cli::verify {

const char* PresetName(Preset p) {
  return p == Preset::kQuick ? "quick" : "standard";
}

Row Check(std::string case_name, std::string quantity, double computed, double reference,
          std::string source, double error, std::string unit, double tolerance, Bound bound) {
  bool passed = false;
  switch (bound) {
    case Bound::kAbsolute:
      passed = std::abs(error) <= tolerance;
      break;
    case Bound::kUpper:
      passed = error <= tolerance;
      break;
    case Bound::kLower:
      passed = error > -tolerance;
      break;
    case Bound::kAtLeast:
      passed = error >= tolerance;
      break;
  }
  return {std::move(case_name), std::move(quantity), computed, reference, std::move(source), error,
          std::move(unit),      tolerance,           bound,    passed};
}

double Percent(double computed, double reference) {
  return 100.0 * (computed - reference) / reference;
}

double ObservedOrder(const std::vector<double>& resolution, const std::vector<double>& error) {
  const std::size_t n = std::min(resolution.size(), error.size());
  if (n < 2) return std::nan("");
  const double e0 = error[n - 2], e1 = error[n - 1];
  if (!(e0 > 0.0) || !(e1 > 0.0)) return std::nan("");
  return std::log(e0 / e1) / std::log(resolution[n - 1] / resolution[n - 2]);
}

double RichardsonOrder(const std::vector<double>& resolution, const std::vector<double>& value) {
  const std::size_t n = std::min(resolution.size(), value.size());
  if (n < 3) return std::nan("");
  const double h1 = 1.0 / resolution[n - 3], h2 = 1.0 / resolution[n - 2];
  const double h3 = 1.0 / resolution[n - 1];
  const double q = (value[n - 1] - value[n - 2]) / (value[n - 2] - value[n - 3]);
  // q(p) = (h3^p − h2^p)/(h2^p − h1^p) falls monotonically from its p → 0 limit
  // ln(h3/h2)/ln(h2/h1) to 0 as p grows (h1 > h2 > h3): bisect for q(p) = q.
  const auto model = [&](double p) {
    return (std::pow(h3, p) - std::pow(h2, p)) / (std::pow(h2, p) - std::pow(h1, p));
  };
  double lo = 1e-3, hi = 20.0;
  if (!(q < model(lo) && q > model(hi))) return std::nan("");
  for (int k = 0; k < 200 && hi - lo > 1e-10; ++k) {
    const double mid = 0.5 * (lo + hi);
    (model(mid) > q ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

Refinement MakeRefinement(std::string title, std::string quantity, std::string resolution_label,
                          std::string error_label, std::vector<double> resolution,
                          std::vector<double> error) {
  Refinement r;
  r.title = std::move(title);
  r.quantity = std::move(quantity);
  r.resolution_label = std::move(resolution_label);
  r.error_label = std::move(error_label);
  r.resolution = std::move(resolution);
  r.error = std::move(error);
  r.observed_order = ObservedOrder(r.resolution, r.error);
  r.order_method = "observed order of the error between the two finest levels";
  return r;
}

std::string ErrorText(const Row& r) {
  if (r.error_unit == "%" || r.error_unit == "dB")
    return fmt::format("{:+.2f} {}", r.error, r.error_unit);
  if (r.error_unit.empty()) return fmt::format("{:+.3g}", r.error);
  return fmt::format("{:.3g} {}", r.error, r.error_unit);
}

std::string ToleranceText(const Row& r) {
  const std::string unit = r.error_unit.empty() ? "" : " " + r.error_unit;
  switch (r.bound) {
    case Bound::kAbsolute:
      return fmt::format("{:g}{}", r.tolerance, unit);
    case Bound::kUpper:
      return fmt::format("<= {:g}{}", r.tolerance, unit);
    case Bound::kLower:
      return fmt::format("> -{:g}{}", r.tolerance, unit);
    case Bound::kAtLeast:
      return fmt::format(">= {:g}{}", r.tolerance, unit);
  }
  return "";
}

const char* BoundText(Bound b) {
  switch (b) {
    case Bound::kAbsolute:
      return "|error| <= tolerance";
    case Bound::kUpper:
      return "error <= tolerance";
    case Bound::kLower:
      return "error > -tolerance";
    case Bound::kAtLeast:
      return "error >= tolerance";
  }
  return "";
}

}  // namespace tpn::cli::verify
