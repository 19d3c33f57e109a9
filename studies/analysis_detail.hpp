// Private to the analyses (analysis*.cpp): selecting and grouping the cases, number formats,
// the reference CSVs, chart series, and the analysis of each type.
#pragma once

#include <functional>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "io/csv_table.hpp"
#include "io/svg_plot.hpp"
#include "studies/analysis.hpp"

namespace tpn::studies::detail {

// A factor value as a grouping key: numbers by value and before texts, texts by text.
struct Level {
  std::optional<double> number;
  std::string text;
};
bool operator<(const Level& a, const Level& b);
// The number with {:.6g}, or the text.
std::string Label(const Level& level);
// A number when the whole text parses as one (a reference CSV's field), else the text.
Level LevelFromText(const std::string& text);
// A case's factor value as a level.
Level LevelOf(const FactorValue& value);

// "operating.load_N" → "load_N".
std::string LastComponent(std::string_view key);
std::string Db(double value_dB);  // {:.2f}; "" when not finite
std::string Ratio(double value);  // {:.4f}; "" when not finite
std::string Num(double value);    // {:.6g}; "" when not finite
// The axis label of a factor ("Speed (km/h)" for operating.speed_kmh), or the key itself.
std::string AxisLabel(std::string_view key);
// "B" + "_1000" for group label "1000"; just "B" when ungrouped (empty label).
std::string MeritName(std::string_view base, const std::string& group_label);
// How many distinct values xs holds.
int DistinctCount(std::vector<double> xs);

// One usable case: its metric value, x and group levels.
struct Sample {
  const CaseResult* result = nullptr;
  double value = 0;
  Level x;
  Level group;  // empty text, no number when ungrouped
};

struct Selection {
  std::vector<Sample> samples;  // in the order of the cases
  bool grouped = false;         // some usable case has the group factor
  std::vector<std::string> notes;
};

// The cases with ok and the metric, and (when the key is not empty) the x factor (a number if
// x_numeric) and the group factor. When no such case has the group factor, all form one group;
// otherwise those without it are skipped. Every skipped case is named in notes.
Selection Select(const std::vector<CaseResult>& cases, const std::string& metric,
                 const std::string& x_key, bool x_numeric, const std::string& group_key);

// The samples per group level, in group order.
std::map<Level, std::vector<const Sample*>> ByGroup(const std::vector<Sample>& samples);
// The mean metric per x level; an x level with more than one case is noted (the cases' ids),
// as "<where> = <x> has …" (where: "speed_kmh", or "load_N 1000: speed_kmh").
std::map<Level, double> MeanByX(const std::vector<const Sample*>& samples, std::string_view where,
                                std::vector<std::string>* notes);

// The levels with a number and their values, as x, y (appended; text levels are left out).
void NumericPoints(const std::map<Level, double>& values, std::vector<double>* x,
                   std::vector<double>* y);

// A reference CSV and the name its legend entries use: the first row's `source` up to " (", or
// "reference" when the file has no source column.
struct Reference {
  io::CsvTable table;
  std::string name;
};
// Reads it (core::InputError from io::ReadCsvTable on failure) and checks that it has `columns`.
Reference ReadReference(const std::filesystem::path& path, const std::vector<std::string>& columns,
                        std::string_view accepted);

// Colours: a dark one for tpn's series and a light one of the same hue for the reference's.
std::string DarkColor(size_t index);
std::string LightColor(size_t index);
// Isolated points (separated by gaps, drawn as markers on a chart with markers = true).
io::LineSeries PointsSeries(std::string name, const std::vector<double>& x,
                            const std::vector<double>& y, std::string color);
// The line y = model(x) from x_lo to x_hi (two points: straight on the chart's axis).
io::LineSeries ModelSeries(std::string name, double x_lo, double x_hi,
                           const std::function<double(double)>& model, std::string color);

// A Markdown table ('|' in fields escaped).
std::string MarkdownTable(const std::vector<std::string>& header,
                          const std::vector<std::vector<std::string>>& rows);

// The notes as AnalysisOutput::notes (one per line).
std::string JoinNotes(const std::vector<std::string>& notes);

// The analyses, one per type (the spec is valid).
AnalysisOutput RunPivot(const AnalysisSpec& spec, const std::vector<CaseResult>& cases);
AnalysisOutput RunSpeedFit(const AnalysisSpec& spec, const std::vector<CaseResult>& cases);
AnalysisOutput RunLoadDoubling(const AnalysisSpec& spec, const std::vector<CaseResult>& cases);
AnalysisOutput RunWidth(const AnalysisSpec& spec, const std::vector<CaseResult>& cases);
AnalysisOutput RunFrictionBands(const AnalysisSpec& spec, const std::vector<CaseResult>& cases);
AnalysisOutput RunCornering(const AnalysisSpec& spec, const std::vector<CaseResult>& cases);
AnalysisOutput RunRadius(const AnalysisSpec& spec, const std::vector<CaseResult>& cases);

}  // namespace tpn::studies::detail
