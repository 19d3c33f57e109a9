// The analyses of turning: cornering (thesis §6.5, Fig 6.15: left and right cornering against
// straight rolling, overall and per one-third-octave band) and radius (§6.6.2, Fig 6.19: the
// level against the turning radius).
//
// Figures of merit:
//   cornering  left_minus_straight_<g>, right_minus_straight_<g>, left_minus_right_<g> (overall
//              metric, dB) per group value g (the speed)
//   radius     radius_slope_dB_per_m, R2_radius (fitted), sharpest_minus_widest_dB (the mean level
//              at the smallest radius minus that at the largest)
#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <set>

#include "io/csv_writer.hpp"
#include "studies/analysis_detail.hpp"

namespace tpn::studies::detail {

namespace {

constexpr std::array<std::string_view, 3> kTurnings = {"straight", "left", "right"};
// The comparisons, as indices into kTurnings: left − straight, right − straight, left − right.
constexpr std::array<std::pair<int, int>, 3> kPairs = {{{1, 0}, {2, 0}, {1, 2}}};
constexpr std::array<std::string_view, 3> kPairNames = {"left_minus_straight",
                                                        "right_minus_straight", "left_minus_right"};

// The mean overall level and the mean band levels of one turning at one speed.
struct Turning {
  int cases = 0;
  double overall = 0;
  std::map<double, std::pair<double, int>> bands;  // band_Hz → (sum of levels, count)

  [[nodiscard]] double Band(double f) const {
    const auto it = bands.find(f);
    return it == bands.end() ? NAN : it->second.first / it->second.second;
  }
};

}  // namespace

AnalysisOutput RunCornering(const AnalysisSpec& spec, const std::vector<CaseResult>& cases) {
  AnalysisOutput out;
  out.type = spec.type;
  const std::string xk = spec.XKey(), gk = spec.GroupKey(), gn = LastComponent(gk);
  out.title =
      fmt::format("Cornering against straight rolling: {} (thesis §6.5, Fig 6.15)", spec.metric);
  Selection sel = Select(cases, spec.metric, xk, false, gk);
  std::vector<std::vector<std::string>> overall_rows, band_rows;
  for (const auto& [g, list] : ByGroup(sel.samples)) {
    const std::string label = sel.grouped ? Label(g) : "";
    const std::string cell = sel.grouped ? Label(g) : "all";
    const std::string where = sel.grouped ? fmt::format("{} = {}", gn, label) : "all cases";
    std::array<Turning, 3> turning;
    for (const Sample* s : list) {
      const auto it = std::find(kTurnings.begin(), kTurnings.end(), Label(s->x));
      if (it == kTurnings.end()) {
        sel.notes.push_back(fmt::format("Skipped {} ({} = '{}': not straight, left or right).",
                                        s->result->id, xk, Label(s->x)));
        continue;
      }
      Turning& t = turning[it - kTurnings.begin()];
      t.overall += s->value;
      ++t.cases;
      for (const SpectrumBand& b : s->result->spectrum) {
        t.bands[b.band_Hz].first += b.level_dBA;
        ++t.bands[b.band_Hz].second;
      }
    }
    std::set<double> bands;
    for (size_t k = 0; k < 3; ++k) {
      if (turning[k].cases > 1) {
        sel.notes.push_back(fmt::format("{}: {} has {} cases; their mean levels are used.", where,
                                        kTurnings[k], turning[k].cases));
      }
      if (turning[k].cases > 0) turning[k].overall /= turning[k].cases;
      for (const auto& [f, sum] : turning[k].bands) bands.insert(f);
    }
    std::vector<std::string> missing;
    for (size_t p = 0; p < kPairs.size(); ++p) {
      const Turning &a = turning[kPairs[p].first], &b = turning[kPairs[p].second];
      if (a.cases == 0 || b.cases == 0) {
        missing.emplace_back(kPairNames[p]);
        continue;
      }
      const double d = a.overall - b.overall;
      overall_rows.push_back({cell, std::string(kPairNames[p]), Db(d)});
      out.figures_of_merit[MeritName(kPairNames[p], label)] = d;
      out.lines.push_back(fmt::format("{}: {} {:+.2f} dB", where, kPairNames[p], d));
    }
    if (!missing.empty()) {
      sel.notes.push_back(
          fmt::format("{}: no {} (a turning was not run).", where, fmt::join(missing, ", ")));
    }
    if (bands.empty()) {
      sel.notes.push_back(fmt::format("{}: no spectra, no band differences.", where));
      continue;
    }
    io::BandChart levels;
    levels.title = fmt::format("Spectra by turning, {} (thesis Fig 6.15)", where);
    levels.y_label = "Level (dB(A))";
    io::LineChart diffs;
    diffs.title = fmt::format("Cornering minus straight rolling per band, {}", where);
    diffs.y_label = "Level difference (dB)";
    diffs.markers = true;
    for (const double f : bands) levels.band_labels.push_back(Num(f));
    for (size_t k = 0; k < 3; ++k) {
      if (turning[k].bands.empty()) continue;
      io::BarSeries s{std::string(kTurnings[k]), {}, DarkColor(k)};
      for (const double f : bands) s.values_dB.push_back(turning[k].Band(f));
      levels.series.push_back(std::move(s));
    }
    for (size_t p = 0; p < kPairs.size(); ++p) {
      diffs.series.push_back(io::LineSeries{std::string(kPairNames[p]), {}, {}, DarkColor(p)});
    }
    for (const double f : bands) {
      std::vector<std::string> row = {cell, Num(f)};
      for (size_t p = 0; p < kPairs.size(); ++p) {
        const double d =
            turning[kPairs[p].first].Band(f) - turning[kPairs[p].second].Band(f);  // NaN if absent
        row.push_back(Db(d));
        diffs.series[p].x.push_back(f);
        diffs.series[p].y.push_back(d);
      }
      band_rows.push_back(std::move(row));
    }
    out.figures.push_back(io::BandChartSvg(levels));
    out.figures.push_back(io::LineChartSvg(diffs));
  }
  out.files.emplace_back("cornering.csv",
                         io::FormatCsv({gn, "comparison", "overall_difference_dB"}, overall_rows));
  std::vector<std::string> header = {gn, "band_Hz"};
  for (const std::string_view name : kPairNames) header.emplace_back(name);
  out.files.emplace_back("cornering_bands.csv", io::FormatCsv(header, band_rows));
  out.notes = JoinNotes(sel.notes);
  return out;
}

AnalysisOutput RunRadius(const AnalysisSpec& spec, const std::vector<CaseResult>& cases) {
  AnalysisOutput out;
  out.type = spec.type;
  const std::string xk = spec.XKey(), xn = LastComponent(xk);
  out.title = fmt::format("{} against {} (thesis §6.6.2, Fig 6.19)", spec.metric, xn);
  Selection sel = Select(cases, spec.metric, xk, true, "");
  std::vector<const Sample*> all;
  std::vector<double> r_all, level_all;
  for (const Sample& s : sel.samples) {
    all.push_back(&s);
    r_all.push_back(*s.x.number);
    level_all.push_back(s.value);
  }
  const std::map<Level, double> means = MeanByX(all, xn, &sel.notes);
  std::vector<double> r, level;
  NumericPoints(means, &r, &level);
  io::LineChart chart;
  chart.title = fmt::format("{} against {}", spec.metric, xn);
  chart.x_label = AxisLabel(xk);
  chart.y_label = "Level (dB(A))";
  chart.x_scale = io::AxisScale::kLinear;
  chart.markers = true;
  chart.series.push_back(PointsSeries("tpn", r_all, level_all, DarkColor(0)));
  std::vector<std::vector<std::string>> rows;
  if (DistinctCount(r_all) >= 2) {
    const LineFit fit = FitLine(r_all, level_all);
    out.figures_of_merit["radius_slope_dB_per_m"] = fit.slope;
    out.figures_of_merit["R2_radius"] = fit.r2;
    const double span = level.front() - level.back();
    out.figures_of_merit["sharpest_minus_widest_dB"] = span;
    out.lines.push_back(fmt::format("L = {:.2f} {} {:.4f} dB/m × {} (R² = {:.3f}, {} points)",
                                    fit.intercept, fit.slope < 0 ? "−" : "+", std::abs(fit.slope),
                                    xn, fit.r2, fit.points));
    out.lines.push_back(fmt::format("{} {} → {}: {:+.2f} dB (sharpest minus widest)", xn,
                                    Num(r.front()), Num(r.back()), span));
    for (size_t k = 0; k < r.size(); ++k) {
      rows.push_back({Num(r[k]), Db(level[k]), Db(fit.intercept + fit.slope * r[k])});
    }
    chart.series.push_back(ModelSeries(
        fmt::format("fit, {:+.3f} dB/m", fit.slope), r.front(), r.back(),
        [fit](double x) { return fit.intercept + fit.slope * x; }, LightColor(0)));
  } else {
    sel.notes.push_back(fmt::format("Fewer than 2 values of {}: no fit.", xn));
    for (size_t k = 0; k < r.size(); ++k) rows.push_back({Num(r[k]), Db(level[k]), ""});
  }
  out.files.emplace_back("radius.csv", io::FormatCsv({xn, "level_dBA", "fitted_dBA"}, rows));
  out.figures.push_back(io::LineChartSvg(chart));
  out.notes = JoinNotes(sel.notes);
  return out;
}

}  // namespace tpn::studies::detail
