// A case file: strict TOML loading, the schema's checks and the tire file it names
// (core::LoadCase, as `tpn check` and every command read it).
#include "core/case.hpp"
#include "core/error.hpp"
#include "fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto path = tpn::fuzz::WriteScratchInput("cases/fuzz_input.toml", data, size);
  try {
    (void)tpn::core::LoadCase(path);
  } catch (const tpn::core::InputError&) {
  }
  return 0;
}
