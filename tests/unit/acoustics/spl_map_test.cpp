// SplMap grid, accumulation and Eq 4.23, its CSV and SVG output.
#include "acoustics/spl_map.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/error.hpp"

namespace tpn::acoustics {
namespace {

TireEnvelope Tire() {
  TireEnvelope t;
  t.outer_radius_m = 0.30;
  t.section_width_m = 0.20;
  t.axle_height_m = 0.29;
  t.patch_half_length_m = 0.077;
  return t;
}

// `periods` whole periods of A·sin + offset at every point, N samples per period, weight dt.
void AccumulateTone(SplMap& map, double amplitude_Pa, double offset_Pa, int periods) {
  const int per_period = 40;
  const double f = 1000.0, dt = 1.0 / (f * per_period);
  std::vector<double> p(map.Points().size());
  for (int k = 0; k < periods * per_period; ++k) {
    const double value =
        offset_Pa + amplitude_Pa * std::sin(2.0 * std::numbers::pi * k / per_period);
    std::fill(p.begin(), p.end(), value);
    map.Accumulate(p, dt);
  }
}

TEST(DefaultSplMap, CoversTheTireAndTheCpxMicrophones) {
  const SplMapOptions o = DefaultSplMap(Tire());
  // By construction (spl_map.hpp): z = 0.1 m, x ±(R + 0.15), y ±(w/2 + 0.3); 1e-12 m round-off.
  EXPECT_DOUBLE_EQ(o.height_m, 0.1);
  EXPECT_NEAR(o.x_max_m, 0.45, 1e-12);
  EXPECT_NEAR(o.x_min_m, -0.45, 1e-12);
  EXPECT_NEAR(o.y_max_m, 0.40, 1e-12);
  EXPECT_TRUE(o.IsValid(nullptr));
  const SplMap map(o, Tire());
  EXPECT_EQ(map.CountX(), 91);  // 0.9 m / 10 mm + 1
  EXPECT_EQ(map.CountY(), 81);
  EXPECT_EQ(map.Points().size(), 91u * 81u);
}

TEST(SplMap, UniformToneGivesEq423Everywhere) {
  const double amplitude = 0.5;
  // Eq 4.23 with p_rms = A/√2 (whole periods: the discrete mean of sin² is exactly 1/2).
  const double expected = 20.0 * std::log10(amplitude / std::sqrt(2.0) / 2e-5);
  for (bool remove_mean : {true, false}) {
    SplMapOptions o = DefaultSplMap(Tire());
    o.remove_mean = remove_mean;
    SplMap map(o, Tire());
    AccumulateTone(map, amplitude, 0.0, 5);
    EXPECT_NEAR(map.AccumulatedTime_s(), 5e-3, 1e-15);
    const std::vector<double> spl = map.SplDb();
    int outside = 0;
    for (std::size_t k = 0; k < spl.size(); ++k) {
      if (map.InsideTire()[k]) {
        EXPECT_TRUE(std::isnan(spl[k])) << k;  // inside the tire: NaN by definition
      } else {
        ++outside;
        ASSERT_NEAR(spl[k], expected, 0.01) << k << " remove_mean " << remove_mean;
      }
    }
    EXPECT_GT(outside, 0);
  }
}

TEST(SplMap, RemovingALargeMeanKeepsTheToneLevel) {
  // The sound of 0.02 Pa amplitude on an absolute pressure of 101325 Pa (ratio 2e-7): West's
  // update recovers Eq 4.23 of the fluctuation to 0.01 dB, which Σp² − (Σp)²/T would not.
  SplMap map(DefaultSplMap(Tire()), Tire());
  AccumulateTone(map, 0.02, 101325.0, 5);
  const double expected = 20.0 * std::log10(0.02 / std::sqrt(2.0) / 2e-5);
  EXPECT_NEAR(map.SplDb().front(), expected, 0.01);
  EXPECT_NEAR(map.MeanPa().front(), 101325.0, 1e-6);  // the mean, to 1e-11 relative
}

TEST(SplMap, PointsInTheTireAreMarked) {
  const SplMap map(DefaultSplMap(Tire()), Tire());
  const auto& pts = map.Points();
  for (std::size_t k = 0; k < pts.size(); ++k) {
    // The grid contains (0, 0, 0.1): 0.19 m below the axle, on the mid-plane, in the rubber.
    if (pts[k].norm() < 0.1 + 1e-9) {
      EXPECT_TRUE(map.InsideTire()[k]) << k;
    }
    EXPECT_EQ(map.InsideTire()[k], IsInsideTire(Tire(), pts[k])) << k;
  }
  EXPECT_FALSE(map.InsideTire().front());        // corner (−0.45, −0.4)
  EXPECT_TRUE(std::isnan(map.SplDb().front()));  // nothing accumulated yet
}

TEST(SplMap, NonFinitePressureOutsideTheTireIsANumericalError) {
  SplMap map(DefaultSplMap(Tire()), Tire());
  std::vector<double> p(map.Points().size(), 0.0);
  for (std::size_t k = 0; k < p.size(); ++k) {
    if (map.InsideTire()[k]) p[k] = std::nan("");  // ignored there
  }
  EXPECT_NO_THROW(map.Accumulate(p, 1e-5));
  p.front() = std::nan("");
  EXPECT_THROW(map.Accumulate(p, 1e-5), core::NumericalError);
  EXPECT_THROW(map.Accumulate(std::vector<double>(3, 0.0), 1e-5), std::invalid_argument);
  p.front() = 0.0;
  EXPECT_THROW(map.Accumulate(p, -1e-5), std::invalid_argument);
}

TEST(SplMapOptions, InvalidValuesAreNamed) {
  SplMapOptions o;
  o.spacing_m = 0.0;
  std::string why;
  EXPECT_FALSE(o.IsValid(&why));
  EXPECT_NE(why.find("spl_map.spacing_m"), std::string::npos) << why;
  o = SplMapOptions{};
  o.spacing_m = 1e-4;  // 9001 × 8001 points > kMaxPoints
  EXPECT_FALSE(o.IsValid(&why));
  EXPECT_NE(why.find("points"), std::string::npos) << why;
  o = SplMapOptions{};
  o.x_max_m = o.x_min_m;
  EXPECT_FALSE(o.IsValid(&why));
  EXPECT_NE(why.find("spl_map.x_max_m"), std::string::npos) << why;
  EXPECT_THROW((SplMap{o, Tire()}), core::InputError);
}

TEST(SplMapCsv, ColumnsAndNanInsideTheTire) {
  SplMapOptions o = DefaultSplMap(Tire());
  o.spacing_m = 0.05;
  SplMap map(o, Tire());
  AccumulateTone(map, 1.0, 0.0, 1);
  const std::string csv = SplMapCsv(map);
  EXPECT_EQ(csv.substr(0, csv.find('\n')), "x_m,y_m,z_m,spl_dB");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'),
            static_cast<long>(map.Points().size()) + 1);  // header + one row per point
  EXPECT_NE(csv.find(",nan\n"), std::string::npos);
  EXPECT_NE(csv.find("\n-0.45,-0.4,0.1,"), std::string::npos);  // first point, x fastest
}

TEST(SplMapSvg, IsAStandaloneSvgWithTheTireOutline) {
  SplMapOptions o = DefaultSplMap(Tire());
  o.spacing_m = 0.03;
  SplMap map(o, Tire());
  AccumulateTone(map, 1.0, 0.0, 1);
  const std::vector<Probe> mics = {{"cpx_rear", Eigen::Vector3d(-0.2, 0.3, 0.1)}};
  const std::string svg = SplMapSvg(map, Tire(), "SPL map test", mics);
  EXPECT_EQ(svg.rfind("<?xml", 0), 0u);  // io's SVG header starts with the XML declaration
  EXPECT_NE(svg.find("<svg"), std::string::npos);
  EXPECT_NE(svg.find("<g class=\"outlines\""), std::string::npos);  // tire and microphone
  EXPECT_NE(svg.find("cpx_rear"), std::string::npos);               // footnote
  EXPECT_NE(svg.find("</svg>"), std::string::npos);
}

}  // namespace
}  // namespace tpn::acoustics
