// `tpn footprint CASE --load-N 1980,2920,3980`: static footprints of the inflated tire pressed on
// the case's pavement (issue 4, "Static footprint"; contact/footprint.hpp): a table, and under the
// output folder footprints.csv, summary.json and per load footprint_<load>.csv (contact stresses
// per node), footprint_<load>.svg (vertical stress map with the interpolated outline) and
// footprint_<load>.vtu (the deformed tire with its contact fields).
#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <limits>
#include <nlohmann/json.hpp>

#include "cli_options.hpp"
#include "commands.hpp"
#include "contact/footprint.hpp"
#include "contact/rolling.hpp"
#include "core/case.hpp"
#include "io/atomic_file.hpp"
#include "io/csv_writer.hpp"
#include "io/svg_map.hpp"
#include "io/vtk.hpp"
#include "pavement/surface.hpp"
#include "pavement/texture.hpp"
#include "rolling_outputs.hpp"
#include "structure/tire_structure.hpp"
#include "tpn_version.hpp"
#include "vtk_convert.hpp"

namespace tpn::cli {
namespace {

struct FootprintArgs {
  std::string case_file;
  std::string out;
  std::string preset;
  std::vector<double> loads_N;
  int load_steps = contact::FootprintOptions{}.load_steps;
  double penetration_ratio = contact::ContactOptions{}.penetration_ratio;
  double patch_grading = -1.0;  // < 0: the case's
  bool verbose = false;
};

std::string LoadTag(double load_N) {
  return fmt::format("{:.0f}N", load_N);
}

// Contact stresses of the nodes in contact (and their open neighbours' gaps are in the VTU).
std::string StressCsv(const contact::FootprintRun& run, const contact::Footprint& f) {
  std::vector<std::vector<std::string>> rows;
  for (std::size_t k = 0; k < f.nodes.size(); ++k) {
    const contact::NodeContact& n = f.nodes[k];
    if (n.state == contact::NodeState::kOpen) continue;
    rows.push_back(
        {std::to_string(run.contact.nodes[k]), fmt::format("{:.3f}", n.point_m.x() * 1e3),
         fmt::format("{:.3f}", n.point_m.y() * 1e3), fmt::format("{:.2f}", n.pressure_Pa * 1e-3),
         fmt::format("{:.2f}", n.traction_Pa.x() * 1e-3),
         fmt::format("{:.2f}", n.traction_Pa.y() * 1e-3),
         n.state == contact::NodeState::kStick ? "stick" : "slip",
         fmt::format("{:.4f}", n.slip_m * 1e3), fmt::format("{:.4f}", -n.gap_m * 1e3)});
  }
  return io::FormatCsv({"node", "x_mm", "y_mm", "vertical_kPa", "longitudinal_kPa", "lateral_kPa",
                        "state", "slip_mm", "penetration_mm"},
                       rows);
}

// The patch seen from above: the mesh cells near the patch projected on the pavement (mm),
// coloured by the vertical stress, with the interpolated outline.
std::string PatchSvg(const structure::TireStructure& tire, const contact::FootprintRun& run,
                     const contact::Footprint& f) {
  io::ScalarMap map;
  map.title = fmt::format("Footprint at {:.0f} N: vertical contact stress", f.target_load_N);
  map.x_label = "x, direction of travel (mm)";
  map.y_label = "y, lateral (mm)";
  map.value_label = "vertical stress (kPa)";
  const std::size_t nodes = tire.mesh.nodes_m.size();
  std::vector<int> point_of(nodes, -1);
  std::vector<double> value(nodes, 0.0);
  std::vector<double> gap(nodes, std::numeric_limits<double>::max());
  std::vector<Eigen::Vector2d> xy(nodes, Eigen::Vector2d::Zero());
  for (std::size_t k = 0; k < f.nodes.size(); ++k) {
    const int n = run.contact.nodes[k];
    value[n] = f.nodes[k].pressure_Pa * 1e-3;
    gap[n] = f.nodes[k].gap_m;
    xy[n] = f.nodes[k].point_m.head<2>() * 1e3;
  }
  // Cells with a corner within 2 node spacings of the road: the patch and a margin around it.
  const double near_m = 2.0 * run.contact.node_spacing_m;
  for (const auto& q : tire.mesh.quads) {
    bool near = false;
    for (int v : q) near = near || gap[v] < near_m;
    if (!near) continue;
    std::array<int, 4> cell{};
    for (int c = 0; c < 4; ++c) {
      const int v = q[c];
      if (point_of[v] < 0) {
        point_of[v] = static_cast<int>(map.points.size());
        map.points.push_back({xy[v].x(), xy[v].y()});
        map.point_values.push_back(value[v]);
      }
      cell[c] = point_of[v];
    }
    map.quads.push_back(cell);
  }
  for (const auto& loop : f.patch.loops_m) {
    std::vector<std::array<double, 2>> line;
    line.reserve(loop.size());
    for (const Eigen::Vector2d& p : loop) line.push_back({p.x() * 1e3, p.y() * 1e3});
    map.outlines.push_back(std::move(line));
  }
  map.value_min = 0.0;
  map.hide_below_min = false;
  map.footnote = fmt::format(
      "Length {:.1f} mm, width {:.1f} mm, area {:.0f} mm² (interpolated edge, black); peak "
      "{:.0f} kPa, mean {:.0f} kPa.\nMesh {} × {} nodes; contact node spacing {:.1f} mm.",
      f.patch.length_m * 1e3, f.patch.width_m * 1e3, f.patch.area_m2 * 1e6,
      f.peak_pressure_Pa * 1e-3, f.mean_pressure_Pa * 1e-3, tire.mesh.circumferential_divisions,
      tire.mesh.meridional_nodes, run.contact.node_spacing_m * 1e3);
  return io::ScalarMapSvg(map);
}

// The deformed tire with its contact fields (point data), for ParaView.
io::VtuGrid FootprintGrid(const structure::TireStructure& tire, const contact::FootprintRun& run,
                          const contact::Footprint& f) {
  io::VtuGrid grid = ShellGrid(tire.mesh);
  const std::size_t nodes = tire.mesh.nodes_m.size();
  io::VtuVectorArray displacement{"displacement_m", {}};
  for (std::size_t n = 0; n < nodes; ++n)
    displacement.values.push_back(ToArray(f.state.displacement_m[n]));
  io::VtuScalarArray pressure{"vertical_stress_kPa", std::vector<double>(nodes, 0.0)};
  io::VtuScalarArray gap{"gap_mm", std::vector<double>(nodes, 0.0)};
  io::VtuVectorArray traction{"traction_kPa", std::vector<std::array<double, 3>>(nodes, {0, 0, 0})};
  io::VtuScalarArray state{"contact_state",
                           std::vector<double>(nodes, 0.0)};  // 0 open, 1 stick, 2 slip
  for (std::size_t k = 0; k < f.nodes.size(); ++k) {
    const int n = run.contact.nodes[k];
    pressure.values[n] = f.nodes[k].pressure_Pa * 1e-3;
    gap.values[n] = f.nodes[k].gap_m * 1e3;
    traction.values[n] = ToArray(f.nodes[k].traction_Pa * 1e-3);
    state.values[n] = static_cast<double>(f.nodes[k].state);
  }
  grid.point_vectors.push_back(std::move(displacement));
  grid.point_vectors.push_back(std::move(traction));
  grid.point_scalars.push_back(std::move(pressure));
  grid.point_scalars.push_back(std::move(gap));
  grid.point_scalars.push_back(std::move(state));
  return grid;
}

nlohmann::ordered_json Summary(const FootprintArgs& args, const core::Case& c,
                               const structure::TireStructure& tire,
                               const pavement::Surface& surface, const contact::FootprintRun& run,
                               const contact::FootprintOptions& options) {
  nlohmann::ordered_json j;
  j["tpn_version"] = kVersion;
  j["command"] = "footprint";
  j["case"] = args.case_file;
  j["tire"] = c.tire_spec.name;
  j["width_mm"] = c.tire.width_m * 1e3;
  j["inflation_kPa"] = tire.inflation_Pa * 1e-3;
  j["friction"] = options.contact.friction;
  j["pavement"] = {{"surface", surface.Describe()},
                   {"mpd_mm", 1e3 * pavement::MeanProfileDepth_m(surface)}};
  j["mesh"] = {{"circumferential_divisions", tire.mesh.circumferential_divisions},
               {"meridional_nodes", tire.mesh.meridional_nodes},
               {"patch_grading", tire.mesh.patch_grading},
               {"shell_elements", tire.model.quads.size()},
               {"dofs", tire.model.DofCount()}};
  j["contact"] = {{"law", "penalty normal, elastic-stick Coulomb friction"},
                  {"node_spacing_mm", run.contact.node_spacing_m * 1e3},
                  {"penetration_ratio", options.contact.penetration_ratio},
                  {"normal_stiffness_Pa_m", run.contact.normal_stiffness_Pa_m},
                  {"tangential_stiffness_Pa_m", run.contact.tangential_stiffness_Pa_m},
                  {"load_steps", options.load_steps},
                  {"load_tolerance", options.load_tolerance}};
  j["inflation_solve"] = {{"iterations", run.inflation.iterations.size()},
                          {"final_relative_residual", run.inflation.final_relative_residual}};
  nlohmann::ordered_json list = nlohmann::ordered_json::array();
  for (const contact::Footprint& f : run.footprints) {
    list.push_back({{"load_N", f.target_load_N},
                    {"length_mm", f.patch.length_m * 1e3},
                    {"width_mm", f.patch.width_m * 1e3},
                    {"area_mm2", f.patch.area_m2 * 1e6},
                    {"peak_kPa", f.peak_pressure_Pa * 1e-3},
                    {"mean_kPa", f.mean_pressure_Pa * 1e-3},
                    {"reached_load_N", f.load_N},
                    {"peak_longitudinal_kPa", f.peak_longitudinal_Pa * 1e-3},
                    {"peak_lateral_kPa", f.peak_lateral_Pa * 1e-3},
                    {"Fx_N", f.resultants.force_N.x()},
                    {"Fy_N", f.resultants.force_N.y()},
                    {"Fz_N", f.resultants.force_N.z()},
                    {"Mz_Nm", f.resultants.moment_z_Nm},
                    {"deflection_mm", f.deflection_m * 1e3},
                    {"pavement_height_mm", f.pavement_height_m * 1e3},
                    {"nodes_in_contact", f.patch.nodes_in_contact},
                    {"nodes_slipping", f.resultants.nodes_slipping},
                    {"newton_iterations", f.iterations},
                    {"factorizations", f.factorizations}});
  }
  j["footprints"] = std::move(list);
  return j;
}

int RunFootprint(FootprintArgs args) {
  core::Case c = core::LoadCase(args.case_file);
  ApplyPresetOption(args.preset, c.mesh);
  if (args.patch_grading >= 0.0) {
    if (!(args.patch_grading < 0.9)) {
      throw OptionError("--patch-grading", fmt::format("{:g}", args.patch_grading), "out of range",
                        "0 (uniform) to 0.9");
    }
    c.mesh.patch_grading = args.patch_grading;
  }
  if (args.loads_N.empty()) args.loads_N = {c.operating.load_N};
  for (double w : args.loads_N) {
    if (!(w > 0.0 && w <= 20000.0)) {
      throw OptionError("--load-N", fmt::format("{:g}", w), "not a wheel load",
                        "0 < load ≤ 20000 N, comma-separated");
    }
  }
  contact::FootprintOptions options;
  options.contact = contact::ContactOptionsOf(c);
  options.contact.penetration_ratio = args.penetration_ratio;
  options.load_steps = args.load_steps;
  options.report_iterations = args.verbose;
  std::string why;
  if (!options.IsValid(&why)) throw OptionError("footprint options", "", why, "see --help");
  const std::filesystem::path out = args.out.empty()
                                        ? std::filesystem::path("results") / c.name / "footprint"
                                        : std::filesystem::path(args.out);
  const pavement::Surface surface =
      pavement::SurfaceFromCase(c.pavement, c.source_file.parent_path());

  const auto t0 = std::chrono::steady_clock::now();
  const structure::TireStructure tire = structure::BuildTireStructure(c);
  fmt::print("{}: {} tire, width {:.0f} mm, {:.0f} kPa, μ = {:g}, on {}\n", args.case_file,
             c.tire_spec.name, c.tire.width_m * 1e3, tire.inflation_Pa * 1e-3,
             options.contact.friction, surface.Describe());
  fmt::print("mesh: {} × {} nodes{}, {} shells, {} DOFs\n", tire.mesh.circumferential_divisions,
             tire.mesh.meridional_nodes,
             c.mesh.patch_grading > 0
                 ? fmt::format(" graded {:g} to the patch", c.mesh.patch_grading)
                 : "",
             tire.model.quads.size(), tire.model.DofCount());
  std::fflush(stdout);
  const contact::FootprintRun run =
      contact::SolveFootprints(tire, surface, args.loads_N, options, [](const std::string& line) {
        fmt::print("  {}\n", line);
        std::fflush(stdout);
      });

  io::CreateOutputDirectory(out);
  for (const contact::Footprint& f : run.footprints) {
    const std::string tag = LoadTag(f.target_load_N);
    io::WriteFileAtomically(out / ("footprint_" + tag + ".csv"), StressCsv(run, f));
    io::WriteFileAtomically(out / ("footprint_" + tag + ".svg"), PatchSvg(tire, run, f));
    io::WriteVtu(out / ("footprint_" + tag + ".vtu"), FootprintGrid(tire, run, f));
  }
  io::WriteFileAtomically(out / "footprints.csv", FootprintsCsv(run));
  // Wall-clock times go to their own file, so that a rerun gives summary.json byte for byte.
  nlohmann::ordered_json timings = {{"inflation", run.inflation_s},
                                    {"footprints", nlohmann::ordered_json::array()},
                                    {"total", run.total_s}};
  for (const contact::Footprint& f : run.footprints) timings["footprints"].push_back(f.seconds);
  io::WriteFileAtomically(out / "timings.json", timings.dump(2) + "\n");
  io::WriteFileAtomically(out / "summary.json",
                          Summary(args, c, tire, surface, run, options).dump(2) + "\n");

  fmt::print("\n  load (N)  length (mm)  width (mm)  area (mm²)  peak (kPa)  mean (kPa)\n");
  for (const contact::Footprint& f : run.footprints) {
    fmt::print("  {:8.0f}  {:11.1f}  {:10.1f}  {:10.0f}  {:10.0f}  {:10.0f}\n", f.target_load_N,
               f.patch.length_m * 1e3, f.patch.width_m * 1e3, f.patch.area_m2 * 1e6,
               f.peak_pressure_Pa * 1e-3, f.mean_pressure_Pa * 1e-3);
  }
  const double total_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  fmt::print(
      "\ntotal {:.2f} s; wrote {}/footprints.csv, summary.json, timings.json, "
      "footprint_<load>.csv|svg|vtu\n",
      total_s, out.string());
  return 0;
}

}  // namespace

Runner AddFootprintCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "footprint",
      "Static footprints: the tire inflated on its fixed rim, then the case's pavement brought\n"
      "up under it until the axle load matches each --load-N (load control to 0.05 %), with\n"
      "Coulomb friction (operating.friction). Length, width and area come from the\n"
      "interpolated edge of the contact region. Writes footprints.csv (load_N, length_mm,\n"
      "width_mm, area_mm2, peak_kPa, mean_kPa), summary.json, timings.json, and per load\n"
      "footprint_<load>N.csv (stresses per node), .svg (vertical stress map) and .vtu.");
  auto a = std::make_shared<FootprintArgs>();
  cmd->add_option("CASE", a->case_file, "Case file (TOML)")->required();
  cmd->add_option("--load-N", a->loads_N,
                  "Axle loads in N, comma-separated (default: the case's operating.load_N)")
      ->delimiter(',');
  cmd->add_option("--preset", a->preset,
                  "Mesh preset, overriding the case: quick, standard or fine");
  cmd->add_option("--patch-grading", a->patch_grading,
                  "Circumferential grading towards the patch, 0 to 0.9 (case key "
                  "mesh.patch_grading; 0.6 makes 80 divisions as fine at the patch as 320)");
  cmd->add_option("--load-steps", a->load_steps,
                  "Load increments to each load from the previous one (friction path; default 1)");
  cmd->add_flag("--verbose", a->verbose, "A line per Newton iteration and the time split per load");
  cmd->add_option("--penetration-ratio", a->penetration_ratio,
                  "Penalty: penetration at the inflation pressure as a fraction of the node "
                  "spacing (default 0.01)");
  cmd->add_option("--out", a->out, "Output folder (default: results/<case name>/footprint/)");
  cmd->footer(
      "Example (Table 3.4 loads):\n"
      "  tpn footprint data/cases/standard_70kmh.toml --load-N 1980,2920,3980 --out "
      "results/fp\n"
      "  (open footprint_2920N.svg in a browser, footprint_2920N.vtu in ParaView)");
  return [a]() { return RunFootprint(*a); };
}

}  // namespace tpn::cli
