// The page is assembled as text, like the run report (tools/tpn/report.cpp): a fixed stylesheet,
// tables, and the SVG charts inlined without their XML declarations (HTML parses inline SVG as
// foreign content). Everything that comes from the study is XML-escaped.
#include "studies/report.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <iterator>
#include <optional>
#include <string_view>

#include "io/svg_plot.hpp"
#include "io/xml.hpp"

namespace tpn::studies {

namespace {

using Out = std::back_insert_iterator<std::string>;

constexpr std::string_view kStyle = R"(
body { font-family: Helvetica, Arial, sans-serif; color: #222; background: #fff;
       max-width: 1120px; margin: 0 auto; padding: 12px 24px 40px; line-height: 1.4; }
h1 { font-size: 1.6em; margin: 0.3em 0 0.1em; }
h2 { font-size: 1.25em; margin: 1.4em 0 0.4em; border-bottom: 1px solid #ccc; }
h3 { font-size: 1.05em; margin: 1em 0 0.3em; }
.meta { color: #555; margin: 0; }
table { border-collapse: collapse; margin: 0.4em 0 0.8em; }
th, td { padding: 2px 12px 2px 0; text-align: left; vertical-align: top; }
thead th { border-bottom: 1px solid #999; }
tbody td, tbody th { border-bottom: 1px solid #eee; }
td.num { text-align: right; font-variant-numeric: tabular-nums; }
td.failed { color: #a61b1b; }
pre.lines { background: #f6f6f6; padding: 6px 12px; overflow-x: auto; }
.note { background: #fff4e0; border-left: 4px solid #e8a33d; padding: 6px 12px; max-width: 60em; }
.note p { margin: 0.2em 0; }
figure { margin: 1.2em 0 2em; }
figure svg { display: block; max-width: 100%; height: auto; }
figcaption { color: #444; font-size: 0.93em; max-width: 62em; margin-top: 0.4em; }
code { font-family: Menlo, Consolas, monospace; font-size: 0.92em; }
@media print { figure { break-inside: avoid; } }
)";

std::string Escape(std::string_view text) {
  return io::XmlEscape(text);
}

// The standalone SVG document without its XML declaration, for inlining.
std::string_view InlineSvg(std::string_view svg) {
  if (!svg.starts_with("<?xml")) return svg;
  return svg.substr(svg.find("?>") + 2);
}

bool IsNumber(std::string_view field) {
  double v = 0;
  const auto [ptr, ec] = std::from_chars(field.data(), field.data() + field.size(), v);
  return !field.empty() && ec == std::errc() && ptr == field.data() + field.size();
}

// The records of CSV text as io::FormatCsv writes it (RFC 4180: quoted fields with doubled
// quotes; LF or CRLF line ends); blank lines are skipped.
std::vector<std::vector<std::string>> ParseCsv(std::string_view text) {
  std::vector<std::vector<std::string>> records;
  std::vector<std::string> record;
  std::string field;
  bool quoted = false, any = false;
  for (size_t k = 0; k < text.size(); ++k) {
    const char c = text[k];
    if (quoted) {
      if (c != '"') {
        field += c;
      } else if (k + 1 < text.size() && text[k + 1] == '"') {
        field += '"';
        ++k;
      } else {
        quoted = false;
      }
    } else if (c == '"') {
      quoted = any = true;
    } else if (c == ',') {
      record.push_back(std::move(field));
      field.clear();
      any = true;
    } else if (c == '\n' || c == '\r') {
      if (c == '\r' && k + 1 < text.size() && text[k + 1] == '\n') ++k;
      if (any || !field.empty()) {
        record.push_back(std::move(field));
        records.push_back(std::move(record));
      }
      field.clear();
      record.clear();
      any = false;
    } else {
      field += c;
      any = true;
    }
  }
  if (any || !field.empty()) {
    record.push_back(std::move(field));
    records.push_back(std::move(record));
  }
  return records;
}

std::string LastComponent(std::string_view key) {
  const size_t dot = key.rfind('.');
  return std::string(dot == std::string_view::npos ? key : key.substr(dot + 1));
}

// "c001: speed_kmh 70, load_N 3000".
std::string CaseName(const CaseResult& c) {
  std::string name = c.id;
  for (size_t k = 0; k < c.factors.size(); ++k) {
    fmt::format_to(std::back_inserter(name), "{}{} {}", k == 0 ? ": " : ", ",
                   LastComponent(c.factors[k].first), c.factors[k].second.text);
  }
  return name;
}

void AppendHeader(const StudyReportInfo& info, Out out) {
  fmt::format_to(out, "<header>\n<h1>Tire–pavement noise study: {}</h1>\n", Escape(info.name));
  if (!info.description.empty()) fmt::format_to(out, "<p>{}</p>\n", Escape(info.description));
  fmt::format_to(out,
                 "<table>\n<tbody>\n"
                 "<tr><td>analysis</td><td><code>{}</code></td></tr>\n"
                 "<tr><td>preset</td><td><code>{}</code></td></tr>\n"
                 "<tr><td>metric</td><td><code>{}</code></td></tr>\n"
                 "<tr><td>cases</td><td class=\"num\">{}</td></tr>\n"
                 "<tr><td>failed</td><td class=\"num\">{}</td></tr>\n"
                 "<tr><td>wall time</td><td class=\"num\">{:.1f} s</td></tr>\n"
                 "</tbody>\n</table>\n</header>\n",
                 Escape(info.analysis), Escape(info.preset), Escape(info.metric), info.cases_total,
                 info.cases_failed, info.wall_s);
  if (info.unsettled.empty()) return;
  fmt::format_to(out,
                 "<div class=\"note\">\n<p>Not settled: at these microphones the level without "
                 "the tones moved by more than {:g} dB between the first and the second half of "
                 "the record, so the case's level depends on how long it was recorded (settle "
                 "longer: <code>run.settle_revolutions</code>).</p>\n<p>",
                 info.unsettled_threshold_dB);
  for (std::size_t k = 0; k < info.unsettled.size(); ++k) {
    const UnsettledRecord& u = info.unsettled[k];
    fmt::format_to(out, "{}{} {} {:+.1f} dB", k == 0 ? "" : "; ", Escape(u.id),
                   Escape(u.microphone), u.change_dB);
  }
  fmt::format_to(out, "</p>\n</div>\n");
}

void AppendCases(const StudyReportInfo& info, const std::vector<CaseResult>& cases, Out out) {
  std::vector<std::string> keys;  // every factor key, in the order first met
  for (const CaseResult& c : cases) {
    for (const auto& [key, value] : c.factors) {
      if (std::find(keys.begin(), keys.end(), key) == keys.end()) keys.push_back(key);
    }
  }
  fmt::format_to(out, "<section id=\"cases\">\n<h2>Cases</h2>\n<table>\n<thead><tr><th>case</th>");
  for (const std::string& key : keys) fmt::format_to(out, "<th><code>{}</code></th>", Escape(key));
  fmt::format_to(out, "<th><code>{}</code></th></tr></thead>\n<tbody>\n", Escape(info.metric));
  for (const CaseResult& c : cases) {
    fmt::format_to(out, "<tr><td>{}</td>", Escape(c.id));
    for (const std::string& key : keys) {
      const FactorValue* v = c.Factor(key);
      fmt::format_to(out, "<td class=\"num\">{}</td>", v == nullptr ? "" : Escape(v->text));
    }
    const std::optional<double> m = c.Metric(info.metric);
    if (!c.ok) {
      fmt::format_to(out, "<td class=\"failed\">failed: {}</td>", Escape(c.message));
    } else if (!m) {
      fmt::format_to(out, "<td class=\"failed\">no such metric</td>");
    } else {
      fmt::format_to(out, "<td class=\"num\">{:.2f}</td>", *m);
    }
    fmt::format_to(out, "</tr>\n");
  }
  fmt::format_to(out, "</tbody>\n</table>\n</section>\n");
}

void AppendSpectra(const std::vector<CaseResult>& cases, Out out) {
  io::LineChart chart;
  chart.title = "Spectra of the cases";
  chart.y_label = "Level (dB(A))";
  for (const CaseResult& c : cases) {
    if (!c.ok || c.spectrum.empty()) continue;
    io::LineSeries s{CaseName(c), {}, {}, ""};
    for (const SpectrumBand& b : c.spectrum) {
      s.x.push_back(b.band_Hz);
      s.y.push_back(b.level_dBA);
    }
    chart.series.push_back(std::move(s));
  }
  if (chart.series.empty()) return;
  fmt::format_to(out,
                 "<section id=\"spectra\">\n<h2>Spectra</h2>\n<figure>\n{}<figcaption>A-weighted "
                 "one-third-octave band levels of every case that ran, without the "
                 "element-passing tones of the mesh.</figcaption>\n</figure>\n</section>\n",
                 InlineSvg(io::LineChartSvg(chart)));
}

void AppendCsvTable(const std::string& name, const std::string& content, Out out) {
  const auto records = ParseCsv(content);
  fmt::format_to(out, "<h3><code>{}</code></h3>\n", Escape(name));
  if (records.empty()) {
    fmt::format_to(out, "<p class=\"meta\">(empty)</p>\n");
    return;
  }
  fmt::format_to(out, "<table>\n<thead><tr>");
  for (const std::string& h : records[0]) fmt::format_to(out, "<th>{}</th>", Escape(h));
  fmt::format_to(out, "</tr></thead>\n<tbody>\n");
  for (size_t r = 1; r < records.size(); ++r) {
    fmt::format_to(out, "<tr>");
    for (const std::string& f : records[r]) {
      fmt::format_to(out, "<td{}>{}</td>", IsNumber(f) ? " class=\"num\"" : "", Escape(f));
    }
    fmt::format_to(out, "</tr>\n");
  }
  if (records.size() == 1) {
    fmt::format_to(out, "<tr><td colspan=\"{}\" class=\"meta\">(no rows)</td></tr>\n",
                   records[0].size());
  }
  fmt::format_to(out, "</tbody>\n</table>\n");
}

void AppendAnalysis(const AnalysisOutput& a, size_t index, Out out) {
  fmt::format_to(out, "<section id=\"analysis-{}\">\n<h2>{}</h2>\n<p class=\"meta\">{}</p>\n",
                 index + 1, Escape(a.title), Escape(a.type));
  if (!a.lines.empty()) {
    fmt::format_to(out, "<pre class=\"lines\">");
    for (const std::string& line : a.lines) fmt::format_to(out, "{}\n", Escape(line));
    fmt::format_to(out, "</pre>\n");
  }
  for (const std::string& svg : a.figures) {
    fmt::format_to(out, "<figure>\n{}</figure>\n", InlineSvg(svg));
  }
  if (!a.notes.empty()) {
    fmt::format_to(out, "<div class=\"note\">\n");
    std::string_view rest = a.notes;
    while (!rest.empty()) {
      const size_t end = std::min(rest.find('\n'), rest.size());
      if (end > 0) fmt::format_to(out, "<p>{}</p>\n", Escape(rest.substr(0, end)));
      rest.remove_prefix(std::min(end + 1, rest.size()));
    }
    fmt::format_to(out, "</div>\n");
  }
  std::vector<std::string> others;
  for (const auto& [name, content] : a.files) {
    if (name.ends_with(".csv")) {
      AppendCsvTable(name, content, out);
    } else {
      others.push_back(name);
    }
  }
  if (!others.empty()) {
    fmt::format_to(out, "<p class=\"meta\">Also written:");
    for (const std::string& name : others) fmt::format_to(out, " <code>{}</code>", Escape(name));
    fmt::format_to(out, "</p>\n");
  }
  fmt::format_to(out, "</section>\n");
}

}  // namespace

std::string StudyReportHtml(const StudyReportInfo& info, const std::vector<CaseResult>& cases,
                            const std::vector<AnalysisOutput>& analyses) {
  std::string html;
  const Out out(html);
  fmt::format_to(out,
                 "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
                 "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n"
                 "<title>tpn study report: {}</title>\n<style>{}</style>\n</head>\n<body>\n",
                 Escape(info.name), kStyle);
  AppendHeader(info, out);
  AppendCases(info, cases, out);
  AppendSpectra(cases, out);
  for (size_t k = 0; k < analyses.size(); ++k) AppendAnalysis(analyses[k], k, out);
  fmt::format_to(out, "</body>\n</html>\n");
  return html;
}

}  // namespace tpn::studies
