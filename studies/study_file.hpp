// A study file: which analysis to run over which cases, and what to make of the results.
//
//   [study]
//   name = "speed_load"                    # default: the file's stem
//   description = "Thesis Table 7.1 …"
//   base_case = "../cases/speed_load_70kmh_3000N.toml"   # relative to the study file
//   analysis = "run"                       # run | footprint | modes | roll (a `tpn` command)
//   preset = "quick"                       # quick | standard | fine | case (the base case's mesh)
//   microphone = "cpx_rear"                # whose level the analyses use (run)
//   metric = "…"                           # default: per analysis (see DefaultMetric)
//   metrics = ["…", …]                     # the columns of results.csv beside the factors
//
//   [set]                                  # case keys set in every case
//   "run.revolutions" = 0.5
//
//   [[designs]]                            # one or more; the study's cases are their union
//   type = "full_factorial"                # | one_at_a_time | latin_hypercube
//   samples = 10                           # latin_hypercube only
//   seed = 1                               # latin_hypercube only
//   [[designs.factors]]
//   key = "operating.speed_kmh"            # any `section.key` of a case file
//   values = [30, 50, 70, 90]              # or range = [lo, hi] / log_range = [lo, hi], steps = n
//   [[designs.factors]]                    # keys that go with a factor's levels, one value each:
//   key = "operating.turning"              # level l sets every key of `with` to its l-th value
//   values = ["straight", "left", "right"]
//   with = { "operating.slip_angle_deg" = [0.0, -3.5, 3.5] }
//
//   [[analyses]]                           # analysis.hpp: pivot, speed_fit, load_doubling, width,
//   type = "speed_fit"                     # friction_bands, cornering, radius
//   reference = "../measurements/noise_table_7_4.csv"    # optional, relative to the study file
//
// Unknown keys are errors, as in case files; every message names the file, the key and the value.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "studies/analysis.hpp"

namespace tpn::studies {

enum class CaseAnalysis { kRun, kFootprint, kModes, kRoll };
enum class DesignType { kFullFactorial, kOneAtATime, kLatinHypercube };

// A value a factor takes (or a [set] key is given), kept as written: a TOML integer stays an
// integer (mesh.circumferential_divisions), a real a real, text text.
struct CaseValue {
  enum class Kind { kInteger, kReal, kText, kBoolean } kind = Kind::kReal;
  double number = 0;  // integer, real or boolean (0/1)
  std::string text;   // kText only
  // As a TOML value ("70.0", "\"left\"") and as a label ("70", "left").
  [[nodiscard]] std::string Toml() const;
  [[nodiscard]] std::string Label() const;
};

struct Factor {
  std::string key;                // "operating.speed_kmh"
  std::vector<CaseValue> levels;  // the values a full factorial or one-at-a-time design takes
  // A continuous range, for a Latin hypercube: sampled uniformly (or uniformly in log).
  std::optional<double> lower, upper;
  bool logarithmic = false;
  bool integer = false;  // a range of integers: samples are rounded
  // Keys set together with the factor, one value per level (as many as `levels`): level l
  // sets each of them to its l-th value, so that a turning comes with its slip angle. Only for
  // a factor given as values; the keys appear in the cases and results.csv like factors.
  std::vector<std::pair<std::string, std::vector<CaseValue>>> with;
};

struct Design {
  DesignType type = DesignType::kFullFactorial;
  std::vector<Factor> factors;
  int samples = 10;       // Latin hypercube
  std::int64_t seed = 1;  // Latin hypercube (std::mt19937_64)
};

struct StudySpec {
  std::filesystem::path file;  // the study file as given
  std::string name, description;
  std::filesystem::path base_case;  // resolved against the study file's folder
  CaseAnalysis analysis = CaseAnalysis::kRun;
  std::string preset = "quick";  // quick | standard | fine | case
  std::string microphone = "cpx_rear";
  std::string metric;                                  // the level the analyses use
  std::vector<std::string> metrics;                    // columns of results.csv
  std::vector<std::pair<std::string, CaseValue>> set;  // [set]
  std::vector<Design> designs;
  std::vector<AnalysisSpec> analyses;
};

// Reads and checks a study file (not the cases it makes: plan.hpp does that). Throws
// core::InputError naming the file, line, key and value.
StudySpec LoadStudy(const std::filesystem::path& file);

std::string_view CaseAnalysisName(CaseAnalysis analysis);  // "run", "footprint", …
// The metric a study of this analysis reads when the file names none.
std::string DefaultMetric(CaseAnalysis analysis, const std::string& microphone);
// The results.csv columns when the file names none (no timings: equal inputs, equal files).
std::vector<std::string> DefaultMetrics(CaseAnalysis analysis, const std::string& microphone);

}  // namespace tpn::studies
