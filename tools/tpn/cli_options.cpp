#include "cli_options.hpp"

#include <fmt/format.h>

#include <array>
#include <utility>

namespace tpn::cli {

core::InputError OptionError(std::string option, std::string value, std::string problem,
                             std::string accepted) {
  return core::InputError(core::ValueError(std::move(option), std::move(value), std::move(problem),
                                           std::move(accepted)));
}

void ApplyPresetOption(const std::string& name, core::MeshSpec& mesh) {
  if (name.empty()) return;
  const std::array<std::pair<const char*, core::MeshPreset>, 3> presets = {
      {{"quick", core::MeshPreset::kQuick},
       {"standard", core::MeshPreset::kStandard},
       {"fine", core::MeshPreset::kFine}}};
  for (const auto& [preset_name, preset] : presets) {
    if (name == preset_name) {
      mesh.preset = preset;
      return;
    }
  }
  throw OptionError("--preset", name, "unknown mesh preset", "quick, standard or fine");
}

// The band the quick preset's 30 000 air cells carry at 10 cells per wavelength (≈ 1.1 kHz
// around the standard tire): `--preset quick` on a case made for a finer grid lowers its fmax
// to this, saying so, rather than refusing to run.
constexpr double kQuickPresetFmax_Hz = 1000.0;

void ApplyRunPresetOption(const std::string& name, core::Case& c) {
  ApplyPresetOption(name, c.mesh);
  if (name == "quick" && c.run.fmax_Hz > kQuickPresetFmax_Hz) {
    fmt::print(
        "note: --preset quick: the band is cut from {:g} to {:g} Hz (30 000 air cells carry 10 "
        "cells per wavelength to ≈ 1.1 kHz; the standard preset carries the case's band)\n",
        c.run.fmax_Hz, kQuickPresetFmax_Hz);
    c.run.fmax_Hz = kQuickPresetFmax_Hz;
  }
}

std::unique_ptr<tbb::global_control> ThreadLimit(int threads) {
  if (threads < 0 || threads > 1024)
    throw OptionError("--threads", std::to_string(threads), "out of range",
                      "1 to 1024 (0 = all cores)");
  if (threads == 0) return nullptr;
  return std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism,
                                               static_cast<std::size_t>(threads));
}

}  // namespace tpn::cli
