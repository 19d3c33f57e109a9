// A pressure record as WAV, read through libsndfile (io::ReadPressureRecord, as `tpn spectrum`
// and `tpn calibrate friction` read a measured recording).
#include "core/error.hpp"
#include "fuzz_input.hpp"
#include "io/record.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto path = tpn::fuzz::WriteScratchInput("measurements/fuzz_record.wav", data, size);
  try {
    (void)tpn::io::ReadPressureRecord(path, tpn::io::RecordOptions{});
  } catch (const tpn::core::InputError&) {
  }
  return 0;
}
