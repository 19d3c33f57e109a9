// Whole-run timer of the stiffness calibration against the three Table 3.4 footprints (issue 7
// budgets on 2 cores: ≤ 3 min on the quick mesh, ≤ 30 min on the standard mesh), with one
// footprint evaluation (inflation and the three loads) on the same mesh as the baseline in the
// same process. Argument 1: "quick" (default) or "standard"; argument 2: the method (default
// ga+ipopt); further arguments "thicknesses" and "profile" add those parameters. Both meshes are
// graded to the patch (0.6) as `tpn calibrate stiffness` does; the standard run's genetic search is
// on the quick mesh, shifted (stiffness_calibration.hpp).
#include <fmt/format.h>

#include <chrono>
#include <filesystem>
#include <string>

#include "calibrate/measured_footprints.hpp"
#include "calibrate/stiffness_calibration.hpp"
#include "contact/rolling.hpp"
#include "core/case.hpp"
#include "core/tire_file.hpp"

int main(int argc, char** argv) {
  using namespace tpn;
  namespace fs = std::filesystem;
  const std::string preset = argc > 1 ? argv[1] : "quick";
  const std::string method_name = argc > 2 ? argv[2] : "ga+ipopt";
  const auto method = calibrate::ParseMethod(method_name);
  if (!method || (preset != "quick" && preset != "standard")) {
    fmt::print(stderr,
               "usage: bench_calibrate [quick|standard] [ga|ceres|ipopt|ga+ipopt] [thicknesses] "
               "[profile]\n");
    return 2;
  }
  const fs::path src(TPN_SOURCE_DIR);
  core::Case c = core::LoadCase(src / "data/cases/standard_70kmh.toml");
  const core::TireSpec expected =
      core::LoadTireFile(src / "data/tires/piarc_smooth_table_3_1.toml");
  c.tire_spec = expected;
  c.mesh.preset = preset == "quick" ? core::MeshPreset::kQuick : core::MeshPreset::kStandard;
  c.mesh.patch_grading = 0.6;
  const auto measured =
      calibrate::ReadMeasuredFootprints(src / "data/measurements/footprints_table_3_4.csv");

  calibrate::StiffnessCalibrationOptions o;
  o.method = *method;
  for (int i = 3; i < argc; ++i) {
    const std::string extra = argv[i];
    if (extra == "thicknesses") {
      o.parameters.thicknesses = true;
    } else if (extra == "profile") {
      o.parameters.profile = true;
    } else {
      fmt::print(stderr, "unknown parameter set '{}': thicknesses or profile\n", extra);
      return 2;
    }
  }
  if (preset == "standard") {
    core::MeshSpec quick = c.mesh;
    quick.preset = core::MeshPreset::kQuick;
    o.search_mesh = quick;
  }
  calibrate::FootprintObjectiveOptions fo;
  fo.footprint.contact = contact::ContactOptionsOf(c);
  const calibrate::FootprintObjective one(c, measured, calibrate::StiffnessParameters(expected, {}),
                                          fo);
  auto t0 = std::chrono::steady_clock::now();
  const calibrate::Evaluation e = one.Evaluate(std::vector<double>(8, 1.0));
  const double baseline_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  t0 = std::chrono::steady_clock::now();
  const calibrate::StiffnessCalibrationResult r =
      calibrate::CalibrateStiffness(c, expected, measured, o);
  const double total_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const double budget_s = preset == "quick" ? 180.0 : 1800.0;
  fmt::print("stiffness calibration, {} mesh (graded 0.6), {}, {} constants, 3 loads\n", preset,
             method_name, calibrate::StiffnessParameters(expected, o.parameters).size());
  fmt::print("  one footprint evaluation  {:8.2f} s   (baseline; worst error {:.1f} %)\n",
             baseline_s, 100.0 * e.Worst());
  fmt::print(
      "  calibration               {:8.1f} s   ({:.2f} × the {:.0f} s budget; {:.0f} × the "
      "baseline; {} evaluations)\n",
      total_s, total_s / budget_s, budget_s, total_s / baseline_s, r.evaluations);
  fmt::print("  worst relative error {:.1f} % (at Table 3.1: {:.1f} %)\n", 100.0 * r.best.Worst(),
             100.0 * r.start.Worst());
  for (const auto& s : r.stop_reasons) fmt::print("  {}\n", s);
  // The note's figures: every error, and the constants next to Table 3.1 (the start) and
  // Table 3.3 (the thesis's calibration).
  fmt::print("  errors (%):  load    length   width   √area\n");
  for (std::size_t k = 0; k < r.measured.size(); ++k) {
    const double* err = &r.best.residuals[3 * k];
    fmt::print("             {:5.0f}  {:+7.1f} {:+7.1f} {:+7.1f}\n", r.measured[k].load_N,
               100 * err[2], 100 * err[1], 100 * err[0]);
  }
  const auto table_3_3 = calibrate::StiffnessParameters(
      core::LoadTireFile(src / "data/tires/piarc_smooth.toml"), o.parameters);
  fmt::print("  constant                     Table 3.1   Table 3.3  calibrated\n");
  for (std::size_t i = 0; i < r.parameters.size(); ++i) {
    fmt::print("  {:<26} {:11.4g} {:11.4g} {:11.4g}\n", r.parameters[i].Name(),
               r.parameters[i].FileValue(1.0), table_3_3[i].FileValue(1.0),
               r.parameters[i].FileValue(r.best.x[i]));
  }
  return 0;
}
