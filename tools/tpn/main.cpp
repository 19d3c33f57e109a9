// tpn — tire-pavement noise simulator, command line.
// Exit status: 0 success, 1 a verification check failed (`tpn verify`), 2 bad input (case file,
// record, options), 3 numerical trouble, 4 internal error.
#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <cstdio>
#include <map>

#include "commands.hpp"
#include "core/error.hpp"
#include "tpn_version.hpp"

namespace {

int RunTpn(int argc, char** argv) {
  CLI::App app{
      "tpn — tire-pavement noise simulator.\n"
      "Predicts what a CPX trailer microphone (ISO 11819-2) hears next to a rolling tire.\n"
      "Available now: `check` (validate a case file), `spectrum` (A-weighted one-third-octave\n"
      "spectrum and overall dB(A) of a pressure record), `mesh` (the tire's shell mesh),\n"
      "`modes` (natural modes of the inflated tire on its rim), `frf` (its point\n"
      "mobility at the crown), `footprint` (static contact patches under load), `roll`\n"
      "(the rolling tire in time: forces, tread motion), `air` (the air around the rigid\n"
      "rolling tire: probes, spectra, SPL map), `run` (the rolling tire with the air around\n"
      "it, one- or two-way coupled: spectra and dB(A) at the microphones, and report.html),\n"
      "`report` (remake report.html from a run's results folder) and `verify` (the structure,\n"
      "contact, acoustics and coupling suites against published and analytic references, and\n"
      "verification_report.html), `calibrate stiffness` (the tire's stiffness fitted to\n"
      "measured footprints), `calibrate friction` (the effective friction fitted to a\n"
      "measured level), and `study` (sweeps of whole analyses over operating conditions, with the\n"
      "thesis's regressions and study_report.html). `tpn COMMAND --help` describes each."};
  app.set_version_flag("--version", fmt::format("tpn {}", tpn::kVersion));
  app.require_subcommand(1);
  std::map<CLI::App*, tpn::cli::Runner> runners;
  auto add = [&](tpn::cli::Runner (*adder)(CLI::App&)) {
    auto runner = adder(app);
    runners[app.get_subcommands({}).back()] = std::move(runner);
  };
  add(tpn::cli::AddCheckCommand);
  add(tpn::cli::AddSpectrumCommand);
  add(tpn::cli::AddMeshCommand);
  add(tpn::cli::AddModesCommand);
  add(tpn::cli::AddFrfCommand);
  add(tpn::cli::AddFootprintCommand);
  add(tpn::cli::AddRollCommand);
  add(tpn::cli::AddAirCommand);
  add(tpn::cli::AddRunCommand);
  add(tpn::cli::AddReportCommand);
  add(tpn::cli::AddVerifyCommand);
  add(tpn::cli::AddCalibrateCommand);
  add(tpn::cli::AddStudyCommand);

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::fprintf(stderr, "tpn: %s\nRun with --help for the accepted options.\n", e.what());
    return tpn::core::kExitInputError;
  }
  try {
    for (auto* sub : app.get_subcommands())
      if (runners.contains(sub)) return runners[sub]();
    return tpn::core::kExitInternalError;
  } catch (const tpn::core::InputError& e) {
    std::fprintf(stderr, "tpn: error: %s\n", e.what());
    return tpn::core::kExitInputError;
  } catch (const tpn::core::NumericalError& e) {
    std::fprintf(stderr, "tpn: numerical error: %s\n", e.what());
    return tpn::core::kExitNumericalError;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "tpn: internal error: %s\n", e.what());
    return tpn::core::kExitInternalError;
  }
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return RunTpn(argc, argv);
  } catch (...) {  // e.g. while building the command line, before any command runs
    std::fputs("tpn: internal error while starting\n", stderr);
    return tpn::core::kExitInternalError;
  }
}
