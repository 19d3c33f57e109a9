// The page is assembled as text: a fixed stylesheet, tables from summary.json, and the SVG plots
// of report_figures.hpp inlined (their XML declarations dropped; HTML parses inline SVG as
// foreign content). Everything written from the files is XML-escaped.
#include "report.hpp"

#include <fmt/format.h>

#include <cmath>
#include <iterator>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "acoustics/analysis.hpp"
#include "io/atomic_file.hpp"
#include "io/xml.hpp"
#include "report_figures.hpp"
#include "report_inputs.hpp"
#include "tpn_version.hpp"

namespace tpn::cli {
namespace {

namespace fs = std::filesystem;
using report::Find;
using report::RunOutputs;
using Json = nlohmann::ordered_json;

constexpr std::string_view kStyle = R"(
body { font-family: Helvetica, Arial, sans-serif; color: #222; background: #fff;
       max-width: 1120px; margin: 0 auto; padding: 12px 24px 40px; line-height: 1.4; }
h1 { font-size: 1.6em; margin: 0.3em 0 0.1em; }
h2 { font-size: 1.25em; margin: 1.4em 0 0.4em; border-bottom: 1px solid #ccc; }
.meta { color: #555; margin: 0; }
table { border-collapse: collapse; margin: 0.4em 0 0.8em; }
th, td { padding: 2px 12px 2px 0; text-align: left; vertical-align: top; }
thead th { border-bottom: 1px solid #999; }
tbody td, tbody th { border-bottom: 1px solid #eee; }
th.group { padding-top: 0.7em; color: #555; }
td.num { text-align: right; font-variant-numeric: tabular-nums; }
.columns { display: flex; flex-wrap: wrap; gap: 0 48px; }
.note { background: #fff4e0; border-left: 4px solid #e8a33d; padding: 6px 12px; max-width: 60em; }
.missing { color: #555; font-style: italic; }
figure { margin: 1.2em 0 2em; }
figure svg { display: block; max-width: 100%; height: auto; }
figcaption { color: #444; font-size: 0.93em; max-width: 62em; margin-top: 0.4em; }
code { font-family: Menlo, Consolas, monospace; font-size: 0.92em; }
@media print { figure { break-inside: avoid; } }
)";

using Out = std::back_insert_iterator<std::string>;

std::string Escape(std::string_view text) {
  return io::XmlEscape(text);
}

std::string Text(const Json& value) {
  if (value.is_string()) return value.get<std::string>();
  if (value.is_boolean()) return value.get<bool>() ? "yes" : "no";
  if (value.is_number_integer() || value.is_number_unsigned()) return value.dump();
  if (value.is_number()) return fmt::format("{:.6g}", value.get<double>());
  if (value.is_array()) return fmt::format("{} entries", value.size());
  return value.dump();
}

// The standalone SVG document without its XML declaration, for inlining.
std::string InlineSvg(const std::string& svg) {
  if (!svg.starts_with("<?xml")) return svg;
  return svg.substr(svg.find("?>") + 2);
}

std::string Dba(double level) {
  return std::isfinite(level) ? fmt::format("{:.1f}", level) : "–";
}

// The level without the tones over each half of the recording, and a note naming the
// microphones where it moved by more than acoustics::kUnsettledChange_dB (tpn run's note).
void AppendSettling(const RunOutputs& r, const std::string& band, Out out) {
  std::string halves;
  std::string unsettled;
  for (const auto& mic : r.microphones) {
    if (!std::isfinite(mic.first_half_dBA) || !std::isfinite(mic.second_half_dBA)) continue;
    const double change_dB = mic.second_half_dBA - mic.first_half_dBA;
    fmt::format_to(std::back_inserter(halves), "{}{} {} / {} dB(A) ({:+.1f} dB)",
                   halves.empty() ? "" : "; ", Escape(mic.name), Dba(mic.first_half_dBA),
                   Dba(mic.second_half_dBA), change_dB);
    if (std::abs(change_dB) > acoustics::kUnsettledChange_dB)
      fmt::format_to(std::back_inserter(unsettled), "{}{}", unsettled.empty() ? "" : ", ",
                     Escape(mic.name));
  }
  if (halves.empty()) return;
  fmt::format_to(out,
                 "<p>Without the tones, {}, over the recording's first and second half: {}.</p>\n",
                 Escape(band), halves);
  if (!unsettled.empty())
    fmt::format_to(out,
                   "<p class=\"note\">Not settled: at {} the level moved by more than {:g} dB "
                   "between the halves, so it depends on how long the run was recorded (settle "
                   "longer: <code>run.settle_revolutions</code>).</p>\n",
                   unsettled, acoustics::kUnsettledChange_dB);
}

void AppendHeader(const RunOutputs& r, Out out) {
  const std::string name = Find(r.summary, "case.name")->get<std::string>();
  const Json* file = Find(r.summary, "case.file");
  fmt::format_to(out,
                 "<header>\n<h1>Tire–pavement noise run: {}</h1>\n<p class=\"meta\">Case file "
                 "<code>{}</code> · run with tpn {} · report by tpn {}</p>\n</header>\n",
                 Escape(name), Escape(file != nullptr ? Text(*file) : "?"),
                 Escape(Find(r.summary, "tpn_version")->get<std::string>()), Escape(kVersion));
}

void AppendLevels(const RunOutputs& r, Out out) {
  const Json* fmin = Find(r.summary, "inputs.fmin_Hz");
  const Json* fmax = Find(r.summary, "inputs.fmax_Hz");
  const bool band_known =
      fmin != nullptr && fmax != nullptr && fmin->is_number() && fmax->is_number();
  const std::string band =
      band_known ? fmt::format("{}–{} Hz", Text(*fmin), Text(*fmax)) : "the case's band";
  // The thesis's band is only partly inside a case's band that does not reach it.
  std::string partial;
  if (band_known && (fmin->get<double>() > 500 || fmax->get<double>() < 2500)) {
    partial = fmt::format(
        "<p class=\"meta\">* Only the bands of 500–2500 Hz inside the case's band ({}) are "
        "summed.</p>\n",
        Escape(band));
  }
  fmt::format_to(out,
                 "<section id=\"levels\">\n<h2>Levels at the microphones</h2>\n<table>\n<thead><tr>"
                 "<th>microphone</th><th>x, y, z (mm)</th><th>dB(A), {}</th>"
                 "<th>dB(A), 500–2500 Hz{}</th><th>dB(A), 500–2500 Hz{} without the "
                 "element-passing tones</th><th>dB(A), {} without marked bands</th></tr>"
                 "</thead>\n<tbody>\n",
                 Escape(band), partial.empty() ? "" : "*", partial.empty() ? "" : "*",
                 Escape(band));
  for (std::size_t m = 0; m < r.microphones.size(); ++m) {
    const auto& mic = r.microphones[m];
    std::size_t s = 0;
    while (r.spectra.microphones[s] != mic.name) ++s;  // present: checked on reading
    fmt::format_to(out,
                   "<tr><td>{}</td><td class=\"num\">{:.0f}, {:.0f}, {:.0f}</td>"
                   "<td class=\"num\">{}</td><td class=\"num\">{}</td><td class=\"num\">{}</td>"
                   "<td class=\"num\">{}</td></tr>\n",
                   Escape(mic.name), mic.position_mm[0], mic.position_mm[1], mic.position_mm[2],
                   Dba(mic.overall_dBA), Dba(mic.overall_500_2500Hz_dBA),
                   Dba(mic.overall_500_2500Hz_without_tones_dBA),
                   Dba(report::SumOfBands_dBA(r.spectra, s, true)));
  }
  fmt::format_to(out, "</tbody>\n</table>\n{}", partial);
  AppendSettling(r, band, out);
  const Json* tone = Find(r.summary, "element_passing_Hz");
  fmt::format_to(
      out,
      "<p class=\"note\">The faceted tire mesh makes a tone at N·f<sub>rot</sub>{} and its "
      "harmonics (the element-passing tone). It is a numerical artefact, not tire noise; the "
      "first two levels include it. The third takes its lines out of the spectrum and keeps the "
      "broadband under them (the mean of the lines beside each tone, as tonal assessments do: "
      "ISO 1996-2 Annex J); that is the level to compare with measurements. The last column sums "
      "the bands without the ones that hold these tones (and whatever else falls in them); the "
      "spectra below mark them.</p>\n"
      "</section>\n",
      tone != nullptr ? fmt::format(" = {} Hz", Escape(Text(*tone))) : "");
}

// One table of key–value rows, with a group heading per summary.json object.
void AppendTable(const RunOutputs& r, std::string_view id, std::string_view heading,
                 const std::vector<std::pair<std::string, std::string>>& groups, Out out) {
  fmt::format_to(out, "<div id=\"{}\">\n<h3>{}</h3>\n<table>\n<tbody>\n", id, heading);
  for (const auto& [key, title] : groups) {
    const Json* group = Find(r.summary, key);
    if (group == nullptr || !group->is_object()) continue;
    if (groups.size() > 1)
      fmt::format_to(out, "<tr><th class=\"group\" colspan=\"2\">{}</th></tr>\n", Escape(title));
    for (const auto& [name, value] : group->items()) {
      fmt::format_to(out, "<tr><td><code>{}</code></td><td class=\"num\">{}</td></tr>\n",
                     Escape(name), Escape(Text(value)));
    }
  }
  fmt::format_to(out, "</tbody>\n</table>\n</div>\n");
}

void AppendInputsAndStatistics(const RunOutputs& r, Out out) {
  fmt::format_to(
      out,
      "<section id=\"run\">\n<h2>Inputs and run statistics</h2>\n<p>As recorded in "
      "<code>summary.json</code>; keys carry their units.</p>\n<div class=\"columns\">\n");
  AppendTable(r, "inputs", "Inputs", {{"inputs", "Inputs"}}, out);
  AppendTable(r, "statistics", "Run statistics",
              {{"air", "Air: grid and steps"},
               {"structure", "Structure"},
               {"timings_s", "Timings (s, wall clock)"}},
              out);
  if (!r.in_air)
    AppendTable(r, "results", "Forces and footprint",
                {{"forces", "Mean forces while recording"}, {"footprint", "Static footprint"}},
                out);
  const Json* regrids = Find(r.summary, "regrids");
  fmt::format_to(
      out, "</div>\n<p>Air regrids during the run: {}.</p>\n</section>\n",
      regrids != nullptr && regrids->is_array() ? std::to_string(regrids->size()) : "not recorded");
}

void AppendFigure(std::string_view id, const std::vector<std::string>& svgs,
                  std::string_view caption, Out out) {
  fmt::format_to(out, "<figure id=\"{}\">\n", id);
  for (const std::string& svg : svgs) {
    if (!svg.empty()) fmt::format_to(out, "{}", InlineSvg(svg));
  }
  fmt::format_to(out, "<figcaption>{}</figcaption>\n</figure>\n", caption);
}

void AppendFigures(const RunOutputs& r, Out out) {
  fmt::format_to(out, "<section id=\"plots\">\n<h2>Plots</h2>\n");
  AppendFigure("spectra", {report::SpectraSvg(r)},
               "<b>(a) Spectra.</b> A-weighted one-third-octave band levels at each microphone "
               "(<code>spectra.csv</code>). Shaded bands hold an element-passing tone of the "
               "mesh — the number of circumferential divisions times the rotation frequency, or a "
               "harmonic (tag ×k above the band): a numerical artefact of the faceted tire that "
               "moves when the mesh is refined, never tire noise.",
               out);
  if (r.spl_map) {
    AppendFigure("spl-map", {report::SplMapSvg(r)},
                 "<b>(b) SPL map.</b> Sound pressure level on the horizontal plane of the CPX "
                 "microphones (<code>spl_map.csv</code>); black: the tire's section by the plane "
                 "and the microphones.",
                 out);
  } else {
    fmt::format_to(out,
                   "<p class=\"missing\" id=\"spl-map-missing\"><b>(b) SPL map:</b> this folder "
                   "has no <code>spl_map.csv</code>. Run <code>tpn run CASE --spl-map</code> (or "
                   "set <code>output.spl_map = true</code> in the case) to get one.</p>\n");
  }
  if (r.in_air) {
    fmt::format_to(out,
                   "<p class=\"missing\" id=\"in-air\"><b>(c, d) Footprint and forces:</b> the "
                   "tire rolled in air, lifted off the road (thesis §4.7.1): no contact, so no "
                   "footprint and no pavement forces.</p>\n</section>\n");
    return;
  }
  AppendFigure("footprint", {report::FootprintSvg(r), report::ContactAreaSvg(r)},
               "<b>(c) Footprint.</b> The static contact patch under the wheel load before "
               "rolling (<code>footprint.csv</code>: its length × width box, area and stresses), "
               "and the contact area while rolling (<code>forces.csv</code>).",
               out);
  AppendFigure("forces", {report::VerticalForceSvg(r), report::TangentialForcesSvg(r)},
               "<b>(d) Forces.</b> The pavement's force on the tire during the recorded stage "
               "(<code>forces.csv</code>, axle frame: x forward, y lateral, z up).",
               out);
  fmt::format_to(out, "</section>\n");
}

void AppendFiles(const RunOutputs& r, Out out) {
  const std::vector<std::pair<std::string, std::string>> files = {
      {"summary.json", "inputs echoed, levels, forces, footprint, statistics"},
      {"timings.json", "wall-clock times of the run's stages, and its checkpointing"},
      {"spectra.csv", "one-third-octave bands per microphone, artefact bands named"},
      {"probes.csv", "pressure at each microphone against time"},
      {"forces.csv", "the pavement's force on the tire, hub speed, contact, against time"},
      {"air_forces.csv", "the air's force on the tire against time"},
      {"footprint.csv", "static footprint: load, length, width, area, stresses"},
      {"spl_map.csv", "SPL on the map plane"},
      {"spl_map.svg", "the SPL map as drawn by the run"},
      {"fields/air.pvd", "air-field snapshots, for ParaView"}};
  fmt::format_to(out, "<section id=\"files\">\n<h2>Files in this folder</h2>\n<ul>\n");
  for (const auto& [name, what] : files) {
    if (!fs::exists(r.dir / name)) continue;
    fmt::format_to(out, "<li><a href=\"{0}\"><code>{0}</code></a> — {1}</li>\n", Escape(name),
                   Escape(what));
  }
  fmt::format_to(out,
                 "</ul>\n<p class=\"meta\">Regenerate this page with <code>tpn report "
                 "DIR</code>.</p>\n</section>\n");
}

}  // namespace

void WriteRunReport(const fs::path& dir) {
  const RunOutputs r = report::ReadRunOutputs(dir);
  std::string html;
  const Out out(html);
  fmt::format_to(out,
                 "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
                 "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n"
                 "<title>tpn run report: {}</title>\n<style>{}</style>\n</head>\n<body>\n",
                 Escape(Find(r.summary, "case.name")->get<std::string>()), kStyle);
  AppendHeader(r, out);
  AppendLevels(r, out);
  AppendInputsAndStatistics(r, out);
  AppendFigures(r, out);
  AppendFiles(r, out);
  fmt::format_to(out, "</body>\n</html>\n");
  io::WriteFileAtomically(dir / "report.html", html);
}

}  // namespace tpn::cli
