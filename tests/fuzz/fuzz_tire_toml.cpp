// A tire file: its layers, materials and geometry, range-checked (core::LoadTireFile).
#include "core/tire_file.hpp"
#include "fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return tpn::fuzz::ReadAcceptingOnlyInputErrors(
      "tires/fuzz_input.toml", data, size,
      [](const std::filesystem::path& path) { (void)tpn::core::LoadTireFile(path); });
}
