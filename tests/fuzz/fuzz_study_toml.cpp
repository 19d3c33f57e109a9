// A study file and the cases it makes: studies::LoadStudy, then studies::MakePlan, which writes
// every case file and loads it as `tpn check` would (what `tpn study` does before running).
#include "fuzz_input.hpp"
#include "studies/plan.hpp"
#include "studies/study_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return tpn::fuzz::ReadAcceptingOnlyInputErrors(
      "studies/fuzz_input.toml", data, size, [](const std::filesystem::path& path) {
        (void)tpn::studies::MakePlan(tpn::studies::LoadStudy(path), "fuzz");
      });
}
