// Microphone placement (ISO 11819-2 CPX, AASHTO T 360 OBSI, points) and the thesis §4.5
// collection points.
#include "acoustics/microphones.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "core/error.hpp"

namespace tpn::acoustics {
namespace {

// A 190 mm wide passenger tire, R = 0.32 m, loaded to an axle height of 0.31 m (thesis §4.5's
// collection points put the road 0.31 m below the axle); patch half length √(R² − h²) = 0.079 m.
TireEnvelope Tire190() {
  TireEnvelope t;
  t.outer_radius_m = 0.32;
  t.section_width_m = 0.19;
  t.axle_height_m = 0.31;
  t.patch_half_length_m = 0.079;
  return t;
}

core::MicrophoneSpec Spec(core::MicrophonePosition position, std::string name = "") {
  core::MicrophoneSpec s;
  s.name = std::move(name);
  s.position = position;
  return s;
}

core::MicrophoneSpec Point(std::string name, double x, double y, double z) {
  core::MicrophoneSpec s = Spec(core::MicrophonePosition::kPoint, std::move(name));
  s.x_m = x;
  s.y_m = y;
  s.z_m = z;
  return s;
}

TEST(PlaceMicrophones, CpxRearAndFrontFollowIso11819_2) {
  const std::vector<Probe> p = PlaceMicrophones(
      {Spec(core::MicrophonePosition::kCpxRear), Spec(core::MicrophonePosition::kCpxFront)},
      Tire190());
  ASSERT_EQ(p.size(), 2u);
  // ISO 11819-2 / thesis Fig 2.16: 200 mm behind the axle, 200 mm from the sidewall at
  // w/2 = 0.095 m, 100 mm above the road. Exact up to round-off of 0.095 + 0.2 (4 ulp).
  EXPECT_EQ(p[0].name, "cpx_rear");  // empty name takes the position's name
  EXPECT_DOUBLE_EQ(p[0].position_m.x(), -0.2);
  EXPECT_DOUBLE_EQ(p[0].position_m.y(), 0.095 + 0.2);
  EXPECT_DOUBLE_EQ(p[0].position_m.z(), 0.1);
  EXPECT_EQ(p[1].name, "cpx_front");
  EXPECT_DOUBLE_EQ(p[1].position_m.x(), 0.2);  // 200 mm ahead of the axle
}

TEST(PlaceMicrophones, ObsiAtThePatchEdgesFollowAashtoT360) {
  TireEnvelope t = Tire190();
  t.centre_y_m = 0.01;  // the sidewall moves with the tire's mid-plane
  const std::vector<Probe> p =
      PlaceMicrophones({Spec(core::MicrophonePosition::kObsiLeading, "lead"),
                        Spec(core::MicrophonePosition::kObsiTrailing, "trail")},
                       t);
  ASSERT_EQ(p.size(), 2u);
  // AASHTO T 360: 101.6 mm (4 in) from the sidewall, 76.2 mm (3 in) above the road, at the
  // leading / trailing edge x = ±patch_half_length. Exact up to round-off (4 ulp).
  EXPECT_EQ(p[0].name, "lead");
  EXPECT_DOUBLE_EQ(p[0].position_m.x(), 0.079);
  EXPECT_DOUBLE_EQ(p[0].position_m.y(), 0.01 + 0.095 + 0.1016);
  EXPECT_DOUBLE_EQ(p[0].position_m.z(), 0.0762);
  EXPECT_DOUBLE_EQ(p[1].position_m.x(), -0.079);
}

TEST(PlaceMicrophones, PointIsTakenAsGiven) {
  const std::vector<Probe> p = PlaceMicrophones({Point("far", 1.0, -2.0, 0.5)}, Tire190());
  ASSERT_EQ(p.size(), 1u);
  EXPECT_EQ(p[0].position_m, Eigen::Vector3d(1.0, -2.0, 0.5));  // copied, bit for bit
}

TEST(PlaceMicrophones, PointInsideTheTireIsRejectedNamingIt) {
  // (0, 0, 0.1): 0.21 m from the axle (< R = 0.32) on the mid-plane: in the rubber.
  try {
    (void)PlaceMicrophones({Point("inner_mic", 0.0, 0.0, 0.1)}, Tire190());
    FAIL() << "expected core::InputError";
  } catch (const core::InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("microphones.inner_mic"), std::string::npos) << what;
    EXPECT_NE(what.find("inside the tire"), std::string::npos) << what;
    EXPECT_NE(what.find("(0, 0, 0.1)"), std::string::npos) << what;
  }
  // The same x, z beside the sidewall (|y| = 0.1 > w/2) is in the air.
  EXPECT_NO_THROW((void)PlaceMicrophones({Point("beside", 0.0, 0.1, 0.1)}, Tire190()));
}

TEST(PlaceMicrophones, PointBelowTheRoadIsRejected) {
  try {
    (void)PlaceMicrophones({Point("buried", 1.0, 0.0, -0.01)}, Tire190());
    FAIL() << "expected core::InputError";
  } catch (const core::InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("buried"), std::string::npos) << what;
    EXPECT_NE(what.find("below the road"), std::string::npos) << what;
  }
}

TEST(TireEnvelope, AxleAboveTheTreadIsInvalid) {
  TireEnvelope t = Tire190();
  t.axle_height_m = 0.33;  // > R = 0.32
  std::string why;
  EXPECT_FALSE(t.IsValid(&why));
  EXPECT_NE(why.find("axle_height_m"), std::string::npos) << why;
  EXPECT_THROW((void)PlaceMicrophones({}, t), core::InputError);
}

TEST(ThesisCollectionPoints, ConvertedForAnAxleHeightOf031) {
  const std::vector<Probe> p = ThesisCollectionPoints(Tire190());
  ASSERT_EQ(p.size(), 2u);
  // Thesis §4.5: (−0.1, 0.05, −0.31) with z_road = z + 0.31 = 0 → raised to 5 mm (rule 1). It is
  // then hypot(0.1, 0.305) = 0.32097 m from the axle, outside R = 0.32: x is kept. Tolerance
  // 1e-12 m for the round-off of −0.31 + 0.31.
  EXPECT_EQ(p[0].name, "collection_1_patch");
  EXPECT_NEAR(p[0].position_m.x(), -0.1, 1e-12);
  EXPECT_NEAR(p[0].position_m.y(), 0.05, 1e-12);
  EXPECT_NEAR(p[0].position_m.z(), 0.005, 1e-12);
  // (−0.2, 0.29, −0.22) → z = 0.09 m, beside the sidewall: unchanged (1e-12 m round-off).
  EXPECT_EQ(p[1].name, "collection_2_microphone");
  EXPECT_NEAR(p[1].position_m.x(), -0.2, 1e-12);
  EXPECT_NEAR(p[1].position_m.y(), 0.29, 1e-12);
  EXPECT_NEAR(p[1].position_m.z(), 0.09, 1e-12);
}

TEST(ThesisCollectionPoints, PointInTheRubberIsMovedBehindTheTire) {
  TireEnvelope t = Tire190();
  t.outer_radius_m = 0.33;  // point 1 at 0.32097 m from the axle is now inside
  const std::vector<Probe> p = ThesisCollectionPoints(t);
  // Rule 2: |x| = √((R + 0.005)² − (z − h)²) = √(0.335² − 0.305²) = √0.0192, at the trailing side
  // (x < 0), height kept at 5 mm. 1e-12 m round-off.
  EXPECT_NEAR(p[0].position_m.x(), -std::sqrt(0.0192), 1e-12);
  EXPECT_NEAR(p[0].position_m.z(), 0.005, 1e-12);
  EXPECT_FALSE(IsInsideTire(t, p[0].position_m));
}

}  // namespace
}  // namespace tpn::acoustics
