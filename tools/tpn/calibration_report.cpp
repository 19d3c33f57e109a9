#include "calibration_report.hpp"

#include <fmt/format.h>

#include <iterator>
#include <map>

#include "io/svg_plot.hpp"
#include "io/xml.hpp"
#include "tpn_version.hpp"

namespace tpn::cli {
namespace {

using Out = std::back_insert_iterator<std::string>;

constexpr const char* kStyle =
    "body{font-family:sans-serif;max-width:1100px;margin:2em auto;color:#222}"
    "table{border-collapse:collapse;margin:1em 0}td,th{border:1px solid #ccc;padding:3px 8px;"
    "text-align:right}th{background:#f3f3f3}.plot{display:inline-block;margin:0.5em}";

std::string Inline(std::string svg) {
  if (svg.rfind("<?xml", 0) == 0) svg.erase(0, svg.find('\n') + 1);
  return svg;
}

std::string ConvergenceSvg(const calibrate::StiffnessCalibrationResult& r) {
  io::LineChart chart;
  chart.title = "Convergence: worst relative error (Eq 3.38)";
  chart.x_label = "footprint evaluations";
  chart.y_label = "worst relative error (%)";
  chart.x_scale = io::AxisScale::kLinear;
  chart.min_y_step = 0.1;
  chart.markers = true;
  std::map<std::string, io::LineSeries> by_stage;
  std::vector<std::string> order;
  for (const auto& h : r.history) {
    if (!by_stage.contains(h.stage)) order.push_back(h.stage);
    auto& s = by_stage[h.stage];
    s.name = h.stage == "ga" ? "genetic search (best of generation)" : h.stage;
    s.x.push_back(static_cast<double>(h.evaluations));
    s.y.push_back(100.0 * h.worst);
  }
  for (const auto& stage : order) chart.series.push_back(by_stage[stage]);
  chart.footnote = "The genetic search's points are on its own (search) mesh when it differs.";
  return io::LineChartSvg(chart);
}

std::string OutlineSvg(const calibrate::MeasuredFootprint& m,
                       const calibrate::SimulatedFootprint& s) {
  io::LineChart chart;
  chart.title = fmt::format("Footprint at {:.0f} N", m.load_N);
  chart.x_label = "x, direction of travel (mm)";
  chart.y_label = "y, lateral (mm)";
  chart.x_scale = io::AxisScale::kLinear;
  const double hl = 0.5e3 * m.length_m;
  const double hw = 0.5e3 * m.width_m;
  chart.series.push_back(
      {"measured length × width", {-hl, hl, hl, -hl, -hl}, {-hw, -hw, hw, hw, -hw}, "#444444"});
  io::LineSeries sim{"simulated outline", {}, {}, "#d62728"};
  for (const auto& p : s.outline_m) {
    sim.x.push_back(p.x() * 1e3);
    sim.y.push_back(p.y() * 1e3);
  }
  if (!s.outline_m.empty()) {
    sim.x.push_back(s.outline_m.front().x() * 1e3);
    sim.y.push_back(s.outline_m.front().y() * 1e3);
  }
  chart.series.push_back(std::move(sim));
  chart.footnote = fmt::format(
      "Measured {:.0f} × {:.0f} mm, {:.0f} mm²; simulated {:.1f} × {:.1f} mm, {:.0f} mm².",
      m.length_m * 1e3, m.width_m * 1e3, m.area_m2 * 1e6, s.length_m * 1e3, s.width_m * 1e3,
      s.area_m2 * 1e6);
  return io::LineChartSvg(chart);
}

}  // namespace

std::string CalibrationReportHtml(const calibrate::StiffnessCalibrationResult& r,
                                  const std::string& method) {
  std::string html;
  const Out out(html);
  fmt::format_to(out,
                 "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
                 "<title>tpn stiffness calibration</title>\n<style>{}</style>\n</head>\n<body>\n"
                 "<h1>Stiffness calibration</h1>\n<p>tpn {}, method {}, {} footprint evaluations "
                 "in {:.1f} s. Worst relative error {:.1f} % (at the expected constants {:.1f} "
                 "%).</p>\n",
                 kStyle, kVersion, io::XmlEscape(method), r.evaluations, r.seconds,
                 100.0 * r.best.Worst(), 100.0 * r.start.Worst());
  fmt::format_to(out, "<ul>\n");
  for (const auto& s : r.stop_reasons) fmt::format_to(out, "<li>{}</li>\n", io::XmlEscape(s));
  fmt::format_to(out,
                 "</ul>\n<h2>Measured and simulated footprints (as Table 3.4)</h2>\n<table>\n"
                 "<tr><th>load (N)</th><th>length measured (mm)</th><th>simulated</th>"
                 "<th>error</th><th>width measured (mm)</th><th>simulated</th><th>error</th>"
                 "<th>area measured (mm²)</th><th>simulated</th><th>error of √area</th></tr>\n");
  for (std::size_t k = 0; k < r.measured.size() && k < r.best.footprints.size(); ++k) {
    const auto& m = r.measured[k];
    const auto& s = r.best.footprints[k];
    const double* e = &r.best.residuals[3 * k];
    fmt::format_to(out,
                   "<tr><td>{:.0f}</td><td>{:.1f}</td><td>{:.1f}</td><td>{:+.1f} %</td><td>{:.1f}"
                   "</td><td>{:.1f}</td><td>{:+.1f} %</td><td>{:.0f}</td><td>{:.0f}</td><td>{:+.1f}"
                   " %</td></tr>\n",
                   m.load_N, m.length_m * 1e3, s.length_m * 1e3, 100 * e[2], m.width_m * 1e3,
                   s.width_m * 1e3, 100 * e[1], m.area_m2 * 1e6, s.area_m2 * 1e6, 100 * e[0]);
  }
  fmt::format_to(out,
                 "</table>\n<h2>Parameters</h2>\n<table>\n<tr><th>parameter</th><th>expected"
                 "</th><th>lower</th><th>upper</th><th>calibrated</th></tr>\n");
  for (std::size_t i = 0; i < r.parameters.size(); ++i) {
    const auto& p = r.parameters[i];
    fmt::format_to(
        out, "<tr><td>{}</td><td>{:.4g}</td><td>{:.4g}</td><td>{:.4g}</td><td>{:.4g}</td></tr>\n",
        io::XmlEscape(p.Name()), p.FileValue(1.0), p.FileValue(p.lower), p.FileValue(p.upper),
        p.FileValue(r.best.x[i]));
  }
  fmt::format_to(out,
                 "</table>\n<h2>Convergence</h2>\n<div class=\"plot\">{}</div>\n"
                 "<h2>Patch outlines</h2>\n",
                 Inline(ConvergenceSvg(r)));
  for (std::size_t k = 0; k < r.measured.size() && k < r.best.footprints.size(); ++k) {
    fmt::format_to(out, "<div class=\"plot\">{}</div>\n",
                   Inline(OutlineSvg(r.measured[k], r.best.footprints[k])));
  }
  fmt::format_to(out, "</body>\n</html>\n");
  return html;
}

}  // namespace tpn::cli
