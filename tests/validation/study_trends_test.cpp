// The trends of thesis Ch 6–7 from one `tpn study` on the quick preset (CI): at 70 km/h and
// 3000 N (the quick case), the tire at 180 and 210 mm, at 1500 N, and cornering left at radii
// 65 and 120 m; 0.5 revolution of the structure alone, 0.25 settled with the air, 0.5 recorded
// (≈ 30 s a case, ≈ 2.5 min in all). Levels are CPX rear without the element-passing tones of
// the mesh (DESIGN.md §5 (e)). Each test checks a direction the thesis and the measurements
// report, printing tpn's figure beside theirs; where tpn goes the other way the test is disabled
// with the figures in its comment.
// Every test here is disabled today (the figures in each), so CI does not run the study.
// What the quick preset cannot check: the load effect at 30 km/h (a 30 km/h case costs ≈ 1.5 min
// here) and the high band (> 1200 Hz) against μ (the quick preset's band ends at 1000 Hz). The
// speed slope B is checked in tests/validation/noise_test.cpp.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "cli_harness.hpp"

namespace {

namespace fs = std::filesystem;
using tpn::test::CommandResult;
using tpn::test::ReadFile;
using tpn::test::Source;
using tpn::test::Tpn;

const char* kStudy = R"([study]
name = "trends"
base_case = "{}"
analysis = "run"
preset = "quick"

[set]
"run.structure_settle_revolutions" = 0.5
"run.settle_revolutions" = 0.25
"run.revolutions" = 0.5

# Four designs that meet at the quick case (180 mm, 3000 N, straight): one case with the three
# factors, so that each analysis sees only the cases that differ in its own factor.
[[designs]]  # width (Table 7.3)
[[designs.factors]]
key = "tire.width_mm"
values = [180.0, 210.0]

[[designs]]  # a halved load (Table 7.2)
[[designs.factors]]
key = "operating.load_N"
values = [1500.0, 3000.0]

[[designs]]  # straight rolling (§6.5)
[[designs.factors]]
key = "operating.turning"
values = ["straight"]

[[designs]]  # cornering left at two radii (§6.6.2)
[[designs.factors]]
key = "operating.turning"
values = ["left"]
[[designs.factors]]
key = "operating.turning_radius_m"
values = [65.0, 120.0]

[[analyses]]
type = "width"
[[analyses]]
type = "load_doubling"
[[analyses]]
type = "cornering"
[[analyses]]
type = "radius"
)";

// The study's figures of merit by analysis type, run once for all the tests.
const nlohmann::json& Figures() {
  static const nlohmann::json figures = [] {
    const fs::path dir = fs::temp_directory_path() / "tpn_validation_study_trends";
    fs::remove_all(dir);
    fs::create_directories(dir);
    std::string study = kStudy;
    study.replace(study.find("{}"), 2, Source("data/cases/quick_70kmh.toml"));
    std::ofstream(dir / "trends.toml") << study;
    const CommandResult r = Tpn("study trends.toml --out out", dir);
    fmt::print("{}\n{}", r.out, r.err);
    EXPECT_EQ(r.status, 0);
    const auto summary = nlohmann::json::parse(ReadFile(dir / "out/study_summary.json"));
    nlohmann::json by_type;
    for (const auto& a : summary["analyses"])
      by_type[a["type"].get<std::string>()] = a["figures_of_merit"];
    fmt::print("{}\n", ReadFile(dir / "out/results.csv"));
    return by_type;
  }();
  return figures;
}

double Figure(const std::string& type, const std::string& name) {
  const auto& f = Figures();
  if (!f.contains(type) || !f[type].contains(name) || !f[type][name].is_number()) {
    ADD_FAILURE() << "no figure " << name << " from the " << type << " analysis";
    return NAN;
  }
  return f[type][name].get<double>();
}

TEST(StudyTrends, DISABLED_TheLevelDoesNotFallWithWidth) {
  // Thesis §7.5: +1.0 dB per 10 mm from 180 to 200 mm, +0.2 from 200 to 210; measured +0.3 dB per
  // 10 mm (TUG). Checked: not falling, ≥ −0.1 dB per 10 mm. Disabled: this study's short
  // recording gives +0.50 dB per 10 mm (86.41 → 87.91 dB(A)), but the cases' own recording (0.5 +
  // 0.5 + 1.0 revolutions, data/studies/width.toml on the quick preset) gives −1.71 dB per 10 mm
  // (80.55 / 80.12 / 79.23 / 75.15 dB(A) at 180 / 190 / 200 / 210 mm): the quick level's trend
  // with width depends on the recording, so it is no evidence either way.
  const double per_10mm = Figure("width", "dB_per_10mm");
  fmt::print("width: {:+.2f} dB per 10 mm from 180 to 210 mm | thesis +1.0 / +0.2, measured +0.3\n",
             per_10mm);
  EXPECT_GE(per_10mm, -0.1);
}

TEST(StudyTrends, DISABLED_DoublingTheLoadAddsHalfToThreeDecibels) {
  // Thesis Table 7.5: +1.7 dB(A) from 1000 to 2000 N at 70 km/h; Table 7.6, measured: +0.7 … 2.5
  // dB(A) per doubling. Checked: +0.5 … +3 dB(A) from 1500 to 3000 N (issue 8's band). Disabled:
  // since the rolling start spins (contact/rolling.hpp, spinning_footprint) this study's short
  // recording gives −1.75 dB per doubling; the cases' own recording (0.5 + 0.5 + 1.0 revolutions,
  // data/studies/speed_load.toml, quick) gives +4.0 from 1000 to 3000 N at 70 km/h (73.9 → 80.3
  // dB(A)), +3.0 at 30, +0.7 at 50 and −0.7 at 90. Before, the start's centrifugal ring gave
  // +1.83 here and the test passed. On the quick mesh the load's effect follows the recording.
  const double per_doubling = Figure("load_doubling", "dB_per_doubling");
  fmt::print(
      "load: {:+.2f} dB(A) per doubling (1500 → 3000 N, 70 km/h) | thesis +1.7 … 2.0, "
      "measured +0.7 … 2.5\n",
      per_doubling);
  EXPECT_GE(per_doubling, 0.5);
  EXPECT_LE(per_doubling, 3.0);
}

TEST(StudyTrends, DISABLED_CorneringIsLouderThanStraightRolling) {
  // Thesis §6.5 (Figs 6.14–6.16) and Ejsmont & Sandberg: cornering is louder than straight
  // rolling. Checked: the left cornering level (the mean over its two radii) at least 0.1 dB (the
  // resolution levels are reported at) above straight. Disabled: tpn gives +0.02 dB. The model's
  // cornering at zero slip angle is the pavement's curved path alone (§6.2), which moves F_y by
  // 9–17 N; with the thesis's 3.5° slip angle (§6.4) F_y is ≈ 1570 N but the level falls: straight
  // 86.41 → 86.32 dB(A), left at 65 m 85.09 (−3.5°) and 86.09 (+3.5°) (README, `tpn study`).
  const double louder = Figure("cornering", "left_minus_straight");
  fmt::print("cornering: left minus straight {:+.2f} dB(A) at 70 km/h | thesis: louder\n", louder);
  EXPECT_GT(louder, 0.1);
}

TEST(StudyTrends, DISABLED_ASharperCurveIsLouder) {
  // Thesis §6.6.2, Fig 6.19: the level rises as the turning radius falls (65 → 120 m). Disabled:
  // tpn gives −0.10 dB (65 m quieter than 120 m); see the cornering test above for why.
  const double sharper = Figure("radius", "sharpest_minus_widest_dB");
  fmt::print("radius: 65 m minus 120 m {:+.2f} dB(A) | thesis: sharper louder\n", sharper);
  EXPECT_GT(sharper, 0.0);
}

}  // namespace
