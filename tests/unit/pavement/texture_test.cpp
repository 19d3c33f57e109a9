// Texture: the ISO 13473-1 mean profile depth on profiles whose MPD follows by hand, generated
// profiles (target MPD, determinism), and texture files — reading and every rejected input.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "core/error.hpp"
#include "pavement/surface.hpp"
#include "pavement/texture.hpp"

namespace tpn::pavement {
namespace {

constexpr double kPi = 3.14159265358979323846;

// A sampled cosine z_j = a cos(2π (j + ½)/P) with P samples per period, `samples` in all.
std::vector<double> HalfSampleCosine(double a, int period, int samples) {
  std::vector<double> z(static_cast<std::size_t>(samples));
  for (int j = 0; j < samples; ++j)
    z[static_cast<std::size_t>(j)] = a * std::cos(2 * kPi * (j + 0.5) / period);
  return z;
}

// Derivation. Over a baseline of N = 200 samples (100 mm at 0.5 mm) holding whole periods of P
// samples, Σ_j z_j = 0 and Σ_j j·z_j = Re(a e^{iφ} N / (e^{iθ} − 1)) = (N a / 2)(sin φ cot(θ/2) −
// cos φ) with θ = 2π/P, which vanishes for the phase φ = θ/2 used here. So the regression line is
// z = 0 and the mean level 0. Each 50 mm half holds whole periods, whose largest sample is
// a cos(θ/2) (at j + ½ = ±½ mod P). Hence MSD = MPD = a cos(π/P) exactly; for the continuous
// sinusoid (P → ∞) MPD = a, its amplitude.
TEST(MeanProfileDepth, SampledCosineHasMpdEqualToItsSampledPeak) {
  const double a = 0.7e-3;
  for (int period : {10, 20, 25, 50, 100}) {  // 5, 10, 12.5, 25, 50 mm: all divide 50 mm
    const double mpd = MeanProfileDepth_m(HalfSampleCosine(a, period, 2000), 0.5e-3);
    EXPECT_NEAR(mpd, a * std::cos(kPi / period), 1e-12 * a) << "P = " << period;
  }
}

TEST(MeanProfileDepth, FinelySampledSinusoidHasMpdEqualToItsAmplitude) {
  // 10 mm wavelength at 10 µm spacing (P = 1000): a cos(π/1000) = a (1 − 4.9e-6).
  const double a = 0.4e-3;
  EXPECT_NEAR(MeanProfileDepth_m(HalfSampleCosine(a, 1000, 40000), 1e-5), a, 5e-6 * a);
}

// Derivation. A square wave of period P samples, land (0) on P − g samples and groove floor (−d)
// on g samples placed symmetrically in the period (so the baseline is symmetric about its centre
// and the regression slope is 0). The mean level is −d·g/P; every 50 mm half holds land, so both
// peaks are 0: MSD = 0 − (−d g/P) = d·g/P — the depth times the GROOVE fraction (not the land
// fraction).
TEST(MeanProfileDepth, SquareWaveOfGroovesHasDepthTimesGrooveFraction) {
  const double d = 5e-3;
  const int period = 50, grooved = 10;  // 25 mm spacing, 5 mm grooves at 0.5 mm
  std::vector<double> z(1000);
  for (std::size_t j = 0; j < z.size(); ++j) {
    const int r = static_cast<int>(j % period);
    z[j] = (r >= (period - grooved) / 2 && r < (period + grooved) / 2) ? -d : 0.0;
  }
  EXPECT_NEAR(MeanProfileDepth_m(z, 0.5e-3), d * grooved / period, 1e-12 * d);
  // The grooved Surface sampled from x = 0: the same 20 % groove fraction up to one sample per
  // wall (the walls fall on samples) and the small regression tilt that asymmetry brings.
  const Surface s = Surface::Grooved(core::GrooveDirection::kTransverse, 0.005, 0.025, d);
  EXPECT_NEAR(MeanProfileDepth_m(s, 1.0), 0.2 * d, 0.025 * d);
}

TEST(MeanProfileDepth, IsZeroForAPlaneAtAnyTilt) {
  EXPECT_EQ(MeanProfileDepth_m(std::vector<double>(600, -0.3e-3), 0.5e-3), 0.0);
  EXPECT_EQ(MeanProfileDepth_m(Surface::Smooth()), 0.0);
  std::vector<double> tilted(600);
  for (std::size_t j = 0; j < tilted.size(); ++j)
    tilted[j] = 0.01 * 0.5e-3 * static_cast<double>(j);
  EXPECT_NEAR(MeanProfileDepth_m(tilted, 0.5e-3), 0.0, 1e-15);
}

TEST(MeanProfileDepth, IsInvariantUnderALinearSlopeAndLinearInScale) {
  GeneratedTextureOptions o;
  o.length_m = 1.0;
  const std::vector<double> z = GenerateProfile_m(o);
  std::vector<double> sloped = z, scaled = z;
  for (std::size_t j = 0; j < z.size(); ++j) {
    sloped[j] += 0.02 * 0.5e-3 * static_cast<double>(j) - 1e-3;  // 2 % grade, offset
    scaled[j] *= 3.0;
  }
  const double mpd = MeanProfileDepth_m(z, 0.5e-3);
  EXPECT_NEAR(MeanProfileDepth_m(sloped, 0.5e-3), mpd, 1e-10 * mpd);
  EXPECT_NEAR(MeanProfileDepth_m(scaled, 0.5e-3), 3.0 * mpd, 1e-12 * mpd);
}

TEST(MeanProfileDepth, UsesWholeBaselinesOnlyAndInterpolatesDropouts) {
  // 250 mm: two baselines of 100 mm, the last 50 mm (a large spike) is not evaluated.
  std::vector<double> z = HalfSampleCosine(1e-3, 20, 500);
  const double two_baselines = MeanProfileDepth_m(z, 0.5e-3);
  z[450] = 1.0;
  EXPECT_EQ(MeanProfileDepth_m(z, 0.5e-3), two_baselines);
  // A dropout at a trough is filled from its neighbours (z[10], z[11] straddle the trough).
  std::vector<double> with_dropout = HalfSampleCosine(1e-3, 20, 400);
  std::vector<double> filled = with_dropout;
  with_dropout[10] = NAN;
  filled[10] = 0.5 * (filled[9] + filled[11]);
  EXPECT_EQ(MeanProfileDepth_m(with_dropout, 0.5e-3), MeanProfileDepth_m(filled, 0.5e-3));
  // A baseline with more than 10 % dropouts is left out: only the second one counts.
  std::vector<double> bad_first = HalfSampleCosine(1e-3, 20, 400);
  for (int j = 0; j < 30; ++j) bad_first[static_cast<std::size_t>(j)] = NAN;
  bad_first[300] = 5e-3;  // a peak that only the second baseline sees
  EXPECT_NEAR(
      MeanProfileDepth_m(bad_first, 0.5e-3),
      MeanProfileDepth_m(std::vector<double>(bad_first.begin() + 200, bad_first.end()), 0.5e-3),
      1e-18);
}

TEST(MeanProfileDepth, RejectsProfilesShorterThanABaseline) {
  EXPECT_THROW(MeanProfileDepth_m(std::vector<double>(199, 0.0), 0.5e-3), core::InputError);
  EXPECT_THROW(MeanProfileDepth_m(std::vector<double>(400, 0.0), 0.0), core::InputError);
  EXPECT_THROW(MeanProfileDepth_m(std::vector<double>(400, NAN), 0.5e-3), core::InputError);
}

TEST(GeneratedProfile, HitsTheRequestedMpdAndDependsOnlyOnTheSeed) {
  GeneratedTextureOptions o;
  o.mpd_m = 0.62e-3;
  o.seed = 7;
  const std::vector<double> a = GenerateProfile_m(o);
  ASSERT_EQ(a.size(), 8000u);  // 4 m at 0.5 mm
  EXPECT_NEAR(MeanProfileDepth_m(a, o.spacing_m), o.mpd_m, 1e-9 * o.mpd_m);
  double mean = 0;
  for (double v : a) mean += v;
  EXPECT_NEAR(mean / 8000.0, 0.0, 1e-12 * o.mpd_m);
  EXPECT_EQ(GenerateProfile_m(o), a);  // the same seed: bit-identical
  o.seed = 8;
  const std::vector<double> b = GenerateProfile_m(o);
  EXPECT_NE(b, a);
  EXPECT_NEAR(MeanProfileDepth_m(b, o.spacing_m), o.mpd_m, 1e-9 * o.mpd_m);
  // The surface made from it keeps that MPD (samples reproduced, datum shifted).
  EXPECT_NEAR(MeanProfileDepth_m(GeneratedSurface(o), 4.0), o.mpd_m, 1e-9 * o.mpd_m);
}

TEST(GeneratedProfile, IsPeriodicOverItsLength) {
  // Every component has a whole number of periods in L: continuing the synthesis one sample
  // past the end gives the first sample, so the spline's wrap joins smoothly. Check the jump
  // across the wrap against the typical jump between neighbours.
  GeneratedTextureOptions o;
  o.length_m = 0.5;
  const std::vector<double> z = GenerateProfile_m(o);
  double typical = 0;
  for (std::size_t j = 1; j < z.size(); ++j) typical = std::max(typical, std::abs(z[j] - z[j - 1]));
  EXPECT_LT(std::abs(z.front() - z.back()), typical);
}

TEST(GeneratedProfile, RejectsBadOptionsNamingTheField) {
  GeneratedTextureOptions o;
  std::string why;
  EXPECT_TRUE(o.IsValid(&why));
  o.mpd_m = -1;
  EXPECT_FALSE(o.IsValid(&why));
  EXPECT_NE(why.find("mpd_m"), std::string::npos) << why;
  EXPECT_THROW(GenerateProfile_m(o), core::InputError);
  o = {};
  o.length_m = 0.05;
  EXPECT_FALSE(o.IsValid(&why));
  EXPECT_NE(why.find("length_m"), std::string::npos) << why;
  o = {};
  o.min_wavelength_m = 0.6;
  EXPECT_FALSE(o.IsValid(&why));
  EXPECT_NE(why.find("max_wavelength_m"), std::string::npos) << why;
}

// A scratch folder under the build tree per test.
class TextureFile : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = std::filesystem::path(TPN_BINARY_DIR) / "tests-tmp" / "unit_pavement" /
           (std::string(info->test_suite_name()) + "." + info->name());
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override {
    if (!HasFailure()) std::filesystem::remove_all(dir_);
  }
  std::filesystem::path Write(std::string_view name, std::string_view content) const {
    const std::filesystem::path path = dir_ / name;
    std::ofstream(path, std::ios::binary) << content;
    return path;
  }
  // Reading `content` fails with a message that contains the file name and every piece.
  void ExpectRejected(std::string_view name, std::string_view content,
                      const std::vector<std::string>& pieces) const {
    const auto path = Write(name, content);
    try {
      ReadTextureFile(path);
      ADD_FAILURE() << name << ": no InputError";
    } catch (const core::InputError& e) {
      const std::string message = e.what();
      EXPECT_NE(message.find(std::string(name)), std::string::npos) << message;
      for (const auto& piece : pieces)
        EXPECT_NE(message.find(piece), std::string::npos)
            << "lacks \"" << piece << "\": " << message;
    }
  }
  std::filesystem::path dir_;
};

TEST_F(TextureFile, ReadsTheShippedExampleInMillimetres) {
  const auto file = std::filesystem::path(TPN_SOURCE_DIR) / "data/textures/example_profile.csv";
  const Surface s = ReadTextureFile(file);
  EXPECT_DOUBLE_EQ(s.PeriodX_m(), 0.4);
  // First rows of the file: 0.0,0.3559 and 0.5,0.2902 (mm).
  EXPECT_NEAR(s.Height_m(0.0, 0.0) - s.Height_m(0.5e-3, 0.0), (0.3559 - 0.2902) * 1e-3, 1e-15);
  EXPECT_EQ(s.Describe().rfind("profile example_profile.csv, 0.4 m, MPD ", 0), 0u);
}

TEST_F(TextureFile, ReadsMetresCommentsAndAGrid) {
  const Surface p =
      ReadTextureFile(Write("m.csv", "# c\n\nx_m, z_m\r\n0,0\n0.001,-0.0002\n0.002,0.0001\n"));
  EXPECT_NEAR(p.Height_m(0.001, 0.0) - p.Height_m(0.002, 0.0), -0.0003, 1e-15);
  const Surface g = ReadTextureFile(
      Write("g.csv", "grid_z_mm,dx_mm=1,dy_mm=2\n0,-0.3,-0.1\n-0.2,0.1,0\n# end\n"));
  EXPECT_DOUBLE_EQ(g.PeriodX_m(), 0.002);
  EXPECT_DOUBLE_EQ(g.PeriodY_m(), 0.006);
  EXPECT_NEAR(g.Height_m(0.001, 0.002) - g.Height_m(0.0, 0.002), 0.4e-3, 1e-15);
  EXPECT_NE(g.Describe().find("g.csv"), std::string::npos) << g.Describe();
}

TEST_F(TextureFile, RejectsEachBadInputNamingFileLineAndValue) {
  ExpectRejected("empty.csv", "", {"empty file", "x_mm,z_mm"});
  ExpectRejected("comments.csv", "# only\n# comments\n", {"empty file"});
  ExpectRejected("header.csv", "x,z\n0,0\n1,0\n", {":1:", "unknown header", "x_m,z_m"});
  ExpectRejected("fields.csv", "x_mm,z_mm\n0,0\n0.5,1,2\n", {":3:", "3 fields", "2 fields"});
  ExpectRejected("missing.csv", "x_mm,z_mm\n0,0\n0.5,\n", {":3:", "'z_mm'", "missing value"});
  ExpectRejected("word.csv", "x_mm,z_mm\n0,0\n0.5,abc\n", {":3:", "abc", "not a number"});
  ExpectRejected("nan.csv", "x_mm,z_mm\n0,0\n0.5,nan\n", {":3:", "nan", "not a finite number"});
  ExpectRejected("order.csv", "x_mm,z_mm\n0,0\n0.5,0\n0.4,0\n",
                 {":4:", "'x_mm' = 0.4", "not strictly increasing"});
  ExpectRejected("uneven.csv", "# x\nx_mm,z_mm\n0,0\n0.5,0\n1.0,0\n1.6,0\n",
                 {":6:", "'x_mm' = 1.6", "non-uniform spacing"});
  ExpectRejected("one_row.csv", "x_mm,z_mm\n0,0\n", {":1:", "fewer than 2 data rows"});
  ExpectRejected("ragged.csv", "grid_z_mm,dx_mm=1,dy_mm=1\n0,0,0\n0,0\n",
                 {":3:", "ragged grid", "3 values per row"});
  ExpectRejected("spacing.csv", "grid_z_mm,dx_mm=0,dy_mm=1\n0,0\n0,0\n",
                 {":1:", "dx_mm", "not positive"});
  try {
    ReadTextureFile(dir_ / "absent.csv");
    ADD_FAILURE() << "no InputError for a missing file";
  } catch (const core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("absent.csv: file not found"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace tpn::pavement
