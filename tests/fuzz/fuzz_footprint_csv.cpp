// Measured footprints for `tpn calibrate stiffness` (calibrate::ReadMeasuredFootprints).
#include "calibrate/measured_footprints.hpp"
#include "core/error.hpp"
#include "fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto path = tpn::fuzz::WriteScratchInput("measurements/fuzz_input.csv", data, size);
  try {
    (void)tpn::calibrate::ReadMeasuredFootprints(path);
  } catch (const tpn::core::InputError&) {
  }
  return 0;
}
