// Small pieces the commands share: the message of a bad command-line option, --preset and
// --threads.
#pragma once

#include <tbb/global_control.h>

#include <memory>
#include <string>

#include "core/case.hpp"
#include "core/error.hpp"

namespace tpn::cli {

// The InputError of a bad option: "key 'OPTION' = VALUE: PROBLEM; accepted: ACCEPTED".
core::InputError OptionError(std::string option, std::string value, std::string problem,
                             std::string accepted);

// --preset quick|standard|fine over the case's [mesh] preset; an empty name keeps the case's.
void ApplyPresetOption(const std::string& name, core::MeshSpec& mesh);

// --preset of a run with the air (`tpn run`, `tpn calibrate friction`): the mesh preset, and on
// the quick preset the case's band cut to what its 30 000 air cells carry, saying so.
void ApplyRunPresetOption(const std::string& name, core::Case& c);

// The --threads option: a oneTBB limit of `threads` workers for as long as the returned object
// lives (0: no limit, all cores). Throws an OptionError outside 0 … 1024.
std::unique_ptr<tbb::global_control> ThreadLimit(int threads);

}  // namespace tpn::cli
