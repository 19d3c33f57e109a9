// Case files that are valid: defaults, unit conversion, microphones, the resolved printout, and
// every case and tire file shipped in data/.
#include <gtest/gtest.h>

#include <cmath>

#include "case_test_support.hpp"
#include "core/case.hpp"
#include "core/error.hpp"

namespace tpn::core {
namespace {

using testing::CaseFolder;

TEST(CaseLoading, MinimalCaseTakesDocumentedDefaults) {
  CaseFolder folder("defaults");
  const Case c = LoadCase(folder.WriteCase(""));
  EXPECT_EQ(c.name, "case");                            // file stem
  EXPECT_DOUBLE_EQ(c.operating.speed_m_s, 70.0 / 3.6);  // Table 4.1
  EXPECT_DOUBLE_EQ(c.operating.load_N, 3000.0);
  EXPECT_DOUBLE_EQ(c.operating.friction, 0.7);
  EXPECT_DOUBLE_EQ(c.tire.inflation_Pa, 190e3);
  EXPECT_DOUBLE_EQ(c.tire.width_m, 0.180);  // from the tire file
  EXPECT_EQ(c.mesh.preset, MeshPreset::kStandard);
  ASSERT_EQ(c.microphones.size(), 2U);
  EXPECT_EQ(c.microphones[0].name, "cpx_rear");
  EXPECT_EQ(c.microphones[1].position, MicrophonePosition::kCpxFront);
  // Table 4.2: c = sqrt(142000 / 1.205) = 343.3 m/s.
  EXPECT_NEAR(c.air.SoundSpeed_m_s(), 343.3, 0.05);
}

TEST(CaseLoading, KeysAreConvertedToSi) {
  CaseFolder folder("si");
  const Case d = LoadCase(folder.WriteFile("si.toml", R"(
[tire]
file = "tire.toml"
width_mm = 200
inflation_kPa = 200
[operating]
speed_kmh = 36
load_N = 4980
slip_angle_deg = 90e-1
turning = "left"
turning_radius_m = 65
[pavement]
surface = "grooved"
groove_width_mm = 3
groove_spacing_mm = 20
groove_depth_mm = 4
[mesh]
preset = "quick"
circumferential_divisions = 24
[[microphones]]
position = "point"
x_mm = -200
y_mm = 300
z_mm = 100
)"));
  EXPECT_DOUBLE_EQ(d.tire.width_m, 0.200);
  EXPECT_DOUBLE_EQ(d.tire.inflation_Pa, 200e3);
  EXPECT_DOUBLE_EQ(d.operating.speed_m_s, 10.0);
  EXPECT_NEAR(d.operating.slip_angle_rad, 9.0 * M_PI / 180.0, 1e-15);
  EXPECT_EQ(d.operating.turning, Turning::kLeft);
  EXPECT_DOUBLE_EQ(d.pavement.groove_spacing_m, 0.020);
  EXPECT_EQ(d.mesh.circumferential_divisions, 24);
  EXPECT_FALSE(d.mesh.meridional_nodes.has_value());
  ASSERT_EQ(d.microphones.size(), 1U);
  EXPECT_EQ(d.microphones[0].name, "point");
  EXPECT_DOUBLE_EQ(d.microphones[0].y_m, 0.3);
}

TEST(CaseLoading, ResolvedTextReadsBackToTheSameCase) {
  CaseFolder folder("resolved");
  const Case c = LoadCase(folder.WriteCase("[operating]\nspeed_kmh = 50\nfriction = 0.65\n"));
  const std::string text = ResolvedCaseText(c);
  EXPECT_NE(text.find("speed_kmh = 50.0"), std::string::npos) << text;
  EXPECT_NE(text.find("# km/h, given"), std::string::npos) << text;
  EXPECT_NE(text.find("load_N = 3000.0"), std::string::npos) << text;
  EXPECT_NE(text.find("# N, default"), std::string::npos) << text;
  // The case part (before the derived line) is a valid case file with the same values.
  std::string case_part = text.substr(0, text.find("\n# derived"));
  const auto tire_line = case_part.find("file = ");
  ASSERT_NE(tire_line, std::string::npos);
  const Case again = LoadCase(folder.WriteFile("again.toml", case_part));
  EXPECT_DOUBLE_EQ(again.operating.speed_m_s, c.operating.speed_m_s);
  EXPECT_DOUBLE_EQ(again.operating.friction, 0.65);
  EXPECT_DOUBLE_EQ(again.tire.width_m, c.tire.width_m);
  EXPECT_EQ(again.microphones.size(), c.microphones.size());
}

TEST(CaseLoading, EveryShippedCaseFileLoads) {
  const std::filesystem::path cases = std::filesystem::path(TPN_SOURCE_DIR) / "data" / "cases";
  int count = 0;
  for (const auto& entry : std::filesystem::directory_iterator(cases)) {
    if (entry.path().extension() != ".toml") continue;
    SCOPED_TRACE(entry.path().string());
    EXPECT_NO_THROW({
      const Case c = LoadCase(entry.path());
      EXPECT_FALSE(c.name.empty());
    });
    ++count;
  }
  // Tables 4.1, 5.1, 6.1, 7.1–7.3 give at least 20 operating points.
  EXPECT_GE(count, 20);
}

TEST(CaseLoading, EveryShippedTireFileLoads) {
  const std::filesystem::path tires = std::filesystem::path(TPN_SOURCE_DIR) / "data" / "tires";
  for (const auto& entry : std::filesystem::directory_iterator(tires)) {
    if (entry.path().extension() != ".toml") continue;
    SCOPED_TRACE(entry.path().string());
    EXPECT_NO_THROW(LoadTireFile(entry.path()));
  }
}

TEST(CaseLoading, PiarcTireMatchesTable33AndTheRollingRadius) {
  const auto tire =
      LoadTireFile(std::filesystem::path(TPN_SOURCE_DIR) / "data/tires/piarc_smooth.toml");
  // Table 3.3 (calibrated): tread E_circ 1.0e8, E_cross 9.0e7, G 2.5e6 Pa, ν 0.45; sidewall
  // 1.5e8, 4.5e7, 1.5e7, 0.38; density 1200 kg/m³. Exact copies of the table.
  EXPECT_DOUBLE_EQ(tire.tread.E_circumferential_Pa, 1.0e8);
  EXPECT_DOUBLE_EQ(tire.tread.E_cross_Pa, 9.0e7);
  EXPECT_DOUBLE_EQ(tire.tread.G_Pa, 2.5e6);
  EXPECT_DOUBLE_EQ(tire.sidewall.E_circumferential_Pa, 1.5e8);
  EXPECT_DOUBLE_EQ(tire.sidewall.nu, 0.38);
  EXPECT_DOUBLE_EQ(tire.tread.density_kg_m3, 1200.0);
  // Table 3.1 thicknesses: tread 15 mm, sidewall 10 mm.
  EXPECT_DOUBLE_EQ(tire.geometry.tread_thickness_m, 0.015);
  EXPECT_DOUBLE_EQ(tire.geometry.sidewall_thickness_m, 0.010);
  // DESIGN.md §5: 8.35 rad/s free rolling at 10 km/h → r_e = (10/3.6)/8.35 = 0.3327 m (±1 mm).
  EXPECT_NEAR(tire.geometry.effective_rolling_radius_m, (10.0 / 3.6) / 8.35, 1e-3);
  EXPECT_EQ(tire.geometry.meridional_nodes, 51);
  EXPECT_EQ(tire.geometry.circumferential_divisions, 80);
}

}  // namespace
}  // namespace tpn::core

namespace tpn::core {
namespace {

TEST(SectionIsValid, DefaultsAreValid) {
  std::string why;
  EXPECT_TRUE(OperatingPoint{}.IsValid(&why)) << why;
  EXPECT_TRUE(PavementSpec{}.IsValid(&why)) << why;
  EXPECT_TRUE(AirProperties{}.IsValid(&why)) << why;
  EXPECT_TRUE(RunControl{}.IsValid(&why)) << why;
  EXPECT_TRUE(MeshSpec{}.IsValid(&why)) << why;
  EXPECT_TRUE(OutputSpec{}.IsValid(&why)) << why;
  EXPECT_TRUE(MicrophoneSpec{}.IsValid(&why)) << why;
}

TEST(SectionIsValid, NamesTheKeyValueAndAcceptedRange) {
  OperatingPoint op;
  op.speed_m_s = 300.0 / 3.6;
  std::string why;
  EXPECT_FALSE(op.IsValid(&why));
  EXPECT_EQ(why, "operating.speed_kmh = 300.0: out of range; accepted: 0 to 200 km/h");
}

TEST(SectionIsValid, RulesBetweenKeys) {
  RunControl run;
  run.fmin_Hz = 3000;
  run.fmax_Hz = 1000;
  std::string why;
  EXPECT_FALSE(run.IsValid(&why));
  EXPECT_NE(why.find("the band range is empty"), std::string::npos) << why;
  PavementSpec p;
  p.surface = Surface::kGrooved;
  p.groove_width_m = 0.01;
  p.groove_spacing_m = 0.008;
  EXPECT_FALSE(p.IsValid(&why));
  EXPECT_NE(why.find("groove_spacing_mm > groove_width_mm"), std::string::npos) << why;
  MeshSpec m;
  m.meridional_nodes = 31;
  m.meridional_refinement = 2;
  EXPECT_FALSE(m.IsValid(&why));
  EXPECT_NE(why.find("one of mesh.meridional_nodes and mesh.meridional_refinement"),
            std::string::npos)
      << why;
  Case c;
  c.microphones = {{"a", MicrophonePosition::kCpxRear}, {"a", MicrophonePosition::kCpxFront}};
  EXPECT_FALSE(c.IsValid(&why));
  EXPECT_NE(why.find("two microphones share a name"), std::string::npos) << why;
}

}  // namespace
}  // namespace tpn::core
