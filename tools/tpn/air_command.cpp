// `tpn air CASE`: the air alone around the prescribed rigid rolling tire (issue 5;
// fsi/air_run.hpp). Writes probes.csv (pressure at each microphone at the output rate), spectra.csv
// (A-weighted one-third-octave bands per microphone), spl_map.csv/.svg (when output.spl_map),
// forces.csv (air force on the tire), summary.json and fields/air.pvd (ParaView, with --snapshots).
#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "air_outputs.hpp"
#include "cli_options.hpp"
#include "commands.hpp"
#include "core/case.hpp"
#include "fsi/air_run.hpp"
#include "io/atomic_file.hpp"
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
  int threads = 0;
};

int RunAirCommand(const AirArgs& args) {
  const auto t0 = std::chrono::steady_clock::now();
  const auto threads = ThreadLimit(args.threads);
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

  const auto analyses = AnalyseAir(c, r);
  io::CreateOutputDirectory(out);
  WriteAirFiles(out, c, r, analyses, {}, "forces.csv",
                fmt::format("{}: SPL {:.0f} mm above the road (air only)", c.name,
                            1e3 * c.output.spl_map_height_m));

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
  j["regrids"] = RegridsJson(r);
  j["air"] = AirJson(r);
  const double total_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  // Wall-clock times go to their own file, so that a rerun gives summary.json byte for byte.
  const nlohmann::ordered_json timings = {{"shape", r.shape_s},
                                          {"air", r.air_s},
                                          {"body_builds", r.body_build_s},
                                          {"regrids", RegridSeconds(r)},
                                          {"total", total_s}};
  io::WriteFileAtomically(out / "timings.json", timings.dump(2) + "\n");
  io::WriteFileAtomically(out / "summary.json", j.dump(2) + "\n");

  PrintLevels(r, analyses);
  fmt::print(
      "\n{} steps of {:.2e} s on {} cells in {:.1f} s; total {:.1f} s; wrote {}/summary.json, "
      "timings.json, "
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
      "forces.csv, summary.json, timings.json, spl_map.csv|svg (--spl-map) and fields/air.pvd "
      "(--snapshots).");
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
  cmd->add_option("--threads", a->threads, "Worker threads (default 0: all cores)");
  cmd->add_option("--out", a->out, "Output folder (default: results/<case name>/air/)");
  return [a]() { return RunAirCommand(*a); };
}

}  // namespace tpn::cli
