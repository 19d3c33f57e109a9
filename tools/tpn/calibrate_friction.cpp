// `tpn calibrate friction --case CASE --measured-dBA L`: the effective friction coefficient at
// which the case's simulated overall level matches a measured one (issue 7; thesis §6.3, Fig
// 6.5–6.6; calibrate/friction_search.hpp), one coupled run per evaluation. Every evaluation is
// printed and kept in OUT/friction_state.json, so `--resume` reuses the levels a killed search
// computed; the outputs are friction_calibration.csv (every evaluation), summary.json and
// friction_calibration.svg (the gap against μ, as Fig 6.6).
#include <fmt/format.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <nlohmann/json.hpp>

#include "calibrate/friction_search.hpp"
#include "calibrate/noise_level.hpp"
#include "cli_options.hpp"
#include "commands.hpp"
#include "core/case.hpp"
#include "io/atomic_file.hpp"
#include "io/csv_writer.hpp"
#include "io/svg_plot.hpp"
#include "tpn_version.hpp"

namespace tpn::cli {
namespace {

namespace fs = std::filesystem;

struct FrictionArgs {
  std::string case_file;
  double measured_dBA = std::nan("");
  calibrate::FrictionSearchOptions search;
  calibrate::NoiseLevelOptions level;
  std::string preset;
  bool resume = false;
  int threads = 0;
  std::string out;
};

const char* kStateFile = "friction_state.json";

// What the levels of a resumed search must have been computed with: the resolved case (its
// friction aside, with the preset applied; the tire file's constants included), the microphone
// and the revolutions. The measured level, the starts and the tolerance may change on resume.
std::string InputsKey(const core::Case& c, const FrictionArgs& a) {
  core::Case any_friction = c;
  any_friction.operating.friction = 0.0;
  return fmt::format("{:016x}|{}|{:.17g}|{:.17g}|{:.17g}|{}",
                     std::hash<std::string>{}(core::ResolvedCaseText(any_friction)),
                     a.level.microphone, a.level.structure_settle_revolutions,
                     a.level.settle_revolutions, a.level.revolutions, kVersion);
}

struct Computed {
  double level_dBA = 0, level_with_tones_dBA = 0, seconds = 0;
};

nlohmann::json StateJson(const std::string& key, const std::map<double, Computed>& computed) {
  nlohmann::json j;
  j["inputs"] = key;
  nlohmann::json e = nlohmann::json::array();
  for (const auto& [mu, c] : computed)
    e.push_back({{"friction", mu},
                 {"level_dBA", c.level_dBA},
                 {"level_with_tones_dBA", c.level_with_tones_dBA},
                 {"seconds", c.seconds}});
  j["evaluations"] = std::move(e);
  return j;
}

// The levels an interrupted search in `dir` computed, if with the same inputs.
std::map<double, Computed> ReadState(const fs::path& dir, const std::string& key) {
  const fs::path file = dir / kStateFile;
  std::map<double, Computed> computed;
  if (!fs::exists(file)) return computed;
  core::InputErrorInfo info;
  info.file = file.string();
  try {
    std::ifstream in(file);
    const nlohmann::json j = nlohmann::json::parse(in);
    if (j.value("inputs", std::string()) != key) {
      info.problem = "written by a friction search of another case, preset, microphone or run";
      info.accepted = "--resume with the interrupted search's case and options, or another --out";
      throw core::InputError(info);
    }
    for (const auto& e : j.at("evaluations"))
      computed[e.at("friction").get<double>()] = {e.at("level_dBA").get<double>(),
                                                  e.at("level_with_tones_dBA").get<double>(),
                                                  e.at("seconds").get<double>()};
  } catch (const nlohmann::json::exception& e) {
    info.problem = fmt::format("unreadable ({})", e.what());
    info.accepted =
        "a friction_state.json written by tpn calibrate friction; delete it to start over";
    throw core::InputError(info);
  }
  return computed;
}

std::string EvaluationsCsv(const calibrate::FrictionSearchResult& r,
                           const calibrate::FrictionSearchOptions& o,
                           const std::map<double, Computed>& computed) {
  std::vector<std::vector<std::string>> rows;
  for (const auto& e : r.evaluations) {
    const Computed& c = computed.at(e.friction);
    rows.push_back({fmt::format("{:g}", o.starts[static_cast<std::size_t>(e.start)]),
                    std::to_string(e.step), fmt::format("{:.6g}", e.friction),
                    fmt::format("{:.3f}", e.level_dB), fmt::format("{:+.3f}", e.gap_dB),
                    fmt::format("{:.3f}", c.level_with_tones_dBA),
                    fmt::format("{:.1f}", c.seconds)});
  }
  return io::FormatCsv(
      {"start", "step", "friction", "level_dBA", "gap_dB", "level_with_tones_dBA", "seconds"},
      rows);
}

// The gap against μ of every start's evaluations (thesis Fig 6.6), with the tolerance band.
std::string GapSvg(const calibrate::FrictionSearchResult& r,
                   const calibrate::FrictionSearchOptions& o, const std::string& case_name) {
  io::LineChart chart;
  chart.title = fmt::format("{}: simulated − measured level against friction", case_name);
  chart.x_label = "Friction coefficient μ";
  chart.y_label = "Level difference (dB)";
  chart.x_scale = io::AxisScale::kLinear;
  chart.markers = true;
  for (std::size_t s = 0; s < o.starts.size(); ++s) {
    io::LineSeries series;
    series.name = fmt::format("start μ = {:g}", o.starts[s]);
    for (const auto& e : r.evaluations) {
      if (e.start != static_cast<int>(s)) continue;
      series.x.push_back(e.friction);
      series.y.push_back(e.gap_dB);
    }
    chart.series.push_back(std::move(series));
  }
  for (const double sign : {1.0, -1.0}) {
    chart.series.push_back({fmt::format("{:+g} dB tolerance", sign * o.tolerance_dB),
                            {o.lower, o.upper},
                            {sign * o.tolerance_dB, sign * o.tolerance_dB},
                            "#999999"});
  }
  chart.footnote =
      "Each start's evaluations in the order computed (a friction another start had computed is "
      "not repeated).\nLevels: overall dB(A) without the element-passing tones of the tire mesh.";
  return io::LineChartSvg(chart);
}

int RunFriction(FrictionArgs a) {
  const auto limit = ThreadLimit(a.threads);
  if (!std::isfinite(a.measured_dBA) || a.measured_dBA < 0.0 || a.measured_dBA > 200.0)
    throw OptionError("--measured-dBA", fmt::format("{:g}", a.measured_dBA), "out of range",
                      "a measured overall level, 0 to 200 dB(A)");
  std::string why;
  if (!a.search.IsValid(&why)) throw OptionError("friction search", "", why, "see --help");
  core::Case c = core::LoadCase(a.case_file);
  ApplyRunPresetOption(a.preset, c);
  if (c.operating.in_air)
    throw OptionError("--case", a.case_file, "a case in air (operating.in_air): no friction acts",
                      "a case on the road");
  calibrate::CheckNoiseLevelInputs(c, a.level);  // before anything is written
  a.level.progress_interval_s = 10.0;

  const fs::path out =
      a.out.empty() ? fs::path("results") / (c.name + "_friction") : fs::path(a.out);
  io::CreateOutputDirectory(out);
  const std::string key = InputsKey(c, a);
  std::map<double, Computed> computed;
  if (a.resume) {
    computed = ReadState(out, key);
    fmt::print("resuming: {} levels already computed in {}\n", computed.size(), out.string());
  }
  fmt::print(
      "{}: effective friction for a measured {:.1f} dB(A) at {} ({:.0f} km/h, {:.0f} N), "
      "starts {}, tolerance {:g} dB; one coupled run per evaluation\n",
      a.case_file, a.measured_dBA, a.level.microphone, c.operating.speed_m_s * 3.6,
      c.operating.load_N, fmt::join(a.search.starts, ", "), a.search.tolerance_dB);
  std::fflush(stdout);

  int runs = 0;
  const auto level_at = [&](double mu) {
    if (auto it = computed.find(mu); it != computed.end()) return it->second.level_dBA;
    core::Case ci = c;
    ci.operating.friction = mu;
    fmt::print("  run {} at μ = {:.4f} ...\n", ++runs, mu);
    std::fflush(stdout);
    const calibrate::NoiseLevel l =
        calibrate::SimulatedNoiseLevel(ci, a.level, [](const std::string& line) {
          fmt::print("    {}\n", line);
          std::fflush(stdout);
        });
    computed[mu] = {l.overall_dBA, l.overall_dBA_with_tones, l.seconds};
    io::WriteFileAtomically(out / kStateFile, StateJson(key, computed).dump() + "\n");
    return l.overall_dBA;
  };
  const auto on_evaluation = [&](const calibrate::FrictionEvaluation& e) {
    fmt::print("  start {:g}, step {}: μ = {:.4f}  {:.2f} dB(A)  gap {:+.2f} dB{}\n",
               a.search.starts[static_cast<std::size_t>(e.start)], e.step, e.friction, e.level_dB,
               e.gap_dB, std::abs(e.gap_dB) <= a.search.tolerance_dB ? "  (within tolerance)" : "");
    std::fflush(stdout);
  };
  const calibrate::FrictionSearchResult r =
      calibrate::FindFriction(level_at, a.measured_dBA, a.search, on_evaluation);

  io::WriteFileAtomically(out / "friction_calibration.csv", EvaluationsCsv(r, a.search, computed));
  io::WriteFileAtomically(out / "friction_calibration.svg", GapSvg(r, a.search, c.name));
  nlohmann::ordered_json j;
  j["tpn_version"] = kVersion;
  j["command"] = "calibrate friction";
  j["case"] = {{"file", a.case_file}, {"name", c.name}};
  j["measured_dBA"] = a.measured_dBA;
  j["microphone"] = a.level.microphone;
  j["level"] = "overall dB(A) over the case's band, without the element-passing tones";
  j["preset"] = a.preset.empty() ? "case" : a.preset;
  j["band_Hz"] = {c.run.fmin_Hz, c.run.fmax_Hz};
  j["tolerance_dB"] = a.search.tolerance_dB;
  j["bounds"] = {a.search.lower, a.search.upper};
  j["effective_friction"] = r.best.friction;
  j["level_dBA"] = r.best.level_dB;
  j["gap_dB"] = r.best.gap_dB;
  j["matched"] = r.matched;
  if (r.matched) j["matched_friction_range"] = {r.matched_lower, r.matched_upper};
  nlohmann::ordered_json starts = nlohmann::ordered_json::array();
  for (const auto& s : r.starts)
    starts.push_back({{"start", s.start},
                      {"friction", s.best.friction},
                      {"level_dBA", s.best.level_dB},
                      {"gap_dB", s.best.gap_dB},
                      {"matched", s.matched},
                      {"evaluations", s.evaluations},
                      {"stop", s.stop_reason}});
  j["starts"] = std::move(starts);
  j["evaluations"] = r.evaluations.size();  // with those a resumed search took from its state
  j["runs"] = runs;                         // coupled runs by this process
  io::WriteFileAtomically(out / "summary.json", j.dump(2) + "\n");
  fs::remove(out / kStateFile);  // complete: nothing to resume

  fmt::print("\n  start | μ found | level (dB(A)) | gap (dB) | evaluations | stop\n");
  for (const auto& s : r.starts)
    fmt::print("  {:5g} | {:7.4f} | {:13.2f} | {:+8.2f} | {:11} | {}\n", s.start, s.best.friction,
               s.best.level_dB, s.best.gap_dB, s.evaluations, s.stop_reason);
  fmt::print(
      "\n{} evaluations ({} coupled runs now); wrote {}/friction_calibration.csv, summary.json, "
      "friction_calibration.svg\n",
      r.evaluations.size(), runs, out.string());
  if (!r.matched) {
    fmt::print(
        "no friction in [{:g}, {:g}] matches {:.1f} dB(A) within {:g} dB: the closest is μ = "
        "{:.4f} at {:.2f} dB(A) ({:+.2f} dB)\n",
        a.search.lower, a.search.upper, a.measured_dBA, a.search.tolerance_dB, r.best.friction,
        r.best.level_dB, r.best.gap_dB);
    return 1;
  }
  if (r.matched_upper > r.matched_lower)
    fmt::print("the evaluated frictions that match within {2:g} dB span {0:.4f} to {1:.4f}\n",
               r.matched_lower, r.matched_upper, a.search.tolerance_dB);
  fmt::print("effective friction: μ = {:.4f} ({:.2f} dB(A), {:+.2f} dB from the measured)\n",
             r.best.friction, r.best.level_dB, r.best.gap_dB);
  return 0;
}

}  // namespace

Runner AddCalibrateFrictionSubcommand(CLI::App& calibrate) {
  auto* cmd = calibrate.add_subcommand(
      "friction",
      "The effective friction coefficient (thesis §6.3, Fig 6.5): the μ at which the case's\n"
      "simulated overall level (dB(A) over the case's band at --microphone, without the\n"
      "element-passing tones of the tire mesh) matches a measured one within --tolerance-dB,\n"
      "searched from each of --starts by a bracketing 1-D search (calibrate/friction_search.hpp).\n"
      "One coupled run (`tpn run`'s) per evaluation. Writes friction_calibration.csv (every\n"
      "evaluation), summary.json and friction_calibration.svg. Exit status 1 when no friction\n"
      "within the bounds matches.");
  auto a = std::make_shared<FrictionArgs>();
  cmd->add_option("--case", a->case_file, "Case on the road (its friction is the one searched)")
      ->required();
  cmd->add_option("--measured-dBA", a->measured_dBA, "Measured overall level, dB(A)")->required();
  cmd->add_option("--starts", a->search.starts, "Initial frictions, comma-separated")
      ->delimiter(',')
      ->capture_default_str();
  cmd->add_option("--tolerance-dB", a->search.tolerance_dB,
                  "Accepted |simulated − measured| (thesis §6.3: 3 dB)")
      ->capture_default_str();
  cmd->add_option("--lower", a->search.lower, "Lowest friction searched")->capture_default_str();
  cmd->add_option("--upper", a->search.upper, "Highest friction searched")->capture_default_str();
  cmd->add_option("--max-evaluations", a->search.max_evaluations_per_start,
                  "Evaluations per start, the start included")
      ->capture_default_str();
  cmd->add_option("--microphone", a->level.microphone, "Microphone of the case compared")
      ->capture_default_str();
  cmd->add_option("--preset", a->preset, "Mesh preset, overriding the case: quick or standard");
  cmd->add_option("--structure-settle-revolutions", a->level.structure_settle_revolutions,
                  "Revolutions the structure rolls alone (default: the case's)");
  cmd->add_option("--settle-revolutions", a->level.settle_revolutions,
                  "Revolutions with the air before recording (default: the case's)");
  cmd->add_option("--revolutions", a->level.revolutions,
                  "Revolutions recorded (default: the case's)");
  cmd->add_flag("--resume", a->resume,
                "Reuse the levels an interrupted search computed in --out (same case, preset, "
                "microphone and revolutions; the measured level, starts and tolerance may differ)");
  cmd->add_option("--threads", a->threads, "Worker threads (0: all cores)")->capture_default_str();
  cmd->add_option("--out", a->out, "Output folder (default: results/<case name>_friction/)");
  cmd->footer(
      "Example (the thesis's 70 km/h, 3000 N point against a measured 88.2 dB(A)):\n"
      "  tpn calibrate friction --case data/cases/standard_70kmh.toml --measured-dBA 88.2");
  return [a]() { return RunFriction(*a); };
}

}  // namespace tpn::cli
