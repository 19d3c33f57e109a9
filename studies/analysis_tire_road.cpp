// The analyses of the tire and the road: width (thesis §7.5, dB per 10 mm of tire width) and
// friction_bands (thesis §5.4, Figs 5.16–5.17: the low band is weakly correlated with friction,
// the high band rises linearly with it).
//
// Figures of merit:
//   width           dB_per_10mm (fitted over all cases), R2_width, dB_per_10mm_<from>_<to> (per
//                   interval between neighbouring widths)
//   friction_bands  r_low_band, r_high_band, r_overall (Pearson r against μ);
//                   slope_{low_band,high_band,overall}_dB_per_unit_mu (fitted, dB per 1.0 of μ);
//                   low_minus_high_band_mean_dB (thesis §5.4: low band > 6 dB above the high band)
#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numeric>

#include "io/csv_writer.hpp"
#include "studies/analysis_detail.hpp"

namespace tpn::studies::detail {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

std::vector<const Sample*> Pointers(const std::vector<Sample>& samples) {
  std::vector<const Sample*> out;
  for (const Sample& s : samples) out.push_back(&s);
  return out;
}

// tpn's increase per 10 mm from `from` to `to` (both run), or NaN.
double IntervalPer10mm(const std::map<Level, double>& means, double from, double to) {
  const auto a = means.find(Level{from, ""}), b = means.find(Level{to, ""});
  if (a == means.end() || b == means.end() || from == to) return NAN;
  return (b->second - a->second) * 10.0 / (to - from);
}

}  // namespace

AnalysisOutput RunWidth(const AnalysisSpec& spec, const std::vector<CaseResult>& cases) {
  AnalysisOutput out;
  out.type = spec.type;
  const std::string xk = spec.XKey(), xn = LastComponent(xk);
  out.title = fmt::format("{}: dB per 10 mm of {} (thesis §7.5)", spec.metric, xn);
  Selection sel = Select(cases, spec.metric, xk, true, "");
  const std::map<Level, double> means = MeanByX(Pointers(sel.samples), xn, &sel.notes);
  std::vector<double> w, level;
  NumericPoints(means, &w, &level);
  std::vector<std::vector<std::string>> rows;
  for (size_t k = 0; k + 1 < w.size(); ++k) {
    const double per10 = (level[k + 1] - level[k]) * 10.0 / (w[k + 1] - w[k]);
    rows.push_back({Num(w[k]), Num(w[k + 1]), Db(per10), "interval", ""});
    out.figures_of_merit[fmt::format("dB_per_10mm_{}_{}", Num(w[k]), Num(w[k + 1]))] = per10;
    out.lines.push_back(
        fmt::format("{} → {}: {:+.2f} dB per 10 mm", Num(w[k]), Num(w[k + 1]), per10));
  }
  io::LineChart chart;
  chart.title = fmt::format("{} against {}", spec.metric, xn);
  chart.x_label = AxisLabel(xk);
  chart.y_label = "Level (dB(A))";
  chart.x_scale = io::AxisScale::kLinear;
  chart.markers = true;
  std::vector<double> all_w, all_level;
  for (const Sample& s : sel.samples) {
    all_w.push_back(*s.x.number);
    all_level.push_back(s.value);
  }
  chart.series.push_back(PointsSeries("tpn", all_w, all_level, DarkColor(0)));
  double fitted = NAN;
  if (DistinctCount(all_w) >= 2) {
    const LineFit fit = FitPer10mm(all_w, all_level);
    fitted = fit.slope;
    rows.push_back({Num(w.front()), Num(w.back()), Db(fit.slope), "fit", Ratio(fit.r2)});
    out.figures_of_merit["dB_per_10mm"] = fit.slope;
    out.figures_of_merit["R2_width"] = fit.r2;
    out.lines.push_back(fmt::format("{:.2f} dB per 10 mm of {} (fit over {} points, R² = {:.3f})",
                                    fit.slope, xn, fit.points, fit.r2));
    chart.series.push_back(ModelSeries(
        fmt::format("fit, {:.2f} dB per 10 mm", fit.slope), w.front(), w.back(),
        [fit](double x) { return fit.intercept + fit.slope * x / 10.0; }, DarkColor(0)));
  } else {
    sel.notes.push_back(fmt::format("Fewer than 2 values of {}: no fit.", xn));
  }
  const std::string from = "from_" + xn, to = "to_" + xn;
  out.files.emplace_back("width.csv",
                         io::FormatCsv({from, to, "increase_dB_per_10mm", "kind", "R2"}, rows));
  if (!spec.reference.empty()) {
    const Reference ref =
        ReadReference(spec.reference, {from, to, "increase_dB_per_10mm"},
                      fmt::format("{},{},increase_dB_per_10mm per row", from, to));
    const io::CsvTable& t = ref.table;
    const size_t cf = t.Column(from), ct = t.Column(to), ci = t.Column("increase_dB_per_10mm");
    std::vector<std::vector<std::string>> compared;
    for (size_t k = 0; k < t.rows.size(); ++k) {
      auto field = [&](std::string_view name) {
        return t.HasColumn(name) ? t.rows[k][t.Column(name)] : std::string();
      };
      double tpn = NAN;
      std::string basis = "widths not run";
      if (t.rows[k][cf].empty() || t.rows[k][ct].empty()) {
        tpn = fitted;
        basis = "fit over all widths";
      } else {
        tpn = IntervalPer10mm(means, t.Number(k, cf), t.Number(k, ct));
        if (std::isfinite(tpn)) basis = "interval";
      }
      compared.push_back({t.rows[k][cf], t.rows[k][ct], Db(t.Number(k, ci)), Db(tpn), basis,
                          field("kind"), field("source")});
      const std::string range = t.rows[k][cf].empty() || t.rows[k][ct].empty()
                                    ? "(no range)"
                                    : t.rows[k][cf] + "–" + t.rows[k][ct] + " mm";
      out.lines.push_back(
          fmt::format("{} {}: {:.2f} dB per 10 mm; tpn {} ({})", ref.name, range, t.Number(k, ci),
                      std::isfinite(tpn) ? fmt::format("{:.2f}", tpn) : "–", basis));
    }
    out.files.emplace_back("width_vs_thesis.csv",
                           io::FormatCsv({from, to, "thesis_dB_per_10mm", "tpn_dB_per_10mm",
                                          "tpn_basis", "kind", "source"},
                                         compared));
  }
  out.figures.push_back(io::LineChartSvg(chart));
  out.notes = JoinNotes(sel.notes);
  return out;
}

AnalysisOutput RunFrictionBands(const AnalysisSpec& spec, const std::vector<CaseResult>& cases) {
  AnalysisOutput out;
  out.type = spec.type;
  const std::string xk = spec.XKey(), xn = LastComponent(xk);
  out.title = fmt::format("Band levels against {} (thesis §5.4, Figs 5.16–5.17)", xn);
  Selection sel = Select(cases, spec.metric, xk, true, "");
  // The samples by (μ, case id), so that the file does not depend on the cases' order.
  std::vector<const Sample*> order = Pointers(sel.samples);
  std::sort(order.begin(), order.end(), [](const Sample* a, const Sample* b) {
    if (*a->x.number != *b->x.number) return *a->x.number < *b->x.number;
    return a->result->id < b->result->id;
  });
  // Per band kind (low, high, overall): the μ and levels where known.
  std::array<std::vector<double>, 3> mu, level;
  std::vector<std::vector<std::string>> rows;
  double low_minus_high = 0;
  int both = 0;
  for (const Sample* s : order) {
    const auto& spectrum = s->result->spectrum;
    double low = BandLevel_dBA(spectrum, -kInf, spec.low_band_upper_Hz);
    double high = BandLevel_dBA(spectrum, spec.high_band_lower_Hz, kInf);
    if (spectrum.empty()) {
      sel.notes.push_back(fmt::format("{} has no spectrum: overall level only.", s->result->id));
    } else if (!std::isfinite(low) || !std::isfinite(high)) {
      sel.notes.push_back(
          fmt::format("{}: its spectrum has no band in the {} band.", s->result->id,
                      std::isfinite(low) ? "high" : (std::isfinite(high) ? "low" : "low or high")));
    }
    const std::array<double, 3> values = {low, high, s->value};
    for (size_t k = 0; k < 3; ++k) {
      if (!std::isfinite(values[k])) continue;
      mu[k].push_back(*s->x.number);
      level[k].push_back(values[k]);
    }
    if (std::isfinite(low) && std::isfinite(high)) {
      low_minus_high += low - high;
      ++both;
    }
    rows.push_back({s->result->id, Num(*s->x.number), Db(low), Db(high), Db(s->value)});
  }
  out.files.emplace_back("friction_bands.csv",
                         io::FormatCsv({"case", xn, "low_dBA", "high_dBA", "overall_dBA"}, rows));
  io::LineChart chart;
  chart.title = fmt::format("Band levels against {} (thesis Figs 5.16–5.17)", xn);
  chart.x_label = AxisLabel(xk);
  chart.y_label = "Level (dB(A))";
  chart.x_scale = io::AxisScale::kLinear;
  chart.markers = true;
  const std::array<std::string, 3> names = {
      fmt::format("low band (< {:g} Hz)", spec.low_band_upper_Hz),
      fmt::format("high band (≥ {:g} Hz)", spec.high_band_lower_Hz), spec.metric};
  const std::array<std::string, 3> merit = {"low_band", "high_band", "overall"};
  for (size_t k = 0; k < 3; ++k) {
    chart.series.push_back(PointsSeries(names[k], mu[k], level[k], DarkColor(k)));
    const double r = PearsonCorrelation(mu[k], level[k]);
    out.figures_of_merit["r_" + merit[k]] = r;
    if (DistinctCount(mu[k]) < 2) {
      sel.notes.push_back(fmt::format("{}: fewer than 2 values of {}, no fit.", names[k], xn));
      continue;
    }
    const LineFit fit = FitLine(mu[k], level[k]);
    out.figures_of_merit["slope_" + merit[k] + "_dB_per_unit_mu"] = fit.slope;
    out.lines.push_back(fmt::format(
        "{}: r = {:.3f}, L = {:.1f} {} {:.1f} μ (R² = {:.3f}, {} cases)", names[k], r,
        fit.intercept, fit.slope < 0 ? "−" : "+", std::abs(fit.slope), fit.r2, fit.points));
    const auto [lo, hi] = std::minmax_element(mu[k].begin(), mu[k].end());
    chart.series.push_back(ModelSeries(
        fmt::format("fit, {:+.1f} dB per unit μ", fit.slope), *lo, *hi,
        [fit](double x) { return fit.intercept + fit.slope * x; }, LightColor(k)));
  }
  if (both > 0) {
    out.figures_of_merit["low_minus_high_band_mean_dB"] = low_minus_high / both;
    out.lines.push_back(fmt::format("low band − high band: {:.1f} dB on average over {} cases",
                                    low_minus_high / both, both));
  }
  out.figures.push_back(io::LineChartSvg(chart));
  out.notes = JoinNotes(sel.notes);
  return out;
}

}  // namespace tpn::studies::detail
