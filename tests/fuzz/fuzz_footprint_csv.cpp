// Measured footprints for `tpn calibrate stiffness` (calibrate::ReadMeasuredFootprints).
#include "calibrate/measured_footprints.hpp"
#include "fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return tpn::fuzz::ReadAcceptingOnlyInputErrors(
      "measurements/fuzz_input.csv", data, size, [](const std::filesystem::path& path) {
        (void)tpn::calibrate::ReadMeasuredFootprints(path);
      });
}
