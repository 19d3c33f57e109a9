// A study file and the cases it makes: studies::LoadStudy, then studies::MakePlan, which writes
// every case file and loads it as `tpn check` would (what `tpn study` does before running).
#include "core/error.hpp"
#include "fuzz_input.hpp"
#include "studies/plan.hpp"
#include "studies/study_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto path = tpn::fuzz::WriteScratchInput("studies/fuzz_input.toml", data, size);
  try {
    const tpn::studies::StudySpec spec = tpn::studies::LoadStudy(path);
    (void)tpn::studies::MakePlan(spec, "fuzz");
  } catch (const tpn::core::InputError&) {
  }
  return 0;
}
