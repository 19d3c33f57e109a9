// Internal to tpn::studies: reading a TOML file (the study file, its base case).
#pragma once

#include <toml++/toml.h>
#include <filesystem>

namespace tpn::studies {

// The file parsed, or core::InputError naming the file and line of the syntax error.
toml::table ParseTomlFile(const std::filesystem::path& file);

}  // namespace tpn::studies
