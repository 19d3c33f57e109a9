// The fits and the study analyses of studies/analysis.hpp: closed-form checks of the math, the
// thesis's own Eq 7.3–7.4 fits of Table 7.4 (a regression check of the fitting code, not of the
// simulator), and each analysis type on synthetic results whose answer is known exactly.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "io/csv_table.hpp"
#include "studies/analysis.hpp"

namespace tpn::studies {
namespace {

constexpr const char* kMetric = "microphones.cpx_rear.overall_dBA_without_tones";
const std::string kData = std::string(TPN_SOURCE_DIR) + "/data/measurements/";

FactorValue Number(double v) {
  return FactorValue{fmt::format("{:g}", v), v};
}

CaseResult Case(std::string id, std::vector<std::pair<std::string, FactorValue>> factors,
                double level, std::vector<SpectrumBand> spectrum = {}) {
  CaseResult c;
  c.id = std::move(id);
  c.factors = std::move(factors);
  c.ok = true;
  c.metrics[kMetric] = level;
  c.spectrum = std::move(spectrum);
  return c;
}

CaseResult Failed(std::string id, std::vector<std::pair<std::string, FactorValue>> factors) {
  CaseResult c;
  c.id = std::move(id);
  c.factors = std::move(factors);
  c.message = "contact did not converge";
  return c;
}

AnalysisSpec Spec(std::string type) {
  AnalysisSpec s;
  s.type = std::move(type);
  s.metric = kMetric;
  return s;
}

const std::string& File(const AnalysisOutput& out, const std::string& name) {
  for (const auto& [file, content] : out.files) {
    if (file == name) return content;
  }
  ADD_FAILURE() << "no file " << name;
  static const std::string kNone;
  return kNone;
}

std::string Header(const std::string& csv) {
  return csv.substr(0, csv.find('\n'));
}

// L = 30 + 30 log10 V + 2 log2(W / 1000) at 30–90 km/h and 1000, 2000, 4000 N: B = 30 per load,
// A = 30, 32, 34, and 2 dB per doubling of the load at every speed; plus a failed case and one
// without the metric.
std::vector<CaseResult> SpeedLoadCases() {
  std::vector<CaseResult> cases;
  int n = 0;
  for (const double w : {1000.0, 2000.0, 4000.0}) {
    for (const double v : {30.0, 50.0, 70.0, 90.0}) {
      cases.push_back(Case(fmt::format("c{:03d}", ++n),
                           {{"operating.speed_kmh", Number(v)}, {"operating.load_N", Number(w)}},
                           30 + 30 * std::log10(v) + 2 * std::log2(w / 1000)));
    }
  }
  cases.push_back(
      Failed("c013", {{"operating.speed_kmh", Number(30)}, {"operating.load_N", Number(3000)}}));
  cases.push_back(cases[0]);
  cases.back().id = "c014";
  cases.back().metrics.clear();
  return cases;
}

TEST(FitLine, RecoversAnExactLine) {
  const LineFit fit = FitLine({0, 1, 2, 5, 7}, {2.5, 1.25, 0, -3.75, -6.25});  // y = 2.5 − 1.25x
  EXPECT_NEAR(fit.intercept, 2.5, 1e-12);
  EXPECT_NEAR(fit.slope, -1.25, 1e-12);
  EXPECT_DOUBLE_EQ(fit.r2, 1.0);
  EXPECT_EQ(fit.points, 5);
}

TEST(FitLine, GivesTheHandComputedR2OfANoisyDataSet) {
  // x̄ = 2.5, ȳ = 2.75, Sxx = 5, Sxy = 5.5, Syy = 8.75: slope 1.1, intercept 0,
  // R² = Sxy²/(Sxx·Syy) = 30.25/43.75 = 0.691428571… (by hand).
  const LineFit fit = FitLine({1, 2, 3, 4}, {1, 3, 2, 5});
  EXPECT_NEAR(fit.slope, 1.1, 1e-12);
  EXPECT_NEAR(fit.intercept, 0.0, 1e-12);
  EXPECT_NEAR(fit.r2, 30.25 / 43.75, 1e-12);
}

TEST(FitLine, ConstantYIsAnExactFitWithR2One) {
  const LineFit fit = FitLine({1, 2, 3}, {4, 4, 4});  // SS_tot = 0: documented R² = 1
  EXPECT_NEAR(fit.slope, 0.0, 1e-15);
  EXPECT_DOUBLE_EQ(fit.r2, 1.0);
}

TEST(FitLine, ThrowsWithFewerThanTwoDistinctX) {
  EXPECT_THROW(FitLine({3, 3, 3}, {1, 2, 3}), std::invalid_argument);
  EXPECT_THROW(FitLine({3}, {1}), std::invalid_argument);
  EXPECT_THROW(FitLine({1, 2}, {1}), std::invalid_argument);  // sizes differ
}

// Table 7.4's row at `load_N` (noise_table_7_4.csv) as speeds and levels.
void Table74Row(double load_N, std::vector<double>* v, std::vector<double>* level) {
  const io::CsvTable t = io::ReadCsvTable(kData + "noise_table_7_4.csv", "Table 7.4");
  for (size_t k = 0; k < t.rows.size(); ++k) {
    if (t.Number(k, t.Column("load_N")) != load_N) continue;
    v->push_back(t.Number(k, t.Column("speed_kmh")));
    level->push_back(t.Number(k, t.Column("level_dBA")));
  }
}

TEST(ThesisFits, Table74At1000NGivesEq73ToTheThesisRounding) {
  std::vector<double> v, level;
  Table74Row(1000, &v, &level);
  ASSERT_EQ(v.size(), 4u);  // 75.2, 78.8, 84.1, 89.2 dB(A) at 30, 50, 70, 90 km/h
  const LineFit fit = FitSpeedLaw(v, level);
  // The least-squares values, computed independently (Python, centred sums): 31.4954 + 28.8611
  // log10 V, R² = 0.94441.
  EXPECT_NEAR(fit.intercept, 31.4954196804, 1e-9);
  EXPECT_NEAR(fit.slope, 28.8610550293, 1e-9);
  EXPECT_NEAR(fit.r2, 0.9444122944, 1e-9);
  // Thesis Eq 7.3 (speed_fits_eq_7_3_7_4.csv): L = 31.2 + 29.0 log10 V, R² = 0.93. B agrees
  // within 0.15 (28.86); A = L̄ − B·mean(log10 V) moves by 1.74 per unit of B, so A agrees only
  // within 0.35 (31.50), and R² within 0.02 (0.944) — more than the thesis's rounding to 0.1 /
  // 0.01, so the thesis's fit is reproduced as a line, not digit for digit: the two lines differ
  // by less than 0.1 dB over 30–90 km/h (0.090 dB at 30 km/h, the largest).
  EXPECT_NEAR(fit.slope, 29.0, 0.15);
  EXPECT_NEAR(fit.intercept, 31.2, 0.35);
  EXPECT_NEAR(fit.r2, 0.93, 0.02);
  for (const double s : v) {
    EXPECT_NEAR(fit.intercept + fit.slope * std::log10(s), 31.2 + 29.0 * std::log10(s), 0.1) << s;
  }
}

TEST(ThesisFits, Table74At3000NDoesNotReproduceEq74) {
  std::vector<double> v, level;
  Table74Row(3000, &v, &level);
  ASSERT_EQ(v.size(), 4u);  // 78.6, 81.2, 88.2, 92.3 dB(A) at 30, 50, 70, 90 km/h
  const LineFit fit = FitSpeedLaw(v, level);
  // Least squares, computed independently (Python): 34.0264 + 29.2734 log10 V, R² = 0.92011.
  EXPECT_NEAR(fit.intercept, 34.0264215830, 1e-9);
  EXPECT_NEAR(fit.slope, 29.2733581624, 1e-9);
  EXPECT_NEAR(fit.r2, 0.9201113494, 1e-9);
  // Thesis Eq 7.4 says 35.9 + 28.5 log10 V with R² = 0.98: no least-squares fit of these four
  // points (nor of any three of them) gives it; its line lies ≈ 0.5 dB above the points' mean.
  // Kept as a finding, not loosened into a pass: A is off by 1.9, B by 0.8, R² by 0.06.
  EXPECT_GT(std::abs(fit.intercept - 35.9), 1.0);
  EXPECT_GT(std::abs(fit.slope - 28.5), 0.5);
}

TEST(PearsonCorrelation, IsOneMinusOneOrNaN) {
  EXPECT_NEAR(PearsonCorrelation({1, 2, 3, 4}, {3, 5, 7, 9}), 1.0, 1e-12);  // y = 2x + 1
  EXPECT_NEAR(PearsonCorrelation({1, 2, 3, 4}, {8, 6, 4, 2}), -1.0, 1e-12);
  EXPECT_TRUE(std::isnan(PearsonCorrelation({1, 2, 3}, {5, 5, 5})));  // zero variance: NaN
  EXPECT_TRUE(std::isnan(PearsonCorrelation({2, 2, 2}, {1, 2, 3})));
  EXPECT_TRUE(std::isnan(PearsonCorrelation({1}, {1})));
}

TEST(BandLevel, SumsEnergiesWithTheLowerEdgeInAndTheUpperEdgeOut) {
  const std::vector<SpectrumBand> two = {{1000, 70}, {1250, 70}};
  // Two equal bands: L + 10 log10 2 (energetic sum), to rounding.
  EXPECT_NEAR(BandLevel_dBA(two, 0, 2000), 70 + 10 * std::log10(2.0), 1e-12);
  EXPECT_NEAR(BandLevel_dBA(two, 1000, 1250), 70.0, 1e-12);  // 1000 in, 1250 out
  EXPECT_NEAR(BandLevel_dBA(two, 1250, std::numeric_limits<double>::infinity()), 70.0, 1e-12);
  EXPECT_EQ(BandLevel_dBA(two, 2000, 4000), -std::numeric_limits<double>::infinity());
}

TEST(AnalysisSpec, RejectsAnUnknownTypeNamingItAndTheAcceptedOnes) {
  std::string why;
  EXPECT_FALSE(Spec("pivott").IsValid(&why));
  EXPECT_NE(why.find("'pivott'"), std::string::npos) << why;
  EXPECT_NE(why.find("pivot, speed_fit, load_doubling, width, friction_bands, cornering, radius"),
            std::string::npos)
      << why;
  EXPECT_THROW(RunAnalysis(Spec("pivott"), {}), std::invalid_argument);
}

TEST(AnalysisSpec, RejectsKeysTheTypeDoesNotUse) {
  AnalysisSpec s = Spec("width");
  s.group = "operating.speed_kmh";
  std::string why;
  EXPECT_FALSE(s.IsValid(&why));
  EXPECT_NE(why.find("group 'operating.speed_kmh'"), std::string::npos) << why;
  AnalysisSpec bands = Spec("friction_bands");
  bands.high_band_lower_Hz = 500;  // below low_band_upper_Hz = 800
  EXPECT_FALSE(bands.IsValid(&why));
  EXPECT_NE(why.find("high_band_lower_Hz"), std::string::npos) << why;
  EXPECT_TRUE(Spec("cornering").IsValid(&why)) << why;
}

TEST(SpeedFit, RecoversBPerLoadAndSkipsFailedCases) {
  const AnalysisOutput out = RunAnalysis(Spec("speed_fit"), SpeedLoadCases());
  for (const auto& [load, a] : {std::pair{"1000", 30.0}, {"2000", 32.0}, {"4000", 34.0}}) {
    // Exact data L = 30 + 30 log10 V + 2 log2(W/1000): B = 30, A = 30 + 2 log2(W/1000).
    EXPECT_NEAR(out.figures_of_merit.at(fmt::format("B_{}", load)), 30.0, 1e-9);
    EXPECT_NEAR(out.figures_of_merit.at(fmt::format("A_{}", load)), a, 1e-9);
    EXPECT_NEAR(out.figures_of_merit.at(fmt::format("R2_{}", load)), 1.0, 1e-12);
  }
  EXPECT_EQ(Header(File(out, "fits.csv")), "load_N,A,B,R2");
  ASSERT_EQ(out.lines.size(), 3u);
  EXPECT_EQ(out.lines[0], "L = 30.0 + 30.0 log10 V   (load_N = 1000, R² = 1.000, 4 points)");
  EXPECT_NE(out.notes.find("c013 (failed: contact did not converge)"), std::string::npos);
  EXPECT_NE(out.notes.find(fmt::format("c014 (no metric {})", kMetric)), std::string::npos);
  ASSERT_EQ(out.figures.size(), 1u);
  EXPECT_NE(out.figures[0].find("<svg"), std::string::npos);
}

TEST(SpeedFit, DrawsAndFitsTheThesisTableBeside) {
  AnalysisSpec s = Spec("speed_fit");
  s.reference = kData + "noise_table_7_4.csv";
  const AnalysisOutput out = RunAnalysis(s, SpeedLoadCases());
  EXPECT_NE(out.figures[0].find("thesis Table 7.4, load_N 1000"), std::string::npos);
  // The fit of Table 7.4's 1000 N row (ThesisFits above: B = 28.8611).
  EXPECT_NEAR(out.figures_of_merit.at("reference_B_1000"), 28.8610550293, 1e-9);
}

TEST(LoadDoubling, GivesTwoDecibelsPerDoublingPerIntervalAndFitted) {
  AnalysisSpec s = Spec("load_doubling");
  s.reference = kData + "load_doubling_table_7_5.csv";
  const AnalysisOutput out = RunAnalysis(s, SpeedLoadCases());
  for (const char* v : {"30", "50", "70", "90"}) {
    // 2 log2(W/1000): exactly 2 dB per doubling.
    EXPECT_NEAR(out.figures_of_merit.at(fmt::format("dB_per_doubling_{}", v)), 2.0, 1e-9);
    EXPECT_NEAR(out.figures_of_merit.at(fmt::format("increase_1000_2000_{}", v)), 2.0, 1e-9);
    EXPECT_NEAR(out.figures_of_merit.at(fmt::format("increase_2000_4000_{}", v)), 2.0, 1e-9);
  }
  const std::string& intervals = File(out, "load_doubling.csv");
  EXPECT_EQ(Header(intervals), "speed_kmh,from_load_N,to_load_N,increase_dBA,thesis_increase_dBA");
  // Thesis Table 7.5 at 30 km/h, 1000 → 2000 N: 2.4 dB; 50 km/h is not in the table.
  EXPECT_NE(intervals.find("30,1000,2000,2.00,2.40\n"), std::string::npos) << intervals;
  EXPECT_NE(intervals.find("50,1000,2000,2.00,\n"), std::string::npos) << intervals;
  EXPECT_EQ(Header(File(out, "load_doubling_fit.csv")), "speed_kmh,dB_per_doubling,R2");
  EXPECT_NE(out.notes.find("c013"), std::string::npos);
}

TEST(Width, GivesOneDecibelPer10mmForPointOneDecibelPerMillimetre) {
  std::vector<CaseResult> cases;
  for (const double w : {180.0, 195.0, 200.0, 210.0}) {
    cases.push_back(Case(fmt::format("w{:g}", w), {{"tire.width_mm", Number(w)}},
                         80 + 0.1 * (w - 200)));  // 0.1 dB/mm
  }
  cases.push_back(Failed("w0", {{"tire.width_mm", Number(190)}}));
  AnalysisSpec s = Spec("width");
  s.reference = kData + "width_ch7.csv";
  const AnalysisOutput out = RunAnalysis(s, cases);
  EXPECT_NEAR(out.figures_of_merit.at("dB_per_10mm"), 1.0, 1e-9);  // 10 × 0.1 dB/mm
  EXPECT_NEAR(out.figures_of_merit.at("dB_per_10mm_180_195"), 1.0, 1e-9);
  EXPECT_NEAR(out.figures_of_merit.at("dB_per_10mm_200_210"), 1.0, 1e-9);
  EXPECT_EQ(Header(File(out, "width.csv")),
            "from_width_mm,to_width_mm,increase_dB_per_10mm,kind,R2");
  const std::string& versus = File(out, "width_vs_thesis.csv");
  EXPECT_EQ(Header(versus),
            "from_width_mm,to_width_mm,thesis_dB_per_10mm,tpn_dB_per_10mm,tpn_basis,kind,source");
  // Thesis §7.5: 1.0 dB per 10 mm from 180 to 200 mm; tpn's synthetic 1.00 over the interval.
  EXPECT_NE(versus.find("180,200,1.00,1.00,interval,thesis_model"), std::string::npos) << versus;
  EXPECT_NE(out.notes.find("w0 (failed"), std::string::npos);
}

// Bands of 400–630 Hz (low), 1000 Hz (between the bands) and 1250–2000 Hz (high).
std::vector<SpectrumBand> FrictionSpectrum(double low, double high) {
  return {{400, low}, {500, low}, {630, low}, {1000, 90}, {1250, high}, {1600, high}, {2000, high}};
}

TEST(FrictionBands, HighBandFollowsFrictionAndLowBandDoesNot) {
  std::vector<CaseResult> cases;
  // The low band's levels are symmetric about the middle μ, so uncorrelated with μ (r = 0 to
  // rounding); the high band is 60 + 10 μ in each of its three bands.
  const std::vector<double> mu = {0.65, 0.75, 0.85, 0.95, 1.05};
  const std::vector<double> low = {80, 82, 79, 82, 80};
  for (size_t k = 0; k < mu.size(); ++k) {
    cases.push_back(Case(fmt::format("f{}", k), {{"operating.friction", Number(mu[k])}}, 88 + mu[k],
                         FrictionSpectrum(low[k], 60 + 10 * mu[k])));
  }
  cases.push_back(Case("f9", {{"operating.friction", Number(0.7)}}, 88.7));  // no spectrum
  const AnalysisOutput out = RunAnalysis(Spec("friction_bands"), cases);
  EXPECT_NEAR(out.figures_of_merit.at("r_high_band"), 1.0, 1e-12);  // exactly linear
  EXPECT_NEAR(out.figures_of_merit.at("slope_high_band_dB_per_unit_mu"), 10.0, 1e-9);
  EXPECT_LT(std::abs(out.figures_of_merit.at("r_low_band")), 1e-9);  // symmetric: r = 0
  EXPECT_NEAR(out.figures_of_merit.at("r_overall"), 1.0, 1e-12);     // 88 + μ, six cases
  EXPECT_EQ(Header(File(out, "friction_bands.csv")), "case,friction,low_dBA,high_dBA,overall_dBA");
  EXPECT_NE(out.notes.find("f9 has no spectrum"), std::string::npos) << out.notes;
}

// One speed's three turnings: left = straight + 2 dB and right = straight + 0.5 dB in every band;
// the metric is the sum of the bands, so it differs by the same amounts.
void AddTurnings(double speed, std::vector<CaseResult>* cases) {
  const std::vector<SpectrumBand> straight = {{500, 70}, {1000, 75}, {2000, 68}};
  for (const auto& [turning, shift] : {std::pair{"straight", 0.0}, {"left", 2.0}, {"right", 0.5}}) {
    std::vector<SpectrumBand> s = straight;
    for (SpectrumBand& b : s) b.level_dBA += shift;
    cases->push_back(
        Case(fmt::format("{}_{:g}", turning, speed),
             {{"operating.speed_kmh", Number(speed)}, {"operating.turning", {turning, {}}}},
             BandLevel_dBA(s, 0, 1e9), s));
  }
}

TEST(Cornering, LeftTwoDecibelsAboveStraightOverallAndPerBand) {
  std::vector<CaseResult> cases;
  AddTurnings(50, &cases);
  AddTurnings(70, &cases);
  cases.push_back(Failed(
      "left_90", {{"operating.speed_kmh", Number(90)}, {"operating.turning", {"left", {}}}}));
  const AnalysisOutput out = RunAnalysis(Spec("cornering"), cases);
  for (const char* v : {"50", "70"}) {
    // The shifts of AddTurnings, exact up to rounding of the energetic sums.
    EXPECT_NEAR(out.figures_of_merit.at(fmt::format("left_minus_straight_{}", v)), 2.0, 1e-9);
    EXPECT_NEAR(out.figures_of_merit.at(fmt::format("right_minus_straight_{}", v)), 0.5, 1e-9);
    EXPECT_NEAR(out.figures_of_merit.at(fmt::format("left_minus_right_{}", v)), 1.5, 1e-9);
  }
  const std::string& overall = File(out, "cornering.csv");
  EXPECT_EQ(Header(overall), "speed_kmh,comparison,overall_difference_dB");
  EXPECT_NE(overall.find("50,left_minus_straight,2.00\n"), std::string::npos) << overall;
  const std::string& bands = File(out, "cornering_bands.csv");
  EXPECT_EQ(Header(bands),
            "speed_kmh,band_Hz,left_minus_straight,right_minus_straight,left_minus_right");
  for (const char* band : {"500", "1000", "2000"}) {
    EXPECT_NE(bands.find(fmt::format("70,{},2.00,0.50,1.50\n", band)), std::string::npos) << bands;
  }
  EXPECT_EQ(out.figures.size(), 4u);  // spectra and differences per speed
  EXPECT_NE(out.notes.find("left_90 (failed"), std::string::npos);
}

TEST(Radius, FitsTheSlopeAndTheSharpestMinusWidest) {
  std::vector<CaseResult> cases;
  for (const double r : {10.0, 20.0, 50.0, 100.0}) {
    cases.push_back(Case(fmt::format("r{:g}", r), {{"operating.turning_radius_m", Number(r)}},
                         90 - 0.05 * r));  // −0.05 dB per metre
  }
  const AnalysisOutput out = RunAnalysis(Spec("radius"), cases);
  EXPECT_NEAR(out.figures_of_merit.at("radius_slope_dB_per_m"), -0.05, 1e-12);
  EXPECT_NEAR(out.figures_of_merit.at("sharpest_minus_widest_dB"), 4.5, 1e-12);  // 0.05 × 90 m
  EXPECT_EQ(Header(File(out, "radius.csv")), "turning_radius_m,level_dBA,fitted_dBA");
}

TEST(Pivot, TablesTheMetricAndComparesWithTable74) {
  // The thesis's Table 7.4 + 0.5 dB at each of its 12 cells.
  const io::CsvTable t = io::ReadCsvTable(kData + "noise_table_7_4.csv", "Table 7.4");
  std::vector<CaseResult> cases;
  for (size_t k = 0; k < t.rows.size(); ++k) {
    cases.push_back(Case(fmt::format("c{:02d}", k),
                         {{"operating.load_N", Number(t.Number(k, t.Column("load_N")))},
                          {"operating.speed_kmh", Number(t.Number(k, t.Column("speed_kmh")))}},
                         t.Number(k, t.Column("level_dBA")) + 0.5));
  }
  AnalysisSpec s = Spec("pivot");
  s.reference = kData + "noise_table_7_4.csv";
  const AnalysisOutput out = RunAnalysis(s, cases);
  const std::string& pivot = File(out, "pivot.csv");
  EXPECT_EQ(Header(pivot), "load_N,30,50,70,90");
  EXPECT_NE(pivot.find("\n2000,78.10,,86.30,\n"), std::string::npos) << pivot;  // 77.6, 85.8
  EXPECT_EQ(out.figures_of_merit.at("cells"), 12);
  EXPECT_EQ(out.figures_of_merit.at("compared_cells"), 12);
  EXPECT_NEAR(out.figures_of_merit.at("mean_difference_dB"), 0.5, 1e-9);
  EXPECT_NEAR(out.figures_of_merit.at("max_abs_difference_dB"), 0.5, 1e-9);
  EXPECT_EQ(Header(File(out, "pivot_vs_thesis.csv")),
            "load_N,speed_kmh,tpn_dBA,thesis_dBA,tpn_minus_thesis_dB");
  EXPECT_NE(File(out, "pivot.md").find("| load_N \\ speed_kmh | 30 |"), std::string::npos);
  // Identical inputs, identical files.
  EXPECT_EQ(RunAnalysis(s, cases).files, out.files);
}

}  // namespace
}  // namespace tpn::studies
