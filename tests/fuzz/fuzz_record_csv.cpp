// A pressure record as CSV (io::ReadPressureRecord, as `tpn spectrum` reads it).
#include "core/error.hpp"
#include "fuzz_input.hpp"
#include "io/record.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto path = tpn::fuzz::WriteScratchInput("measurements/fuzz_record.csv", data, size);
  try {
    (void)tpn::io::ReadPressureRecord(path, tpn::io::RecordOptions{});
  } catch (const tpn::core::InputError&) {
  }
  return 0;
}
