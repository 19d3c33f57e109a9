// Study files, designs, plans and the runner, on an analytic analysis standing in for `tpn run`
// (the runner's job is scheduling, resuming and recording, whatever the analysis computes).
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <numbers>
#include <set>
#include <sstream>
#include <stdexcept>

#include "core/case.hpp"
#include "core/error.hpp"
#include "studies/design.hpp"
#include "studies/outputs.hpp"
#include "studies/plan.hpp"
#include "studies/runner.hpp"
#include "studies/study_file.hpp"

namespace tpn::studies {
namespace {

namespace fs = std::filesystem;

fs::path Scratch(const std::string& name) {
  const fs::path dir = fs::path(::testing::TempDir()) / ("tpn_study_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

// A study file in `dir` over the repository's speed_load base case.
fs::path WriteStudy(const fs::path& dir, const std::string& body) {
  const fs::path file = dir / "study.toml";
  std::ofstream(file) << fmt::format(
      "[study]\nname = \"t\"\nbase_case = \"{}\"\nanalysis = \"run\"\n{}",
      (fs::path(TPN_SOURCE_DIR) / "data/cases/speed_load_70kmh_3000N.toml").string(), body);
  return file;
}

std::string ErrorOf(const fs::path& file) {
  try {
    (void)MakePlan(LoadStudy(file), "test");
  } catch (const core::InputError& e) {
    return e.what();
  }
  return "";
}

const char* kSpeedLoad =
    "[[designs]]\n"
    "[[designs.factors]]\nkey = \"operating.load_N\"\nvalues = [1000.0, 3000.0]\n"
    "[[designs.factors]]\nkey = \"operating.speed_kmh\"\nvalues = [30.0, 50.0, 70.0, 90.0]\n";

TEST(StudyDesign, FullFactorialVariesTheFirstFactorSlowest) {
  const fs::path dir = Scratch("ff");
  const StudySpec s = LoadStudy(WriteStudy(dir, kSpeedLoad));
  const auto cases = ExpandDesigns(s.designs);
  ASSERT_EQ(cases.size(), 8u);  // 2 loads × 4 speeds
  EXPECT_EQ(cases[0][0].second.Label(), "1000");
  EXPECT_EQ(cases[0][1].second.Label(), "30");
  EXPECT_EQ(cases[3][1].second.Label(), "90");
  EXPECT_EQ(cases[4][0].second.Label(), "3000");
}

TEST(StudyDesign, OneAtATimeVariesEachFactorFromItsFirstLevel) {
  Design d;
  d.type = DesignType::kOneAtATime;
  auto real = [](double x) { return CaseValue{CaseValue::Kind::kReal, x, ""}; };
  Factor load, speed;
  load.key = "operating.load_N";
  load.levels = {real(3000), real(1000)};
  speed.key = "operating.speed_kmh";
  speed.levels = {real(70), real(30), real(90)};
  d.factors = {load, speed};
  const auto cases = ExpandDesign(d);
  ASSERT_EQ(cases.size(), 4u);  // 1 base + (2 − 1) + (3 − 1)
  EXPECT_EQ(cases[0][0].second.Label() + "/" + cases[0][1].second.Label(), "3000/70");
  EXPECT_EQ(cases[1][0].second.Label() + "/" + cases[1][1].second.Label(), "1000/70");
  EXPECT_EQ(cases[3][0].second.Label() + "/" + cases[3][1].second.Label(), "3000/90");
}

TEST(StudyDesign, LatinHypercubeUsesEveryStratumOnceAndRepeatsWithItsSeed) {
  Design d;
  d.type = DesignType::kLatinHypercube;
  d.samples = 20;
  d.seed = 7;
  Factor speed, load;
  speed.key = "operating.speed_kmh";
  speed.lower = 30.0;
  speed.upper = 90.0;
  load.key = "operating.load_N";
  load.lower = 1000.0;
  load.upper = 4000.0;
  load.logarithmic = true;
  d.factors = {speed, load};
  const auto a = ExpandDesign(d), b = ExpandDesign(d);
  ASSERT_EQ(a.size(), 20u);
  std::set<int> speed_strata, load_strata;
  for (std::size_t k = 0; k < a.size(); ++k) {
    const double v = a[k][0].second.number, w = a[k][1].second.number;
    EXPECT_EQ(v, b[k][0].second.number);  // same seed, same design, to the bit
    speed_strata.insert(static_cast<int>((v - 30.0) / 60.0 * 20));
    load_strata.insert(static_cast<int>(std::log(w / 1000.0) / std::log(4.0) * 20));  // log range
  }
  EXPECT_EQ(speed_strata.size(), 20u);  // Latin: each of the 20 strata exactly once
  EXPECT_EQ(load_strata.size(), 20u);
  d.seed = 8;
  EXPECT_NE(ExpandDesign(d)[0][0].second.number, a[0][0].second.number);
}

// A turning with its slip angle (data/studies/cornering.toml): `with` keys take the value at the
// factor's level index, in every design type.
const char* kTurningWithSlip =
    "[[designs.factors]]\nkey = \"operating.turning\"\n"
    "values = [\"straight\", \"left\", \"right\"]\n"
    "with = { \"operating.slip_angle_deg\" = [0.0, -3.5, 3.5] }\n";

TEST(StudyDesign, KeysThatGoWithAFactorFollowItsLevel) {
  const fs::path dir = Scratch("with");
  const StudySpec s =
      LoadStudy(WriteStudy(dir,
                           "[[designs]]\n[[designs.factors]]\nkey = \"operating.speed_kmh\"\n"
                           "values = [50.0, 70.0]\n" +
                               std::string(kTurningWithSlip)));
  const auto cases = ExpandDesigns(s.designs);
  ASSERT_EQ(cases.size(), 6u);  // 2 speeds × 3 turnings, not × 3 slip angles
  auto text = [](const Settings& c) {
    std::string t;
    for (const auto& [key, value] : c) t += key + "=" + value.Label() + " ";
    return t;
  };
  EXPECT_EQ(text(cases[1]),
            "operating.speed_kmh=50 operating.turning=left "
            "operating.slip_angle_deg=-3.5 ");
  EXPECT_EQ(text(cases[5]),
            "operating.speed_kmh=70 operating.turning=right "
            "operating.slip_angle_deg=3.5 ");
  // One at a time: the base is each factor's first level with its keys.
  Design d = s.designs[0];
  d.type = DesignType::kOneAtATime;
  const auto oat = ExpandDesign(d);
  ASSERT_EQ(oat.size(), 4u);  // base + 1 speed + 2 turnings
  EXPECT_EQ(text(oat[0]),
            "operating.speed_kmh=50 operating.turning=straight "
            "operating.slip_angle_deg=0 ");
  EXPECT_EQ(text(oat[3]),
            "operating.speed_kmh=50 operating.turning=right "
            "operating.slip_angle_deg=3.5 ");
  // Latin hypercube over the list: each case's slip angle is its turning's.
  d.type = DesignType::kLatinHypercube;
  d.samples = 9;
  for (const Settings& c : ExpandDesign(d)) {
    ASSERT_EQ(c.size(), 3u);
    const std::string turning = c[1].second.Label(), slip = c[2].second.Label();
    EXPECT_EQ(slip, turning == "left" ? "-3.5" : turning == "right" ? "3.5" : "0") << text(c);
  }
  // The cases' files carry both keys.
  const StudyPlan plan = MakePlan(s, "test");
  const fs::path copy = Scratch("with_copy") / "case.toml";
  std::ofstream(copy) << plan.cases[1].case_toml;
  EXPECT_NEAR(core::LoadCase(copy).operating.slip_angle_rad, -3.5 * std::numbers::pi / 180.0,
              1e-15);
}

TEST(StudyFile, KeysThatGoWithAFactorAreChecked) {
  const fs::path dir = Scratch("with_bad");
  auto error = [&](const std::string& factor) {
    return ErrorOf(WriteStudy(dir, "[[designs]]\n[[designs.factors]]\n" + factor));
  };
  const std::string too_few = error(
      "key = \"operating.turning\"\nvalues = [\"left\", \"right\"]\n"
      "with = { \"operating.slip_angle_deg\" = [-3.5] }\n");
  EXPECT_NE(too_few.find("operating.slip_angle_deg"), std::string::npos) << too_few;
  EXPECT_NE(too_few.find("2 values"), std::string::npos) << too_few;
  const std::string with_range = error(
      "key = \"operating.load_N\"\nrange = [1000, 3000]\nsteps = 2\n"
      "with = { \"operating.speed_kmh\" = [30.0, 70.0] }\n");
  EXPECT_NE(with_range.find("only with values"), std::string::npos) << with_range;
  const std::string own_key = error(
      "key = \"operating.load_N\"\nvalues = [1000.0]\nwith = { \"operating.load_N\" = [2.0] }\n");
  EXPECT_NE(own_key.find("own key"), std::string::npos) << own_key;
  const std::string twice = error(
      "key = \"operating.load_N\"\nvalues = [1000.0]\n"
      "with = { \"operating.speed_kmh\" = [30.0] }\n[[designs.factors]]\n"
      "key = \"operating.speed_kmh\"\nvalues = [50.0]\n");
  EXPECT_NE(twice.find("twice"), std::string::npos) << twice;
  const std::string not_a_key =
      error("key = \"operating.load_N\"\nvalues = [1000.0]\nwith = { \"slip\" = [1.0] }\n");
  EXPECT_NE(not_a_key.find("not a case key"), std::string::npos) << not_a_key;
  const std::string in_set =
      ErrorOf(WriteStudy(dir, "[set]\n\"operating.slip_angle_deg\" = 1.0\n[[designs]]\n" +
                                  std::string(kTurningWithSlip)));
  EXPECT_NE(in_set.find("also in [set]"), std::string::npos) << in_set;
}

TEST(StudyFile, RangesGiveEvenlySpacedLevels) {
  const fs::path dir = Scratch("range");
  const StudySpec s = LoadStudy(WriteStudy(
      dir,
      "[[designs]]\n[[designs.factors]]\nkey = \"operating.friction\"\nrange = [0.65, 1.05]\n"
      "steps = 5\n[[designs.factors]]\nkey = \"operating.load_N\"\nlog_range = [1000, 4000]\n"
      "steps = 3\n"));
  ASSERT_EQ(s.designs[0].factors[0].levels.size(), 5u);
  EXPECT_NEAR(s.designs[0].factors[0].levels[1].number, 0.75, 1e-12);  // 0.65 + 0.1
  EXPECT_EQ(s.designs[0].factors[1].levels[1].Label(), "2000");        // √(1000 · 4000)
  EXPECT_EQ(s.designs[0].factors[1].levels[1].kind, CaseValue::Kind::kInteger);
}

TEST(StudyFile, BadInputNamesTheFileKeyAndValue) {
  const fs::path dir = Scratch("bad");
  auto error = [&](const std::string& body) { return ErrorOf(WriteStudy(dir, body)); };
  EXPECT_NE(error("colour = 1\n" + std::string(kSpeedLoad)).find("unknown key"), std::string::npos);
  EXPECT_NE(error("").find("designs"), std::string::npos);  // no design
  const std::string unknown_case_key =
      error("[[designs]]\n[[designs.factors]]\nkey = \"operating.sped_kmh\"\nvalues = [30.0]\n");
  EXPECT_NE(unknown_case_key.find("study.toml"), std::string::npos) << unknown_case_key;
  EXPECT_NE(unknown_case_key.find("sped_kmh"), std::string::npos) << unknown_case_key;
  const std::string out_of_range = error(
      "[[designs]]\n[[designs.factors]]\nkey = \"operating.speed_kmh\"\nvalues = [30.0, 900.0]\n");
  EXPECT_NE(out_of_range.find("c002"), std::string::npos) << out_of_range;  // names the case
  EXPECT_NE(out_of_range.find("900"), std::string::npos) << out_of_range;
  EXPECT_NE(
      error("[[designs]]\ntype = \"random\"\n[[designs.factors]]\nkey = \"operating.load_N\"\n"
            "values = [1000.0]\n")
          .find("latin_hypercube"),
      std::string::npos);
  EXPECT_NE(error(std::string(kSpeedLoad) + "[[analyses]]\ntype = \"anova\"\n").find("anova"),
            std::string::npos);
}

TEST(StudyPlan, HashesFollowTheInputsAndMergeEqualCases) {
  const fs::path dir = Scratch("hash");
  const StudySpec s = LoadStudy(WriteStudy(
      dir, std::string(kSpeedLoad) +
               "[[designs]]\n[[designs.factors]]\nkey = \"operating.speed_kmh\"\nvalues = [70.0]\n"
               "[[designs.factors]]\nkey = \"operating.load_N\"\nvalues = [3000.0]\n"
               "[[designs.factors]]\nkey = \"operating.friction\"\nvalues = [0.7, 0.9]\n"));
  const StudyPlan plan = MakePlan(s, "test");
  // 8 + 2, of which (70 km/h, 3000 N, μ 0.7) is the base case's μ: one case with three factors.
  ASSERT_EQ(plan.cases.size(), 9u);
  std::set<std::string> hashes;
  for (const auto& c : plan.cases) hashes.insert(c.input_hash);
  EXPECT_EQ(hashes.size(), 9u);
  EXPECT_EQ(plan.cases[6].factors.size(), 3u);  // c007 = 3000 N, 70 km/h, and μ 0.7
  EXPECT_EQ(MakePlan(s, "test").cases[3].input_hash, plan.cases[3].input_hash);  // stable
  EXPECT_NE(MakePlan(s, "other version").cases[3].input_hash, plan.cases[3].input_hash);
  StudySpec standard = s;
  standard.preset = "standard";
  EXPECT_NE(MakePlan(standard, "test").cases[3].input_hash, plan.cases[3].input_hash);
  // The case file reads back from anywhere: its tire path is absolute.
  const fs::path copy = Scratch("hash_copy") / "case.toml";
  std::ofstream(copy) << plan.cases[0].case_toml;
  const core::Case c = core::LoadCase(copy);
  EXPECT_DOUBLE_EQ(c.operating.load_N, 1000.0);
  EXPECT_DOUBLE_EQ(c.operating.speed_m_s, 30.0 / 3.6);
}

// The analytic stand-in: L = 30 + 30 log10 V + 2 log2(W / 1000 N), written as `tpn run` would;
// the 90 km/h, 3000 N case fails like a diverging run.
CaseRunner AnalyticRunner(std::atomic<int>& calls) {
  return [&calls](const PlannedCase&, const fs::path& folder) {
    ++calls;
    const core::Case c = core::LoadCase(folder / "case.toml");
    const double v = c.operating.speed_m_s * 3.6, w = c.operating.load_N;
    if (v > 89 && w > 2999) throw core::NumericalError("air: NaN at step 12 (CFL 1.3 > 1)");
    const double level = 30 + 30 * std::log10(v) + 2 * std::log2(w / 1000);
    std::ofstream(folder / "summary.json") << fmt::format(
        "{{\"microphones\": {{\"cpx_rear\": {{\"overall_dBA_without_tones\": "
        "{:.17g}}}}}}}\n",
        level);
  };
}

TEST(StudyPlan, TheBuiltInStudiesPlanTheThesisCases) {
  // data/studies: Ch 7 Tables 7.1–7.3, Ch 5 §5.4, Ch 6 §6.5–6.6.2 (case counts from those tables),
  // and the Ch 7 factors on a textured road.
  const std::pair<const char*, std::size_t> studies[] = {
      {"speed_load", 8},  // 4 speeds × 2 loads (Table 7.1)
      {"load", 8},        // 2 speeds × 4 loads (Table 7.2)
      {"width", 4},       // 4 widths (Table 7.3)
      {"friction", 5},    // μ 0.65 … 1.05 by 0.1 (§5.4)
      {"cornering", 9},   // 2 speeds × 3 states + 3 more radii at 70 km/h (§6.5, §6.6.2)
      {"texture", 4},     // the quick case, half its load, 30 mm wider, no friction
  };
  for (const auto& [name, cases] : studies) {
    const StudySpec s =
        LoadStudy(fs::path(TPN_SOURCE_DIR) / "data/studies" / (std::string(name) + ".toml"));
    EXPECT_EQ(s.name, name);
    EXPECT_FALSE(s.analyses.empty()) << name;
    EXPECT_EQ(MakePlan(s, "test").cases.size(), cases) << name;
  }
}

TEST(StudyRunner, RecordsAFailureGoesOnAndResumesOnlyWhatIsLeft) {
  const fs::path dir = Scratch("runner");
  StudySpec s =
      LoadStudy(WriteStudy(dir, std::string(kSpeedLoad) + "[[analyses]]\ntype = \"speed_fit\"\n"));
  const StudyPlan plan = MakePlan(s, "test");
  std::atomic<int> calls{0};
  RunnerOptions o;
  o.jobs = 2;
  std::vector<std::string> lines;
  const RunSummary first = RunCases(plan, dir / "out", AnalyticRunner(calls), o,
                                    [&](const std::string& l) { lines.push_back(l); });
  EXPECT_EQ(first.ran, 8);
  EXPECT_EQ(first.failed, 1);  // 90 km/h, 3000 N
  EXPECT_EQ(calls.load(), 8);
  const auto results = CollectResults(plan, dir / "out");
  EXPECT_FALSE(results[7].ok);
  EXPECT_NE(results[7].message.find("CFL"), std::string::npos);
  EXPECT_NEAR(*results[0].Metric("microphones.cpx_rear.overall_dBA_without_tones"),
              30 + 30 * std::log10(30.0), 1e-9);
  bool progress = false;
  for (const auto& l : lines) progress = progress || l.starts_with("[8/8]");
  EXPECT_TRUE(progress);

  // A kill after some cases: c003's status is gone, c005's result is of other inputs.
  fs::remove(dir / "out/cases/c003" / kStatusFileName);
  {
    std::ifstream in(dir / "out/cases/c005" / kStatusFileName);
    std::stringstream text;
    text << in.rdbuf();
    std::string s5 = text.str();
    s5.replace(s5.find(plan.cases[4].input_hash), 16, "0000000000000000");
    std::ofstream(dir / "out/cases/c005" / kStatusFileName) << s5;
  }
  calls = 0;
  const RunSummary second =
      RunCases(plan, dir / "out", AnalyticRunner(calls), o, [](const std::string&) {});
  EXPECT_EQ(calls.load(), 2);  // c003 and c005 only; the failure is kept, not rerun
  EXPECT_EQ(second.reused, 6);
  EXPECT_EQ(second.failed, 1);
  o.retry_failed = true;
  calls = 0;
  (void)RunCases(plan, dir / "out", AnalyticRunner(calls), o, [](const std::string&) {});
  EXPECT_EQ(calls.load(), 1);
}

TEST(StudyRunner, OneOrTwoJobsAndTwoRanksGiveTheSameResults) {
  const fs::path dir = Scratch("jobs");
  const StudySpec s =
      LoadStudy(WriteStudy(dir, std::string(kSpeedLoad) + "[[analyses]]\ntype = \"speed_fit\"\n"
                                                          "[[analyses]]\ntype = \"pivot\"\n"));
  const StudyPlan plan = MakePlan(s, "test");
  std::atomic<int> calls{0};
  auto run = [&](const fs::path& out, int jobs, int ranks) {
    for (int r = 0; r < ranks; ++r) {
      RunnerOptions o;
      o.jobs = jobs;
      o.rank = r;
      o.ranks = ranks;
      (void)RunCases(plan, out, AnalyticRunner(calls), o, [](const std::string&) {});
    }
    WriteStudyOutputs(plan, CollectResults(plan, out), out, 0.0, "test");
    std::ifstream in(out / "study_summary.json");
    std::stringstream text;
    text << in.rdbuf() << ResultsCsv(plan, CollectResults(plan, out));
    return text.str();
  };
  const std::string serial = run(dir / "serial", 1, 1);
  EXPECT_EQ(run(dir / "two_jobs", 2, 1), serial);
  EXPECT_EQ(run(dir / "two_ranks", 1, 2), serial);
  std::ifstream in(dir / "serial/study_summary.json");
  const auto summary = nlohmann::json::parse(in);
  // B = 30 dB per decade by construction of the analytic level; round-off only.
  EXPECT_NEAR(summary["analyses"][0]["figures_of_merit"]["B_1000"].get<double>(), 30.0, 1e-9);
}

TEST(StudyRunner, OptionsAreChecked) {
  RunnerOptions o;
  std::string why;
  o.jobs = 0;
  EXPECT_FALSE(o.IsValid(&why));
  EXPECT_NE(why.find("jobs"), std::string::npos);
  o.jobs = 1;
  o.rank = 2;
  o.ranks = 2;
  EXPECT_FALSE(o.IsValid(&why));
}

}  // namespace
}  // namespace tpn::studies
