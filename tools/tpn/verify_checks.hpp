// The pieces `tpn verify`'s suites share (verify_command.cpp runs them): one checked row, a
// refinement study for the report's convergence plot, and a case — its --only name, its progress
// description and the function that runs it. Each suite lives in its own file
// (verify_structure.cpp, verify_contact.cpp, verify_acoustics.cpp) and states the source of every
// reference and the reason for every tolerance next to the check.
#pragma once

#include <filesystem>
#include <functional>
#include <limits>
#include <string>
#include <utility>
#include <vector>

namespace tpn::cli::verify {

enum class Preset { kQuick, kStandard };
const char* PresetName(Preset p);

// How a row's error is compared with its tolerance.
enum class Bound {
  kAbsolute,  // |error| ≤ tolerance
  kUpper,     // error ≤ tolerance (a quantity whose reference is 0, e.g. an echo)
  kLower,     // error > −tolerance (an observed order against the design order)
  kAtLeast,   // error ≥ tolerance (a force that must reach a share of the load)
};

struct Row {
  std::string case_name;
  std::string quantity;
  double computed = 0;
  double reference = 0;
  std::string source;  // where the reference comes from: paper, closed form, conservation law
  double error = 0;
  std::string error_unit;  // "%", "dB", "" (dimensionless) or the quantity's unit
  double tolerance = 0;
  Bound bound = Bound::kAbsolute;
  bool passed = false;
};

// The row, with `passed` from the bound.
Row Check(std::string case_name, std::string quantity, double computed, double reference,
          std::string source, double error, std::string unit, double tolerance,
          Bound bound = Bound::kAbsolute);

double Percent(double computed, double reference);

// A refinement study: one quantity's error at increasing resolution, drawn log–log in the
// report, with the observed order between the two finest levels. Studies with the same title and
// resolution_label share one chart, one line each.
struct Refinement {
  std::string title;               // the chart: "Scordelis-Lo roof"
  std::string quantity;            // the line: "midside vertical displacement"
  std::string resolution_label;    // x axis: "quads per side", "cells per wavelength"
  std::string error_label;         // y axis: "|w/w_ref - 1|"
  std::vector<double> resolution;  // increasing
  std::vector<double> error;       // ≥ 0 (0 is not drawn on the log axis)
  double observed_order = std::numeric_limits<double>::quiet_NaN();
  std::string order_method;  // how observed_order was taken (the chart's footnote)
};

// log(e_{n−2}/e_{n−1}) / log(r_{n−1}/r_{n−2}) of the error against an exact solution at the last
// two levels (resolution r ∝ 1/h); NaN with fewer than two levels or a non-positive error.
double ObservedOrder(const std::vector<double>& resolution, const std::vector<double>& error);

// The order p of v(h) = v∞ + C h^p through the last three levels' values (h = 1/resolution),
// which needs no reference: the root of (h3^p − h2^p)/(h2^p − h1^p) = (v3 − v2)/(v2 − v1), for
// any refinement ratios (Roache, Verification and Validation in Computational Science and
// Engineering, 1998, §5.4). It tells how fast a mesh sequence settles where a published
// reference differs from the element's converged limit (Scordelis–Lo's 0.3024 against ≈ 0.301
// for flat facets), so that the error against the reference stops falling. NaN with fewer than
// three levels or a sequence that is not monotone and contracting.
double RichardsonOrder(const std::vector<double>& resolution, const std::vector<double>& value);

// The study with its observed order from the last two levels (ObservedOrder).
Refinement MakeRefinement(std::string title, std::string quantity, std::string resolution_label,
                          std::string error_label, std::vector<double> resolution,
                          std::vector<double> error);

struct CaseResult {
  std::vector<Row> rows;
  std::vector<Refinement> refinements;
};

struct VerifyCase {
  VerifyCase(std::string key_, std::string description_, std::function<CaseResult()> run_,
             std::function<void()> prepare_ = {})
      : key(std::move(key_)),
        description(std::move(description_)),
        run(std::move(run_)),
        prepare(std::move(prepare_)) {}

  std::string key;          // its --only name
  std::string description;  // the progress line
  std::function<CaseResult()> run;
  // Checks the case's inputs (e.g. reads a case file) before any case of the command runs, so a
  // bad input stops with nothing run and nothing written; empty when there is nothing to check.
  std::function<void()> prepare;
};

// The suites, in the order `tpn verify` runs them. The contact suite rolls the tire of
// `tire_case` (a case file; only its tire and mesh are used).
std::vector<VerifyCase> StructureCases(Preset preset);
std::vector<VerifyCase> ContactCases(Preset preset, const std::filesystem::path& tire_case);
std::vector<VerifyCase> AcousticsCases(Preset preset);
std::vector<VerifyCase> CouplingCases(Preset preset);

// The row's error and tolerance as printed ("+0.25 %", "<= 3 %"), and its bound in words.
std::string ErrorText(const Row& r);
std::string ToleranceText(const Row& r);
const char* BoundText(Bound b);

}  // namespace tpn::cli::verify
