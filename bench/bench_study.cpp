// Whole-run timers of the studies module (issue 8 budgets, 2 cores):
//   bench_study overhead [CASES]   the runner's own cost per case (≤ 1 s): a study of CASES cases
//                                  (default 100) planned, run with an analysis that only writes
//                                  its summary, read back and analysed: every step but the case
//   bench_study speed_load [PRESET] the Ch 7 speed × load study (8 cases, data/studies/
//                                  speed_load.toml) through `tpn study`, ≤ 15 min on quick
// Each prints its figure and the ratio to its budget.
#include <fmt/format.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "core/timing.hpp"
#include "studies/outputs.hpp"
#include "studies/plan.hpp"
#include "studies/runner.hpp"
#include "studies/study_file.hpp"

namespace fs = std::filesystem;
using namespace tpn;

int Overhead(int cases) {
  const fs::path dir = fs::temp_directory_path() / "tpn_bench_study";
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / "study.toml") << fmt::format(
      "[study]\nname = \"overhead\"\nbase_case = \"{}/data/cases/speed_load_70kmh_3000N.toml\"\n"
      "[[designs]]\n[[designs.factors]]\nkey = \"operating.load_N\"\nrange = [1000, 4000]\n"
      "steps = {}\n[[analyses]]\ntype = \"load_doubling\"\n",
      TPN_SOURCE_DIR, cases);
  const auto t0 = core::Clock::now();
  const studies::StudyPlan plan =
      studies::MakePlan(studies::LoadStudy(dir / "study.toml"), "bench");
  const double plan_s = core::SecondsSince(t0);
  // The analysis stands in for a case: it only writes what CollectResults reads.
  const studies::CaseRunner runner = [](const studies::PlannedCase& c, const fs::path& folder) {
    std::ofstream(folder / "summary.json") << fmt::format(
        "{{\"microphones\": {{\"cpx_rear\": {{\"overall_dBA_without_tones\": {}}}}}}}\n",
        80.0 + static_cast<double>(c.id.size()));
  };
  const auto t1 = core::Clock::now();
  const studies::RunSummary run =
      studies::RunCases(plan, dir / "out", runner, {}, [](const std::string&) {});
  const auto results = studies::CollectResults(plan, dir / "out");
  const studies::StudyOutputs written =
      studies::WriteStudyOutputs(plan, results, dir / "out", 0.0, "bench");
  const double run_s = core::SecondsSince(t1);
  const double per_case_s = (plan_s + run_s) / cases;
  fmt::print(
      "runner overhead: {} cases ({} ok) planned in {:.3f} s (every case file loaded and "
      "hashed), run, read back and analysed in {:.3f} s: {:.4f} s per case = {:.4f} × the 1 s "
      "budget (the cases' own {:.3f} s included)\n",
      cases, written.ok, plan_s, run_s, per_case_s, per_case_s / 1.0, run.cases_s);
  fs::remove_all(dir);
  return written.ok == cases ? 0 : 1;
}

int SpeedLoad(const std::string& preset) {
  const fs::path out = fs::temp_directory_path() / "tpn_bench_study_speed_load";
  fs::remove_all(out);
  const std::string command =
      fmt::format("'{}' study '{}/data/studies/speed_load.toml' --preset {} --out '{}'",
                  TPN_EXECUTABLE, TPN_SOURCE_DIR, preset, out.string());
  const auto t0 = core::Clock::now();
  const int status = std::system(command.c_str());
  const double seconds = core::SecondsSince(t0);
  constexpr double kBudget_s = 15 * 60.0;
  fmt::print(
      "speed_load study (8 cases, {} preset): {:.1f} s = {:.2f} × the 15 min budget; exit "
      "{}; tables in {}\n",
      preset, seconds, seconds / kBudget_s, status, out.string());
  return status == 0 ? 0 : 1;
}

int main(int argc, char** argv) {
  const std::string what = argc > 1 ? argv[1] : "overhead";
  if (what == "overhead") return Overhead(argc > 2 ? std::stoi(argv[2]) : 100);
  if (what == "speed_load") return SpeedLoad(argc > 2 ? argv[2] : "quick");
  fmt::print(stderr, "usage: bench_study overhead [CASES] | speed_load [quick|standard]\n");
  return 2;
}
