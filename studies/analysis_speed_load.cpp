// The analyses of speed and load (thesis Ch 7): pivot (Table 7.4), speed_fit (Eq 7.2–7.4) and
// load_doubling (Table 7.5).
//
// Figures of merit:
//   pivot          cells (filled), and with a reference: compared_cells, mean_difference_dB,
//                  max_abs_difference_dB (tpn − reference)
//   speed_fit      A_<g>, B_<g>, R2_<g> per group value g; reference_A_<g>, reference_B_<g>
//   load_doubling  dB_per_doubling_<g>, R2_doubling_<g>, increase_<g>_<W>_<2W>
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <sstream>

#include "io/csv_writer.hpp"
#include "studies/analysis_detail.hpp"

namespace tpn::studies::detail {

namespace {

// "load_N = 1000", or "" when ungrouped.
std::string GroupText(const std::string& name, const Level& g, bool grouped) {
  return grouped ? fmt::format("{} = {}", name, Label(g)) : "";
}

std::string GroupCell(const Level& g, bool grouped) {
  return grouped ? Label(g) : "all";
}

// Reference levels by (group/row level, x/column level), from columns a, b, level_dBA.
std::map<Level, std::map<Level, double>> ReferenceLevels(const Reference& r, const std::string& a,
                                                         const std::string& b) {
  std::map<Level, std::map<Level, double>> levels;
  const size_t ca = r.table.Column(a), cb = r.table.Column(b), cl = r.table.Column("level_dBA");
  for (size_t k = 0; k < r.table.rows.size(); ++k) {
    levels[LevelFromText(r.table.rows[k][ca])][LevelFromText(r.table.rows[k][cb])] =
        r.table.Number(k, cl);
  }
  return levels;
}

}  // namespace

AnalysisOutput RunPivot(const AnalysisSpec& spec, const std::vector<CaseResult>& cases) {
  AnalysisOutput out;
  out.type = spec.type;
  const std::string rk = spec.RowsKey(), ck = spec.ColumnsKey();
  const std::string rn = LastComponent(rk), cn = LastComponent(ck);
  out.title = fmt::format("Table of {} by {} and {} (in the form of thesis Table 7.4)", spec.metric,
                          rn, cn);
  Selection sel = Select(cases, spec.metric, ck, false, rk);
  std::map<Level, std::map<Level, double>> cells;
  std::set<Level> columns;
  for (const auto& [row, list] : ByGroup(sel.samples)) {
    cells[row] =
        MeanByX(list, fmt::format("{} {}: {}", rn, GroupCell(row, sel.grouped), cn), &sel.notes);
    for (const auto& [column, value] : cells[row]) columns.insert(column);
  }
  std::vector<std::string> header = {rn};
  for (const Level& c : columns) header.push_back(Label(c));
  std::vector<std::vector<std::string>> rows;
  int filled = 0;
  for (const auto& [row, values] : cells) {
    rows.push_back({GroupCell(row, sel.grouped)});
    for (const Level& c : columns) {
      const auto it = values.find(c);
      rows.back().push_back(it == values.end() ? "" : Db(it->second));
      filled += it != values.end() ? 1 : 0;
    }
  }
  out.files.emplace_back("pivot.csv", io::FormatCsv(header, rows));
  header[0] = fmt::format("{} \\ {}", rn, cn);
  out.files.emplace_back("pivot.md", fmt::format("{}, rows {}, columns {}\n\n{}", spec.metric, rn,
                                                 cn, MarkdownTable(header, rows)));
  out.figures_of_merit["cells"] = filled;
  out.lines.push_back(fmt::format("{}: {} rows ({}) × {} columns ({}), {} cells filled",
                                  spec.metric, cells.size(), rn, columns.size(), cn, filled));
  // The table itself on the terminal, as in pivot.md.
  std::istringstream table(MarkdownTable(header, rows));
  for (std::string line; std::getline(table, line);)
    if (!line.empty()) out.lines.push_back(line);

  io::LineChart chart;
  chart.title = fmt::format("{} against {}", spec.metric, cn);
  chart.x_label = AxisLabel(ck);
  chart.y_label = "Level (dB(A))";
  chart.x_scale = io::AxisScale::kLinear;
  chart.markers = true;
  size_t index = 0;
  for (const auto& [row, values] : cells) {
    io::LineSeries s{
        fmt::format("tpn, {} = {}", rn, GroupCell(row, sel.grouped)), {}, {}, DarkColor(index++)};
    NumericPoints(values, &s.x, &s.y);
    chart.series.push_back(std::move(s));
  }
  if (!spec.reference.empty()) {
    const Reference ref = ReadReference(spec.reference, {rn, cn, "level_dBA"},
                                        fmt::format("{},{},level_dBA per row", rn, cn));
    std::vector<std::vector<std::string>> compared;
    double sum = 0, worst = 0;
    index = 0;
    for (const auto& [row, values] : ReferenceLevels(ref, rn, cn)) {
      io::LineSeries s{
          fmt::format("{}, {} = {}", ref.name, rn, Label(row)), {}, {}, LightColor(index++)};
      NumericPoints(values, &s.x, &s.y);
      chart.series.push_back(std::move(s));
      const auto tpn_row = cells.find(row);
      for (const auto& [column, thesis] : values) {
        if (tpn_row == cells.end() || !tpn_row->second.contains(column)) continue;
        const double tpn = tpn_row->second.at(column);
        compared.push_back({Label(row), Label(column), Db(tpn), Db(thesis), Db(tpn - thesis)});
        sum += tpn - thesis;
        worst = std::max(worst, std::abs(tpn - thesis));
      }
    }
    const std::vector<std::string> h = {rn, cn, "tpn_dBA", "thesis_dBA", "tpn_minus_thesis_dB"};
    out.files.emplace_back("pivot_vs_thesis.csv", io::FormatCsv(h, compared));
    out.files.emplace_back("pivot_vs_thesis.md",
                           fmt::format("{} (dB): tpn against {}\n\n{}", spec.metric, ref.name,
                                       MarkdownTable(h, compared)));
    out.figures_of_merit["compared_cells"] = static_cast<double>(compared.size());
    if (!compared.empty()) {
      const double mean = sum / static_cast<double>(compared.size());
      out.figures_of_merit["mean_difference_dB"] = mean;
      out.figures_of_merit["max_abs_difference_dB"] = worst;
      out.lines.push_back(
          fmt::format("tpn − {}: mean {:+.2f} dB, largest |difference| {:.2f} dB "
                      "over {} cells",
                      ref.name, mean, worst, compared.size()));
    } else {
      sel.notes.push_back(fmt::format("No cell of {} matches one of tpn's.", ref.name));
    }
  }
  out.figures.push_back(io::LineChartSvg(chart));
  out.notes = JoinNotes(sel.notes);
  return out;
}

AnalysisOutput RunSpeedFit(const AnalysisSpec& spec, const std::vector<CaseResult>& cases) {
  AnalysisOutput out;
  out.type = spec.type;
  const std::string xk = spec.XKey(), gk = spec.GroupKey();
  const std::string xn = LastComponent(xk), gn = LastComponent(gk);
  out.title = fmt::format("{} against {}: L = A + B log10 V (thesis Eq 7.2–7.4)", spec.metric, xn);
  Selection sel = Select(cases, spec.metric, xk, true, gk);
  io::LineChart chart;
  chart.title = fmt::format("{}: L = A + B log10 V", spec.metric);
  chart.x_label = AxisLabel(xk);
  chart.y_label = "Level (dB(A))";
  chart.markers = true;
  std::vector<std::vector<std::string>> rows;
  size_t index = 0;
  for (const auto& [g, list] : ByGroup(sel.samples)) {
    const std::string where = GroupText(gn, g, sel.grouped);
    const std::string label = sel.grouped ? Label(g) : "";
    std::vector<double> v, level;
    for (const Sample* s : list) {
      if (*s->x.number > 0) {
        v.push_back(*s->x.number);
        level.push_back(s->value);
      } else {
        sel.notes.push_back(fmt::format("Skipped {} ({} = {}: log10 V needs V > 0).", s->result->id,
                                        xn, Label(s->x)));
      }
    }
    const std::string color = DarkColor(index++);
    chart.series.push_back(PointsSeries(where.empty() ? "tpn" : "tpn, " + where, v, level, color));
    if (DistinctCount(v) < 2) {
      sel.notes.push_back(
          fmt::format("{}: fewer than 2 speeds, no fit.", where.empty() ? "All cases" : where));
      continue;
    }
    const LineFit fit = FitSpeedLaw(v, level);
    out.lines.push_back(fmt::format("L = {:.1f} + {:.1f} log10 V   ({}{}R² = {:.3f}, {} points)",
                                    fit.intercept, fit.slope, where, where.empty() ? "" : ", ",
                                    fit.r2, fit.points));
    rows.push_back({GroupCell(g, sel.grouped), Db(fit.intercept), Db(fit.slope), Ratio(fit.r2)});
    out.figures_of_merit[MeritName("A", label)] = fit.intercept;
    out.figures_of_merit[MeritName("B", label)] = fit.slope;
    out.figures_of_merit[MeritName("R2", label)] = fit.r2;
    const auto [lo, hi] = std::minmax_element(v.begin(), v.end());
    chart.series.push_back(ModelSeries(
        fmt::format("fit {:.1f} + {:.1f} log10 V", fit.intercept, fit.slope), *lo, *hi,
        [fit](double s) { return fit.intercept + fit.slope * std::log10(s); }, color));
  }
  if (!spec.reference.empty()) {
    const Reference ref = ReadReference(spec.reference, {gn, xn, "level_dBA"},
                                        fmt::format("{},{},level_dBA per row", gn, xn));
    index = 0;
    for (const auto& [g, values] : ReferenceLevels(ref, gn, xn)) {
      std::vector<double> v, level;
      NumericPoints(values, &v, &level);
      chart.series.push_back(io::LineSeries{fmt::format("{}, {} {}", ref.name, gn, Label(g)), v,
                                            level, LightColor(index++)});
      if (DistinctCount(v) < 2 || *std::min_element(v.begin(), v.end()) <= 0) continue;
      const LineFit fit = FitSpeedLaw(v, level);
      out.lines.push_back(
          fmt::format("{}: L = {:.1f} + {:.1f} log10 V   ({} = {}, R² = {:.3f}, {} points)",
                      ref.name, fit.intercept, fit.slope, gn, Label(g), fit.r2, fit.points));
      out.figures_of_merit[MeritName("reference_A", Label(g))] = fit.intercept;
      out.figures_of_merit[MeritName("reference_B", Label(g))] = fit.slope;
    }
  }
  out.files.emplace_back("fits.csv", io::FormatCsv({gn, "A", "B", "R2"}, rows));
  out.figures.push_back(io::LineChartSvg(chart));
  out.notes = JoinNotes(sel.notes);
  return out;
}

AnalysisOutput RunLoadDoubling(const AnalysisSpec& spec, const std::vector<CaseResult>& cases) {
  AnalysisOutput out;
  out.type = spec.type;
  const std::string xk = spec.XKey(), gk = spec.GroupKey();
  const std::string xn = LastComponent(xk), gn = LastComponent(gk);
  out.title = fmt::format("{}: dB per doubling of {} (thesis Table 7.5)", spec.metric, xn);
  Selection sel = Select(cases, spec.metric, xk, true, gk);
  // Reference increases by (group, from) when given.
  std::map<Level, std::map<Level, double>> thesis;
  std::string ref_name;
  if (!spec.reference.empty()) {
    const std::vector<std::string> cols = {gn, "from_" + xn, "to_" + xn, "increase_dBA"};
    const Reference ref =
        ReadReference(spec.reference, cols, fmt::format("{} per row", fmt::join(cols, ",")));
    ref_name = ref.name;
    const size_t cg = ref.table.Column(gn), cf = ref.table.Column(cols[1]);
    for (size_t k = 0; k < ref.table.rows.size(); ++k) {
      thesis[LevelFromText(ref.table.rows[k][cg])][LevelFromText(ref.table.rows[k][cf])] =
          ref.table.Number(k, ref.table.Column("increase_dBA"));
    }
  }
  io::LineChart chart;
  chart.title = fmt::format("{} against {}", spec.metric, xn);
  chart.x_label = AxisLabel(xk);
  chart.y_label = "Level (dB(A))";
  chart.markers = true;
  std::vector<std::vector<std::string>> intervals, fits;
  size_t index = 0;
  for (const auto& [g, list] : ByGroup(sel.samples)) {
    const std::string where = GroupText(gn, g, sel.grouped);
    const std::string label = sel.grouped ? Label(g) : "";
    std::vector<const Sample*> positive;
    for (const Sample* s : list) {
      if (*s->x.number > 0)
        positive.push_back(s);
      else
        sel.notes.push_back(fmt::format("Skipped {} ({} ≤ 0).", s->result->id, xn));
    }
    const std::map<Level, double> means =
        MeanByX(positive, where.empty() ? xn : where + ": " + xn, &sel.notes);
    std::vector<double> w, level;
    NumericPoints(means, &w, &level);
    const std::string color = DarkColor(index++);
    chart.series.push_back(
        io::LineSeries{where.empty() ? "tpn" : "tpn, " + where, w, level, color});
    for (size_t a = 0; a < w.size(); ++a) {
      for (size_t b = a + 1; b < w.size(); ++b) {
        if (std::abs(w[b] - 2 * w[a]) > 1e-9 * w[a]) continue;
        const double increase = level[b] - level[a];
        std::vector<std::string> row = {GroupCell(g, sel.grouped), Num(w[a]), Num(w[b]),
                                        Db(increase)};
        std::string versus;
        if (!spec.reference.empty()) {
          const auto tg = thesis.find(g);
          const bool has = tg != thesis.end() && tg->second.contains(Level{w[a], ""});
          const double t = has ? tg->second.at(Level{w[a], ""}) : NAN;
          row.push_back(Db(t));
          if (has) versus = fmt::format(" ({} {:+.1f})", ref_name, t);
        }
        intervals.push_back(row);
        out.figures_of_merit[MeritName(fmt::format("increase_{}_{}", Num(w[a]), Num(w[b])),
                                       label)] = increase;
        out.lines.push_back(fmt::format("{}{}{} → {}: {:+.2f} dB{}", where,
                                        where.empty() ? "" : ": ", Num(w[a]), Num(w[b]), increase,
                                        versus));
      }
    }
    std::vector<double> all_w, all_level;
    for (const Sample* s : positive) {
      all_w.push_back(*s->x.number);
      all_level.push_back(s->value);
    }
    if (DistinctCount(all_w) < 2) {
      sel.notes.push_back(
          fmt::format("{}: fewer than 2 loads, no fit.", where.empty() ? "All cases" : where));
      continue;
    }
    const LineFit fit = FitLoadDoubling(all_w, all_level);
    fits.push_back({GroupCell(g, sel.grouped), Db(fit.slope), Ratio(fit.r2)});
    out.figures_of_merit[MeritName("dB_per_doubling", label)] = fit.slope;
    out.figures_of_merit[MeritName("R2_doubling", label)] = fit.r2;
    out.lines.push_back(
        fmt::format("{}{}{:.2f} dB per doubling of {} (fit over {} points, "
                    "R² = {:.3f})",
                    where, where.empty() ? "" : ": ", fit.slope, xn, fit.points, fit.r2));
    chart.series.push_back(ModelSeries(
        fmt::format("fit, {:.2f} dB per doubling", fit.slope), w.front(), w.back(),
        [fit](double x) { return fit.intercept + fit.slope * std::log2(x); },
        LightColor(index - 1)));
  }
  std::vector<std::string> header = {gn, "from_" + xn, "to_" + xn, "increase_dBA"};
  if (!spec.reference.empty()) header.push_back("thesis_increase_dBA");
  out.files.emplace_back("load_doubling.csv", io::FormatCsv(header, intervals));
  out.files.emplace_back("load_doubling_fit.csv",
                         io::FormatCsv({gn, "dB_per_doubling", "R2"}, fits));
  if (intervals.empty()) sel.notes.push_back(fmt::format("No pair of {} W and 2W was run.", xn));
  out.figures.push_back(io::LineChartSvg(chart));
  out.notes = JoinNotes(sel.notes);
  return out;
}

}  // namespace tpn::studies::detail
