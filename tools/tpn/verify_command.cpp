// `tpn verify acoustics|coupling [--preset quick|standard] [--only CASE,…] [--out DIR]`: the air
// solver's verification cases (fluid/verification.hpp, fluid/verification_radiation.hpp,
// fluid/les.hpp) or the coupling's (fsi/verification_piston.hpp) against their analytic
// references, so that a user can check them on their own machine. Prints one row per check
// (computed, reference, error, tolerance, ok) and writes verify_<what>.csv and summary.json. Exit
// status 0 if every check passes, 1 if any fails, 2 for bad options (nothing run, nothing written).
//
// The tolerances are those of tests/verification/fluid and tests/unit/fluid/les_test.cpp (issue
// 5 and the radiation issue); quick runs the tests' sizes, standard finer grids of the same
// physics.
#include <fmt/format.h>

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <nlohmann/json.hpp>
#include <numbers>
#include <string>
#include <utility>
#include <vector>

#include "cli_options.hpp"
#include "commands.hpp"
#include "core/timing.hpp"
#include "fluid/les.hpp"
#include "fluid/verification.hpp"
#include "fluid/verification_radiation.hpp"
#include "fsi/verification_piston.hpp"
#include "io/atomic_file.hpp"
#include "io/csv_writer.hpp"
#include "tpn_version.hpp"

namespace tpn::cli {
namespace {

struct VerifyArgs {
  std::string what;
  std::string preset = "quick";
  std::vector<std::string> only;
  std::string out;
};

// How a row's error is compared with its tolerance.
enum class Bound {
  kAbsolute,  // |error| ≤ tolerance
  kUpper,     // error ≤ tolerance (a quantity whose reference is 0, e.g. an echo)
  kLower,     // error > −tolerance (an observed order against the design order)
};

struct Row {
  std::string case_name;
  std::string quantity;
  double computed = 0;
  double reference = 0;
  double error = 0;
  std::string error_unit;  // "%", "dB", "" (dimensionless) or the quantity's unit
  double tolerance = 0;
  Bound bound = Bound::kAbsolute;
  bool passed = false;
};

Row Check(std::string case_name, std::string quantity, double computed, double reference,
          double error, std::string unit, double tolerance, Bound bound = Bound::kAbsolute) {
  bool passed = false;
  switch (bound) {
    case Bound::kAbsolute:
      passed = std::abs(error) <= tolerance;
      break;
    case Bound::kUpper:
      passed = error <= tolerance;
      break;
    case Bound::kLower:
      passed = error > -tolerance;
      break;
  }
  return {std::move(case_name), std::move(quantity), computed, reference, error,
          std::move(unit),      tolerance,           bound,    passed};
}

double Percent(double computed, double reference) {
  return 100.0 * (computed - reference) / reference;
}

struct Preset {
  std::string name;
  std::vector<double> pulse_ppw;
  double sphere_ppw = 0;
  fluid::VerificationSize monopole_size = fluid::VerificationSize::kQuick;
  int taylor_green_cells = 0;
};

Preset MakePreset(const std::string& name) {
  if (name == "quick") return {name, {10.0, 20.0}, 10.0, fluid::VerificationSize::kQuick, 32};
  if (name == "standard")
    return {name, {10.0, 20.0, 28.0}, 14.0, fluid::VerificationSize::kStandard, 64};
  throw OptionError("--preset", name, "unknown verification preset", "quick or standard");
}

// One verification case: its --only name, the progress line's description and the run.
struct Case {
  const char* key;
  std::string description;
  std::function<std::vector<Row>()> run;
};

std::vector<Row> PulseRows(const Preset& p) {
  // Issue 5: peak error ≤ 2 % after 0.3 m at 10 cells per wavelength (and finer); observed L2
  // order of the design order 4 between the last two levels (order + 0.3 > 4).
  const fluid::PulseConvergence conv =
      fluid::RunTamPulseConvergence(fluid::PulseCase{}, p.pulse_ppw);
  std::vector<Row> rows;
  for (const auto& l : conv.levels)
    rows.push_back(Check("Tam pulse",
                         fmt::format("peak after 0.3 m, {:g} ppw", l.cells_per_wavelength),
                         l.peak_computed_Pa, l.peak_analytic_Pa, 100.0 * l.peak_error, "%", 2.0));
  const auto n = conv.levels.size();
  rows.push_back(
      Check("Tam pulse",
            fmt::format("L2 order, {:g}->{:g} ppw", conv.levels[n - 2].cells_per_wavelength,
                        conv.levels[n - 1].cells_per_wavelength),
            conv.observed_order, 4.0, conv.observed_order - 4.0, "", 0.3, Bound::kLower));
  return rows;
}

std::vector<Row> SpongeRows() {
  // Radiation issue: the pulse leaving the domain returns with ≤ 3 % of its amplitude; the
  // direct passage within 5 % of the analytic peak (the receiver's trilinear interpolation loses
  // up to (kh)²/8 ≈ 5 % at 10 cells per wavelength).
  const fluid::SpongeResult r = fluid::RunSpongeAbsorption(fluid::SpongeCase{});
  return {Check("sponge exterior", "incident peak at 0.15 m (Pa)", r.incident_Pa,
                r.incident_analytic_Pa, Percent(r.incident_Pa, r.incident_analytic_Pa), "%", 5.0),
          Check("sponge exterior", "returned/incident", r.ratio, 0.0, 100.0 * r.ratio, "%", 3.0,
                Bound::kUpper)};
}

std::vector<Row> MonopoleRows(const Preset& p) {
  // Radiation issue: direct + image source above the rigid ground within 1 dB at each receiver
  // and tone.
  fluid::GroundMonopoleCase c;
  c.size = p.monopole_size;
  const fluid::GroundMonopoleResult r = fluid::RunGroundMonopole(c);
  std::vector<Row> rows;
  for (const auto& t : r.tones) {
    const Eigen::Vector3d& x = c.receivers_m[static_cast<std::size_t>(t.receiver)];
    const double azimuth_deg = std::atan2(x.y(), x.x()) * 180.0 / std::numbers::pi;
    rows.push_back(Check("ground monopole",
                         fmt::format("|p| {:.2f} m {:.0f} deg, {:g} Hz (Pa)",
                                     std::hypot(x.x(), x.y()), azimuth_deg, t.frequency_Hz),
                         t.computed_Pa, t.analytic_Pa, t.level_difference_dB, "dB", 1.0));
  }
  return rows;
}

std::vector<Row> SphereRows(const Preset& p) {
  // Issue 5: the pulsating sphere's field within 1 dB from 500 to 2500 Hz.
  fluid::SphereCase c;
  c.cells_per_wavelength = p.sphere_ppw;
  const fluid::SphereResult r = fluid::RunPulsatingSphere(c);
  std::vector<Row> rows;
  for (const auto& t : r.tones)
    rows.push_back(Check("pulsating sphere",
                         fmt::format("|p| at 0.2 m, {:g} Hz (Pa)", t.frequency_Hz), t.computed_Pa,
                         t.analytic_Pa, t.difference_dB, "dB", 1.0));
  return rows;
}

std::vector<Row> TaylorGreenRows(const Preset& p) {
  // Issue 5: the kinetic energy decay within 2 % of e^{−4νt/L²} (Re = 10, Mach 0.05, C = 0.10).
  fluid::TaylorGreenCase c;
  c.cells = p.taylor_green_cells;
  const fluid::TaylorGreenResult r = fluid::RunTaylorGreen(c);
  return {Check("Taylor-Green vortex", fmt::format("E/E0 after 1 e-fold, {} cells", c.cells),
                r.energy_ratio_computed, r.energy_ratio_analytic, 100.0 * r.relative_error, "%",
                2.0)};
}

std::vector<Row> SmagorinskyRows() {
  // Issue 5: the sub-grid viscosity is exactly zero for a uniform flow and a rigid rotation.
  Eigen::Matrix3d rotation;  // U = ω × x, ω = (1, −2, 3) rad/s: ∇U antisymmetric
  rotation << 0, -3, -2, 3, 0, -1, 2, 1, 0;
  const double uniform = fluid::SmagorinskyViscosity(1.2, 0.1, 0.01, 1e9, Eigen::Matrix3d::Zero());
  const double rigid = fluid::SmagorinskyViscosity(1.2, 0.1, 0.01, 1e9, 1000.0 * rotation);
  return {Check("Smagorinsky", "mu_t, uniform flow (Pa s)", uniform, 0.0, uniform, "Pa s", 0.0),
          Check("Smagorinsky", "mu_t, rigid rotation (Pa s)", rigid, 0.0, rigid, "Pa s", 0.0)};
}

// The partitioned coupling (fsi/coupling.hpp) on the piston closing an anechoic air tube, against
// the radiation-damped oscillator m ẍ + ρ0 c ẋ + k x = 0 (fsi/verification_piston.hpp).
std::vector<Row> PistonRows(const Preset& p) {
  // Issue 6's coupling suite. Air of Table 4.2, f0 = 500 Hz, ζ = 0.1, four periods; the thesis's
  // tolerances (0.1 %, 15 iterations): max |x − x_exact| ≤ 1 % of x0 at 40 cells per wavelength.
  fsi::PistonAirOptions o;
  o.cells_per_wavelength = p.name == "quick" ? 40.0 : 80.0;
  const fsi::PistonAirResult r = fsi::SolvePistonAir(o);
  return {Check("piston-air tube",
                fmt::format("max |x - x_exact| / x0, {:g} cells per wavelength",
                            o.cells_per_wavelength),
                r.max_error_relative, 0.0, 100.0 * r.max_error_relative, "%", 1.0, Bound::kUpper),
          Check("piston-air tube", "steps not converged in 15 iterations",
                static_cast<double>(r.coupling.not_converged), 0.0,
                static_cast<double>(r.coupling.not_converged), "", 0.0, Bound::kUpper)};
}

std::vector<Row> PistonOrderRows() {
  // Design order 2 (leapfrog air, trapezoidal piston, second-order face pressure) at fixed
  // Courant number, from 40 to 80 cells per wavelength with tight coupling tolerances; accepted
  // above 1.7 (order + 0.3 > 2).
  const auto error = [](double ppw) {
    fsi::PistonAirOptions o;
    o.cells_per_wavelength = ppw;
    o.coupling.stress_tolerance = 1e-10;
    o.coupling.displacement_tolerance = 1e-10;
    o.coupling.max_iterations = 50;
    return fsi::SolvePistonAir(o).max_error_relative;
  };
  const double order = std::log2(error(40.0) / error(80.0));
  return {Check("piston-air tube", "observed order, 40 -> 80 cells per wavelength", order, 2.0,
                order - 2.0, "", 0.3, Bound::kLower)};
}

std::vector<Row> AccelerationRows() {
  // The accelerations change how the fixed point is reached, not where it is: plain, Aitken and
  // IQN-ILS iteration to 1e-10 give the same motion (reference: plain iteration; tolerance
  // 1e-6 of x0, far above the 1e-10 tolerances' effect).
  fsi::PistonAirOptions o;
  o.coupling.stress_tolerance = 1e-10;
  o.coupling.displacement_tolerance = 1e-10;
  o.coupling.max_iterations = 50;
  std::vector<Row> rows;
  o.coupling.acceleration = fsi::Acceleration::kNone;
  const fsi::PistonAirResult plain = fsi::SolvePistonAir(o);
  for (const auto& [name, a] : {std::pair{"Aitken", fsi::Acceleration::kAitken},
                                std::pair{"IQN-ILS", fsi::Acceleration::kIqnIls}}) {
    o.coupling.acceleration = a;
    const fsi::PistonAirResult r = fsi::SolvePistonAir(o);
    double worst = 0.0;
    for (std::size_t s = 0; s < plain.displacement_m.size(); ++s)
      worst = std::max(worst, std::abs(r.displacement_m[s] - plain.displacement_m[s]));
    worst /= o.initial_displacement_m;
    rows.push_back(
        Check("piston-air tube",
              fmt::format("{} vs plain iteration, max |dx| / x0 (mean {:.2f} iterations)", name,
                          r.coupling.MeanIterations()),
              worst, 0.0, worst, "", 1e-6, Bound::kUpper));
  }
  return rows;
}

std::vector<Case> CouplingCases(const Preset& p) {
  return {
      {"piston",
       fmt::format("piston closing an air tube, {} cells per wavelength",
                   p.name == "quick" ? 40 : 80),
       [p] { return PistonRows(p); }},
      {"piston-order", "piston-air tube, observed order (40, 80 cells per wavelength)",
       PistonOrderRows},
      {"accelerations", "piston-air tube, plain vs Aitken vs IQN-ILS iteration", AccelerationRows},
  };
}

std::vector<Case> AllCases(const Preset& p) {
  const auto ppw = [](const std::vector<double>& v) {
    std::string s;
    for (double x : v) s += fmt::format("{}{:g}", s.empty() ? "" : ", ", x);
    return s;
  };
  return {
      {"pulse", fmt::format("Tam pulse, {} cells per wavelength", ppw(p.pulse_ppw)),
       [p] { return PulseRows(p); }},
      {"sponge", "sponge exterior, Tam pulse's echo at 10 cells per wavelength", SpongeRows},
      {"ground-monopole",
       fmt::format("monopole above the rigid ground, {} cells per wavelength",
                   p.monopole_size == fluid::VerificationSize::kQuick ? 8 : 14),
       [p] { return MonopoleRows(p); }},
      {"sphere", fmt::format("pulsating sphere, {:g} cells per wavelength", p.sphere_ppw),
       [p] { return SphereRows(p); }},
      {"taylor-green", fmt::format("Taylor-Green vortex, {} cells", p.taylor_green_cells),
       [p] { return TaylorGreenRows(p); }},
      {"smagorinsky", "Smagorinsky viscosity of a uniform flow and a rigid rotation",
       SmagorinskyRows},
  };
}

// The cases named by --only (all when empty), in the order of AllCases.
std::vector<Case> SelectCases(std::vector<Case> all, const std::vector<std::string>& only) {
  std::string accepted;
  for (const auto& c : all) accepted += fmt::format("{}{}", accepted.empty() ? "" : ", ", c.key);
  for (const auto& name : only)
    if (std::none_of(all.begin(), all.end(), [&](const Case& c) { return name == c.key; }))
      throw OptionError("--only", name, "unknown verification case", accepted);
  if (only.empty()) return all;
  std::erase_if(
      all, [&](const Case& c) { return std::find(only.begin(), only.end(), c.key) == only.end(); });
  return all;
}

std::string ErrorText(const Row& r) {
  if (r.error_unit == "%" || r.error_unit == "dB")
    return fmt::format("{:+.2f} {}", r.error, r.error_unit);
  if (r.error_unit.empty()) return fmt::format("{:+.3f}", r.error);
  return fmt::format("{:.3g} {}", r.error, r.error_unit);
}

std::string ToleranceText(const Row& r) {
  const std::string unit = r.error_unit.empty() ? "" : " " + r.error_unit;
  switch (r.bound) {
    case Bound::kAbsolute:
      return fmt::format("{:g}{}", r.tolerance, unit);
    case Bound::kUpper:
      return fmt::format("<= {:g}{}", r.tolerance, unit);
    case Bound::kLower:
      return fmt::format("> -{:g}{}", r.tolerance, unit);
  }
  return "";
}

const char* BoundText(Bound b) {
  switch (b) {
    case Bound::kAbsolute:
      return "|error| <= tolerance";
    case Bound::kUpper:
      return "error <= tolerance";
    case Bound::kLower:
      return "error > -tolerance";
  }
  return "";
}

void PrintTable(const std::vector<Row>& rows) {
  fmt::print("\n{:<20} {:<34} {:>12} {:>12} {:>10}  {:<10} {}\n", "case", "quantity", "computed",
             "reference", "error", "tolerance", "ok");
  for (const auto& r : rows)
    fmt::print("{:<20} {:<34} {:>12.6g} {:>12.6g} {:>10}  {:<10} {}\n", r.case_name, r.quantity,
               r.computed, r.reference, ErrorText(r), ToleranceText(r), r.passed ? "yes" : "NO");
}

std::string RowsCsv(const std::vector<Row>& rows) {
  std::vector<std::vector<std::string>> cells;
  for (const auto& r : rows)
    cells.push_back({r.case_name, r.quantity, fmt::format("{:.9g}", r.computed),
                     fmt::format("{:.9g}", r.reference), fmt::format("{:.6g}", r.error),
                     r.error_unit, fmt::format("{:g}", r.tolerance), r.passed ? "true" : "false"});
  return io::FormatCsv(
      {"case", "quantity", "computed", "reference", "error", "error_unit", "tolerance", "passed"},
      cells);
}

int RunVerifyCommand(const VerifyArgs& args) {
  const auto t0 = core::Clock::now();
  if (args.what != "acoustics" && args.what != "coupling")
    throw OptionError("WHAT", args.what, "nothing to verify by that name", "acoustics, coupling");
  const Preset preset = MakePreset(args.preset);
  const std::vector<Case> cases =
      SelectCases(args.what == "acoustics" ? AllCases(preset) : CouplingCases(preset), args.only);
  const std::string table = "verify_" + args.what;
  const std::filesystem::path out =
      args.out.empty() ? std::filesystem::path("results") / table : std::filesystem::path(args.out);
  io::CreateOutputDirectory(out);  // before the runs: a bad folder fails in a second, not later

  fmt::print("tpn verify {}, preset {}: {} case{}\n", args.what, preset.name, cases.size(),
             cases.size() == 1 ? "" : "s");
  std::vector<Row> rows;
  nlohmann::json case_times = nlohmann::json::array();
  for (std::size_t n = 0; n < cases.size(); ++n) {
    fmt::print("[{}/{}] {} …\n", n + 1, cases.size(), cases[n].description);
    std::fflush(stdout);
    const auto start = core::Clock::now();
    const std::vector<Row> case_rows = cases[n].run();
    const double seconds = core::SecondsSince(start);
    const bool ok =
        std::all_of(case_rows.begin(), case_rows.end(), [](const Row& r) { return r.passed; });
    fmt::print("      {:.1f} s, {}\n", seconds, ok ? "passed" : "FAILED");
    std::fflush(stdout);
    case_times.push_back({{"case", cases[n].key},
                          {"description", cases[n].description},
                          {"seconds", seconds},
                          {"passed", ok}});
    rows.insert(rows.end(), case_rows.begin(), case_rows.end());
  }
  const double total_s = core::SecondsSince(t0);
  const auto failed =
      std::count_if(rows.begin(), rows.end(), [](const Row& r) { return !r.passed; });

  nlohmann::json j;
  j["tpn_version"] = kVersion;
  j["preset"] = preset.name;
  j["cases"] = std::move(case_times);
  nlohmann::json jrows = nlohmann::json::array();
  for (const auto& r : rows)
    jrows.push_back({{"case", r.case_name},
                     {"quantity", r.quantity},
                     {"computed", r.computed},
                     {"reference", r.reference},
                     {"error", r.error},
                     {"error_unit", r.error_unit},
                     {"tolerance", r.tolerance},
                     {"check", BoundText(r.bound)},
                     {"passed", r.passed}});
  j["rows"] = std::move(jrows);
  j["passed"] = failed == 0;
  j["total_seconds"] = total_s;
  io::WriteFileAtomically(out / (table + ".csv"), RowsCsv(rows));
  io::WriteFileAtomically(out / "summary.json", j.dump(2) + "\n");

  PrintTable(rows);
  fmt::print("\n{} of {} checks passed in {:.1f} s; wrote {}/{}.csv, summary.json\n",
             rows.size() - static_cast<std::size_t>(failed), rows.size(), total_s, out.string(),
             table);
  return failed == 0 ? 0 : 1;
}

}  // namespace

Runner AddVerifyCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "verify",
      "Runs the solver's verification cases against analytic references and prints computed,\n"
      "reference, error and tolerance per check. `tpn verify acoustics`: the air solver (Tam's\n"
      "pulse and its order, the sponge's echo, a monopole above the rigid ground, a pulsating\n"
      "sphere, the Taylor-Green vortex, the Smagorinsky model). `tpn verify coupling`: the\n"
      "partitioned coupling of Eq 4.14-4.20 on a piston closing an anechoic air tube (error,\n"
      "order, the accelerations). Writes verify_<what>.csv and summary.json. Exit status 0 if\n"
      "every check passes, 1 if any fails, 2 for bad options.");
  auto a = std::make_shared<VerifyArgs>();
  cmd->add_option("WHAT", a->what, "What to verify: acoustics or coupling")->required();
  cmd->add_option("--preset", a->preset,
                  "quick (the test suite's sizes, ≈ 10 s on 2 cores) or standard (finer, ≈ 1 min)");
  cmd->add_option("--only", a->only,
                  "Run only these cases (comma-separated). acoustics: pulse, sponge, "
                  "ground-monopole, sphere, taylor-green, smagorinsky; coupling: piston, "
                  "piston-order, accelerations")
      ->delimiter(',');
  cmd->add_option("--out", a->out, "Output folder (default: results/verify_<what>/)");
  return [a]() { return RunVerifyCommand(*a); };
}

}  // namespace tpn::cli
