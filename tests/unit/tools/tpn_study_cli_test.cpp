// `tpn study` end to end on footprint studies (≈ 1 s a case on the quick preset): the serial
// run, the same study under `mpirun -n 2`, a study killed and run again, a failing case, and
// bad input.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "cli_harness.hpp"
#include "support/sanitizers.hpp"

namespace {

namespace fs = std::filesystem;
using tpn::test::CommandResult;
using tpn::test::KillDelays;
using tpn::test::ReadFile;
using tpn::test::RunAndKillAfter;
using tpn::test::RunUntilFileAppears;
using tpn::test::Scratch;
using tpn::test::Shell;
using tpn::test::Source;
using tpn::test::Tpn;

// Four footprints of the quick tire: 2 loads × 2 inflation pressures; `extra_load` adds a load.
std::string FootprintStudy(const std::string& loads = "[2000.0, 3000.0]") {
  return "[study]\nname = \"fp\"\nbase_case = \"" + Source("data/cases/quick_70kmh.toml") +
         "\"\nanalysis = \"footprint\"\npreset = \"quick\"\n"
         "[[designs]]\n[[designs.factors]]\nkey = \"operating.load_N\"\nvalues = " +
         loads +
         "\n[[designs.factors]]\nkey = \"tire.inflation_kPa\"\nvalues = [190.0, 250.0]\n"
         "[[analyses]]\ntype = \"pivot\"\nmetric = \"footprints.0.area_mm2\"\n"
         "rows = \"operating.load_N\"\ncolumns = \"tire.inflation_kPa\"\n";
}

// What must be equal between two runs of one study: its tables and summary.
std::string Tables(const fs::path& out) {
  return ReadFile(out / "results.csv") + ReadFile(out / "pivot.csv") +
         ReadFile(out / "study_summary.json");
}

TEST(TpnStudyCli, UnderMpirunTwoRanksShareTheCasesAndGiveTheSerialResults) {
  Scratch s("study_mpi");
  s.Write("fp.toml", FootprintStudy());
  const CommandResult serial = Tpn("study fp.toml --out serial", s.dir());
  ASSERT_EQ(serial.status, 0) << serial.out << serial.err;
  EXPECT_NE(serial.out.find("4 cases: 4 ok, 0 failed"), std::string::npos) << serial.out;
  // As root in CI, OpenMPI needs --allow-run-as-root; 2 slots on any machine: --oversubscribe.
  std::string command;
  if (tpn::testing::kSanitizedBuild) {
    // OpenMPI leaves blocks of its own unfreed, which LeakSanitizer can match to OpenMPI's
    // libraries (tests/support/lsan_suppressions.txt) only with the slow unwinder.
    command +=
        "ASAN_OPTIONS=\"$ASAN_OPTIONS:fast_unwind_on_malloc=0\" "
        "OMPI_MCA_mca_base_component_disable_dlclose=1 ";
  }
  command += "'";
  command += TPN_MPIEXEC;
  command += "' --allow-run-as-root --oversubscribe -n 2 '";
  command += TPN_EXECUTABLE;
  command += "' study fp.toml --out mpi";
  const CommandResult mpi = Shell(command, s.dir());
  ASSERT_EQ(mpi.status, 0) << mpi.out << mpi.err;
  EXPECT_NE(mpi.out.find("[rank 1] 2 cases (rank 1 of 2)"), std::string::npos) << mpi.out;
  EXPECT_NE(mpi.out.find("[rank 0] 2 cases (rank 0 of 2)"), std::string::npos) << mpi.out;
  EXPECT_EQ(Tables(s.dir() / "mpi"), Tables(s.dir() / "serial"));
  const auto summary = nlohmann::json::parse(ReadFile(s.dir() / "serial/study_summary.json"));
  EXPECT_EQ(summary["cases"]["ok"], 4);
  EXPECT_TRUE(fs::exists(s.dir() / "serial/study_report.html"));
  EXPECT_TRUE(fs::exists(s.dir() / "serial/cases/c004/log.txt"));
}

TEST(TpnStudyCli, KilledAndRunAgainItRunsOnlyTheCasesLeftAndGivesTheSameTables) {
  Scratch s("study_kill");
  s.Write("fp.toml", FootprintStudy());
  const CommandResult whole = Tpn("study fp.toml --out whole", s.dir());
  ASSERT_EQ(whole.status, 0) << whole.err;
  // Killed (SIGKILL) as soon as the second case's result is on disk.
  const int raw = RunUntilFileAppears(
      "cd '" + s.dir().string() + "' && exec '" + TPN_EXECUTABLE + "' study fp.toml --out killed",
      s.dir() / "killed/cases/c002/status.json");
  ASSERT_TRUE(WIFSIGNALED(raw)) << "the study ended before it was killed";
  const CommandResult again = Tpn("study fp.toml --out killed", s.dir());
  ASSERT_EQ(again.status, 0) << again.out << again.err;
  // At least the two finished cases are kept; at most the two others run (a third may have
  // finished between the status file appearing and the kill).
  EXPECT_TRUE(again.out.find("2 done before, 2 to run") != std::string::npos ||
              again.out.find("3 done before, 1 to run") != std::string::npos)
      << again.out;
  EXPECT_EQ(Tables(s.dir() / "killed"), Tables(s.dir() / "whole"));
  // Run once more: nothing left to run.
  const CommandResult third = Tpn("study fp.toml --out killed", s.dir());
  EXPECT_NE(third.out.find("4 done before, 0 to run"), std::string::npos) << third.out;
}

TEST(TpnStudyCli, KilledAtRandomMomentsAndRunAgainItGivesTheSameTables) {
  // Issue 9: SIGKILL once the first case is done, then at three moments drawn (seed 9) over what
  // is left of the study, each time run again, then run to its end: the tables and the summary
  // equal the uninterrupted study's, byte for byte, whatever the kills hit (a case's run, its
  // result files, the tables). What is left is the uninterrupted study's time times the share of
  // its steps not yet done (the cases, and the tables as one more): a resumed study skips the
  // done cases, so moments drawn over the whole study's time came after the resumed one had
  // ended (2 cores beside other tests: 1 kill of 4).
  Scratch s("study_random_kill");
  s.Write("fp.toml", FootprintStudy());
  const auto start = std::chrono::steady_clock::now();
  const CommandResult whole = Tpn("study fp.toml --out whole", s.dir());
  ASSERT_EQ(whole.status, 0) << whole.err;
  const double whole_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const fs::path killed = s.dir() / "killed";
  const std::string command = "cd '" + s.dir().string() + "' && exec '" + TPN_EXECUTABLE +
                              "' study fp.toml --out killed >/dev/null 2>&1";
  const int first = RunUntilFileAppears(command, killed / "cases/c001/status.json");
  ASSERT_TRUE(WIFSIGNALED(first)) << "the study ended before its first case was done";
  const auto cases_done = [&] {
    int done = 0;
    for (const auto& c : fs::directory_iterator(killed / "cases"))
      done += fs::exists(c.path() / "status.json") ? 1 : 0;
    return done;
  };
  constexpr int kCases = 4;
  int kills = 1;
  for (const double fraction : KillDelays(9, 3, 0.05, 0.9)) {
    const double delay_s = fraction * whole_s * (kCases + 1 - cases_done()) / (kCases + 1);
    const int raw = RunAndKillAfter(command, delay_s);
    std::printf("killed after %.2f s: %s\n", delay_s, WIFSIGNALED(raw) ? "yes" : "ended first");
    if (!WIFSIGNALED(raw)) break;  // the study is complete
    ++kills;
  }
  EXPECT_GE(kills, 2) << "no study run again was interrupted";
  const CommandResult last = Tpn("study fp.toml --out killed", s.dir());
  ASSERT_EQ(last.status, 0) << last.out << last.err;
  EXPECT_EQ(Tables(killed), Tables(s.dir() / "whole"));
}

TEST(TpnStudyCli, AFailingCaseIsRecordedWithItsMessageAndTheOthersRun) {
  Scratch s("study_fail");
  // 16 000 N at 190 kPa on the quick mesh ends in the shell's "rotated by more than 90°" (exit
  // 3), also with its load increment cut in halves three times; at 250 kPa it converges.
  s.Write("fp.toml", FootprintStudy("[2000.0, 16000.0]"));
  const CommandResult r = Tpn("study fp.toml --out out", s.dir());
  EXPECT_EQ(r.status, 1) << r.out << r.err;
  EXPECT_NE(r.out.find("3 ok, 1 failed"), std::string::npos) << r.out;
  const std::string failures = ReadFile(s.dir() / "out/failures.csv");
  EXPECT_NE(failures.find("c003"), std::string::npos) << failures;
  EXPECT_NE(failures.find("numerical trouble (exit 3)"), std::string::npos) << failures;
  EXPECT_NE(failures.find("rotated by more than 90"), std::string::npos) << failures;
  EXPECT_NE(ReadFile(s.dir() / "out/results.csv").find("c002,2000,250,true"), std::string::npos);
  // Run again: the failures are the cases' results, reported without running them again.
  const CommandResult again = Tpn("study fp.toml --out out", s.dir());
  EXPECT_NE(again.out.find("4 done before, 0 to run"), std::string::npos) << again.out;
  EXPECT_EQ(again.status, 1);
}

TEST(TpnStudyCli, AHundredCasesWithTenFailingFinishEveryGoodCaseAndReportEveryFailure) {
  if (tpn::testing::kSanitizedBuild) {
    GTEST_SKIP() << "24 s in Release; TpnStudyCli.AFailingCaseIsRecorded* runs the same failure "
                    "handling under the sanitizers";
  }
  // Issue 9's stress study: 100 footprint cases of the quick tire, 90 that converge (10 loads ×
  // 9 inflation pressures; 2400 N at 250 kPa needs its load increment cut in two) and 10 given a
  // load the quick shell cannot carry (20 000 N at 50 … 140 kPa: "rotated by more than 90°",
  // exit 3). Every good case finishes with its result, every failure is in failures.csv with its
  // message, nothing else is lost (run again, nothing is left to run).
  Scratch s("study_stress");
  s.Write("stress.toml",
          "[study]\nname = \"stress\"\nbase_case = \"" + Source("data/cases/quick_70kmh.toml") +
              "\"\nanalysis = \"footprint\"\npreset = \"quick\"\n"
              "metric = \"footprints.0.area_mm2\"\n"
              "[[designs]]\n[[designs.factors]]\nkey = \"operating.load_N\"\n"
              "values = [1500.0, 1800.0, 2100.0, 2400.0, 2700.0, 3000.0, 3300.0, 3600.0, 3900.0, "
              "4200.0]\n"
              "[[designs.factors]]\nkey = \"tire.inflation_kPa\"\n"
              "values = [190.0, 200.0, 210.0, 220.0, 230.0, 240.0, 250.0, 260.0, 270.0]\n"
              "[[designs]]\n[[designs.factors]]\nkey = \"operating.load_N\"\nvalues = [20000.0]\n"
              "[[designs.factors]]\nkey = \"tire.inflation_kPa\"\n"
              "values = [50.0, 60.0, 70.0, 80.0, 90.0, 100.0, 110.0, 120.0, 130.0, 140.0]\n");
  const CommandResult r = Tpn("study stress.toml --jobs 2 --out out", s.dir());
  EXPECT_EQ(r.status, 1) << r.out << r.err;  // 1: the study ran, some cases failed
  EXPECT_NE(r.out.find("100 cases: 90 ok, 10 failed"), std::string::npos) << r.out;
  // failures.csv: a header and one row per failed case, each with its message.
  const std::string failures = ReadFile(s.dir() / "out/failures.csv");
  std::istringstream rows(failures);
  std::string row;
  std::getline(rows, row);
  int failed = 0;
  while (std::getline(rows, row)) {
    ++failed;
    EXPECT_GE(row.substr(0, 4), std::string("c091")) << row;  // the second design: c091 … c100
    EXPECT_NE(row.find("numerical trouble (exit 3)"), std::string::npos) << row;
    EXPECT_NE(row.find("rotated by more than 90"), std::string::npos) << row;
  }
  EXPECT_EQ(failed, 10) << failures;
  // results.csv: every case, the 90 good ones with their area.
  std::istringstream results(ReadFile(s.dir() / "out/results.csv"));
  std::getline(results, row);
  int ok = 0, all = 0;
  while (std::getline(results, row)) {
    ++all;
    if (row.find(",true,") != std::string::npos) ++ok;
  }
  EXPECT_EQ(all, 100);
  EXPECT_EQ(ok, 90);
  const CommandResult again = Tpn("study stress.toml --out out", s.dir());
  EXPECT_NE(again.out.find("100 done before, 0 to run"), std::string::npos) << again.out;
}

TEST(TpnStudyCli, BadInputExitsTwoWithOneMessageAndWritesNothing) {
  Scratch s("study_bad");
  struct Bad {
    std::string study, option, expected;
  };
  const Bad bad[] = {
      {FootprintStudy() + "colour = 1\n", "", "unknown key"},
      {FootprintStudy("[2000.0, 90000.0]"), "", "operating.load_N"},
      {FootprintStudy("[2000.0, \"heavy\"]"), "", "c003"},
      {FootprintStudy(), "--jobs 0", "--jobs"},
      {FootprintStudy(), "--preset coarse", "--preset"},
  };
  for (const Bad& b : bad) {
    s.Write("bad.toml", b.study);
    const CommandResult r = Tpn("study bad.toml --out out " + b.option, s.dir());
    EXPECT_EQ(r.status, 2) << b.expected << ": " << r.out << r.err;
    EXPECT_NE(r.err.find(b.expected), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("tpn: error:"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(s.dir() / "out")) << b.expected;
  }
  const CommandResult missing = Tpn("study none.toml --out out", s.dir());
  EXPECT_EQ(missing.status, 2);
  EXPECT_NE(missing.err.find("none.toml"), std::string::npos) << missing.err;
}

TEST(TpnStudyCli, DryRunListsTheCasesAndHelpNamesTheOptions) {
  Scratch s("study_dry");
  s.Write("fp.toml", FootprintStudy());
  const CommandResult r = Tpn("study fp.toml --dry-run --out out", s.dir());
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("c004 load_N = 3000, inflation_kPa = 250"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(s.dir() / "out"));
  const CommandResult help = Tpn("study --help");
  for (const char* option : {"--jobs", "--preset", "--out", "--retry-failed", "mpirun"})
    EXPECT_NE(help.out.find(option), std::string::npos) << option;
}

}  // namespace
