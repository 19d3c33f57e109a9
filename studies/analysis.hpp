// The regressions of a study (thesis Ch 5–7) over its cases' results: the closed-form fits they
// use, and one analysis per study type that writes tables (CSV, Markdown), terminal lines, SVG
// figures and named figures of merit. Everything is a pure function of its inputs, so identical
// results give byte-identical files.
//
// Numbers in the files: levels, level differences and fitted coefficients in dB with {:.2f};
// dimensionless R² and correlation coefficients with {:.4f}; factor values (speeds, loads,
// widths, μ, radii) with {:.6g}; a value that could not be computed is an empty field.
#pragma once

#include <filesystem>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "studies/results.hpp"

namespace tpn::studies {

// ---------------------------------------------------------------------------------------------
// The math
// ---------------------------------------------------------------------------------------------

// y ≈ intercept + slope·x by ordinary least squares.
struct LineFit {
  double intercept = 0;
  double slope = 0;
  double r2 = 0;  // 1 − SS_res/SS_tot; 1 when all y are equal (SS_tot = 0: the fit is exact)
  int points = 0;
};

// The closed-form least-squares line through (x[k], y[k]): slope = Sxy/Sxx, intercept =
// ȳ − slope·x̄ (centred sums, for accuracy). Throws std::invalid_argument if x and y differ in
// size or x holds fewer than 2 distinct values (the slope is undefined). Non-finite values are the
// caller's to remove: they propagate into the result.
LineFit FitLine(const std::vector<double>& x, const std::vector<double>& y);

// Pearson's r = Sxy / √(Sxx·Syy). NaN when x or y has zero variance (r is undefined) or fewer
// than 2 points; throws std::invalid_argument if the sizes differ.
double PearsonCorrelation(const std::vector<double>& x, const std::vector<double>& y);

// The energetic sum 10·log10 Σ 10^(L/10) of the bands whose centre f satisfies
// lower_Hz ≤ f < upper_Hz (pass +infinity as upper_Hz for "all bands from lower_Hz up").
// −infinity when no band is in the range (the level of no energy); NaN if a summed level is NaN.
double BandLevel_dBA(const std::vector<SpectrumBand>& spectrum, double lower_Hz, double upper_Hz);

// The thesis's forms, on (factor, level) pairs:
// Eq 7.2–7.4: L = A + B·log10 V with V the speed in km/h (FitLine of L against log10 V).
LineFit FitSpeedLaw(const std::vector<double>& speed_kmh, const std::vector<double>& level_dB);
// dB per doubling of load (Table 7.5): the slope of L against log2 W.
LineFit FitLoadDoubling(const std::vector<double>& load_N, const std::vector<double>& level_dB);
// dB per 10 mm of width (§7.5): the returned slope is 10 × the slope of L against width in mm.
LineFit FitPer10mm(const std::vector<double>& width_mm, const std::vector<double>& level_dB);

// ---------------------------------------------------------------------------------------------
// The study analyses
// ---------------------------------------------------------------------------------------------

// Which analysis runs on which keys. Factor keys are case-file keys ("operating.speed_kmh");
// files and figures of merit name them by their last component ("speed_kmh").
struct AnalysisSpec {
  // One of:
  //   pivot           Table 7.4: the metric in a table of rows × columns.
  //   speed_fit       Eq 7.2–7.4: L = A + B log10 V per group.
  //   load_doubling   Table 7.5: dB per doubling of the load, per interval and fitted, per group.
  //   width           §7.5: dB per 10 mm of tire width, per interval and fitted.
  //   friction_bands  Figs 5.16–5.17: low- and high-band levels against friction.
  //   cornering       Fig 6.15: left/right cornering minus straight rolling, overall and per band.
  //   radius          §6.6.2, Fig 6.19: the level against the turning radius.
  std::string type;
  // The metrics path analysed (a dotted summary.json path), e.g.
  // "microphones.cpx_rear.overall_dBA_without_tones". Required.
  std::string metric;
  // The factor on the x axis; empty = the type's default: speed_fit operating.speed_kmh,
  // load_doubling operating.load_N, width tire.width_mm (in mm), friction_bands
  // operating.friction, cornering operating.turning (texts straight / left / right), radius
  // operating.turning_radius_m. Not used by pivot.
  std::string x;
  // One analysis per value of this factor; empty = the default: speed_fit operating.load_N,
  // load_doubling and cornering operating.speed_kmh. Only these three types accept it. When no
  // case has the group factor, all cases form one group (figures of merit then have no suffix).
  std::string group;
  // pivot only: the factors of the rows and columns; empty = operating.load_N and
  // operating.speed_kmh.
  std::string rows, columns;
  // Optional thesis CSV drawn and tabled beside tpn's (empty = none); pivot and speed_fit read
  // <rows>,<columns>,level_dBA (e.g. data/measurements/noise_table_7_4.csv), load_doubling
  // <group>,from_<x>,to_<x>,increase_dBA (load_doubling_table_7_5.csv), width
  // from_width_mm,to_width_mm,increase_dB_per_10mm (width_ch7.csv); an optional `source` column
  // names the legend. Used as given (the caller resolves relative paths).
  std::filesystem::path reference;
  // friction_bands: the low band is the bands below low_band_upper_Hz, the high band those from
  // high_band_lower_Hz up (thesis Figs 5.16–5.17: < 800 Hz and > 1200 Hz).
  double low_band_upper_Hz = 800;
  double high_band_lower_Hz = 1200;

  // The key of x / group / rows / columns with the type's default filled in.
  [[nodiscard]] std::string XKey() const;
  [[nodiscard]] std::string GroupKey() const;
  [[nodiscard]] std::string RowsKey() const;
  [[nodiscard]] std::string ColumnsKey() const;
  // False, with the field, its value and what is accepted in *why (when not null), if the type is
  // unknown, the metric empty, a key given to a type that does not use it, or the band edges are
  // not 0 < low_band_upper_Hz ≤ high_band_lower_Hz (finite).
  bool IsValid(std::string* why) const;
};

// What an analysis gives.
struct AnalysisOutput {
  std::string type, title;
  // File name in the study folder → content (CSV as io::FormatCsv, or Markdown), in write order.
  std::vector<std::pair<std::string, std::string>> files;
  // Printed to the terminal, e.g. "L = 31.5 + 28.9 log10 V   (load_N = 1000, R² = 0.944, 4
  // points)".
  std::vector<std::string> lines;
  std::vector<std::string> figures;  // standalone SVG texts for the report
  // What was computed and what was left out (skipped cases, groups too small to fit); one
  // sentence or item per line.
  std::string notes;
  // Named numbers for tests and summary.json ("B_1000", "dB_per_doubling_30", "r_high_band",
  // "dB_per_10mm", "left_minus_straight_50", "radius_slope_dB_per_m"); documented per type in
  // analysis.cpp.
  std::map<std::string, double> figures_of_merit;
};

// Runs the analysis on the cases with ok == true that have the metric; the others are listed in
// notes, as are cases without a usable x or group factor. Numeric factors group by their number,
// others by their text. Throws std::invalid_argument if !spec.IsValid (the caller validates
// first), core::InputError if the reference file cannot be read or lacks a needed column.
AnalysisOutput RunAnalysis(const AnalysisSpec& spec, const std::vector<CaseResult>& cases);

}  // namespace tpn::studies
