// `tpn calibrate stiffness --footprints FILE.csv`: the tire's stiffness constants fitted to
// measured footprints (issue 7; calibrate/stiffness_calibration.hpp), with per-generation and
// per-iteration progress, resumable from the last completed generation (--resume), and under
// the output folder calibrated_tire.toml (a drop-in for data/tires/), calibration.csv (the
// history), comparison.csv (the Table 3.4-style comparison), summary.json and
// calibration_report.html.
#include <fmt/format.h>

#include <Eigen/SVD>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "calibrate/measured_footprints.hpp"
#include "calibrate/refine.hpp"
#include "calibrate/stiffness_calibration.hpp"
#include "calibration_report.hpp"
#include "cli_options.hpp"
#include "commands.hpp"
#include "contact/rolling.hpp"
#include "core/case.hpp"
#include "core/tire_file.hpp"
#include "io/atomic_file.hpp"
#include "io/csv_writer.hpp"
#include "tpn_version.hpp"

namespace tpn::cli {
namespace {

namespace fs = std::filesystem;
using calibrate::StiffnessCalibrationResult;

struct StiffnessArgs {
  std::string footprints;
  std::string case_file = TPN_DEFAULT_CALIBRATION_CASE;
  std::string expected = TPN_DEFAULT_EXPECTED_TIRE;
  std::string preset = "standard";
  std::string search_preset = "auto";
  double patch_grading = 0.6;
  std::string method = "ga+ipopt";
  std::string objective = "minimax";
  unsigned seed = 1;
  int population = calibrate::GeneticOptions{}.population;
  int max_generations = calibrate::GeneticOptions{}.max_generations;
  double fluctuation = calibrate::GeneticOptions{}.fluctuation;
  int window = calibrate::GeneticOptions{}.window;
  int max_iterations = calibrate::RefineOptions{}.max_iterations;
  bool thicknesses = false;
  bool density = false;
  bool profile = false;
  bool resume = false;
  bool sensitivity = true;
  int threads = 0;
  std::string out;
};

const char* kStateFile = "ga_state.json";

// What a resumed search must have been started with: the inputs that change its course.
std::string InputsKey(const StiffnessArgs& a, const std::vector<calibrate::MeasuredFootprint>& m) {
  std::string key = fmt::format("{}|{}|{}|{}|{}|{:g}|{}|{}|{}|{}|{}|{:g}|{}|{}|{}|{}", a.case_file,
                                a.expected, a.preset, a.search_preset, a.method, a.patch_grading,
                                a.objective, a.seed, a.population, a.max_generations, a.window,
                                a.fluctuation, a.thicknesses, a.density, a.profile, kVersion);
  for (const auto& f : m) {
    key +=
        fmt::format("|{:.17g},{:.17g},{:.17g},{:.17g}", f.load_N, f.length_m, f.width_m, f.area_m2);
  }
  return key;
}

nlohmann::json StateJson(const std::string& key, const calibrate::GeneticState& s,
                         const std::vector<calibrate::GenerationRecord>& history) {
  nlohmann::json j;
  j["inputs"] = key;
  j["generation"] = s.generation;
  j["evaluations"] = s.evaluations;
  j["x"] = s.x;
  j["f"] = s.f;
  nlohmann::json h = nlohmann::json::array();
  for (const auto& r : history) {
    h.push_back({{"generation", r.generation},
                 {"evaluations", r.evaluations},
                 {"best", r.best},
                 {"median", r.median},
                 {"best_x", r.best_x},
                 {"fluctuation", std::isfinite(r.fluctuation) ? r.fluctuation : -1.0},
                 {"failures", r.failures},
                 {"lookup_misses", r.lookup_misses},
                 {"seconds", r.seconds}});
  }
  j["history"] = std::move(h);
  return j;
}

struct Resume {
  calibrate::GeneticState state;
  std::vector<calibrate::GenerationRecord> history;
};

// The state of an interrupted search in `dir`, if it was started with the same inputs.
std::optional<Resume> ReadState(const fs::path& dir, const std::string& key) {
  const fs::path file = dir / kStateFile;
  if (!fs::exists(file)) return std::nullopt;
  nlohmann::json j;
  try {
    std::ifstream in(file);
    j = nlohmann::json::parse(in);
  } catch (const std::exception& e) {
    core::InputErrorInfo info;
    info.file = file.string();
    info.problem = fmt::format("unreadable checkpoint ({})", e.what());
    info.accepted = "a ga_state.json written by tpn calibrate stiffness; delete it to start over";
    throw core::InputError(info);
  }
  if (j.value("inputs", std::string()) != key) {
    core::InputErrorInfo info;
    info.file = file.string();
    info.problem = "the checkpoint was written by a calibration with other inputs";
    info.accepted = "--resume with the options and files of the interrupted run, or another --out";
    throw core::InputError(info);
  }
  Resume r;
  r.state.generation = j.at("generation").get<int>();
  r.state.evaluations = j.at("evaluations").get<long>();
  r.state.x = j.at("x").get<std::vector<std::vector<double>>>();
  r.state.f = j.at("f").get<std::vector<double>>();
  for (const auto& h : j.at("history")) {
    calibrate::GenerationRecord g;
    g.generation = h.at("generation").get<int>();
    g.evaluations = h.at("evaluations").get<long>();
    g.best = h.at("best").get<double>();
    g.median = h.at("median").get<double>();
    g.best_x = h.at("best_x").get<std::vector<double>>();
    const double f = h.at("fluctuation").get<double>();
    g.fluctuation = f < 0.0 ? std::numeric_limits<double>::infinity() : f;
    g.failures = h.at("failures").get<int>();
    g.lookup_misses = h.at("lookup_misses").get<int>();
    g.seconds = h.at("seconds").get<double>();
    r.history.push_back(std::move(g));
  }
  return r;
}

std::string HistoryCsv(const StiffnessCalibrationResult& r) {
  std::vector<std::string> header{"stage",       "iteration", "evaluations", "worst_error_percent",
                                  "sum_squares", "seconds"};
  for (const auto& p : r.parameters) header.push_back(p.Name());
  std::vector<std::vector<std::string>> rows;
  for (const auto& h : r.history) {
    std::vector<std::string> row{h.stage,
                                 std::to_string(h.iteration),
                                 std::to_string(h.evaluations),
                                 fmt::format("{:.4f}", 100.0 * h.worst),
                                 fmt::format("{:.6g}", h.sum_squares),
                                 fmt::format("{:.2f}", h.seconds)};
    for (std::size_t i = 0; i < r.parameters.size(); ++i) {
      row.push_back(fmt::format("{:.6g}", r.parameters[i].FileValue(h.x[i])));
    }
    rows.push_back(std::move(row));
  }
  return io::FormatCsv(header, rows);
}

std::string ComparisonCsv(const StiffnessCalibrationResult& r) {
  std::vector<std::vector<std::string>> rows;
  for (std::size_t k = 0; k < r.measured.size(); ++k) {
    const auto& m = r.measured[k];
    const auto& s = r.best.footprints[k];
    const double* e = &r.best.residuals[3 * k];
    rows.push_back({fmt::format("{:g}", m.load_N), fmt::format("{:.1f}", m.length_m * 1e3),
                    fmt::format("{:.1f}", s.length_m * 1e3), fmt::format("{:.2f}", 100 * e[2]),
                    fmt::format("{:.1f}", m.width_m * 1e3), fmt::format("{:.1f}", s.width_m * 1e3),
                    fmt::format("{:.2f}", 100 * e[1]), fmt::format("{:.0f}", m.area_m2 * 1e6),
                    fmt::format("{:.0f}", s.area_m2 * 1e6), fmt::format("{:.2f}", 100 * e[0])});
  }
  return io::FormatCsv(
      {"load_N", "length_measured_mm", "length_simulated_mm", "length_error_percent",
       "width_measured_mm", "width_simulated_mm", "width_error_percent", "area_measured_mm2",
       "area_simulated_mm2", "sqrt_area_error_percent"},
      rows);
}

void PrintComparison(const StiffnessCalibrationResult& r) {
  fmt::print(
      "\n  load (N) | length (mm): measured simulated error | width (mm): measured simulated "
      "error | area (mm²): measured simulated error(√A)\n");
  for (std::size_t k = 0; k < r.measured.size(); ++k) {
    const auto& m = r.measured[k];
    const auto& s = r.best.footprints[k];
    const double* e = &r.best.residuals[3 * k];
    fmt::print(
        "  {:8.0f} | {:8.1f} {:9.1f} {:+6.1f} % | {:8.1f} {:9.1f} {:+6.1f} % | {:8.0f} "
        "{:9.0f} {:+6.1f} %\n",
        m.load_N, m.length_m * 1e3, s.length_m * 1e3, 100 * e[2], m.width_m * 1e3, s.width_m * 1e3,
        100 * e[1], m.area_m2 * 1e6, s.area_m2 * 1e6, 100 * e[0]);
  }
  fmt::print("\n  parameter                    expected   calibrated\n");
  for (std::size_t i = 0; i < r.parameters.size(); ++i) {
    const auto& p = r.parameters[i];
    fmt::print("  {:<26} {:10.4g} {:12.4g}\n", p.Name(), p.FileValue(1.0),
               p.FileValue(r.best.x[i]));
  }
  fmt::print("\nworst relative error: {:.1f} %\n", 100.0 * r.best.Worst());
}

int RunStiffness(const StiffnessArgs& a) {
  const auto limit = ThreadLimit(a.threads);
  core::Case c = core::LoadCase(a.case_file);
  ApplyPresetOption(a.preset, c.mesh);
  if (!(a.patch_grading >= 0.0 && a.patch_grading < 0.9)) {
    throw OptionError("--patch-grading", fmt::format("{:g}", a.patch_grading), "out of range",
                      "0 (uniform) to 0.9");
  }
  c.mesh.patch_grading = a.patch_grading;
  const core::TireSpec expected = core::LoadTireFile(a.expected);
  const auto measured = calibrate::ReadMeasuredFootprints(a.footprints);

  calibrate::StiffnessCalibrationOptions o;
  const auto method = calibrate::ParseMethod(a.method);
  if (!method)
    throw OptionError("--method", a.method, "unknown method", "ga, ceres, ipopt or ga+ipopt");
  o.method = *method;
  if (a.objective == "minimax") {
    o.objective = calibrate::ObjectiveKind::kMinimax;
  } else if (a.objective == "least-squares") {
    o.objective = calibrate::ObjectiveKind::kLeastSquares;
  } else {
    throw OptionError("--objective", a.objective, "unknown objective", "minimax or least-squares");
  }
  o.parameters.thicknesses = a.thicknesses;
  o.parameters.density = a.density;
  o.parameters.profile = a.profile;
  o.genetic.seed = a.seed;
  o.genetic.population = a.population;
  o.genetic.max_generations = a.max_generations;
  o.genetic.fluctuation = a.fluctuation;
  o.genetic.window = a.window;
  o.refine.max_iterations = a.max_iterations;
  std::string why;
  if (!o.genetic.IsValid(&why)) throw OptionError("genetic search", "", why, "see --help");
  if (!o.refine.IsValid(&why)) throw OptionError("refinement", "", why, "see --help");
  if (a.search_preset == "auto") {
    if (c.mesh.preset != core::MeshPreset::kQuick) {
      core::MeshSpec quick = c.mesh;
      ApplyPresetOption("quick", quick);  // graded as the answer's mesh
      o.search_mesh = quick;
    }
  } else if (a.search_preset != "none") {
    core::MeshSpec search = c.mesh;
    ApplyPresetOption(a.search_preset, search);
    o.search_mesh = search;
  }

  const fs::path out = a.out.empty() ? fs::path("results") / "calibration" : fs::path(a.out);
  io::CreateOutputDirectory(out);
  const std::string key = InputsKey(a, measured);
  std::optional<Resume> resumed;
  if (a.resume) {
    resumed = ReadState(out, key);
    if (resumed) {
      fmt::print("resuming the genetic search after generation {} ({} evaluations)\n",
                 resumed->state.generation, resumed->state.evaluations);
    } else {
      fmt::print("no checkpoint in {}: starting afresh\n", out.string());
    }
  }
  fmt::print("{}: calibrating {} constants of the {} tire against {} footprints ({}), {} mesh{}\n",
             a.case_file, calibrate::StiffnessParameters(expected, o.parameters).size(),
             c.tire_spec.name, measured.size(), a.footprints, a.preset,
             o.search_mesh ? ", genetic search on the quick mesh (shifted to this one)" : "");
  fmt::print("method {}; expected constants from {}\n", a.method, a.expected);
  std::fflush(stdout);

  calibrate::CalibrationHooks hooks;
  if (resumed) {
    hooks.resume = &resumed->state;
    hooks.resume_history = resumed->history;
  }
  std::vector<calibrate::GenerationRecord> history = hooks.resume_history;
  hooks.on_generation = [&](const calibrate::GenerationRecord& g,
                            const calibrate::GeneticState& s) {
    history.push_back(g);
    io::WriteFileAtomically(out / kStateFile, StateJson(key, s, history).dump() + "\n");
  };
  hooks.on_record = [&](const calibrate::CalibrationRecord& r) {
    fmt::print("  {:<6} {:>4}  {:6} evaluations  worst error {:6.2f} %  {:7.1f} s\n", r.stage,
               r.iteration, r.evaluations, 100.0 * r.worst, r.seconds);
    std::fflush(stdout);
  };
  const StiffnessCalibrationResult r =
      calibrate::CalibrateStiffness(c, expected, measured, o, hooks);
  if (!r.best.converged) {
    throw core::NumericalError("stiffness calibration: no candidate's footprint converged");
  }

  // Identifiability: the Jacobian's singular values at the answer (which directions the
  // footprints determine).
  nlohmann::ordered_json sensitivity;
  if (a.sensitivity) {
    calibrate::FootprintObjectiveOptions fo;
    fo.footprint.contact = contact::ContactOptionsOf(c);
    const calibrate::FootprintObjective objective(c, measured, r.parameters, fo);
    const Eigen::MatrixXd J = objective.Jacobian(r.best);
    Eigen::JacobiSVD<Eigen::MatrixXd> svd(J, Eigen::ComputeThinV);
    const Eigen::VectorXd sv = svd.singularValues();
    sensitivity["singular_values"] = std::vector<double>(sv.data(), sv.data() + sv.size());
    // Each parameter's share of the directions whose singular value is ≥ 1 % of the largest.
    std::vector<double> determined(r.parameters.size(), 0.0);
    for (Eigen::Index k = 0; k < sv.size(); ++k) {
      if (sv(k) < 1e-2 * sv(0)) continue;
      for (Eigen::Index i = 0; i < svd.matrixV().rows(); ++i) {
        determined[static_cast<std::size_t>(i)] += svd.matrixV()(i, k) * svd.matrixV()(i, k);
      }
    }
    nlohmann::ordered_json per;
    for (std::size_t i = 0; i < r.parameters.size(); ++i)
      per[r.parameters[i].Name()] = determined[i];
    sensitivity["determined_share"] = per;
    sensitivity["rule"] =
        "share of each parameter in the right singular vectors with σ ≥ 1 % of σ_max";
    fmt::print("\n  Jacobian singular values: {:.3g}\n",
               fmt::join(std::vector<double>(sv.data(), sv.data() + sv.size()), ", "));
  }

  core::TireSpec tire = r.tire;
  tire.name = c.tire_spec.name + " (calibrated)";
  tire.description = fmt::format(
      "{}; stiffness calibrated by tpn {} ({}) against {}, worst relative error {:.1f} %",
      c.tire_spec.description, kVersion, a.method, fs::path(a.footprints).filename().string(),
      100.0 * r.best.Worst());
  io::WriteFileAtomically(out / "calibrated_tire.toml",
                          fmt::format("# Written by `tpn calibrate stiffness` (tpn {}).\n{}",
                                      kVersion, core::ResolvedTireText(tire)));
  io::WriteFileAtomically(out / "calibration.csv", HistoryCsv(r));
  io::WriteFileAtomically(out / "comparison.csv", ComparisonCsv(r));

  nlohmann::ordered_json j;
  j["tpn_version"] = kVersion;
  j["command"] = "calibrate stiffness";
  j["case"] = a.case_file;
  j["footprints"] = a.footprints;
  j["expected_tire"] = a.expected;
  j["mesh"] = {{"preset", a.preset},
               {"patch_grading", a.patch_grading},
               {"search", o.search_mesh ? "quick (shifted)" : "same"}};
  j["method"] = a.method;
  j["objective"] = a.objective;
  j["seed"] = a.seed;
  nlohmann::ordered_json params = nlohmann::ordered_json::array();
  for (std::size_t i = 0; i < r.parameters.size(); ++i) {
    const auto& p = r.parameters[i];
    params.push_back({{"name", p.Name()},
                      {"expected", p.FileValue(1.0)},
                      {"lower", p.FileValue(p.lower)},
                      {"upper", p.FileValue(p.upper)},
                      {"calibrated", p.FileValue(r.best.x[i])},
                      {"scaled", r.best.x[i]}});
  }
  j["parameters"] = std::move(params);
  nlohmann::ordered_json fps = nlohmann::ordered_json::array();
  for (std::size_t k = 0; k < r.measured.size(); ++k) {
    const auto& m = r.measured[k];
    const auto& s = r.best.footprints[k];
    fps.push_back({{"load_N", m.load_N},
                   {"measured",
                    {{"length_mm", m.length_m * 1e3},
                     {"width_mm", m.width_m * 1e3},
                     {"area_mm2", m.area_m2 * 1e6}}},
                   {"simulated",
                    {{"length_mm", s.length_m * 1e3},
                     {"width_mm", s.width_m * 1e3},
                     {"area_mm2", s.area_m2 * 1e6}}},
                   {"error_percent",
                    {{"sqrt_area", 100 * r.best.residuals[3 * k]},
                     {"width", 100 * r.best.residuals[3 * k + 1]},
                     {"length", 100 * r.best.residuals[3 * k + 2]}}}});
  }
  j["footprints_compared"] = std::move(fps);
  j["worst_error_percent"] = 100.0 * r.best.Worst();
  j["worst_error_percent_at_expected"] = 100.0 * r.start.Worst();
  j["stop_reasons"] = r.stop_reasons;
  j["evaluations"] = r.evaluations;
  if (a.sensitivity) j["sensitivity"] = sensitivity;
  // Wall-clock times go to their own file: the same inputs and seed give summary.json byte for
  // byte (issue 9), also when the search was killed and resumed.
  const nlohmann::ordered_json timings = {{"total", r.seconds}};
  io::WriteFileAtomically(out / "timings.json", timings.dump(2) + "\n");
  io::WriteFileAtomically(out / "summary.json", j.dump(2) + "\n");
  io::WriteFileAtomically(out / "calibration_report.html", CalibrationReportHtml(r, a.method));
  fs::remove(out / kStateFile);  // complete: nothing to resume

  for (const auto& s : r.stop_reasons) fmt::print("  {}\n", s);
  fmt::print(
      "\n{} footprint evaluations in {:.1f} s; wrote {}/calibrated_tire.toml, "
      "calibration.csv, comparison.csv, summary.json, calibration_report.html\n",
      r.evaluations, r.seconds, out.string());
  PrintComparison(r);
  return 0;
}

}  // namespace

Runner AddCalibrateCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "calibrate",
      "Calibration: tire stiffness from measured footprints (`calibrate stiffness`), effective\n"
      "friction from a measured noise level (`calibrate friction`).");
  cmd->require_subcommand(1);
  auto* st = cmd->add_subcommand(
      "stiffness",
      "The tire's stiffness constants (thesis §3.5: tread and sidewall E circumferential,\n"
      "E cross-section, G, ν) fitted to measured footprints: the minimax of Eq 3.38 (the\n"
      "largest relative error of √area, width and length over the loads) by a genetic search\n"
      "(pagmo sga, Table 3.2: population 80, crossover 0.8, mutation 0.1, initial population\n"
      "±20 % around the expected constants, bounds ±90 %) and/or a gradient refinement (Ceres\n"
      "least squares, when built with it; Ipopt on the epigraph form with Eq 3.4 as constraints).\n"
      "On the standard "
      "mesh the genetic search runs on the quick mesh, shifted by the two meshes' difference at\n"
      "the start (--search-preset). Writes calibrated_tire.toml, calibration.csv,\n"
      "comparison.csv, summary.json and calibration_report.html.");
  auto a = std::make_shared<StiffnessArgs>();
  st->add_option("--footprints", a->footprints,
                 "Measured footprints: CSV with load_N, length_mm, width_mm, area_mm2")
      ->required();
  st->add_option("--case", a->case_file, "Case giving the tire, inflation, friction, pavement")
      ->capture_default_str();
  st->add_option("--expected", a->expected,
                 "Tire file with the expected constants (the search's scale and centre)")
      ->capture_default_str();
  st->add_option("--preset", a->preset, "Mesh of the answer: quick or standard")
      ->capture_default_str();
  st->add_option(
        "--search-preset", a->search_preset,
        "Mesh of the genetic search: auto (quick when --preset is finer), none (the same), "
        "quick")
      ->capture_default_str();
  st->add_option("--patch-grading", a->patch_grading,
                 "Circumferential grading of the answer's mesh towards the patch, 0 to 0.9")
      ->capture_default_str();
  st->add_option("--method", a->method,
                 calibrate::CeresAvailable()
                     ? "ga, ceres, ipopt or ga+ipopt"
                     : "ga, ipopt or ga+ipopt (ceres: this build has no Ceres, TPN_WITH_CERES)")
      ->capture_default_str();
  st->add_option("--objective", a->objective,
                 "Of the genetic search: minimax (Eq 3.38) or least-squares")
      ->capture_default_str();
  st->add_option("--seed", a->seed, "Seed of the genetic search")->capture_default_str();
  st->add_option("--population", a->population, "Population (even, ≥ 4)")->capture_default_str();
  st->add_option("--max-generations", a->max_generations, "Generation limit")
      ->capture_default_str();
  st->add_option("--fluctuation", a->fluctuation,
                 "Stop rule: best improved by less than this fraction over --window generations")
      ->capture_default_str();
  st->add_option("--window", a->window, "Generations of the stop rule")->capture_default_str();
  st->add_option("--max-iterations", a->max_iterations, "Iterations of the refinement")
      ->capture_default_str();
  st->add_flag("--thicknesses", a->thicknesses, "Fit the tread and sidewall thicknesses too");
  st->add_flag("--density", a->density, "Fit the density too (no static footprint depends on it)");
  st->add_flag("--profile", a->profile,
               "Fit the crown radius and the tread width too (±50 %): geometry a tire file may "
               "only assume");
  st->add_flag("--resume", a->resume,
               "Continue the genetic search from the last completed generation in --out");
  st->add_flag("!--no-sensitivity", a->sensitivity,
               "Skip the Jacobian's singular values at the answer");
  st->add_option("--threads", a->threads, "Worker threads (0: all cores)")->capture_default_str();
  st->add_option("--out", a->out, "Output folder (default: results/calibration/)");
  st->footer(
      "Example (Table 3.4):\n"
      "  tpn calibrate stiffness --footprints data/measurements/footprints_table_3_4.csv "
      "--out results/cal\n"
      "  tpn calibrate stiffness --footprints data/measurements/footprints_table_3_4.csv "
      "--preset quick --method ipopt");
  const Runner friction = AddCalibrateFrictionSubcommand(*cmd);
  return [st, a, friction]() -> int {
    if (st->parsed()) return RunStiffness(*a);
    return friction();  // the one other subcommand: require_subcommand(1) parsed it
  };
}

}  // namespace tpn::cli
