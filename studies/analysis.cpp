// The fits, AnalysisSpec, the dispatch of RunAnalysis and the helpers the analyses share. The
// analyses themselves are in analysis_speed_load.cpp, analysis_tire_road.cpp and
// analysis_turning.cpp.
#include "studies/analysis.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string_view>

#include "studies/analysis_detail.hpp"

namespace tpn::studies {

namespace {

constexpr std::array<std::string_view, 7> kTypes = {
    "pivot", "speed_fit", "load_doubling", "width", "friction_bands", "cornering", "radius"};

void CheckSizes(const std::vector<double>& x, const std::vector<double>& y, const char* what) {
  if (x.size() != y.size()) {
    throw std::invalid_argument(
        fmt::format("{}: x has {} values, y has {}", what, x.size(), y.size()));
  }
}

double Mean(const std::vector<double>& v) {
  double s = 0;
  for (const double e : v) s += e;
  return s / static_cast<double>(v.size());
}

std::vector<double> Transformed(const std::vector<double>& x, double (*f)(double)) {
  std::vector<double> out;
  out.reserve(x.size());
  for (const double e : x) out.push_back(f(e));
  return out;
}

// Σ(x − x̄)², Σ(x − x̄)(y − ȳ), Σ(y − ȳ)² and the means: centred, for accuracy.
struct CentredSums {
  double mx = 0, my = 0, sxx = 0, sxy = 0, syy = 0;
};

CentredSums Centred(const std::vector<double>& x, const std::vector<double>& y) {
  CentredSums c;
  c.mx = Mean(x);
  c.my = Mean(y);
  for (size_t k = 0; k < x.size(); ++k) {
    c.sxx += (x[k] - c.mx) * (x[k] - c.mx);
    c.sxy += (x[k] - c.mx) * (y[k] - c.my);
    c.syy += (y[k] - c.my) * (y[k] - c.my);
  }
  return c;
}

}  // namespace

LineFit FitLine(const std::vector<double>& x, const std::vector<double>& y) {
  CheckSizes(x, y, "FitLine");
  if (detail::DistinctCount(x) < 2) {
    throw std::invalid_argument(
        fmt::format("FitLine: {} points with fewer than 2 distinct x values", x.size()));
  }
  const CentredSums c = Centred(x, y);
  LineFit fit;
  fit.slope = c.sxy / c.sxx;
  fit.intercept = c.my - fit.slope * c.mx;
  fit.points = static_cast<int>(x.size());
  double ss_res = 0;
  for (size_t k = 0; k < x.size(); ++k) {
    const double e = y[k] - (fit.intercept + fit.slope * x[k]);
    ss_res += e * e;
  }
  fit.r2 = c.syy == 0 ? 1.0 : 1.0 - ss_res / c.syy;
  return fit;
}

double PearsonCorrelation(const std::vector<double>& x, const std::vector<double>& y) {
  CheckSizes(x, y, "PearsonCorrelation");
  if (x.size() < 2) return std::numeric_limits<double>::quiet_NaN();
  const CentredSums c = Centred(x, y);
  if (c.sxx == 0 || c.syy == 0) return std::numeric_limits<double>::quiet_NaN();
  return c.sxy / std::sqrt(c.sxx * c.syy);
}

double BandLevel_dBA(const std::vector<SpectrumBand>& spectrum, double lower_Hz, double upper_Hz) {
  double energy = 0;
  bool any = false;
  for (const SpectrumBand& b : spectrum) {
    if (!(b.band_Hz >= lower_Hz && b.band_Hz < upper_Hz)) continue;
    energy += std::pow(10.0, b.level_dBA / 10.0);
    any = true;
  }
  if (!any) return -std::numeric_limits<double>::infinity();
  return 10.0 * std::log10(energy);
}

LineFit FitSpeedLaw(const std::vector<double>& speed_kmh, const std::vector<double>& level_dB) {
  return FitLine(Transformed(speed_kmh, [](double v) { return std::log10(v); }), level_dB);
}

LineFit FitLoadDoubling(const std::vector<double>& load_N, const std::vector<double>& level_dB) {
  return FitLine(Transformed(load_N, [](double w) { return std::log2(w); }), level_dB);
}

LineFit FitPer10mm(const std::vector<double>& width_mm, const std::vector<double>& level_dB) {
  LineFit fit = FitLine(width_mm, level_dB);
  fit.slope *= 10.0;
  return fit;
}

// ---------------------------------------------------------------------------------------------

std::string AnalysisSpec::XKey() const {
  if (!x.empty()) return x;
  if (type == "speed_fit") return "operating.speed_kmh";
  if (type == "load_doubling") return "operating.load_N";
  if (type == "width") return "tire.width_mm";
  if (type == "friction_bands") return "operating.friction";
  if (type == "cornering") return "operating.turning";
  if (type == "radius") return "operating.turning_radius_m";
  return "";
}

std::string AnalysisSpec::GroupKey() const {
  if (!group.empty()) return group;
  if (type == "speed_fit") return "operating.load_N";
  if (type == "load_doubling" || type == "cornering") return "operating.speed_kmh";
  return "";
}

std::string AnalysisSpec::RowsKey() const {
  return rows.empty() && type == "pivot" ? "operating.load_N" : rows;
}

std::string AnalysisSpec::ColumnsKey() const {
  return columns.empty() && type == "pivot" ? "operating.speed_kmh" : columns;
}

bool AnalysisSpec::IsValid(std::string* why) const {
  auto fail = [&](std::string text) {
    if (why != nullptr) *why = std::move(text);
    return false;
  };
  const std::string accepted = fmt::format("{}", fmt::join(kTypes, ", "));
  if (std::find(kTypes.begin(), kTypes.end(), type) == kTypes.end()) {
    return fail(fmt::format("type '{}': unknown analysis; accepted: {}", type, accepted));
  }
  if (metric.empty()) {
    return fail(
        fmt::format("metric: empty; accepted: a dotted summary.json path such as "
                    "'microphones.cpx_rear.overall_dBA_without_tones' (analysis '{}')",
                    type));
  }
  const bool grouped = type == "speed_fit" || type == "load_doubling" || type == "cornering";
  auto unused = [&](std::string_view field, const std::string& value, std::string_view who) {
    return fail(fmt::format("{} '{}': analysis '{}' does not use it; accepted for: {}", field,
                            value, type, who));
  };
  if (!x.empty() && type == "pivot") return unused("x", x, "all types but pivot");
  if (!group.empty() && !grouped)
    return unused("group", group, "speed_fit, load_doubling, cornering");
  if (!rows.empty() && type != "pivot") return unused("rows", rows, "pivot");
  if (!columns.empty() && type != "pivot") return unused("columns", columns, "pivot");
  const bool has_reference =
      type == "pivot" || type == "speed_fit" || type == "load_doubling" || type == "width";
  if (!reference.empty() && !has_reference)
    return unused("reference", reference.string(), "pivot, speed_fit, load_doubling, width");
  if (!(std::isfinite(low_band_upper_Hz) && low_band_upper_Hz > 0)) {
    return fail(
        fmt::format("low_band_upper_Hz = {:g}: accepted: finite and > 0 (Hz)", low_band_upper_Hz));
  }
  if (!(std::isfinite(high_band_lower_Hz) && high_band_lower_Hz >= low_band_upper_Hz)) {
    return fail(fmt::format(
        "high_band_lower_Hz = {:g}: accepted: finite and ≥ low_band_upper_Hz = {:g} (Hz)",
        high_band_lower_Hz, low_band_upper_Hz));
  }
  return true;
}

AnalysisOutput RunAnalysis(const AnalysisSpec& spec, const std::vector<CaseResult>& cases) {
  std::string why;
  if (!spec.IsValid(&why)) throw std::invalid_argument("RunAnalysis: " + why);
  if (spec.type == "pivot") return detail::RunPivot(spec, cases);
  if (spec.type == "speed_fit") return detail::RunSpeedFit(spec, cases);
  if (spec.type == "load_doubling") return detail::RunLoadDoubling(spec, cases);
  if (spec.type == "width") return detail::RunWidth(spec, cases);
  if (spec.type == "friction_bands") return detail::RunFrictionBands(spec, cases);
  if (spec.type == "cornering") return detail::RunCornering(spec, cases);
  return detail::RunRadius(spec, cases);
}

}  // namespace tpn::studies

// ---------------------------------------------------------------------------------------------
// Shared by the analyses (analysis_detail.hpp)
// ---------------------------------------------------------------------------------------------

namespace tpn::studies::detail {

bool operator<(const Level& a, const Level& b) {
  if (a.number.has_value() != b.number.has_value()) return a.number.has_value();
  if (a.number.has_value() && *a.number != *b.number) return *a.number < *b.number;
  return a.text < b.text;
}

std::string Label(const Level& level) {
  return level.number ? fmt::format("{:.6g}", *level.number) : level.text;
}

Level LevelFromText(const std::string& text) {
  double v = 0;
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, v);
  if (ec == std::errc() && ptr == end && !text.empty()) return Level{v, ""};
  return Level{std::nullopt, text};
}

Level LevelOf(const FactorValue& value) {
  return value.number ? Level{value.number, ""} : Level{std::nullopt, value.text};
}

std::string LastComponent(std::string_view key) {
  const size_t dot = key.rfind('.');
  return std::string(dot == std::string_view::npos ? key : key.substr(dot + 1));
}

std::string Db(double value_dB) {
  return std::isfinite(value_dB) ? fmt::format("{:.2f}", value_dB) : "";
}

std::string Ratio(double value) {
  return std::isfinite(value) ? fmt::format("{:.4f}", value) : "";
}

std::string Num(double value) {
  return std::isfinite(value) ? fmt::format("{:.6g}", value) : "";
}

std::string AxisLabel(std::string_view key) {
  if (key == "operating.speed_kmh") return "Speed (km/h)";
  if (key == "operating.load_N") return "Load (N)";
  if (key == "tire.width_mm") return "Tire width (mm)";
  if (key == "operating.friction") return "Friction coefficient μ";
  if (key == "operating.turning_radius_m") return "Turning radius (m)";
  return std::string(key);
}

std::string MeritName(std::string_view base, const std::string& group_label) {
  return group_label.empty() ? std::string(base) : fmt::format("{}_{}", base, group_label);
}

int DistinctCount(std::vector<double> xs) {
  std::sort(xs.begin(), xs.end());
  return static_cast<int>(std::unique(xs.begin(), xs.end()) - xs.begin());
}

Selection Select(const std::vector<CaseResult>& cases, const std::string& metric,
                 const std::string& x_key, bool x_numeric, const std::string& group_key) {
  Selection s;
  std::vector<std::string> skipped;
  std::vector<const CaseResult*> usable;
  for (const CaseResult& c : cases) {
    const FactorValue* x = x_key.empty() ? nullptr : c.Factor(x_key);
    if (!c.ok) {
      skipped.push_back(fmt::format("{} (failed: {})", c.id, c.message));
    } else if (!c.Metric(metric)) {
      skipped.push_back(fmt::format("{} (no metric {})", c.id, metric));
    } else if (!x_key.empty() && x == nullptr) {
      skipped.push_back(fmt::format("{} (no factor {})", c.id, x_key));
    } else if (x_numeric && !x->number) {
      skipped.push_back(fmt::format("{} ({} = '{}' is not a number)", c.id, x_key, x->text));
    } else {
      usable.push_back(&c);
    }
  }
  s.grouped = !group_key.empty() && std::any_of(usable.begin(), usable.end(), [&](auto* c) {
    return c->Factor(group_key) != nullptr;
  });
  for (const CaseResult* c : usable) {
    Sample sample{c, *c->Metric(metric), {}, {}};
    if (!x_key.empty()) {
      const FactorValue* x = c->Factor(x_key);
      sample.x = LevelOf(*x);
    }
    if (s.grouped) {
      const FactorValue* g = c->Factor(group_key);
      if (g == nullptr) {
        skipped.push_back(fmt::format("{} (no factor {})", c->id, group_key));
        continue;
      }
      sample.group = LevelOf(*g);
    }
    s.samples.push_back(sample);
  }
  s.notes.push_back(fmt::format("Used {} of {} cases.", s.samples.size(), cases.size()));
  constexpr size_t kListed = 20;
  for (size_t k = 0; k < skipped.size() && k < kListed; ++k)
    s.notes.push_back("Skipped " + skipped[k] + ".");
  if (skipped.size() > kListed)
    s.notes.push_back(fmt::format("Skipped {} more cases.", skipped.size() - kListed));
  return s;
}

std::map<Level, std::vector<const Sample*>> ByGroup(const std::vector<Sample>& samples) {
  std::map<Level, std::vector<const Sample*>> groups;
  for (const Sample& s : samples) groups[s.group].push_back(&s);
  return groups;
}

std::map<Level, double> MeanByX(const std::vector<const Sample*>& samples, std::string_view where,
                                std::vector<std::string>* notes) {
  std::map<Level, std::vector<const Sample*>> by_x;
  for (const Sample* s : samples) by_x[s->x].push_back(s);
  std::map<Level, double> means;
  for (const auto& [x, list] : by_x) {
    double sum = 0;
    std::vector<std::string> ids;
    for (const Sample* s : list) {
      sum += s->value;
      ids.push_back(s->result->id);
    }
    means[x] = sum / static_cast<double>(list.size());
    if (list.size() > 1) {
      notes->push_back(fmt::format("{} = {} has {} cases ({}); their mean level is used.", where,
                                   Label(x), list.size(), fmt::join(ids, ", ")));
    }
  }
  return means;
}

void NumericPoints(const std::map<Level, double>& values, std::vector<double>* x,
                   std::vector<double>* y) {
  for (const auto& [level, value] : values) {
    if (!level.number) continue;
    x->push_back(*level.number);
    y->push_back(value);
  }
}

Reference ReadReference(const std::filesystem::path& path, const std::vector<std::string>& columns,
                        std::string_view accepted) {
  Reference r{io::ReadCsvTable(path, accepted), "reference"};
  for (const std::string& c : columns) (void)r.table.Column(c);  // throws when missing
  if (r.table.HasColumn("source") && !r.table.rows.empty()) {
    const std::string& source = r.table.rows[0][r.table.Column("source")];
    r.name = source.substr(0, source.find(" ("));
    if (r.name.empty()) r.name = "reference";
  }
  return r;
}

std::string DarkColor(size_t index) {
  constexpr std::array<std::string_view, 6> kDark = {"#1f77b4", "#d62728", "#2ca02c",
                                                     "#9467bd", "#8c564b", "#e377c2"};
  return std::string(kDark[index % kDark.size()]);
}

std::string LightColor(size_t index) {
  constexpr std::array<std::string_view, 6> kLight = {"#9ecae1", "#fc9272", "#a1d99b",
                                                      "#bcbddc", "#c49c94", "#f7b6d2"};
  return std::string(kLight[index % kLight.size()]);
}

io::LineSeries PointsSeries(std::string name, const std::vector<double>& x,
                            const std::vector<double>& y, std::string color) {
  io::LineSeries s{std::move(name), {}, {}, std::move(color)};
  constexpr double kGap = std::numeric_limits<double>::quiet_NaN();
  for (size_t k = 0; k < x.size() && k < y.size(); ++k) {
    if (k > 0) {
      s.x.push_back(kGap);
      s.y.push_back(kGap);
    }
    s.x.push_back(x[k]);
    s.y.push_back(y[k]);
  }
  return s;
}

io::LineSeries ModelSeries(std::string name, double x_lo, double x_hi,
                           const std::function<double(double)>& model, std::string color) {
  return io::LineSeries{
      std::move(name), {x_lo, x_hi}, {model(x_lo), model(x_hi)}, std::move(color)};
}

std::string MarkdownTable(const std::vector<std::string>& header,
                          const std::vector<std::vector<std::string>>& rows) {
  auto line = [](const std::vector<std::string>& fields) {
    std::string out = "|";
    for (const std::string& f : fields) {
      std::string escaped;
      for (const char ch : f) {
        if (ch == '|') escaped += '\\';
        escaped += ch == '\n' ? ' ' : ch;
      }
      out += " " + escaped + " |";
    }
    return out + "\n";
  };
  std::string md = line(header) + "|";
  for (size_t k = 0; k < header.size(); ++k) md += " --- |";
  md += "\n";
  for (const auto& row : rows) md += line(row);
  return md;
}

std::string JoinNotes(const std::vector<std::string>& notes) {
  return fmt::format("{}", fmt::join(notes, "\n"));
}

}  // namespace tpn::studies::detail
