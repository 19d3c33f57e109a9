// A case file: strict TOML loading, the schema's checks and the tire file it names
// (core::LoadCase, as `tpn check` and every command read it).
#include "core/case.hpp"
#include "fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return tpn::fuzz::ReadAcceptingOnlyInputErrors(
      "cases/fuzz_input.toml", data, size,
      [](const std::filesystem::path& path) { (void)tpn::core::LoadCase(path); });
}
