// Layout: a header with the run's identity and a summary table of the suites, then one section
// per suite (its cases' times, its checks, its convergence plots). The charts come from
// io::LineChartSvg on log–log axes; their XML declaration is dropped so they can sit inline in the
// HTML body.
#include "verification_report.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <iterator>
#include <string>
#include <vector>

#include "io/svg_plot.hpp"
#include "io/xml.hpp"

namespace tpn::cli::verify {
namespace {

using io::XmlEscape;
using Out = std::back_insert_iterator<std::string>;

constexpr const char* kStyle = R"(
body { font-family: Helvetica, Arial, sans-serif; margin: 24px auto; max-width: 1280px;
       color: #222; padding: 0 16px; }
h1 { font-size: 24px; margin-bottom: 4px; }
h2 { font-size: 20px; margin-top: 36px; border-bottom: 2px solid #ddd; padding-bottom: 4px; }
h3 { font-size: 16px; margin-top: 20px; }
table { border-collapse: collapse; margin: 8px 0 16px; font-size: 13px; }
th, td { border: 1px solid #d0d0d0; padding: 3px 8px; vertical-align: top; }
th { background: #f2f2f2; text-align: left; }
td.num { text-align: right; font-variant-numeric: tabular-nums; white-space: nowrap; }
td.source { color: #555; max-width: 360px; }
td.pass, span.pass { background: #e3f4e6; color: #1e6b30; font-weight: bold; }
td.fail, span.fail { background: #fbe3e1; color: #a3231b; font-weight: bold; }
span.pass, span.fail { padding: 2px 8px; border-radius: 3px; }
p.meta { color: #555; margin: 2px 0; }
div.plots { display: flex; flex-wrap: wrap; gap: 12px; }
div.plot { flex: 1 1 560px; max-width: 640px; }
div.plot svg { width: 100%; height: auto; border: 1px solid #e4e4e4; }
)";

std::size_t Failed(const std::vector<Row>& rows) {
  return static_cast<std::size_t>(
      std::count_if(rows.begin(), rows.end(), [](const Row& r) { return !r.passed; }));
}

const char* Verdict(bool passed) {
  return passed ? "<span class=\"pass\">passed</span>" : "<span class=\"fail\">FAILED</span>";
}

std::string Number(double v) {
  return std::isfinite(v) ? fmt::format("{:.6g}", v) : std::string("n/a");
}

void AppendSummary(const VerificationReport& report, Out out) {
  std::size_t rows = 0, failed = 0;
  for (const SuiteRun& s : report.suites) {
    rows += s.rows.size();
    failed += Failed(s.rows);
  }
  fmt::format_to(out, "<h1>tpn verification report</h1>\n");
  fmt::format_to(out, "<p class=\"meta\">{} &mdash; {} of {} checks passed</p>\n",
                 Verdict(failed == 0), rows - failed, rows);
  fmt::format_to(out,
                 "<p class=\"meta\">tpn {} &middot; preset <b>{}</b> &middot; total wall time "
                 "{:.1f} s &middot; <code>{}</code></p>\n",
                 XmlEscape(report.version), XmlEscape(report.preset), report.total_seconds,
                 XmlEscape(report.command));
  fmt::format_to(out,
                 "<table class=\"suites\">\n<tr><th>suite</th><th>cases</th><th>checks</th>"
                 "<th>failed</th><th>time</th><th>result</th></tr>\n");
  for (const SuiteRun& s : report.suites) {
    const std::size_t f = Failed(s.rows);
    fmt::format_to(out,
                   "<tr><td><a href=\"#suite-{0}\">{0}</a></td><td class=\"num\">{1}</td>"
                   "<td class=\"num\">{2}</td><td class=\"num\">{3}</td>"
                   "<td class=\"num\">{4:.1f} s</td><td class=\"{5}\">{6}</td></tr>\n",
                   XmlEscape(s.name), s.cases.size(), s.rows.size(), f, s.seconds,
                   f == 0 ? "pass" : "fail", f == 0 ? "passed" : "FAILED");
  }
  fmt::format_to(out, "</table>\n");
}

void AppendCases(const SuiteRun& s, Out out) {
  fmt::format_to(out,
                 "<table class=\"cases\">\n<tr><th>case</th><th>what runs</th><th>time</th>"
                 "<th>result</th></tr>\n");
  for (const CaseTiming& c : s.cases) {
    fmt::format_to(out,
                   "<tr><td><code>{}</code></td><td>{}</td><td class=\"num\">{:.2f} s</td>"
                   "<td class=\"{}\">{}</td></tr>\n",
                   XmlEscape(c.key), XmlEscape(c.description), c.seconds,
                   c.passed ? "pass" : "fail", c.passed ? "passed" : "FAILED");
  }
  fmt::format_to(out, "</table>\n");
}

void AppendChecks(const SuiteRun& s, Out out) {
  fmt::format_to(out,
                 "<table class=\"checks\">\n<tr><th>case</th><th>quantity</th><th>computed</th>"
                 "<th>reference</th><th>source of the reference</th><th>error</th>"
                 "<th>tolerance</th><th>result</th></tr>\n");
  for (const Row& r : s.rows) {
    fmt::format_to(out,
                   "<tr class=\"check\"><td>{}</td><td>{}</td><td class=\"num\">{}</td>"
                   "<td class=\"num\">{}</td><td class=\"source\">{}</td><td class=\"num\">{}</td>"
                   "<td class=\"num\">{}</td><td class=\"{}\">{}</td></tr>\n",
                   XmlEscape(r.case_name), XmlEscape(r.quantity), Number(r.computed),
                   Number(r.reference), XmlEscape(r.source), XmlEscape(ErrorText(r)),
                   XmlEscape(ToleranceText(r)), r.passed ? "pass" : "fail",
                   r.passed ? "pass" : "FAIL");
  }
  fmt::format_to(out, "</table>\n");
}

std::string OrderText(double order) {
  return std::isfinite(order) ? fmt::format("observed order {:.2f}", order)
                              : std::string("observed order n/a");
}

// One chart per (title, resolution label): every study of it as a line with markers.
void AppendPlots(const SuiteRun& s, Out out) {
  if (s.refinements.empty()) return;
  fmt::format_to(out, "<h3>Convergence</h3>\n<div class=\"plots\">\n");
  std::vector<bool> drawn(s.refinements.size(), false);
  for (std::size_t i = 0; i < s.refinements.size(); ++i) {
    if (drawn[i]) continue;
    const Refinement& first = s.refinements[i];
    io::LineChart chart;
    chart.title = first.title;
    chart.x_label = first.resolution_label;
    chart.y_label = first.error_label;
    chart.log_y = true;
    chart.markers = true;
    for (std::size_t j = i; j < s.refinements.size(); ++j) {
      const Refinement& r = s.refinements[j];
      if (drawn[j] || r.title != first.title || r.resolution_label != first.resolution_label)
        continue;
      drawn[j] = true;
      chart.series.push_back({fmt::format("{} ({})", r.quantity, OrderText(r.observed_order)),
                              r.resolution, r.error, ""});
    }
    chart.footnote = first.order_method + ".\nZero errors (exact on every mesh) are not drawn.";
    std::string svg = io::LineChartSvg(chart);
    if (svg.rfind("<?xml", 0) == 0) svg.erase(0, svg.find('\n') + 1);  // inline in HTML
    fmt::format_to(out, "<div class=\"plot\">\n{}</div>\n", svg);
  }
  fmt::format_to(out, "</div>\n");
}

}  // namespace

std::string VerificationReportHtml(const VerificationReport& report) {
  std::string html;
  const Out out(html);
  fmt::format_to(out,
                 "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
                 "<title>tpn verification report</title>\n<style>{}</style>\n</head>\n<body>\n",
                 kStyle);
  AppendSummary(report, out);
  for (const SuiteRun& s : report.suites) {
    const std::size_t f = Failed(s.rows);
    fmt::format_to(out,
                   "<section id=\"suite-{0}\">\n<h2>{0} &mdash; {1} of {2} checks passed, "
                   "{3:.1f} s</h2>\n",
                   XmlEscape(s.name), s.rows.size() - f, s.rows.size(), s.seconds);
    AppendCases(s, out);
    AppendChecks(s, out);
    AppendPlots(s, out);
    fmt::format_to(out, "</section>\n");
  }
  fmt::format_to(out, "</body>\n</html>\n");
  return html;
}

}  // namespace tpn::cli::verify
