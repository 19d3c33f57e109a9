// A pressure record as WAV, read through libsndfile (io::ReadPressureRecord, as `tpn spectrum`
// and `tpn calibrate friction` read a measured recording).
#include "fuzz_input.hpp"
#include "io/record.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return tpn::fuzz::ReadAcceptingOnlyInputErrors(
      "measurements/fuzz_record.wav", data, size, [](const std::filesystem::path& path) {
        (void)tpn::io::ReadPressureRecord(path, tpn::io::RecordOptions{});
      });
}
