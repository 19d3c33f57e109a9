#include "report_figures.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

#include "acoustics/levels.hpp"
#include "io/svg_map.hpp"
#include "io/svg_plot.hpp"

namespace tpn::cli::report {
namespace {

constexpr double kMsPerS = 1e3;

double NumberOr(const nlohmann::ordered_json& summary, const std::string& key, double fallback) {
  const auto* value = Find(summary, key);
  return value != nullptr && value->is_number() ? value->get<double>() : fallback;
}

// "element passing ×3; element passing ×4" → "×3 ×4": the harmonics, short enough for a tag.
std::string HarmonicTag(const std::string& artefact) {
  std::string tag;
  std::size_t at = 0;
  while ((at = artefact.find("×", at)) != std::string::npos) {
    const std::size_t end = artefact.find(';', at);
    if (!tag.empty()) tag += ' ';
    tag.append(artefact, at, end == std::string::npos ? std::string::npos : end - at);
    at = end;
  }
  return tag.empty() ? "!" : tag;
}

std::vector<double> Milliseconds(const std::vector<double>& time_s) {
  std::vector<double> ms;
  ms.reserve(time_s.size());
  for (const double t : time_s) ms.push_back(kMsPerS * t);
  return ms;
}

io::LineChart TimeChart(const RunOutputs& r, std::string title, std::string y_label) {
  io::LineChart chart;
  chart.title = std::move(title);
  chart.x_label = "time t (ms)";
  chart.y_label = std::move(y_label);
  chart.x_scale = io::AxisScale::kLinear;
  // Forces are written to 1 mN; a finer step would label noise in the last digit.
  chart.min_y_step = 0.01;
  chart.footnote = fmt::format(
      "Recorded stage of the run: {} samples over t = {:.2f}…{:.2f} ms (forces.csv)",
      r.forces.time_s.size(), kMsPerS * r.forces.time_s.front(), kMsPerS * r.forces.time_s.back());
  return chart;
}

}  // namespace

double SumOfBands_dBA(const Spectra& s, std::size_t mic, bool without_marked) {
  std::vector<double> levels;
  for (std::size_t b = 0; b < s.band_labels.size(); ++b) {
    if (!(without_marked && !s.artefacts[b].empty())) levels.push_back(s.level_dBA[mic][b]);
  }
  return levels.empty() ? -std::numeric_limits<double>::infinity() : acoustics::SumLevelsDb(levels);
}

std::string SpectraSvg(const RunOutputs& r) {
  io::BandChart chart;
  chart.title = "A-weighted one-third-octave spectra";
  chart.y_label = "band level (dB(A) re 20 µPa)";
  chart.band_labels = r.spectra.band_labels;
  for (std::size_t m = 0; m < r.spectra.microphones.size(); ++m)
    chart.series.push_back({r.spectra.microphones[m], r.spectra.level_dBA[m], ""});
  io::BandMark mark;
  mark.name = "element-passing tone of the mesh (artefact)";
  for (std::size_t b = 0; b < r.spectra.artefacts.size(); ++b) {
    if (r.spectra.artefacts[b].empty()) continue;
    mark.bands.push_back(b);
    mark.tags.push_back(HarmonicTag(r.spectra.artefacts[b]));
  }
  chart.footnote =
      "Bands of IEC 61260-1, A-weighting of IEC 61672-1 (spectra.csv, column level_dBA).";
  if (!mark.bands.empty()) {
    chart.marks.push_back(std::move(mark));
    chart.footnote += fmt::format(
        "\nShaded: the bands holding the element-passing tone N·f_rot = {:.0f} Hz (N = {:.0f} "
        "circumferential divisions) and its harmonics ×k:\na numerical artefact of the faceted "
        "tire mesh, not tire noise (it moves with the mesh, DESIGN.md §5 (e)).",
        NumberOr(r.summary, "element_passing_Hz", NAN),
        NumberOr(r.summary, "inputs.circumferential_divisions", NAN));
  }
  return io::BandChartSvg(chart);
}

std::string SplMapSvg(const RunOutputs& r) {
  const SplGrid& g = r.spl_map.value();
  const int nx = static_cast<int>(g.x_mm.size());
  const int ny = static_cast<int>(g.y_mm.size());
  io::ScalarMap m;
  m.id_prefix = "spl";
  m.title = fmt::format("Sound pressure level {:.0f} mm above the road", g.z_mm);
  m.x_label = "x, direction of travel (mm)";
  m.y_label = "y, lateral (mm)";
  m.value_label = "SPL (dB re 20 µPa)";
  int i0 = nx, i1 = -1, j0 = ny, j1 = -1;  // index box of the blank (inside-tire) points
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i < nx; ++i) {
      m.points.push_back(
          {g.x_mm[static_cast<std::size_t>(i)], g.y_mm[static_cast<std::size_t>(j)]});
      if (j + 1 < ny && i + 1 < nx)
        m.quads.push_back({j * nx + i, j * nx + i + 1, (j + 1) * nx + i + 1, (j + 1) * nx + i});
      if (std::isnan(g.spl_dB[static_cast<std::size_t>(j) * g.x_mm.size() +
                              static_cast<std::size_t>(i)])) {
        i0 = std::min(i0, i), i1 = std::max(i1, i), j0 = std::min(j0, j), j1 = std::max(j1, j);
      }
    }
  }
  m.point_values = g.spl_dB;
  if (i1 >= 0) {
    // Halfway to the next grid line outward (the grid's own edge if the blank reaches it).
    const auto edge = [](const std::vector<double>& lines, int k, int outward) {
      const int next = std::clamp(k + outward, 0, static_cast<int>(lines.size()) - 1);
      return 0.5 * (lines[static_cast<std::size_t>(k)] + lines[static_cast<std::size_t>(next)]);
    };
    const double x0 = edge(g.x_mm, i0, -1), x1 = edge(g.x_mm, i1, 1);
    const double y0 = edge(g.y_mm, j0, -1), y1 = edge(g.y_mm, j1, 1);
    m.outlines.push_back({{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}});
  }
  m.footnote = fmt::format(
      "Plane z = {:.0f} mm; SPL (Eq 4.23) of the pressure minus its mean over the recording "
      "(spl_map.csv).\nBlank: inside the tire; outline: its section by the plane, to half a grid "
      "spacing ({:.1f} mm).",
      g.z_mm, 0.5 * (g.x_mm[1] - g.x_mm[0]));
  for (std::size_t k = 0; k < r.microphones.size(); ++k) {
    const MicrophoneLevels& mic = r.microphones[k];
    constexpr int kSides = 16;
    constexpr double kRadius_mm = 5.0;  // as the run's own spl_map.svg draws them
    std::vector<std::array<double, 2>> circle;
    for (int s = 0; s < kSides; ++s) {
      const double a = 2.0 * std::numbers::pi * s / kSides;
      circle.push_back({mic.position_mm[0] + kRadius_mm * std::cos(a),
                        mic.position_mm[1] + kRadius_mm * std::sin(a)});
    }
    m.outlines.push_back(std::move(circle));
    // Three microphones per footnote line keep it within the 640 px canvas.
    m.footnote += k == 0 ? "\nMicrophones (circles; x, y, z in mm): " : (k % 3 == 0 ? ",\n" : ", ");
    m.footnote += fmt::format("{} ({:.0f}, {:.0f}, {:.0f})", mic.name, mic.position_mm[0],
                              mic.position_mm[1], mic.position_mm[2]);
  }
  return io::ScalarMapSvg(m);
}

std::string FootprintSvg(const RunOutputs& r) {
  const FootprintRow& f = r.footprints.front();
  const double hx = 0.5 * f.length_mm, hy = 0.5 * f.width_mm;
  io::ScalarMap m;
  m.id_prefix = "footprint";
  m.title = fmt::format("Static footprint at {:.0f} N", f.load_N);
  m.x_label = "x, direction of travel (mm)";
  m.y_label = "y, lateral (mm)";
  m.value_label = "contact stress (kPa)";
  m.points = {{-hx, -hy}, {hx, -hy}, {hx, hy}, {-hx, hy}};
  m.quads = {{0, 1, 2, 3}};
  m.cell_values = {f.mean_kPa};
  m.value_min = 0.0;
  m.value_max = std::max(f.peak_kPa, f.mean_kPa);
  m.outlines = {m.points};
  const double fill = f.length_mm * f.width_mm > 0 ? f.area_mm2 / (f.length_mm * f.width_mm) : 0;
  m.footnote = fmt::format(
      "Length {:.1f} mm × width {:.1f} mm (the box drawn), area {:.0f} mm² ({:.0f} % of the box);\n"
      "colour: mean stress {:.0f} kPa, on a scale to the peak {:.0f} kPa (footprint.csv).\n"
      "footprint.csv has the patch's dimensions, not its shape; for the stress map and the edge\n"
      "run `tpn footprint CASE --load-N {:.0f}` (footprint_{:.0f}N.svg).",
      f.length_mm, f.width_mm, f.area_mm2, 100.0 * fill, f.mean_kPa, f.peak_kPa, f.load_N,
      f.load_N);
  return io::ScalarMapSvg(m);
}

std::string ContactAreaSvg(const RunOutputs& r) {
  if (r.forces.contact_area_mm2.empty()) return {};
  io::LineChart chart = TimeChart(r, "Contact area while rolling", "contact area (mm²)");
  const std::vector<double> t_ms = Milliseconds(r.forces.time_s);
  chart.series.push_back({"rolling (forces.csv)", t_ms, r.forces.contact_area_mm2, ""});
  const double static_mm2 = r.footprints.front().area_mm2;
  chart.series.push_back(
      {"static footprint", {t_ms.front(), t_ms.back()}, {static_mm2, static_mm2}, "#f28e2b"});
  chart.footnote +=
      "\nRolling: Σ of the areas of the contact points touching (mesh.contact_points per face "
      "side; at 0, the nodes' tributary areas);\nstatic: the area inside the interpolated patch "
      "edge (footprint.csv)";
  return io::LineChartSvg(chart);
}

std::string VerticalForceSvg(const RunOutputs& r) {
  io::LineChart chart = TimeChart(r, "Vertical force of the pavement on the tire", "Fz (N)");
  chart.series.push_back({"Fz", Milliseconds(r.forces.time_s), r.forces.fz_N, "#59a14f"});
  const double load_N = NumberOr(r.summary, "inputs.load_N", NAN);
  if (std::isfinite(load_N)) {
    chart.series.push_back({"wheel load (case)",
                            {kMsPerS * r.forces.time_s.front(), kMsPerS * r.forces.time_s.back()},
                            {load_N, load_N},
                            "#888888"});
  }
  return io::LineChartSvg(chart);
}

std::string TangentialForcesSvg(const RunOutputs& r) {
  io::LineChart chart =
      TimeChart(r, "Longitudinal and lateral force of the pavement on the tire", "force (N)");
  const std::vector<double> t_ms = Milliseconds(r.forces.time_s);
  chart.series.push_back({"Fx, longitudinal", t_ms, r.forces.fx_N, "#4e79a7"});
  chart.series.push_back({"Fy, lateral", t_ms, r.forces.fy_N, "#e15759"});
  return io::LineChartSvg(chart);
}

}  // namespace tpn::cli::report
