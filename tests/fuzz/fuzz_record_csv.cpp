// A pressure record as CSV (io::ReadPressureRecord, as `tpn spectrum` reads it).
#include "fuzz_input.hpp"
#include "io/record.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return tpn::fuzz::ReadAcceptingOnlyInputErrors(
      "measurements/fuzz_record.csv", data, size, [](const std::filesystem::path& path) {
        (void)tpn::io::ReadPressureRecord(path, tpn::io::RecordOptions{});
      });
}
