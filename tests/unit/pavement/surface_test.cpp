// Pavement surfaces: the smooth plane, rectangular grooves, extruded profiles and height grids —
// heights, periodicity, derivatives against finite differences, normals, the datum (max h = 0),
// the input checks and the case's surface.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "core/case.hpp"
#include "core/error.hpp"
#include "pavement/surface.hpp"
#include "pavement/texture.hpp"

namespace tpn::pavement {
namespace {

constexpr double kPi = 3.14159265358979323846;
using core::GrooveDirection;

// A smooth, non-symmetric periodic profile: two cosines over `periods` of 20 mm, step h.
struct Sinusoid {
  double a1_m = 0.4e-3, a2_m = 0.15e-3, wavelength_m = 0.02;
  [[nodiscard]] double Z(double x) const {
    const double k = 2 * kPi / wavelength_m;
    return a1_m * std::cos(k * x) + a2_m * std::sin(2 * k * x + 0.3);
  }
  [[nodiscard]] double Dz(double x) const {
    const double k = 2 * kPi / wavelength_m;
    return -a1_m * k * std::sin(k * x) + 2 * k * a2_m * std::cos(2 * k * x + 0.3);
  }
  [[nodiscard]] double Ddz(double x) const {
    const double k = 2 * kPi / wavelength_m;
    return -a1_m * k * k * std::cos(k * x) - 4 * k * k * a2_m * std::sin(2 * k * x + 0.3);
  }
};

Surface SinusoidProfile(const Sinusoid& s, double h, int samples, std::vector<double>* z_out) {
  std::vector<double> x(static_cast<std::size_t>(samples)), z(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) {
    x[i] = static_cast<double>(i) * h;
    z[i] = s.Z(x[i]);
  }
  if (z_out) *z_out = z;
  return Surface::FromProfile(x, z);
}

// Central differences of a surface's height and gradient at (x, y), step d.
void ExpectDerivativesMatchFiniteDifferences(const Surface& s, double x, double y, double d) {
  const HeightSample at = s.At(x, y);
  const double gx = (s.Height_m(x + d, y) - s.Height_m(x - d, y)) / (2 * d);
  const double gy = (s.Height_m(x, y + d) - s.Height_m(x, y - d)) / (2 * d);
  const double scale = std::max(1.0, at.gradient.norm());
  EXPECT_NEAR(at.gradient.x(), gx, 1e-6 * scale) << "x = " << x << ", y = " << y;
  EXPECT_NEAR(at.gradient.y(), gy, 1e-6 * scale) << "x = " << x << ", y = " << y;
  const Eigen::Vector2d dgx = (s.At(x + d, y).gradient - s.At(x - d, y).gradient) / (2 * d);
  const Eigen::Vector2d dgy = (s.At(x, y + d).gradient - s.At(x, y - d).gradient) / (2 * d);
  const double hscale = std::max(1.0, at.hessian_1_m.norm());
  EXPECT_NEAR(at.hessian_1_m(0, 0), dgx.x(), 1e-5 * hscale);
  EXPECT_NEAR(at.hessian_1_m(1, 0), dgx.y(), 1e-5 * hscale);
  EXPECT_NEAR(at.hessian_1_m(0, 1), dgy.x(), 1e-5 * hscale);
  EXPECT_NEAR(at.hessian_1_m(1, 1), dgy.y(), 1e-5 * hscale);
  EXPECT_EQ(at.hessian_1_m(0, 1), at.hessian_1_m(1, 0));
}

TEST(SmoothSurface, IsThePlaneZEqualsZeroEverywhere) {
  const Surface s = Surface::Smooth();
  EXPECT_TRUE(s.IsSmooth());
  EXPECT_EQ(s.Describe(), "smooth plane");
  for (double x : {-3.0, 0.0, 0.123, 7.5}) {
    for (double y : {-0.1, 0.0, 0.05}) {
      const HeightSample h = s.At(x, y);
      EXPECT_EQ(h.height_m, 0.0);
      EXPECT_EQ(h.gradient, Eigen::Vector2d::Zero());
      EXPECT_EQ(h.hessian_1_m, Eigen::Matrix2d::Zero());
      EXPECT_EQ(s.Normal(x, y), Eigen::Vector3d::UnitZ());
    }
  }
}

TEST(GroovedSurface, TransverseGroovesHaveLandAtTheOriginAndFloorMidway) {
  // Thesis §8.3.1 parameters; the case defaults: 5 mm wide, 25 mm spacing, 5 mm deep.
  const Surface s = Surface::Grooved(GrooveDirection::kTransverse, 0.005, 0.025, 0.005);
  EXPECT_FALSE(s.IsSmooth());
  EXPECT_EQ(s.Describe(), "transverse grooves 5 mm wide, 25 mm spacing, 5 mm deep");
  EXPECT_EQ(s.Height_m(0.0, 0.0), 0.0);               // land mid-way between grooves
  EXPECT_EQ(s.Height_m(0.0125, 0.0), -0.005);         // groove centre at spacing/2
  EXPECT_EQ(s.Height_m(0.0100 + 1e-9, 0.3), -0.005);  // just inside the groove's walls
  EXPECT_EQ(s.Height_m(0.0150 - 1e-9, -0.2), -0.005);
  EXPECT_EQ(s.Height_m(0.0100 - 1e-9, 0.0), 0.0);  // just outside: land
  EXPECT_EQ(s.Height_m(0.0150 + 1e-9, 0.0), 0.0);
  EXPECT_EQ(s.Height_m(-0.0125, 0.0), -0.005);  // grooves on both sides of the origin
  EXPECT_DOUBLE_EQ(s.PeriodX_m(), 0.025);
  EXPECT_EQ(s.PeriodY_m(), 0.0);
  for (int i = 0; i < 400; ++i) {
    const double x = -0.05 + 0.000371 * i;
    const double h = s.Height_m(x, 0.0);
    EXPECT_TRUE(h == 0.0 || h == -0.005) << x;
    EXPECT_EQ(h, s.Height_m(x + 0.025 * 3, 0.17)) << "period 25 mm, independent of y at x = " << x;
    EXPECT_EQ(s.At(x, 0.0).gradient, Eigen::Vector2d::Zero());  // flats: zero slope
    EXPECT_EQ(s.At(x, 0.0).hessian_1_m, Eigen::Matrix2d::Zero());
    EXPECT_EQ(s.Normal(x, 0.0), Eigen::Vector3d::UnitZ());
  }
}

TEST(GroovedSurface, LongitudinalGroovesVaryAcrossTheRoadOnly) {
  const Surface s = Surface::Grooved(GrooveDirection::kLongitudinal, 0.004, 0.02, 0.003);
  EXPECT_EQ(s.Describe(), "longitudinal grooves 4 mm wide, 20 mm spacing, 3 mm deep");
  EXPECT_EQ(s.Height_m(0.0, 0.0), 0.0);
  EXPECT_EQ(s.Height_m(0.0, 0.01), -0.003);
  EXPECT_EQ(s.Height_m(0.37, 0.01), -0.003);  // the same at any x
  EXPECT_EQ(s.Height_m(0.01, 0.0), 0.0);      // x = 10 mm is not a groove here
  EXPECT_EQ(s.PeriodX_m(), 0.0);
  EXPECT_DOUBLE_EQ(s.PeriodY_m(), 0.02);
}

TEST(GroovedSurface, RejectsGroovesWiderThanTheirSpacing) {
  EXPECT_THROW(Surface::Grooved(GrooveDirection::kTransverse, 0.03, 0.025, 0.005),
               core::InputError);
  EXPECT_THROW(Surface::Grooved(GrooveDirection::kTransverse, 0.005, 0.025, 0.0), core::InputError);
  EXPECT_THROW(Surface::Grooved(GrooveDirection::kTransverse, 0.0, 0.025, 0.005), core::InputError);
}

TEST(ProfileSurface, InterpolatesTheSamplesExactlyAndKeepsItsTopsAtZero) {
  const std::vector<double> x = {0.0, 1e-3, 2e-3, 3e-3, 4e-3, 5e-3, 6e-3, 7e-3};
  const std::vector<double> z = {0.1e-3, -0.4e-3, 0.3e-3, 0.25e-3, -0.6e-3, 0.0, 0.2e-3, -0.1e-3};
  const Surface s = Surface::FromProfile(x, z);
  // The datum shift is the interpolant's maximum, at least the largest sample.
  EXPECT_GE(s.DatumShift_m(), 0.3e-3);
  for (std::size_t i = 0; i < x.size(); ++i)
    EXPECT_NEAR(s.Height_m(x[i], 0.0), z[i] - s.DatumShift_m(), 1e-17) << "sample " << i;
  double top = -1;
  for (int i = 0; i <= 8000; ++i) top = std::max(top, s.Height_m(i * 1e-6, 0.0));
  EXPECT_LE(top, 1e-18);  // h ≤ 0 between the samples too (spline overshoot included)
  EXPECT_GT(top, -1e-9);  // and the dense sampling comes within 1 nm of the exact maximum 0
}

TEST(ProfileSurface, IsExtrudedAcrossTheWidthAndRepeatsWithPeriodSamplesTimesSpacing) {
  const Sinusoid shape;
  const Surface s = SinusoidProfile(shape, 0.5e-3, 200, nullptr);  // 100 mm
  EXPECT_DOUBLE_EQ(s.PeriodX_m(), 0.1);
  for (int i = 0; i < 300; ++i) {
    const double x = -0.13 + 0.00117 * i;
    const double h = s.Height_m(x, 0.0);
    EXPECT_EQ(h, s.Height_m(x, 0.731));  // extruded: no y dependence
    EXPECT_EQ(s.At(x, -0.2).gradient.y(), 0.0);
    EXPECT_NEAR(h, s.Height_m(x + 0.1, 0.0), 1e-15) << x;
    EXPECT_NEAR(h, s.Height_m(x - 0.3, 0.0), 1e-15) << x;
  }
}

TEST(ProfileSurface, SplineHeightGradientAndCurvatureFollowASmoothProfile) {
  // 40 samples per 20 mm wavelength: the cubic spline's errors are O(h⁴), O(h³), O(h²), i.e.
  // about 1e-5, 1e-4 and 1e-2 of the profile's own value, derivative and curvature scales.
  const Sinusoid shape;
  std::vector<double> z;
  const Surface s = SinusoidProfile(shape, 0.5e-3, 200, &z);
  const double k = 2 * kPi / shape.wavelength_m, a = shape.a1_m + shape.a2_m;
  for (int i = 0; i < 97; ++i) {
    const double x = 0.00113 + 0.001003 * i;  // off the knots (s''' jumps there)
    const HeightSample at = s.At(x, 0.0);
    EXPECT_NEAR(at.height_m + s.DatumShift_m(), shape.Z(x), 1e-4 * a) << x;
    EXPECT_NEAR(at.gradient.x(), shape.Dz(x), 1e-3 * a * 2 * k) << x;
    EXPECT_NEAR(at.hessian_1_m(0, 0), shape.Ddz(x), 2e-2 * a * 4 * k * k) << x;
    ExpectDerivativesMatchFiniteDifferences(s, x, 0.0, 1e-7);
  }
}

TEST(ProfileSurface, RejectsBadSamples) {
  EXPECT_THROW(Surface::FromProfile({0.0}, {0.0}), core::InputError);
  EXPECT_THROW(Surface::FromProfile({0.0, 1.0}, {0.0}), core::InputError);
  EXPECT_THROW(Surface::FromProfile({0.0, 1.0, 0.5}, {0.0, 0.0, 0.0}), core::InputError);
  EXPECT_THROW(Surface::FromProfile({0.0, 1.0, 2.5}, {0.0, 0.0, 0.0}), core::InputError);
  EXPECT_THROW(Surface::FromProfile({0.0, 1.0, 2.0}, {0.0, NAN, 0.0}), core::InputError);
}

// z(x, y) = a cos(2πx/λx) sin(2πy/λy + 0.4) + b cos(2πx/λx' + 1), sampled on a periodic grid.
Eigen::MatrixXd WavyGrid(int rows, int cols, double dx, double dy) {
  Eigen::MatrixXd z(rows, cols);
  for (int i = 0; i < rows; ++i) {
    for (int j = 0; j < cols; ++j) {
      const double x = i * dx, y = j * dy;
      z(i, j) =
          0.3e-3 * std::cos(2 * kPi * x / (rows * dx)) * std::sin(2 * kPi * y / (cols * dy) + 0.4) +
          0.1e-3 * std::cos(4 * kPi * x / (rows * dx) + 1.0);
    }
  }
  return z;
}

TEST(GridSurface, InterpolatesTheNodesAndIsPeriodicInBothDirections) {
  const double dx = 1e-3, dy = 2e-3;
  const Eigen::MatrixXd z = WavyGrid(24, 12, dx, dy);
  const Surface s = Surface::FromGrid(dx, dy, z);
  EXPECT_DOUBLE_EQ(s.PeriodX_m(), 0.024);
  EXPECT_DOUBLE_EQ(s.PeriodY_m(), 0.024);
  EXPECT_GE(s.DatumShift_m(), z.maxCoeff());
  for (int i = 0; i < 24; ++i)
    for (int j = 0; j < 12; ++j)
      EXPECT_NEAR(s.Height_m(i * dx, j * dy), z(i, j) - s.DatumShift_m(), 1e-17);
  double top = -1, x_top = 0, y_top = 0;
  for (int i = 0; i < 240; ++i) {
    for (int j = 0; j < 240; ++j) {
      const double x = i * 1e-4, y = j * 1e-4;
      const double h = s.Height_m(x, y);
      if (h > top) {
        top = h;
        x_top = x;
        y_top = y;
      }
      if (i % 17 == 0 && j % 13 == 0) {
        EXPECT_NEAR(h, s.Height_m(x + 0.024, y - 0.048), 1e-15);
        EXPECT_NEAR(h, s.Height_m(x - 0.072, y + 0.024), 1e-15);
      }
    }
  }
  // Refined around the best sample at 1 µm: with curvatures ≈ 100 1/m the sampled maximum then
  // lies within ½·100·(1e-6)²·2 = 1e-10 m of the true one, which the datum puts at 0.
  for (int i = -100; i <= 100; ++i)
    for (int j = -100; j <= 100; ++j)
      top = std::max(top, s.Height_m(x_top + i * 1e-6, y_top + j * 1e-6));
  EXPECT_LE(top, 1e-18);
  EXPECT_GT(top, -1e-10);
}

TEST(GridSurface, GradientAndHessianMatchFiniteDifferences) {
  const double dx = 1e-3, dy = 2e-3;
  const Surface s = Surface::FromGrid(dx, dy, WavyGrid(24, 12, dx, dy));
  for (int i = 0; i < 11; ++i)  // points off the knot lines, where the third derivatives jump
    ExpectDerivativesMatchFiniteDifferences(s, 0.00133 + 0.00211 * i, 0.00071 + 0.00193 * i, 1e-7);
}

TEST(GridSurface, RejectsBadGrids) {
  EXPECT_THROW(Surface::FromGrid(0.0, 1e-3, Eigen::MatrixXd::Zero(3, 3)), core::InputError);
  EXPECT_THROW(Surface::FromGrid(1e-3, 1e-3, Eigen::MatrixXd::Zero(1, 3)), core::InputError);
  Eigen::MatrixXd z = Eigen::MatrixXd::Zero(3, 3);
  z(1, 2) = NAN;
  EXPECT_THROW(Surface::FromGrid(1e-3, 1e-3, z), core::InputError);
}

TEST(SurfaceNormal, IsUnitUpwardAndAgainstTheGradient) {
  const Surface profile = SinusoidProfile(Sinusoid{}, 0.5e-3, 200, nullptr);
  const Surface grid = Surface::FromGrid(1e-3, 2e-3, WavyGrid(24, 12, 1e-3, 2e-3));
  for (const Surface* s : {&profile, &grid}) {
    for (int i = 0; i < 50; ++i) {
      const double x = 0.0009 * i, y = 0.0011 * i;
      const Eigen::Vector3d n = s->Normal(x, y);
      const Eigen::Vector2d g = s->At(x, y).gradient;
      EXPECT_NEAR(n.norm(), 1.0, 1e-15);
      EXPECT_GT(n.z(), 0.0);
      EXPECT_NEAR(n.x(), -g.x() * n.z(), 1e-15);
      EXPECT_NEAR(n.y(), -g.y() * n.z(), 1e-15);
    }
  }
}

TEST(SurfaceFromCase, BuildsEachKindOfTheSpec) {
  core::PavementSpec spec;
  EXPECT_TRUE(SurfaceFromCase(spec, ".").IsSmooth());

  spec.surface = core::Surface::kGrooved;
  spec.groove_direction = core::GrooveDirection::kLongitudinal;
  EXPECT_EQ(SurfaceFromCase(spec, ".").Describe(),
            "longitudinal grooves 5 mm wide, 25 mm spacing, 5 mm deep");

  spec.surface = core::Surface::kTextured;
  spec.texture_file = "example_profile.csv";
  const Surface file =
      SurfaceFromCase(spec, std::filesystem::path(TPN_SOURCE_DIR) / "data/textures");
  EXPECT_EQ(file.Describe().rfind("profile example_profile.csv, 0.4 m, MPD ", 0), 0u)
      << file.Describe();

  spec.texture_file.clear();
  spec.texture_mpd_m = 0.8e-3;
  spec.texture_seed = 42;
  const Surface generated = SurfaceFromCase(spec, ".");
  EXPECT_NEAR(MeanProfileDepth_m(generated, 4.0), 0.8e-3, 1e-9 * 0.8e-3);
  EXPECT_EQ(generated.Describe(), "profile generated (seed 42), 4 m, MPD 0.80 mm");
}

}  // namespace
}  // namespace tpn::pavement
