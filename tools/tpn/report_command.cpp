// `tpn report DIR`: (re)makes DIR/report.html from the outputs of `tpn run` in DIR (report.hpp),
// e.g. after a run made by an older tpn, or with the files of a run copied from another machine.
#include <fmt/format.h>

#include <filesystem>
#include <memory>

#include "commands.hpp"
#include "report.hpp"

namespace tpn::cli {

Runner AddReportCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "report",
      "Write DIR/report.html, the run report, from the outputs of `tpn run` in DIR: one\n"
      "self-contained page (no script, no network; opens from file://) with the case, the\n"
      "inputs, the levels at the microphones, the run statistics and plots of the A-weighted\n"
      "spectra (element-passing artefact bands marked), the SPL map (if the run had\n"
      "--spl-map), the footprint and the force histories. `tpn run` writes it already; this\n"
      "remakes it. Reads summary.json, spectra.csv, forces.csv, footprint.csv (required) and\n"
      "spl_map.csv (optional); prints the report's path. Exit 2, writing nothing, if a required\n"
      "file is missing or malformed.");
  auto dir = std::make_shared<std::string>();
  cmd->add_option("DIR", *dir, "Results folder of `tpn run` (its --out)")->required();
  cmd->footer(
      "Example:\n"
      "  tpn run data/cases/quick_70kmh.toml --spl-map --out results/quick\n"
      "  tpn report results/quick      # then open results/quick/report.html in a browser");
  return [dir]() {
    const std::filesystem::path folder(*dir);
    WriteRunReport(folder);
    fmt::print("{}\n",
               std::filesystem::absolute(folder / "report.html").lexically_normal().string());
    return 0;
  };
}

}  // namespace tpn::cli
