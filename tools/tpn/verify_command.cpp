// `tpn verify [all|structure|contact|acoustics|coupling] [--preset quick|standard]
// [--only CASE,…] [--out DIR] [--tire-case CASE]`: the verification suites against their
// references, so that a user can check the solver on their own machine. The suites themselves
// are verify_structure.cpp, verify_contact.cpp and verify_acoustics.cpp (acoustics and coupling);
// this file selects and runs their cases, prints a progress line per case and one row per check
// (computed, reference, error, tolerance, ok), and writes verify_<suite>.csv per suite,
// summary.json and verification_report.html (verification_report.hpp). Exit status 0 if every
// check passes, 1 if any fails (a case that stops with a numerical error is a failed check), 2
// for bad options (nothing run, nothing written).
#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "cli_options.hpp"
#include "commands.hpp"
#include "core/error.hpp"
#include "core/timing.hpp"
#include "io/atomic_file.hpp"
#include "io/csv_writer.hpp"
#include "tpn_version.hpp"
#include "verification_report.hpp"
#include "verify_checks.hpp"

namespace tpn::cli {
namespace {

using verify::CaseTiming;
using verify::Row;
using verify::SuiteRun;
using verify::VerifyCase;

constexpr std::array<const char*, 4> kSuites = {"structure", "contact", "acoustics", "coupling"};

struct VerifyArgs {
  std::string what = "all";
  std::string preset = "quick";
  std::vector<std::string> only;
  std::string out;
  std::string tire_case = TPN_DEFAULT_TIRE_CASE;
};

struct Suite {
  std::string name;
  std::vector<VerifyCase> cases;
};

verify::Preset ParsePreset(const std::string& name) {
  if (name == "quick") return verify::Preset::kQuick;
  if (name == "standard") return verify::Preset::kStandard;
  throw OptionError("--preset", name, "unknown verification preset", "quick or standard");
}

std::vector<VerifyCase> CasesOf(const std::string& suite, verify::Preset p, const VerifyArgs& a) {
  if (suite == "structure") return verify::StructureCases(p);
  if (suite == "contact") return verify::ContactCases(p, a.tire_case);
  if (suite == "acoustics") return verify::AcousticsCases(p);
  return verify::CouplingCases(p);
}

// The suites to run, each with the cases --only names (all when it is empty); a suite left
// without cases is dropped. Throws an OptionError for an unknown suite or case.
std::vector<Suite> SelectSuites(const VerifyArgs& a, verify::Preset p) {
  std::vector<Suite> suites;
  for (const char* name : kSuites)
    if (a.what == "all" || a.what == name) suites.push_back({name, CasesOf(name, p, a)});
  if (suites.empty())
    throw OptionError("SUITE", a.what, "nothing to verify by that name",
                      "all, structure, contact, acoustics, coupling");
  std::string accepted;
  for (const Suite& s : suites)
    for (const VerifyCase& c : s.cases)
      accepted += fmt::format("{}{}", accepted.empty() ? "" : ", ", c.key);
  for (const std::string& name : a.only) {
    const bool known = std::any_of(suites.begin(), suites.end(), [&](const Suite& s) {
      return std::any_of(s.cases.begin(), s.cases.end(),
                         [&](const VerifyCase& c) { return c.key == name; });
    });
    if (!known) throw OptionError("--only", name, "unknown verification case", accepted);
  }
  if (a.only.empty()) return suites;
  for (Suite& s : suites)
    std::erase_if(s.cases, [&](const VerifyCase& c) {
      return std::find(a.only.begin(), a.only.end(), c.key) == a.only.end();
    });
  std::erase_if(suites, [](const Suite& s) { return s.cases.empty(); });
  return suites;
}

// A case that stopped with a numerical error: one failed row that says so.
Row StoppedRow(const VerifyCase& c, const std::string& message) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  return verify::Check(c.key, "ran to completion", nan, nan, message, nan, "", 0.0);
}

SuiteRun RunSuite(const Suite& suite, std::size_t* done, std::size_t total) {
  SuiteRun run;
  run.name = suite.name;
  const auto start = core::Clock::now();
  for (const VerifyCase& c : suite.cases) {
    fmt::print("[{}/{}] {}: {} …\n", ++*done, total, suite.name, c.description);
    std::fflush(stdout);
    const auto case_start = core::Clock::now();
    verify::CaseResult result;
    try {
      result = c.run();
    } catch (const core::NumericalError& e) {
      result.rows = {StoppedRow(c, e.what())};
    }
    const double seconds = core::SecondsSince(case_start);
    const bool ok =
        std::all_of(result.rows.begin(), result.rows.end(), [](const Row& r) { return r.passed; });
    fmt::print("      {:.1f} s, {}\n", seconds, ok ? "passed" : "FAILED");
    std::fflush(stdout);
    run.cases.push_back({c.key, c.description, seconds, ok});
    run.rows.insert(run.rows.end(), result.rows.begin(), result.rows.end());
    run.refinements.insert(run.refinements.end(), result.refinements.begin(),
                           result.refinements.end());
  }
  run.seconds = core::SecondsSince(start);
  return run;
}

void PrintTable(const SuiteRun& s) {
  fmt::print("\n{}\n{:<22} {:<60} {:>12} {:>12} {:>10}  {:<10} {}\n", s.name, "case", "quantity",
             "computed", "reference", "error", "tolerance", "ok");
  for (const auto& r : s.rows)
    fmt::print("{:<22} {:<60} {:>12.6g} {:>12.6g} {:>10}  {:<10} {}\n", r.case_name, r.quantity,
               r.computed, r.reference, verify::ErrorText(r), verify::ToleranceText(r),
               r.passed ? "yes" : "NO");
}

std::string RowsCsv(const std::vector<Row>& rows) {
  std::vector<std::vector<std::string>> cells;
  for (const auto& r : rows)
    cells.push_back({r.case_name, r.quantity, fmt::format("{:.9g}", r.computed),
                     fmt::format("{:.9g}", r.reference), r.source, fmt::format("{:.6g}", r.error),
                     r.error_unit, fmt::format("{:g}", r.tolerance), r.passed ? "true" : "false"});
  return io::FormatCsv({"case", "quantity", "computed", "reference", "reference_source", "error",
                        "error_unit", "tolerance", "passed"},
                       cells);
}

// JSON has no NaN: a value that is not finite is written as null.
nlohmann::json Finite(double v) {
  return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr);
}

nlohmann::json Summary(const verify::VerificationReport& report, bool passed) {
  nlohmann::json j;
  j["tpn_version"] = report.version;
  j["preset"] = report.preset;
  j["command"] = report.command;
  nlohmann::json suites = nlohmann::json::array(), cases = nlohmann::json::array(),
                 rows = nlohmann::json::array();
  for (const SuiteRun& s : report.suites) {
    const bool ok =
        std::all_of(s.rows.begin(), s.rows.end(), [](const Row& r) { return r.passed; });
    suites.push_back({{"suite", s.name},
                      {"cases", s.cases.size()},
                      {"checks", s.rows.size()},
                      {"passed", ok},
                      {"seconds", s.seconds},
                      {"table", "verify_" + s.name + ".csv"}});
    for (const CaseTiming& c : s.cases)
      cases.push_back({{"suite", s.name},
                       {"case", c.key},
                       {"description", c.description},
                       {"seconds", c.seconds},
                       {"passed", c.passed}});
    for (const Row& r : s.rows)
      rows.push_back({{"suite", s.name},
                      {"case", r.case_name},
                      {"quantity", r.quantity},
                      {"computed", Finite(r.computed)},
                      {"reference", Finite(r.reference)},
                      {"reference_source", r.source},
                      {"error", Finite(r.error)},
                      {"error_unit", r.error_unit},
                      {"tolerance", r.tolerance},
                      {"check", verify::BoundText(r.bound)},
                      {"passed", r.passed}});
  }
  j["suites"] = std::move(suites);
  j["cases"] = std::move(cases);
  j["rows"] = std::move(rows);
  j["passed"] = passed;
  j["total_seconds"] = report.total_seconds;
  j["report"] = "verification_report.html";
  return j;
}

std::string CommandLine(const VerifyArgs& a) {
  std::string s = fmt::format("tpn verify {} --preset {}", a.what, a.preset);
  if (!a.only.empty()) s += fmt::format(" --only {}", fmt::join(a.only, ","));
  return s;
}

int RunVerifyCommand(const VerifyArgs& args) {
  const auto t0 = core::Clock::now();
  const verify::Preset preset = ParsePreset(args.preset);
  const std::vector<Suite> suites = SelectSuites(args, preset);
  std::size_t total = 0;
  for (const Suite& s : suites) {
    for (const VerifyCase& c : s.cases)
      if (c.prepare) c.prepare();  // bad inputs stop here, before anything runs or is written
    total += s.cases.size();
  }
  const std::filesystem::path out = args.out.empty()
                                        ? std::filesystem::path("results") / ("verify_" + args.what)
                                        : std::filesystem::path(args.out);
  io::CreateOutputDirectory(out);  // before the runs: a bad folder fails in a second, not later

  fmt::print("tpn verify {}, preset {}: {} case{} in {} suite{}\n", args.what, args.preset, total,
             total == 1 ? "" : "s", suites.size(), suites.size() == 1 ? "" : "s");
  verify::VerificationReport report;
  report.version = kVersion;
  report.preset = args.preset;
  report.command = CommandLine(args);
  std::size_t done = 0;
  for (const Suite& s : suites) report.suites.push_back(RunSuite(s, &done, total));
  report.total_seconds = core::SecondsSince(t0);

  std::size_t rows = 0, failed = 0;
  std::string written;
  for (const SuiteRun& s : report.suites) {
    const std::string table = "verify_" + s.name + ".csv";
    io::WriteFileAtomically(out / table, RowsCsv(s.rows));
    written += table + ", ";
    rows += s.rows.size();
    failed += static_cast<std::size_t>(
        std::count_if(s.rows.begin(), s.rows.end(), [](const Row& r) { return !r.passed; }));
  }
  io::WriteFileAtomically(out / "summary.json", Summary(report, failed == 0).dump(2) + "\n");
  io::WriteFileAtomically(out / "verification_report.html", verify::VerificationReportHtml(report));

  for (const SuiteRun& s : report.suites) PrintTable(s);
  fmt::print(
      "\n{} of {} checks passed in {:.1f} s; wrote {}: {}summary.json, "
      "verification_report.html\n",
      rows - failed, rows, report.total_seconds, out.string(), written);
  return failed == 0 ? 0 : 1;
}

}  // namespace

Runner AddVerifyCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "verify",
      "Runs the verification suites against their references (published benchmarks, closed\n"
      "forms, conservation laws) and prints computed, reference, error and tolerance per check.\n"
      "structure: the shell element (MacNeal-Harder patch, Scordelis-Lo roof, pinched cylinder\n"
      "and hemisphere, twisted beam, end-moment cantilever, pressurised cylinder, plate, "
      "tensioned\n"
      "plate and ring frequencies). contact: penalty and Coulomb laws on one node, the patch\n"
      "tracer, the rolling tire's energy balance, free rolling and Coulomb bounds. acoustics: the\n"
      "air solver (Tam's pulse and its order, the sponge's echo, a monopole above the ground, a\n"
      "pulsating sphere, the Taylor-Green vortex, the Smagorinsky model). coupling: Eq 4.14-4.20\n"
      "on a piston closing an anechoic air tube. Without SUITE (or with all) runs all four.\n"
      "Writes verify_<suite>.csv, summary.json and verification_report.html. Exit status 0 if\n"
      "every check passes, 1 if any fails, 2 for bad options.");
  auto a = std::make_shared<VerifyArgs>();
  cmd->add_option("SUITE", a->what, "all (default), structure, contact, acoustics or coupling");
  cmd->add_option("--preset", a->preset,
                  "quick (the test suite's sizes, ≈ 1 min for all on 2 cores) or standard (one "
                  "mesh refinement more for structure, finer grids for acoustics and coupling, "
                  "contact unchanged)");
  cmd->add_option(
         "--only", a->only,
         "Run only these cases (comma-separated). structure: patch, scordelis-lo, "
         "pinched-cylinder, pinched-hemisphere, twisted-beam, end-moment, "
         "pressurised-cylinder, plate-frequencies, tensioned-plate, ring-frequencies; "
         "contact: sliding-node, patch-outline, footprint, frictionless-rolling, "
         "free-rolling, slip, slip-angle; acoustics: pulse, sponge, ground-monopole, "
         "sphere, taylor-green, smagorinsky; coupling: piston, piston-order, accelerations")
      ->delimiter(',');
  cmd->add_option("--out", a->out, "Output folder (default: results/verify_<suite>/)");
  cmd->add_option("--tire-case", a->tire_case,
                  "Case file whose tire the contact suite loads and rolls (default: the source "
                  "tree's data/cases/quick_70kmh.toml)");
  return [a]() { return RunVerifyCommand(*a); };
}

}  // namespace tpn::cli
