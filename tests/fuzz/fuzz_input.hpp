// What the fuzz targets share: a scratch copy of data/ to write each input into, and the contract
// every reader is fuzzed against.
//
// The contract: whatever the bytes, a reader returns a checked value or throws core::InputError
// (one message naming file, key and value; README "Bad input"). Anything else — a crash, a
// sanitizer report, another exception, a hang — is a bug. Other exceptions are left to escape,
// so that libFuzzer (or the replay driver in the ordinary build) stops on them with the input.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string_view>

#include "core/error.hpp"

namespace tpn::fuzz {

// The input's bytes written to `relative` (e.g. "cases/fuzz_input.toml") under a scratch copy of
// the source tree's data/ folder, made once per process and removed at exit, so that a fuzzed
// case finds "../tires/piarc_smooth.toml" and a fuzzed study its base case. Returns the path.
std::filesystem::path WriteScratchInput(std::string_view relative, const std::uint8_t* data,
                                        std::size_t size);

// The body of every target: the input written to `relative`, then read(path), which may return
// anything or throw core::InputError; whatever else it throws escapes.
template <class Read>
int ReadAcceptingOnlyInputErrors(std::string_view relative, const std::uint8_t* data,
                                 std::size_t size, const Read& read) {
  const std::filesystem::path path = WriteScratchInput(relative, data, size);
  try {
    read(path);
  } catch (const core::InputError&) {
  }
  return 0;
}

}  // namespace tpn::fuzz

// libFuzzer's entry point, defined once by each target.
extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);
