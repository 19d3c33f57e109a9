// `tpn air CASE`: the air alone around the prescribed rigid rolling tire (issue 5;
// fsi/air_run.hpp). Writes probes.csv (pressure at each microphone at the output rate), spectra.csv
// (A-weighted one-third-octave bands per microphone), spl_map.csv/.svg (when output.spl_map),
// forces.csv (air force on the tire), summary.json and fields/air.pvd (ParaView, with --snapshots).
#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "acoustics/analysis.hpp"
#include "acoustics/probes.hpp"
#include "acoustics/spl_map.hpp"
#include "cli_options.hpp"
#include "commands.hpp"
#include "core/case.hpp"
#include "fsi/air_run.hpp"
#include "io/atomic_file.hpp"
#include "io/csv_writer.hpp"
#include "io/vtk.hpp"
#include "tpn_version.hpp"

namespace tpn::cli {
namespace {

struct AirArgs {
  std::string case_file;
  std::string out;
  std::string preset;
  double revolutions = -1;
  double settle_revolutions = -1;
  double speed_kmh = std::nan("");
  double fmax_Hz = std::nan("");
  bool in_air = false;
  bool spl_map = false;
  int snapshots = 0;
};

std::string SpectraCsv(const fsi::AirRunResult& r,
                       const std::vector<acoustics::AnalysisResult>& a) {
  std::vector<std::vector<std::string>> rows;
  for (std::size_t p = 0; p < a.size(); ++p)
    for (const auto& b : a[p].bands)
      rows.push_back({r.probes[p].name, fmt::format("{:g}", b.band.nominal_Hz),
                      fmt::format("{:.4e}", b.power_Pa2), fmt::format("{:.2f}", b.z_dB),
                      fmt::format("{:.2f}", b.weighted_dB)});
  return io::FormatCsv({"microphone", "band_Hz", "power_Pa2", "level_dB", "level_dBA"}, rows);
}

std::string ForcesCsv(const fsi::AirRunResult& r) {
  std::vector<std::vector<std::string>> rows;
  for (const auto& f : r.forces)
    rows.push_back({fmt::format("{:.7f}", f.time_s), fmt::format("{:.5f}", f.force_N.x()),
                    fmt::format("{:.5f}", f.force_N.y()), fmt::format("{:.5f}", f.force_N.z())});
  return io::FormatCsv({"time_s", "Fx_N", "Fy_N", "Fz_N"}, rows);
}

io::VtrGrid AirField(const fsi::AirSnapshot& s) {
  io::VtrGrid g;
  g.coordinates = s.centres_m;
  g.point_scalars.push_back({"pressure_Pa", s.pressure_Pa});
  io::VtuVectorArray u{"velocity_m_s", {}};
  for (const auto& v : s.velocity_m_s) u.values.push_back({v.x(), v.y(), v.z()});
  g.point_vectors.push_back(std::move(u));
  g.point_ints.push_back({"cell_kind", s.kind});  // 0 fluid, 1 ghost, 2 solid
  return g;
}

int RunAirCommand(const AirArgs& args) {
  const auto t0 = std::chrono::steady_clock::now();
  core::Case c = core::LoadCase(args.case_file);
  ApplyPresetOption(args.preset, c.mesh);
  if (!std::isnan(args.speed_kmh)) {
    if (!(args.speed_kmh > 0 && args.speed_kmh <= 200))
      throw OptionError("--speed-kmh", fmt::format("{:g}", args.speed_kmh), "out of range",
                        "0 < V ≤ 200 km/h");
    c.operating.speed_m_s = args.speed_kmh / 3.6;
  }
  if (!std::isnan(args.fmax_Hz)) {
    if (!(args.fmax_Hz >= c.run.fmin_Hz && args.fmax_Hz <= 20000))
      throw OptionError("--fmax-Hz", fmt::format("{:g}", args.fmax_Hz), "out of range",
                        fmt::format("{:g} (run.fmin_Hz) to 20000 Hz", c.run.fmin_Hz));
    c.run.fmax_Hz = args.fmax_Hz;
  }
  if (args.spl_map) c.output.spl_map = true;
  if (args.revolutions == 0 || args.revolutions < -1)
    throw OptionError("--revolutions", fmt::format("{:g}", args.revolutions), "out of range",
                      "> 0");
  fsi::AirRunOptions o;
  o.on_road = !args.in_air;
  o.revolutions = args.revolutions;
  o.settle_revolutions = args.settle_revolutions;
  o.snapshots = args.snapshots;
  const std::filesystem::path out = args.out.empty()
                                        ? std::filesystem::path("results") / c.name / "air"
                                        : std::filesystem::path(args.out);
  fmt::print("{}: air around the rigid rolling tire at {:.0f} km/h, {}, band {:g}–{:g} Hz\n",
             args.case_file, c.operating.speed_m_s * 3.6,
             o.on_road ? "on the road" : "lifted (in air)", c.run.fmin_Hz, c.run.fmax_Hz);
  std::fflush(stdout);
  const fsi::AirRunResult r = fsi::RunAir(c, o, [](const std::string& line) {
    fmt::print("  {}\n", line);
    std::fflush(stdout);
  });

  acoustics::AnalysisOptions ao;
  ao.fmin_Hz = c.run.fmin_Hz;
  ao.fmax_Hz = c.run.fmax_Hz;
  const auto analyses = acoustics::AnalyseProbes(*r.recorder, ao);

  io::CreateOutputDirectory(out);
  if (c.output.probes)
    io::WriteFileAtomically(out / "probes.csv", acoustics::ProbesCsv(*r.recorder));
  io::WriteFileAtomically(out / "spectra.csv", SpectraCsv(r, analyses));
  io::WriteFileAtomically(out / "forces.csv", ForcesCsv(r));
  if (r.spl_map) {
    io::WriteFileAtomically(out / "spl_map.csv", acoustics::SplMapCsv(*r.spl_map));
    io::WriteFileAtomically(
        out / "spl_map.svg",
        acoustics::SplMapSvg(*r.spl_map, r.envelope,
                             fmt::format("{}: SPL {:.0f} mm above the road (air only)", c.name,
                                         1e3 * c.output.spl_map_height_m),
                             r.probes));
  }
  if (!r.snapshots.empty()) {
    io::CreateOutputDirectory(out / "fields");
    std::vector<io::PvdEntry> entries;
    for (std::size_t s = 0; s < r.snapshots.size(); ++s) {
      const std::string name = fmt::format("air_{:04d}.vtr", s);
      io::WriteVtr(out / "fields" / name, AirField(r.snapshots[s]));
      entries.push_back({r.snapshots[s].time_s, name});
    }
    io::WritePvd(out / "fields" / "air.pvd", entries);
  }

  nlohmann::json j;
  j["tpn_version"] = kVersion;
  j["case"] = {{"file", args.case_file}, {"name", c.name}};
  j["inputs"] = {{"speed_kmh", c.operating.speed_m_s * 3.6},
                 {"load_N", c.operating.load_N},
                 {"on_road", o.on_road},
                 {"fmin_Hz", c.run.fmin_Hz},
                 {"fmax_Hz", c.run.fmax_Hz},
                 {"ambient", c.air.ambient == core::AirAmbient::kHood ? "hood" : "wind"},
                 {"fluid_cells_target", r.domain.target_cells}};
  j["tire"] = {{"omega_rad_s", r.omega_rad_s},
               {"axle_height_mm", 1e3 * r.envelope.axle_height_m},
               {"outer_radius_mm", 1e3 * r.envelope.outer_radius_m},
               {"deflection_mm", 1e3 * r.deflection_m},
               {"patch_length_mm", 1e3 * r.patch_length_m},
               {"patch_width_mm", 1e3 * r.patch_width_m}};
  nlohmann::json mics = nlohmann::json::array();
  for (std::size_t p = 0; p < analyses.size(); ++p)
    mics.push_back({{"name", r.probes[p].name},
                    {"position_mm",
                     {1e3 * r.probes[p].position_m.x(), 1e3 * r.probes[p].position_m.y(),
                      1e3 * r.probes[p].position_m.z()}},
                    {"overall_dBA", analyses[p].overall_weighted_dB},
                    {"overall_dBA_500_2500Hz", analyses[p].band_limited_weighted_dB},
                    {"spl_dB", analyses[p].spl_dB}});
  j["microphones"] = std::move(mics);
  nlohmann::json regrids = nlohmann::json::array();
  for (const auto& g : r.regrids)
    regrids.push_back({{"time_s", g.time_s},
                       {"cells_before", g.cells_before},
                       {"cells_after", g.cells_after},
                       {"h_ep_iterations", g.iterations},
                       {"h_ep_mm", 1e3 * g.h_ep_m},
                       {"converged", g.converged},
                       {"message", g.message},
                       {"seconds", g.seconds}});
  j["regrids"] = std::move(regrids);
  j["air"] = {{"cells", r.cells},
              {"ghost_cells", r.ghost_cells},
              {"min_spacing_mm", 1e3 * r.min_spacing_m},
              {"wave_spacing_mm", 1e3 * r.domain.wave_spacing_m},
              {"steps", r.steps},
              {"mean_step_s", r.mean_step_s},
              {"revolution_s", r.revolution_s}};
  const double total_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  j["timings_s"] = {
      {"shape", r.shape_s}, {"air", r.air_s}, {"body_builds", r.body_build_s}, {"total", total_s}};
  io::WriteFileAtomically(out / "summary.json", j.dump(2) + "\n");

  fmt::print("\n  microphone                 dB(A)  dB(A) 500–2500 Hz\n");
  for (std::size_t p = 0; p < analyses.size(); ++p)
    fmt::print("  {:24} {:7.1f}  {:7.1f}\n", r.probes[p].name, analyses[p].overall_weighted_dB,
               analyses[p].band_limited_weighted_dB);
  fmt::print(
      "\n{} steps of {:.2e} s on {} cells in {:.1f} s; total {:.1f} s; wrote {}/summary.json, "
      "probes.csv, spectra.csv, forces.csv{}{}\n",
      r.steps, r.mean_step_s, r.cells, r.air_s, total_s, out.string(),
      r.spl_map ? ", spl_map.csv|svg" : "", r.snapshots.empty() ? "" : ", fields/air.pvd");
  return 0;
}

}  // namespace

Runner AddAirCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "air",
      "The air alone around the case's tire rolled as a rigid body (no structure): the static\n"
      "footprint's shape at the load (or, with --in-air, the unloaded tire lifted off the road)\n"
      "turned at ω = V/r_e, the road moving under it, slightly compressible LES of the air with\n"
      "an absorbing sponge and an adapted grid (Eq 4.21–4.25). Writes probes.csv, spectra.csv,\n"
      "forces.csv, summary.json, spl_map.csv|svg (--spl-map) and fields/air.pvd (--snapshots).");
  auto a = std::make_shared<AirArgs>();
  cmd->add_option("CASE", a->case_file, "Case file (TOML)")->required();
  cmd->add_option("--revolutions", a->revolutions, "Revolutions recorded (default: the case's)");
  cmd->add_option("--settle-revolutions", a->settle_revolutions,
                  "Revolutions before recording (default: the case's)");
  cmd->add_option("--speed-kmh", a->speed_kmh, "Vehicle speed (default: the case's)");
  cmd->add_option("--fmax-Hz", a->fmax_Hz,
                  "Top of the band (default: the case's run.fmax_Hz); sets the air cells (λ/10)");
  cmd->add_flag("--in-air", a->in_air, "Tire lifted off the road: ventilation noise (§4.7.1)");
  cmd->add_flag("--spl-map", a->spl_map, "Write the SPL map (as output.spl_map = true)");
  cmd->add_option("--snapshots", a->snapshots, "Air-field snapshots written while recording (0)");
  cmd->add_option("--preset", a->preset,
                  "Mesh preset, overriding the case: quick, standard or fine");
  cmd->add_option("--out", a->out, "Output folder (default: results/<case name>/air/)");
  return [a]() { return RunAirCommand(*a); };
}

}  // namespace tpn::cli
