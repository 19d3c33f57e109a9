// `tpn run CASE`: the tire rolling on the pavement with the air around it (issue 6;
// fsi/coupled_run.hpp), coupled one-way or two-way (run.coupling): inflation, static load, rolling
// to steady state, then the recording. Writes under results/<case name>/ (or --out): summary.json,
// spectra.csv (with the element-passing tones marked as artefacts, DESIGN.md §5 (e)), probes.csv,
// forces.csv (the pavement on the tire, the hub), air_forces.csv, footprint.csv, spl_map.csv|svg
// and fields/air.pvd. `--checkpoint-every N` keeps DIR/checkpoint.tpnck (fsi/checkpoint.hpp) and
// `tpn run --resume DIR` continues a killed run from it, writing what the whole run would have.
#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <numbers>
#include <optional>

#include "air_outputs.hpp"
#include "cli_options.hpp"
#include "commands.hpp"
#include "core/case.hpp"
#include "fsi/air_run.hpp"
#include "fsi/checkpoint.hpp"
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
  std::string coupling;
  double revolutions = -1;
  double settle_revolutions = -1;
  double structure_settle_revolutions = -1;
  bool spl_map = false;
  int snapshots = 0;
  int threads = 0;
  int checkpoint_every = -1;  // -1: not given (0 when starting, the checkpoint's when resuming)
  std::string resume;         // DIR of a checkpoint.tpnck
};

// How many tread elements the rolling patch spans: its length over the element's length along the
// tread, 2π r/N with r = V/ω the effective rolling radius.
double ElementsAlongPatch(const core::Case& c, const fsi::CoupledRunResult& r) {
  const double omega = r.rolling.mean_omega_rad_s;
  if (!(omega > 0) || r.circumferential_divisions <= 0) return 0.0;
  const double element_m =
      2.0 * std::numbers::pi * (c.operating.speed_m_s / omega) / r.circumferential_divisions;
  return r.rolling.footprint.footprints.front().patch.length_m / element_m;
}

// A patch of fewer than 3 elements gains or loses a third or more of its tread stations at each
// element passing: the faceted tire hops from element to element (on the quick mesh F_z varies by
// 33–49 % at 1000 N, 1.1 elements, against 12–40 % at 3000 N, 2.1 elements; 50–90 km/h), and what
// the microphones hear of it is the mesh, not the tire.
void PrintPatchResolutionNote(const core::Case& c, const fsi::CoupledRunResult& r) {
  const double elements = ElementsAlongPatch(c, r);
  if (elements >= 3.0) return;
  fmt::print(
      "note: the contact patch spans {:.1f} elements of the {}-division mesh (F_z varies by {:.0f} "
      "%): the faceted tire hops from element to element, and the levels without the tones are "
      "the mesh's more than the tire's; use more divisions (mesh.circumferential_divisions, or "
      "--preset standard)\n",
      elements, r.circumferential_divisions, 100.0 * r.rolling.fz_relative_fluctuation);
}

// The options that shape a run, kept in its checkpoint's labels so that --resume rebuilds the
// same case and options; the thread count and the checkpoint interval may change on resume.
std::vector<std::pair<std::string, std::string>> CheckpointLabels(const RunArgs& a) {
  return {{"tpn_version", kVersion},
          {"preset", a.preset},
          {"coupling", a.coupling},
          {"revolutions", fmt::format("{:.17g}", a.revolutions)},
          {"settle_revolutions", fmt::format("{:.17g}", a.settle_revolutions)},
          {"structure_settle_revolutions", fmt::format("{:.17g}", a.structure_settle_revolutions)},
          {"spl_map", a.spl_map ? "true" : "false"},
          {"snapshots", std::to_string(a.snapshots)},
          {"checkpoint_every", std::to_string(std::max(a.checkpoint_every, 0))}};
}

// `tpn run --resume DIR`: the arguments of the run the checkpoint in DIR belongs to. Throws
// OptionError for run options given with --resume, core::InputError for a missing checkpoint or
// one of another tpn version.
RunArgs ResumedArgs(const RunArgs& given) {
  if (!given.case_file.empty())
    throw OptionError("CASE", given.case_file, "given with --resume",
                      "either CASE or --resume DIR (the case is the checkpoint's)");
  const std::pair<const char*, bool> fixed[] = {
      {"--preset", !given.preset.empty()},
      {"--coupling", !given.coupling.empty()},
      {"--revolutions", given.revolutions != -1},
      {"--settle-revolutions", given.settle_revolutions != -1},
      {"--structure-settle-revolutions", given.structure_settle_revolutions != -1},
      {"--spl-map", given.spl_map},
      {"--snapshots", given.snapshots != 0},
      {"--out", !given.out.empty()}};
  for (const auto& [option, set] : fixed)
    if (set)
      throw OptionError(option, "given", "not with --resume",
                        "--threads and --checkpoint-every only: the resumed run keeps the "
                        "checkpoint's case, options and folder");
  const std::filesystem::path file =
      std::filesystem::path(given.resume) / std::string(fsi::kCheckpointFileName);
  if (!core::RegularFileProblem(file).empty()) {
    core::InputErrorInfo info;
    info.file = file.string();
    info.key = "--resume";
    info.value = given.resume;
    info.problem = "no checkpoint in this folder";
    info.accepted = "a folder where `tpn run CASE --checkpoint-every N --out DIR` wrote " +
                    std::string(fsi::kCheckpointFileName);
    throw core::InputError(info);
  }
  const fsi::CheckpointHeader header = fsi::ReadCheckpointHeader(file);
  if (const std::string version = header.Label("tpn_version"); version != kVersion) {
    core::InputErrorInfo info;
    info.file = file.string();
    info.key = "tpn_version";
    info.value = version;
    info.problem = "a checkpoint of another tpn version";
    info.accepted =
        fmt::format("a checkpoint written by tpn {} (this one); run the case again", kVersion);
    throw core::InputError(info);
  }
  RunArgs a;
  a.case_file = header.case_file.string();
  a.out = given.resume;
  a.resume = given.resume;
  a.threads = given.threads;
  a.preset = header.Label("preset");
  a.coupling = header.Label("coupling");
  a.revolutions = std::stod(header.Label("revolutions"));
  a.settle_revolutions = std::stod(header.Label("settle_revolutions"));
  a.structure_settle_revolutions = std::stod(header.Label("structure_settle_revolutions"));
  a.spl_map = header.Label("spl_map") == "true";
  a.snapshots = std::stoi(header.Label("snapshots"));
  a.checkpoint_every = given.checkpoint_every >= 0 ? given.checkpoint_every
                                                   : std::stoi(header.Label("checkpoint_every"));
  return a;
}

// A run option's value: the override, or the case's when it is negative (not given).
double OrCase(double override_value, double case_value) {
  return override_value >= 0 ? override_value : case_value;
}

int RunRunCommand(const RunArgs& given) {
  const auto t0 = std::chrono::steady_clock::now();
  if (given.resume.empty() && given.case_file.empty())
    throw OptionError("CASE", "", "missing", "a case file, or --resume DIR");
  if (given.checkpoint_every < -1 || given.checkpoint_every > 100000000)
    throw OptionError("--checkpoint-every", std::to_string(given.checkpoint_every), "out of range",
                      "0 (none) or N > 0 structure steps");
  const RunArgs args = given.resume.empty() ? given : ResumedArgs(given);
  const auto threads = ThreadLimit(args.threads);
  core::Case c = core::LoadCase(args.case_file);
  ApplyRunPresetOption(args.preset, c);
  if (args.spl_map) c.output.spl_map = true;
  if (args.revolutions == 0 || args.revolutions < -1)
    throw OptionError("--revolutions", fmt::format("{:g}", args.revolutions), "out of range",
                      "> 0");
  if (args.snapshots < 0 || args.snapshots > 10000)
    throw OptionError("--snapshots", std::to_string(args.snapshots), "out of range", "0 to 10000");
  if (!args.coupling.empty()) {
    if (args.coupling != "one-way" && args.coupling != "two-way")
      throw OptionError("--coupling", args.coupling, "not a coupling", "one-way or two-way");
    c.run.coupling = args.coupling == "two-way" ? core::Coupling::kTwoWay : core::Coupling::kOneWay;
  }
  const bool in_air = c.operating.in_air;
  if (in_air && args.checkpoint_every > 0)
    throw OptionError("--checkpoint-every", std::to_string(args.checkpoint_every),
                      "an in-air case (operating.in_air) has no structure steps to checkpoint",
                      "0, or a case on the road");
  fsi::CoupledRunOptions o = fsi::CoupledRunOptionsFromCase(c);
  const bool two_way = !in_air && o.mode == fsi::CouplingMode::kTwoWay;
  o.revolutions = args.revolutions;
  o.settle_revolutions = args.settle_revolutions;
  o.structure_settle_revolutions = args.structure_settle_revolutions;
  o.snapshots = args.snapshots;
  const std::filesystem::path out = args.out.empty() ? std::filesystem::path("results") / c.name
                                                     : std::filesystem::path(args.out);
  // The folder of the checkpoints, also of the one a failed two-way step leaves.
  o.checkpoint_every_steps = std::max(args.checkpoint_every, 0);
  o.checkpoint_dir = out;
  o.checkpoint_labels = CheckpointLabels(args);
  if (!args.resume.empty()) o.resume_from = out / std::string(fsi::kCheckpointFileName);
  const auto say = [](const std::string& line) {
    fmt::print("  {}\n", line);
    std::fflush(stdout);
  };
  if (in_air)
    fmt::print(
        "{}: tire rolling in air at {:.0f} km/h, lifted off the road (§4.7.1): the inflated tire "
        "turns in the air; band {:g}–{:g} Hz\n",
        args.case_file, c.operating.speed_m_s * 3.6, c.run.fmin_Hz, c.run.fmax_Hz);
  else
    fmt::print(
        "{}: tire rolling at {:.0f} km/h, {:.0f} N, μ = {:g}, with the air ({}), band "
        "{:g}–{:g} Hz\n",
        args.case_file, c.operating.speed_m_s * 3.6, c.operating.load_N, c.operating.friction,
        two_way ? "two-way" : "one-way", c.run.fmin_Hz, c.run.fmax_Hz);
  std::fflush(stdout);

  // In air nothing touches the tire but the air's few pascals: its inflated shape turns rigidly
  // (fsi/air_run.hpp), and there is no structure to step.
  std::optional<fsi::CoupledRunResult> coupled;
  fsi::AirRunResult in_air_result;
  if (in_air) {
    fsi::AirRunOptions ao;
    ao.on_road = false;
    ao.revolutions = o.revolutions;
    ao.settle_revolutions = o.settle_revolutions;
    ao.snapshots = o.snapshots;
    in_air_result = fsi::RunAir(c, ao, say);
  } else {
    coupled = fsi::RunCoupled(c, o, say);
  }
  const fsi::AirRunResult& air = coupled ? coupled->air : in_air_result;
  const int stations = coupled ? coupled->circumferential_divisions : 0;
  const auto tones =
      coupled ? ElementPassingTones(stations, coupled->rolling.mean_omega_rad_s, c.run.fmax_Hz)
              : std::vector<MarkedTone>{};
  const auto analyses = AnalyseAir(c, air, tones);
  const auto halves = AnalyseAirHalves(c, air, tones);

  io::CreateOutputDirectory(out);
  WriteAirFiles(
      out, c, air, analyses, tones, "air_forces.csv",
      fmt::format("{}: SPL {:.0f} mm above the road", c.name, 1e3 * c.output.spl_map_height_m));
  if (coupled) {
    io::WriteFileAtomically(out / "forces.csv", RollingForcesCsv(coupled->rolling));
    io::WriteFileAtomically(out / "footprint.csv", FootprintsCsv(coupled->rolling.footprint));
  }

  nlohmann::ordered_json j;
  j["tpn_version"] = kVersion;
  j["command"] = "run";
  j["case"] = {{"file", args.case_file}, {"name", c.name}};
  j["inputs"] = {
      {"speed_kmh", c.operating.speed_m_s * 3.6},
      {"load_N", c.operating.load_N},
      {"inflation_kPa", c.tire.inflation_Pa * 1e-3},
      {"friction", c.operating.friction},
      {"in_air", in_air},
      {"coupling", in_air    ? "none (in air)"
                   : two_way ? "two-way"
                             : "one-way"},
      {"preset", args.preset.empty() ? "case" : args.preset},
      {"fmin_Hz", c.run.fmin_Hz},
      {"fmax_Hz", c.run.fmax_Hz},
      {"circumferential_divisions", stations},
      {"structure_settle_revolutions",
       in_air ? 0.0 : OrCase(o.structure_settle_revolutions, c.run.structure_settle_revolutions)},
      {"settle_revolutions", OrCase(o.settle_revolutions, c.run.settle_revolutions)},
      {"revolutions", OrCase(o.revolutions, c.run.revolutions)},
      {"fluid_cells_target", air.domain.target_cells}};
  nlohmann::ordered_json mics;
  for (std::size_t p = 0; p < analyses.size(); ++p)
    mics[air.probes[p].name] = {
        {"overall_dBA", analyses[p].overall_weighted_dB},
        {"overall_dBA_500_2500Hz", analyses[p].band_limited_weighted_dB},
        // The same without the element-passing tones (DESIGN.md §5 (e): the mesh's artefact,
        // never counted as physics); equal to the above when there are none.
        {"overall_dBA_without_tones", analyses[p].overall_broadband_weighted_dB},
        {"overall_dBA_500_2500Hz_without_tones", analyses[p].band_limited_broadband_weighted_dB},
        // Whether the segments held enough tone periods to separate the tones cleanly
        // (acoustics::AnalysisOptions::tone_window); if not, the above carry their leakage.
        {"tones_separated", analyses[p].tones_separated},
        {"tone_periods_per_segment",
         tones.empty() ? nullptr : nlohmann::ordered_json(analyses[p].tone_spacing_bins)},
        // The same over each half of the recording: a run that has not settled moves between them.
        {"settling", SettlingJson(halves[p])},
        {"spl_dB", analyses[p].spl_dB},
        {"position_mm",
         {1e3 * air.probes[p].position_m.x(), 1e3 * air.probes[p].position_m.y(),
          1e3 * air.probes[p].position_m.z()}},
        {"spectrum_file", "spectra.csv"}};
  j["microphones"] = std::move(mics);
  j["element_passing_Hz"] = tones.empty() ? 0.0 : tones.front().frequency_Hz;
  if (coupled) {
    const contact::RollingResult& rolling = coupled->rolling;
    const auto& f = rolling.footprint.footprints.front();
    j["footprint"] = {{"length_mm", 1e3 * f.patch.length_m},
                      {"width_mm", 1e3 * f.patch.width_m},
                      {"area_mm2", 1e6 * f.patch.area_m2},
                      {"deflection_mm", 1e3 * f.deflection_m},
                      {"elements_along_patch", ElementsAlongPatch(c, *coupled)}};
    j["forces"] = {{"mean_Fx_N", rolling.mean_force_N.x()},
                   {"mean_Fy_N", rolling.mean_force_N.y()},
                   {"mean_Fz_N", rolling.mean_force_N.z()},
                   {"mean_Mz_Nm", rolling.mean_moment_z_Nm},
                   {"mean_omega_rad_s", rolling.mean_omega_rad_s},
                   {"Fz_fluctuation", rolling.fz_relative_fluctuation}};
  }
  j["regrids"] = RegridsJson(air);
  j["air"] = AirJson(air);
  if (coupled) {
    j["structure"] = {{"time_step_s", coupled->rolling.time_step_s},
                      {"air_steps_per_structure_step", coupled->air_steps_per_structure_step},
                      {"graph_steps", coupled->graph_steps}};
    if (two_way)
      j["coupling"] = {{"steps", coupled->coupling.steps},
                       {"mean_iterations", coupled->coupling.MeanIterations()},
                       {"most_iterations", coupled->coupling.most_iterations},
                       {"not_converged", coupled->coupling.not_converged},
                       {"max_iterations", o.coupling.max_iterations},
                       {"tolerance", o.coupling.stress_tolerance}};
  }
  const double total_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  // Wall-clock times and how the run was checkpointed go to their own file: the same case gives
  // summary.json byte for byte, rerun or resumed (issue 9).
  nlohmann::ordered_json timings = {{"air", air.air_s},
                                    {"body_builds", air.body_build_s},
                                    {"coupled", coupled ? coupled->total_s : 0.0},
                                    {"regrids", RegridSeconds(air)},
                                    {"total", total_s}};
  if (o.checkpoint_every_steps > 0 || !o.resume_from.empty())
    timings["checkpoint"] = {{"every_steps", o.checkpoint_every_steps},
                             {"resumed", !o.resume_from.empty()}};
  io::WriteFileAtomically(out / "timings.json", timings.dump(2) + "\n");
  io::WriteFileAtomically(out / "summary.json", j.dump(2) + "\n");

  WriteRunReport(out);
  // The run is complete and its outputs written: its checkpoint would only repeat its end.
  std::error_code ignored;  // a checkpoint left behind costs disk space only
  std::filesystem::remove(out / std::string(fsi::kCheckpointFileName), ignored);

  PrintLevels(air, analyses, !tones.empty());
  PrintSettlingNotes(air, halves);
  PrintToneSeparationNote(analyses, stations);
  if (coupled) PrintPatchResolutionNote(c, *coupled);
  if (!tones.empty())
    fmt::print(
        "\nelement passing at {:.0f} Hz and harmonics: a mesh artefact, marked in spectra.csv "
        "and left out of the levels without the tones\n",
        tones.front().frequency_Hz);
  fmt::print(
      "{} air steps on {} cells; total {:.1f} s; wrote {}/summary.json, timings.json, spectra.csv, "
      "probes.csv, {}air_forces.csv{}{}, report.html\nreport: {}\n",
      air.steps, air.cells, total_s, out.string(), coupled ? "forces.csv, footprint.csv, " : "",
      air.spl_map ? ", spl_map.csv|svg" : "", air.snapshots.empty() ? "" : ", fields/air.pvd",
      (std::filesystem::absolute(out) / "report.html").lexically_normal().string());
  return 0;
}

}  // namespace

Runner AddRunCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "run",
      "The tire rolling on the pavement with the air around it, coupled one-way (the structure\n"
      "drives the air) or two-way (run.coupling, --coupling): inflation, static load, rolling to "
      "steady state\n(the structure alone for run.structure_settle_revolutions, then with the air "
      "for run.settle_revolutions),\n"
      "then run.revolutions recorded at the microphones. Writes summary.json (every level also\n"
      "without the element-passing tones of the mesh), spectra.csv (the tones marked), "
      "probes.csv, timings.json,\n"
      "forces.csv, air_forces.csv, footprint.csv,\n"
      "spl_map.csv|svg (--spl-map), fields/air.pvd (--snapshots) and report.html (one page\n"
      "with every plot; `tpn report DIR` remakes it). A case with operating.in_air = true turns\n"
      "the inflated tire in the air, lifted off the road (§4.7.1: ventilation noise).\n"
      "--checkpoint-every N keeps a checkpoint; `tpn run --resume DIR` continues a killed run.");
  auto a = std::make_shared<RunArgs>();
  cmd->add_option("CASE", a->case_file, "Case file (TOML); not with --resume");
  cmd->add_option("--revolutions", a->revolutions, "Revolutions recorded (default: the case's)");
  cmd->add_option("--settle-revolutions", a->settle_revolutions,
                  "Revolutions before recording (default: the case's)");
  cmd->add_option("--structure-settle-revolutions", a->structure_settle_revolutions,
                  "Revolutions the structure rolls alone before the air starts and the settling "
                  "begins (default: the case's run.structure_settle_revolutions)");
  cmd->add_flag("--spl-map", a->spl_map, "Write the SPL map (as output.spl_map = true)");
  cmd->add_option("--snapshots", a->snapshots, "Air-field snapshots written while recording (0)");
  cmd->add_option("--coupling", a->coupling,
                  "one-way (the structure drives the air) or two-way (Eq 4.14–4.20); default: "
                  "the case's run.coupling");
  cmd->add_option("--preset", a->preset,
                  "Mesh preset, overriding the case: quick, standard or fine");
  cmd->add_option("--threads", a->threads, "Worker threads (default 0: all cores)");
  cmd->add_option("--out", a->out, "Output folder (default: results/<case name>/)");
  cmd->add_option("--checkpoint-every", a->checkpoint_every,
                  "Write OUT/checkpoint.tpnck every N structure steps (default 0: none); removed "
                  "when the run completes");
  cmd->add_option("--resume", a->resume,
                  "Continue the run whose checkpoint.tpnck is in DIR, with its case and options, "
                  "writing its outputs there");
  return [a]() { return RunRunCommand(*a); };
}

}  // namespace tpn::cli
