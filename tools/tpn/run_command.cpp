// `tpn run CASE`: the tire rolling on the pavement with the air around it (issue 6;
// fsi/coupled_run.hpp), one-way coupled: inflation, static load, rolling to steady state, then
// the recording. Writes under results/<case name>/ (or --out): summary.json, spectra.csv (with the
// element-passing tones marked as artefacts, DESIGN.md §5 (e)), probes.csv, forces.csv (the
// pavement on the tire, the hub), air_forces.csv, footprint.csv, spl_map.csv|svg and
// fields/air.pvd.
#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <numbers>

#include "air_outputs.hpp"
#include "cli_options.hpp"
#include "commands.hpp"
#include "core/case.hpp"
#include "fsi/coupled_run.hpp"
#include "io/atomic_file.hpp"
#include "report.hpp"
#include "rolling_outputs.hpp"
#include "tpn_version.hpp"

namespace tpn::cli {
namespace {

struct RunArgs {
  std::string case_file;
  std::string out;
  std::string preset;
  double revolutions = -1;
  double settle_revolutions = -1;
  bool spl_map = false;
  int snapshots = 0;
  int threads = 0;
};

// Harmonics of the element-passing tone N ω/2π up to the top of the band.
std::vector<MarkedTone> ElementPassingTones(int stations, double omega_rad_s, double fmax_Hz) {
  std::vector<MarkedTone> tones;
  const double f = stations * omega_rad_s / (2.0 * std::numbers::pi);
  for (int k = 1; f > 0 && k * f <= fmax_Hz * 1.2 && k <= 50; ++k)
    tones.push_back({k * f, fmt::format("element passing ×{}", k)});
  return tones;
}

int RunRunCommand(const RunArgs& args) {
  const auto t0 = std::chrono::steady_clock::now();
  const auto threads = ThreadLimit(args.threads);
  core::Case c = core::LoadCase(args.case_file);
  ApplyPresetOption(args.preset, c.mesh);
  if (args.spl_map) c.output.spl_map = true;
  if (args.revolutions == 0 || args.revolutions < -1)
    throw OptionError("--revolutions", fmt::format("{:g}", args.revolutions), "out of range",
                      "> 0");
  if (args.snapshots < 0 || args.snapshots > 10000)
    throw OptionError("--snapshots", std::to_string(args.snapshots), "out of range", "0 to 10000");
  fsi::CoupledRunOptions o;
  o.revolutions = args.revolutions;
  o.settle_revolutions = args.settle_revolutions;
  o.snapshots = args.snapshots;
  const std::filesystem::path out = args.out.empty() ? std::filesystem::path("results") / c.name
                                                     : std::filesystem::path(args.out);
  fmt::print(
      "{}: tire rolling at {:.0f} km/h, {:.0f} N, μ = {:g}, with the air (one-way), band "
      "{:g}–{:g} Hz\n",
      args.case_file, c.operating.speed_m_s * 3.6, c.operating.load_N, c.operating.friction,
      c.run.fmin_Hz, c.run.fmax_Hz);
  std::fflush(stdout);
  const fsi::CoupledRunResult r = fsi::RunCoupled(c, o, [](const std::string& line) {
    fmt::print("  {}\n", line);
    std::fflush(stdout);
  });
  const fsi::AirRunResult& air = r.air;
  const auto analyses = AnalyseAir(c, air);
  const int stations = r.circumferential_divisions;
  const auto tones = ElementPassingTones(stations, r.rolling.mean_omega_rad_s, c.run.fmax_Hz);

  io::CreateOutputDirectory(out);
  WriteAirFiles(
      out, c, air, analyses, tones, "air_forces.csv",
      fmt::format("{}: SPL {:.0f} mm above the road", c.name, 1e3 * c.output.spl_map_height_m));
  io::WriteFileAtomically(out / "forces.csv", RollingForcesCsv(r.rolling));
  io::WriteFileAtomically(out / "footprint.csv", FootprintsCsv(r.rolling.footprint));

  nlohmann::ordered_json j;
  j["tpn_version"] = kVersion;
  j["command"] = "run";
  j["case"] = {{"file", args.case_file}, {"name", c.name}};
  j["inputs"] = {{"speed_kmh", c.operating.speed_m_s * 3.6},
                 {"load_N", c.operating.load_N},
                 {"inflation_kPa", c.tire.inflation_Pa * 1e-3},
                 {"friction", c.operating.friction},
                 {"coupling", "one-way"},
                 {"fmin_Hz", c.run.fmin_Hz},
                 {"fmax_Hz", c.run.fmax_Hz},
                 {"circumferential_divisions", stations},
                 {"fluid_cells_target", air.domain.target_cells}};
  nlohmann::ordered_json mics;
  for (std::size_t p = 0; p < analyses.size(); ++p)
    mics[air.probes[p].name] = {
        {"overall_dBA", analyses[p].overall_weighted_dB},
        {"overall_dBA_500_2500Hz", analyses[p].band_limited_weighted_dB},
        {"spl_dB", analyses[p].spl_dB},
        {"position_mm",
         {1e3 * air.probes[p].position_m.x(), 1e3 * air.probes[p].position_m.y(),
          1e3 * air.probes[p].position_m.z()}},
        {"spectrum_file", "spectra.csv"}};
  j["microphones"] = std::move(mics);
  j["element_passing_Hz"] = tones.empty() ? 0.0 : tones.front().frequency_Hz;
  const auto& f = r.rolling.footprint.footprints.front();
  j["footprint"] = {{"length_mm", 1e3 * f.patch.length_m},
                    {"width_mm", 1e3 * f.patch.width_m},
                    {"area_mm2", 1e6 * f.patch.area_m2},
                    {"deflection_mm", 1e3 * f.deflection_m}};
  j["forces"] = {{"mean_Fx_N", r.rolling.mean_force_N.x()},
                 {"mean_Fy_N", r.rolling.mean_force_N.y()},
                 {"mean_Fz_N", r.rolling.mean_force_N.z()},
                 {"mean_Mz_Nm", r.rolling.mean_moment_z_Nm},
                 {"mean_omega_rad_s", r.rolling.mean_omega_rad_s},
                 {"Fz_fluctuation", r.rolling.fz_relative_fluctuation}};
  j["regrids"] = RegridsJson(air);
  j["air"] = AirJson(air);
  j["structure"] = {{"time_step_s", r.rolling.time_step_s},
                    {"air_steps_per_structure_step", r.air_steps_per_structure_step}};
  const double total_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  j["timings_s"] = {{"air", air.air_s},
                    {"body_builds", air.body_build_s},
                    {"coupled", r.total_s},
                    {"total", total_s}};
  io::WriteFileAtomically(out / "summary.json", j.dump(2) + "\n");

  WriteRunReport(out);

  PrintLevels(air, analyses);
  fmt::print(
      "\nelement passing at {:.0f} Hz and harmonics (a mesh artefact, marked in spectra.csv)\n"
      "{} air steps on {} cells; total {:.1f} s; wrote {}/summary.json, spectra.csv, probes.csv, "
      "forces.csv, air_forces.csv, footprint.csv{}{}, report.html\nreport: {}\n",
      tones.empty() ? 0.0 : tones.front().frequency_Hz, air.steps, air.cells, total_s, out.string(),
      air.spl_map ? ", spl_map.csv|svg" : "", air.snapshots.empty() ? "" : ", fields/air.pvd",
      (std::filesystem::absolute(out) / "report.html").lexically_normal().string());
  return 0;
}

}  // namespace

Runner AddRunCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "run",
      "The tire rolling on the pavement with the air around it, one-way coupled (the structure\n"
      "drives the air): inflation, static load, rolling to steady state (run.settle_revolutions),\n"
      "then run.revolutions recorded at the microphones. Writes summary.json, spectra.csv (the\n"
      "element-passing tones marked), probes.csv, forces.csv, air_forces.csv, footprint.csv,\n"
      "spl_map.csv|svg (--spl-map) and fields/air.pvd (--snapshots).");
  auto a = std::make_shared<RunArgs>();
  cmd->add_option("CASE", a->case_file, "Case file (TOML)")->required();
  cmd->add_option("--revolutions", a->revolutions, "Revolutions recorded (default: the case's)");
  cmd->add_option("--settle-revolutions", a->settle_revolutions,
                  "Revolutions before recording (default: the case's)");
  cmd->add_flag("--spl-map", a->spl_map, "Write the SPL map (as output.spl_map = true)");
  cmd->add_option("--snapshots", a->snapshots, "Air-field snapshots written while recording (0)");
  cmd->add_option("--preset", a->preset,
                  "Mesh preset, overriding the case: quick, standard or fine");
  cmd->add_option("--threads", a->threads, "Worker threads (default 0: all cores)");
  cmd->add_option("--out", a->out, "Output folder (default: results/<case name>/)");
  return [a]() { return RunRunCommand(*a); };
}

}  // namespace tpn::cli
