// A tire file: its layers, materials and geometry, range-checked (core::LoadTireFile).
#include "core/error.hpp"
#include "core/tire_file.hpp"
#include "fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto path = tpn::fuzz::WriteScratchInput("tires/fuzz_input.toml", data, size);
  try {
    (void)tpn::core::LoadTireFile(path);
  } catch (const tpn::core::InputError&) {
  }
  return 0;
}
