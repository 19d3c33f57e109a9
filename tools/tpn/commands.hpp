// The subcommands of `tpn`. Each registers its options on the app and returns the function that
// runs it once the command line is parsed; the function returns the exit status.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>

namespace tpn::cli {

using Runner = std::function<int()>;

Runner AddCheckCommand(CLI::App& app);
Runner AddSpectrumCommand(CLI::App& app);
Runner AddMeshCommand(CLI::App& app);
Runner AddModesCommand(CLI::App& app);
Runner AddFrfCommand(CLI::App& app);
Runner AddFootprintCommand(CLI::App& app);
Runner AddRollCommand(CLI::App& app);
Runner AddAirCommand(CLI::App& app);
Runner AddRunCommand(CLI::App& app);
Runner AddReportCommand(CLI::App& app);
Runner AddVerifyCommand(CLI::App& app);
Runner AddCalibrateCommand(CLI::App& app);
Runner AddStudyCommand(CLI::App& app);
// `calibrate friction`, registered under the calibrate command (calibrate_friction.cpp).
Runner AddCalibrateFrictionSubcommand(CLI::App& calibrate);

}  // namespace tpn::cli
