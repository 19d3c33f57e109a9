// The `tpn` command line as a user meets it: help, version, exit codes, messages, outputs, and
// nothing written when the input is bad.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <numbers>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "cli_harness.hpp"
#include "support/sanitizers.hpp"

namespace {

using tpn::test::CommandResult;
using tpn::test::FirstDifference;
using tpn::test::KillDelays;
using tpn::test::ReadFile;
using tpn::test::RunAndKillAfter;
using tpn::test::RunUntilFileAppears;
using tpn::test::Scratch;
using tpn::test::Source;
using tpn::test::Tpn;

namespace fs = std::filesystem;

// A 1 kHz tone of `rms_Pa`, 1 s at 48 kHz, as a record CSV.
std::string ToneCsv(double rms_Pa) {
  std::string text = "time_s,pressure_Pa\n";
  const double fs_Hz = 48000.0;
  for (int n = 0; n < 48000; ++n) {
    const double t = n / fs_Hz;
    text += std::to_string(t) + "," +
            std::to_string(rms_Pa * std::sqrt(2.0) * std::sin(2 * std::numbers::pi * 1000.0 * t)) +
            "\n";
  }
  return text;
}

TEST(TpnCli, HelpListsTheCommands) {
  const CommandResult run = Tpn("--help");
  EXPECT_EQ(run.status, 0);
  EXPECT_NE(run.out.find("check"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("spectrum"), std::string::npos) << run.out;
  const CommandResult sub = Tpn("spectrum --help");
  EXPECT_EQ(sub.status, 0);
  EXPECT_NE(sub.out.find("--weighting"), std::string::npos) << sub.out;
  EXPECT_NE(sub.out.find("--welch-segment"), std::string::npos) << sub.out;
  EXPECT_NE(run.out.find("report"), std::string::npos) << run.out;
  const CommandResult report = Tpn("report --help");
  EXPECT_EQ(report.status, 0);
  for (const char* piece : {"DIR", "report.html", "--spl-map", "file://"})
    EXPECT_NE(report.out.find(piece), std::string::npos) << piece << "\n" << report.out;
}

TEST(TpnCli, VersionPrintsTheProjectVersion) {
  const CommandResult run = Tpn("--version");
  EXPECT_EQ(run.status, 0);
  EXPECT_EQ(run.out.rfind("tpn ", 0), 0U) << run.out;
}

TEST(TpnCli, CheckPrintsTheResolvedCase) {
  const CommandResult run = Tpn("check '" + Source("data/cases/standard_70kmh.toml") + "'");
  ASSERT_EQ(run.status, 0) << run.err;
  EXPECT_NE(run.out.find("speed_kmh = 70.0"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("inflation_kPa = 190.0"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("E_circumferential_MPa"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("# OK:"), std::string::npos);
}

TEST(TpnCli, CheckOfABadCaseExitsTwoWithOneLine) {
  Scratch s("check_bad");
  s.Write("case.toml", "[tire]\nfile = \"" + Source("data/tires/piarc_smooth.toml") +
                           "\"\n[operating]\nspeed_kmh = 500\n");
  const CommandResult run = Tpn("check case.toml", s.dir());
  EXPECT_EQ(run.status, 2);
  EXPECT_EQ(run.out, "");
  EXPECT_EQ(run.err,
            "tpn: error: case.toml:4: key 'operating.speed_kmh' = 500: out of range; accepted: 0 "
            "to 200 km/h\n");
}

TEST(TpnCli, SpectrumOfAToneGivesItsLevelAndWritesOutputs) {
  Scratch s("spectrum_tone");
  s.Write("tone.csv", ToneCsv(1.0));  // 1 Pa rms → 93.98 dB re 20 µPa (Eq 4.23)
  const CommandResult run = Tpn("spectrum tone.csv --plot --out out", s.dir());
  ASSERT_EQ(run.status, 0) << run.err;
  EXPECT_NE(run.out.find("overall L_A: 94.0 dB(A)"), std::string::npos) << run.out;
  for (const char* name : {"spectra.csv", "summary.json", "spectrum.svg"})
    EXPECT_TRUE(fs::exists(s.dir() / "out" / name)) << name;
  std::ifstream in(s.dir() / "out/summary.json");
  const auto summary = nlohmann::json::parse(in);
  // A(1 kHz) = 0 dB, so the A-weighted overall of a 1 kHz tone equals its SPL 20·log10(1/20e-6).
  EXPECT_NEAR(summary["levels"]["overall_A_dB"].get<double>(), 20 * std::log10(1.0 / 20e-6), 0.05);
  EXPECT_EQ(summary["record"]["samples"].get<int>(), 48000);
}

TEST(TpnCli, SpectrumSeparatesGivenTones) {
  // A 1 Pa rms tone at 1 kHz alone: without it (--tones 1000) only the Hann window's sidelobes
  // in its flanks are left, more than 25 dB down (acoustics_tone_separation_test.cpp).
  Scratch s("spectrum_tones");
  s.Write("tone.csv", ToneCsv(1.0));
  const CommandResult run = Tpn("spectrum tone.csv --tones 1000 --out out", s.dir());
  ASSERT_EQ(run.status, 0) << run.err;
  EXPECT_NE(run.out.find("without the tones (--tones): overall"), std::string::npos) << run.out;
  std::ifstream in(s.dir() / "out/summary.json");
  const auto summary = nlohmann::json::parse(in);
  EXPECT_LT(summary["levels"]["overall_A_dB_without_tones"].get<double>(),
            summary["levels"]["overall_A_dB"].get<double>() - 25.0);
  EXPECT_EQ(summary["inputs"]["tones_Hz"][0].get<double>(), 1000.0);
  const CommandResult bad = Tpn("spectrum tone.csv --tones 1000,-5 --out bad", s.dir());
  EXPECT_NE(bad.status, 0);
  EXPECT_NE(bad.err.find("--tones"), std::string::npos) << bad.err;
  EXPECT_FALSE(fs::exists(s.dir() / "bad"));
}

TEST(TpnCli, SpectrumDefaultsToResultsUnderTheWorkingDirectory) {
  Scratch s("spectrum_default_out");
  s.Write("mic.csv", ToneCsv(0.1));
  const CommandResult run = Tpn("spectrum mic.csv", s.dir());
  ASSERT_EQ(run.status, 0) << run.err;
  EXPECT_TRUE(fs::exists(s.dir() / "results/mic/spectra.csv"));
}

TEST(TpnCli, BadRecordExitsTwoAndWritesNothing) {
  Scratch s("spectrum_bad");
  s.Write("bad.csv", "time_s,pressure_Pa\n0,0.1\n0.001,nan\n0.002,0.1\n");
  const CommandResult run = Tpn("spectrum bad.csv --out out", s.dir());
  EXPECT_EQ(run.status, 2);
  EXPECT_NE(run.err.find("bad.csv:3"), std::string::npos) << run.err;
  EXPECT_FALSE(fs::exists(s.dir() / "out"));
}

TEST(TpnCli, FailedRunKeepsThePreviousOutputs) {
  Scratch s("spectrum_keep");
  s.Write("mic.csv", ToneCsv(0.5));
  ASSERT_EQ(Tpn("spectrum mic.csv --out out", s.dir()).status, 0);
  std::ifstream before_in(s.dir() / "out/summary.json");
  const std::string before((std::istreambuf_iterator<char>(before_in)),
                           std::istreambuf_iterator<char>());
  s.Write("short.csv",
          "time_s,pressure_Pa\n0,1\n0.001,2\n0.002,3\n");  // fewer samples than a segment
  const CommandResult run = Tpn("spectrum short.csv --out out", s.dir());
  EXPECT_EQ(run.status, 2);
  EXPECT_NE(run.err.find("short.csv"), std::string::npos) << run.err;
  std::ifstream after_in(s.dir() / "out/summary.json");
  const std::string after((std::istreambuf_iterator<char>(after_in)),
                          std::istreambuf_iterator<char>());
  EXPECT_EQ(before, after);
}

TEST(TpnCli, BadOptionsExitTwo) {
  Scratch s("spectrum_options");
  s.Write("mic.csv", ToneCsv(0.5));
  const CommandResult weighting = Tpn("spectrum mic.csv --weighting B", s.dir());
  EXPECT_EQ(weighting.status, 2);
  EXPECT_NE(weighting.err.find("--weighting"), std::string::npos) << weighting.err;
  EXPECT_NE(weighting.err.find("A, C or Z"), std::string::npos) << weighting.err;
  EXPECT_EQ(Tpn("spectrum mic.csv --no-such-option", s.dir()).status, 2);
  EXPECT_EQ(Tpn("spectrum mic.csv --fmin 5000 --fmax 100", s.dir()).status, 2);
  EXPECT_EQ(Tpn("spectrum missing.csv", s.dir()).status, 2);
  EXPECT_FALSE(fs::exists(s.dir() / "results"));
}

TEST(TpnCli, TemperatureCorrectionShiftsLevelsPerEq22) {
  Scratch s("spectrum_temperature");
  s.Write("mic.csv", ToneCsv(1.0));
  ASSERT_EQ(Tpn("spectrum mic.csv --temperature-C 30 --k-dB-per-C -0.1 --out out", s.dir()).status,
            0);
  std::ifstream in(s.dir() / "out/summary.json");
  const auto summary = nlohmann::json::parse(in);
  // Eq 2.2: L(20 °C) = L(T) − K(T − 20) = L + 0.1·10 = L + 1 dB.
  EXPECT_NEAR(summary["levels"]["temperature_correction_dB"].get<double>(), 1.0, 1e-12);
  EXPECT_NEAR(summary["levels"]["overall_A_dB"].get<double>(), 20 * std::log10(1.0 / 20e-6) + 1.0,
              0.05);
}

TEST(TpnCli, FootprintWritesTheTableSummaryStressesPicturesAndFields) {
  Scratch s("footprint_quick");
  const CommandResult run =
      Tpn("footprint '" + Source("data/cases/quick_70kmh.toml") + "' --load-N 3000,2000 --out out",
          s.dir());
  ASSERT_EQ(run.status, 0) << run.err;
  std::ifstream in(s.dir() / "out/footprints.csv");
  std::string header;
  std::getline(in, header);
  // The columns the issue names, in its order.
  EXPECT_EQ(header, "load_N,length_mm,width_mm,area_mm2,peak_kPa,mean_kPa");
  std::vector<double> loads;
  for (std::string line; std::getline(in, line);) loads.push_back(std::stod(line));
  EXPECT_EQ(loads, (std::vector<double>{2000, 3000}));  // ascending
  std::ifstream summary_in(s.dir() / "out/summary.json");
  const auto summary = nlohmann::json::parse(summary_in);
  ASSERT_EQ(summary["footprints"].size(), 2U);
  EXPECT_NEAR(summary["footprints"][1]["reached_load_N"].get<double>(), 3000.0, 15.0);
  for (const char* ext : {".csv", ".svg", ".vtu"}) {
    EXPECT_TRUE(fs::exists(s.dir() / (std::string("out/footprint_2000N") + ext))) << ext;
  }
  std::ifstream svg_in(s.dir() / "out/footprint_3000N.svg");
  const std::string svg((std::istreambuf_iterator<char>(svg_in)), std::istreambuf_iterator<char>());
  EXPECT_NE(svg.find("vertical stress (kPa)"), std::string::npos);
}

TEST(TpnCli, FootprintAndRollRejectBadOptionsWithExitTwoAndWriteNothing) {
  Scratch s("footprint_bad");
  const std::string quick = "'" + Source("data/cases/quick_70kmh.toml") + "'";
  const CommandResult load = Tpn("footprint " + quick + " --load-N -5 --out out", s.dir());
  EXPECT_EQ(load.status, 2);
  EXPECT_NE(load.err.find("--load-N"), std::string::npos) << load.err;
  const CommandResult grading =
      Tpn("footprint " + quick + " --patch-grading 0.95 --out out", s.dir());
  EXPECT_EQ(grading.status, 2);
  const CommandResult slip = Tpn("roll " + quick + " --slip-ratio 1.5 --out out", s.dir());
  EXPECT_EQ(slip.status, 2);
  EXPECT_NE(slip.err.find("slip_ratio"), std::string::npos) << slip.err;
  EXPECT_FALSE(fs::exists(s.dir() / "out"));
}

TEST(TpnCli, AirWritesProbesSpectraMapFieldsAndLogsTheRegrid) {
  Scratch s("air_quick");
  const CommandResult run = Tpn("air '" + Source("data/cases/quick_70kmh.toml") +
                                    "' --revolutions 0.02 --settle-revolutions 0.25 --spl-map "
                                    "--snapshots 1 --out out",
                                s.dir());
  ASSERT_EQ(run.status, 0) << run.err;
  std::ifstream probes(s.dir() / "out/probes.csv");
  std::string header;
  std::getline(probes, header);
  EXPECT_EQ(header.rfind("time_s,cpx_rear_Pa,cpx_front_Pa,collection_1_patch_Pa", 0), 0U) << header;
  int rows = 0;
  for (std::string line; std::getline(probes, line);) ++rows;
  // 0.02 revolution at 70 km/h ≈ 2.15 ms at 50 kHz: ≈ 107 samples.
  EXPECT_GT(rows, 90);
  std::ifstream summary_in(s.dir() / "out/summary.json");
  const auto summary = nlohmann::json::parse(summary_in);
  ASSERT_GE(summary["regrids"].size(), 1U);  // the first adaptation at 1/8 revolution
  EXPECT_GT(summary["regrids"][0]["cells_after"].get<int>(), 0);
  // No regrid within 0.1 revolution of the recording (each transfer is a click at the probes).
  const double revolution_s = summary["air"]["revolution_s"].get<double>();
  for (const auto& r : summary["regrids"])
    EXPECT_LE(r["time_s"].get<double>(), (0.25 - 0.1) * revolution_s);
  for (const auto& m : summary["microphones"])
    EXPECT_TRUE(std::isfinite(m["overall_dBA"].get<double>()));
  EXPECT_TRUE(fs::exists(s.dir() / "out/spectra.csv"));
  EXPECT_TRUE(fs::exists(s.dir() / "out/spl_map.csv"));
  EXPECT_TRUE(fs::exists(s.dir() / "out/spl_map.svg"));
  EXPECT_TRUE(fs::exists(s.dir() / "out/fields/air.pvd"));
  EXPECT_TRUE(fs::exists(s.dir() / "out/fields/air_0000.vtr"));
}

TEST(TpnCli, AirRefusesABandTheMeshCannotCarryAndWritesNothing) {
  Scratch s("air_band");
  const CommandResult run =
      Tpn("air '" + Source("data/cases/quick_70kmh.toml") + "' --fmax-Hz 2500 --out out", s.dir());
  EXPECT_EQ(run.status, 2);
  EXPECT_NE(run.err.find("run.fmax_Hz"), std::string::npos) << run.err;
  EXPECT_NE(run.err.find("13.7 mm"), std::string::npos) << run.err;  // λ/10 at 2500 Hz
  EXPECT_NE(run.err.find("mesh.fluid_cells"), std::string::npos) << run.err;
  EXPECT_FALSE(fs::exists(s.dir() / "out"));
}

TEST(TpnCli, RunWritesTheCoupledOutputsAndMarksTheElementPassingTone) {
  if (tpn::testing::kSanitizedBuild) {
    GTEST_SKIP() << "17 s in Release; TpnCli.RunTwoWay* and TpnCli.RunOfTheStandardCase* run the "
                    "same command under the sanitizers";
  }
  Scratch s("run_quick");
  const std::string args = "run '" + Source("data/cases/quick_70kmh.toml") +
                           "' --revolutions 0.05 --settle-revolutions 0.25 --out ";
  const CommandResult one = Tpn(args + "one --threads 1", s.dir());
  ASSERT_EQ(one.status, 0) << one.err;
  for (const char* f : {"summary.json", "timings.json", "spectra.csv", "probes.csv", "forces.csv",
                        "air_forces.csv", "footprint.csv", "report.html"})
    EXPECT_TRUE(fs::exists(s.dir() / "one" / f)) << f;
  EXPECT_NE(one.out.find("report: " + (s.dir() / "one/report.html").string()), std::string::npos)
      << one.out;
  std::ifstream summary_in(s.dir() / "one/summary.json");
  const auto summary = nlohmann::json::parse(summary_in);
  EXPECT_TRUE(std::isfinite(summary["microphones"]["cpx_rear"]["overall_dBA"].get<double>()));
  EXPECT_EQ(summary["microphones"]["cpx_rear"]["spectrum_file"], "spectra.csv");
  EXPECT_EQ(summary["inputs"]["coupling"], "one-way");
  // 24 stations at ≈ 58.5 rad/s: the element-passing tone at ≈ 224 Hz, on the edge between the
  // 200 and 250 Hz bands (224.4 Hz): which one holds it follows the free-rolling ω.
  const double passing_Hz = summary["element_passing_Hz"].get<double>();
  EXPECT_NEAR(passing_Hz, 224.0, 3.0);
  const std::string band = passing_Hz < 200.0 * std::pow(2.0, 1.0 / 6.0) ? "200" : "250";
  std::ifstream spectra(s.dir() / "one/spectra.csv");
  std::string header, line;
  std::getline(spectra, header);
  EXPECT_EQ(header,
            "microphone,band_Hz,power_Pa2,level_dB,level_dBA,level_dBA_without_tones,artefact");
  // Without the element-passing tones (acoustics/tones.hpp) the level can only be lower, and
  // the quick mesh's 224 Hz tone and harmonics are most of it (quick, 0.25 + 0.05 rev).
  const auto& rear = summary["microphones"]["cpx_rear"];
  EXPECT_LT(rear["overall_dBA_without_tones"].get<double>(), rear["overall_dBA"].get<double>());
  EXPECT_LE(rear["overall_dBA_500_2500Hz_without_tones"].get<double>(),
            rear["overall_dBA_500_2500Hz"].get<double>() + 1e-9);
  // The recording's halves (acoustics::AnalyseHalves, tested on analytic records): written, and
  // their change is second − first, however much this short recording's halves (one Welch
  // segment each) share.
  ASSERT_TRUE(rear.contains("settling"));
  const auto& settling = rear["settling"];
  ASSERT_TRUE(settling.is_object()) << settling.dump();
  const double shared = settling["shared_fraction"].get<double>();
  EXPECT_GE(shared, 0.0);
  EXPECT_LT(shared, 1.0);
  EXPECT_NEAR(settling["change_dB"].get<double>(),
              settling["second_half_dBA_without_tones"].get<double>() -
                  settling["first_half_dBA_without_tones"].get<double>(),
              1e-9);
  // The note that the run has not settled comes with every change past 1 dB, whatever the
  // halves share (shared samples only shrink it), and never without one; report.html gives
  // both halves' levels and names the same microphones in its own note.
  const std::string page = ReadFile(s.dir() / "one/report.html");
  EXPECT_NE(page.find("over the recording's first and second half: cpx_rear "), std::string::npos);
  const std::size_t page_note = page.find("Not settled: at ");
  for (const char* mic : {"cpx_rear", "cpx_front"}) {
    const double change = summary["microphones"][mic]["settling"]["change_dB"].get<double>();
    const bool noted =
        one.out.find(std::string("note: ") + mic + ": without the tones") != std::string::npos;
    EXPECT_EQ(noted, std::abs(change) > 1.0) << mic << ": " << change << "\n" << one.out;
    const bool on_page =
        page_note != std::string::npos &&
        page.substr(page_note, page.find("</p>", page_note) - page_note).find(mic) !=
            std::string::npos;
    EXPECT_EQ(on_page, noted) << mic;
  }
  // Whether the tones separated cleanly (acoustics/analysis.hpp): this 0.05-revolution recording
  // holds too few tone periods a segment, and says so.
  EXPECT_FALSE(rear["tones_separated"].get<bool>());
  EXPECT_GT(rear["tone_periods_per_segment"].get<double>(), 0.0);
  EXPECT_NE(one.out.find("element-passing periods"), std::string::npos) << one.out;
  // The patch's length in tread elements, 2π (V/ω)/N each.
  const auto& footprint = summary["footprint"];
  const double element_mm = 2e3 * std::numbers::pi * summary["inputs"]["speed_kmh"].get<double>() /
                            3.6 / summary["forces"]["mean_omega_rad_s"].get<double>() /
                            summary["inputs"]["circumferential_divisions"].get<double>();
  EXPECT_NEAR(footprint["elements_along_patch"].get<double>(),
              footprint["length_mm"].get<double>() / element_mm, 1e-9);
  bool marked = false;
  while (std::getline(spectra, line))
    marked = marked || (line.rfind("cpx_rear," + band + ",", 0) == 0 &&
                        line.find("element passing ×1") != std::string::npos);
  EXPECT_TRUE(marked);
  // Two threads: the same spectrum (the solvers are deterministic; issue 6 asks 0.1 dB per band).
  const CommandResult two = Tpn(args + "two --threads 2", s.dir());
  ASSERT_EQ(two.status, 0) << two.err;
  std::ifstream a(s.dir() / "one/spectra.csv"), b(s.dir() / "two/spectra.csv");
  std::string la, lb;
  std::getline(a, la);
  std::getline(b, lb);
  int rows = 0;
  while (std::getline(a, la) && std::getline(b, lb)) {
    const auto level = [](const std::string& row) {
      std::stringstream ss(row);
      std::string cell;
      for (int k = 0; k < 5; ++k) std::getline(ss, cell, ',');
      return std::stod(cell);  // level_dBA
    };
    EXPECT_NEAR(level(la), level(lb), 0.1) << la << " | " << lb;
    ++rows;
  }
  EXPECT_GT(rows, 20);
  // Issue 9: the same case gives summary.json byte for byte, rerun, and here on another thread
  // count too (the solvers' sums do not depend on how the work is shared); the wall-clock times
  // that differ from run to run are in timings.json.
  EXPECT_EQ(FirstDifference(s.dir() / "one/summary.json", s.dir() / "two/summary.json"), "");
  EXPECT_NE(ReadFile(s.dir() / "one/timings.json").find("\"total\""), std::string::npos);
}

// level_dB of each row of a spectra.csv (microphone,band_Hz,power_Pa2,level_dB,…), in order.
std::vector<double> SpectrumLevels(const fs::path& file) {
  std::ifstream in(file);
  std::string line;
  std::getline(in, line);  // header
  std::vector<double> levels;
  while (std::getline(in, line)) {
    std::stringstream ss(line);
    std::string cell;
    for (int k = 0; k < 4; ++k) std::getline(ss, cell, ',');
    levels.push_back(std::stod(cell));
  }
  return levels;
}

TEST(TpnCli, RunKilledAfterACheckpointAndAtRandomMomentsResumesToTheUninterruptedRun) {
  if (tpn::testing::kSanitizedBuild) {
    GTEST_SKIP() << "19 s in Release; TpnCli.RunTwoWay* and TpnCli.ResumeRefuses* run "
                    "its code under the sanitizers";
  }
  // The quick case rolled 0.5 revolution by the structure alone, then 0.25 + 0.05 with the air
  // (≈ 2150 structure steps of 40 µs; the air starts at step ≈ 1346 and regrids at ≈ 1682), once
  // straight through and once killed (SIGKILL) as soon as its first checkpoint has appeared
  // (checkpoints begin with the air; here every 150 steps), then resumed and killed again at
  // three moments drawn (seed 6, issue 9) over a resume's duration, each time resumed from the
  // newest checkpoint, and resumed to the end. Issue 6 asks the spectra to agree within 0.1 dB per
  // band; the solvers are deterministic, so summary.json agrees byte for byte.
  Scratch s("run_resume");
  const std::string args = "run '" + Source("data/cases/quick_70kmh.toml") +
                           "' --revolutions 0.05 --settle-revolutions 0.25 --threads 2 --out ";
  const auto start = std::chrono::steady_clock::now();
  const CommandResult whole = Tpn(args + "whole", s.dir());
  ASSERT_EQ(whole.status, 0) << whole.err;
  const double whole_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  const fs::path killed = s.dir() / "killed";
  const fs::path checkpoint = killed / "checkpoint.tpnck";
  const std::string command = "exec '" + std::string(TPN_EXECUTABLE) + "' " + args + "'" +
                              killed.string() + "' --checkpoint-every 150 >/dev/null 2>&1";
  const int raw = RunUntilFileAppears(command, checkpoint);
  ASSERT_TRUE(WIFSIGNALED(raw)) << "the run ended before its checkpoint appeared";
  ASSERT_FALSE(fs::exists(killed / "spectra.csv")) << "killed after it had finished";

  const std::string resume = "run --resume '" + killed.string() + "' --threads 2";
  int kills = 1;
  for (const double delay_s : KillDelays(6, 3, 0.02 * whole_s, 0.3 * whole_s)) {
    const int again = RunAndKillAfter(
        "exec '" + std::string(TPN_EXECUTABLE) + "' " + resume + " >/dev/null 2>&1", delay_s);
    std::printf("resume killed after %.2f s: %s\n", delay_s,
                WIFSIGNALED(again) ? "yes" : "it ended first");
    if (!WIFSIGNALED(again)) break;
    ++kills;
  }
  if (fs::exists(checkpoint)) {  // not yet complete: the last resume runs to the end
    const CommandResult resumed = Tpn(resume, s.dir());
    ASSERT_EQ(resumed.status, 0) << resumed.err;
    EXPECT_NE(resumed.out.find("resuming from " + checkpoint.string() + ": step "),
              std::string::npos)
        << resumed.out;
  }
  EXPECT_GE(kills, 2) << "no resume was interrupted";
  EXPECT_FALSE(fs::exists(checkpoint));  // removed once the run is complete
  const std::vector<double> a = SpectrumLevels(s.dir() / "whole/spectra.csv");
  const std::vector<double> b = SpectrumLevels(killed / "spectra.csv");
  ASSERT_EQ(a.size(), b.size());
  ASSERT_GT(a.size(), 20U);
  double largest_dB = 0.0;
  for (std::size_t k = 0; k < a.size(); ++k)
    largest_dB = std::max(largest_dB, std::abs(a[k] - b[k]));
  std::printf("killed %d times and resumed: largest band difference %.3g dB\n", kills, largest_dB);
  EXPECT_LE(largest_dB, 0.1);
  EXPECT_EQ(FirstDifference(killed / "summary.json", s.dir() / "whole/summary.json"), "");
}

TEST(TpnCli, ResumeRefusesAMissingCheckpointAndRunOptionsWithExitTwo) {
  Scratch s("run_resume_refusals");
  fs::create_directories(s.dir() / "empty");
  const CommandResult none = Tpn("run --resume empty", s.dir());
  EXPECT_EQ(none.status, 2);
  EXPECT_NE(none.err.find("empty/checkpoint.tpnck"), std::string::npos) << none.err;
  EXPECT_NE(none.err.find("no checkpoint in this folder"), std::string::npos) << none.err;
  const CommandResult options = Tpn("run --resume empty --revolutions 0.3", s.dir());
  EXPECT_EQ(options.status, 2);
  EXPECT_NE(options.err.find("--revolutions"), std::string::npos) << options.err;
  const CommandResult both =
      Tpn("run '" + Source("data/cases/quick_70kmh.toml") + "' --resume empty", s.dir());
  EXPECT_EQ(both.status, 2);
  EXPECT_NE(both.err.find("either CASE or --resume DIR"), std::string::npos) << both.err;
  s.Write("empty/checkpoint.tpnck", "not a checkpoint");
  const CommandResult junk = Tpn("run --resume empty", s.dir());
  EXPECT_EQ(junk.status, 2);
  EXPECT_NE(junk.err.find("not a tpn archive"), std::string::npos) << junk.err;
  const CommandResult negative =
      Tpn("run '" + Source("data/cases/quick_70kmh.toml") + "' --checkpoint-every -2 --out out",
          s.dir());
  EXPECT_EQ(negative.status, 2);
  EXPECT_NE(negative.err.find("--checkpoint-every"), std::string::npos) << negative.err;
  EXPECT_FALSE(fs::exists(s.dir() / "out"));
  EXPECT_EQ(fs::directory_iterator(s.dir() / "empty")->path().filename(), "checkpoint.tpnck");
}

// The page itself is checked in a real browser (tests/browser); here: the command, its messages,
// and that a bad folder leaves the previous report untouched.
TEST(TpnCli, ReportRemakesThePageAndNamesAMissingOrMalformedFile) {
  Scratch s("report");
  const CommandResult run = Tpn("run '" + Source("data/cases/quick_70kmh.toml") +
                                    "' --revolutions 0.05 --settle-revolutions 0.05 --out r",
                                s.dir());
  ASSERT_EQ(run.status, 0) << run.err;
  const fs::path page = s.dir() / "r/report.html";
  const std::string from_run = ReadFile(page);
  fs::remove(page);
  const CommandResult report = Tpn("report r", s.dir());
  ASSERT_EQ(report.status, 0) << report.err;
  EXPECT_EQ(report.out, page.string() + "\n");
  const std::string html = ReadFile(page);
  EXPECT_EQ(html, from_run) << "the page depends only on the folder's files";
  for (const char* piece :
       {"<figure id=\"spectra\">", "<figure id=\"footprint\">", "<figure id=\"forces\">",
        "id=\"spl-map-missing\"", "tpn run CASE --spl-map", "element-passing tone", "<figcaption>"})
    EXPECT_NE(html.find(piece), std::string::npos) << piece;
  EXPECT_EQ(html.find("<figure id=\"spl-map\">"), std::string::npos);
  for (const char* external : {"<script", " src=", "href=\"http", "url(http", "@import"})
    EXPECT_EQ(html.find(external), std::string::npos) << external << ": the page is self-contained";

  fs::rename(s.dir() / "r/forces.csv", s.dir() / "forces.csv");
  const CommandResult missing = Tpn("report r", s.dir());
  EXPECT_EQ(missing.status, 2);
  EXPECT_NE(missing.err.find("r/forces.csv: cannot read"), std::string::npos) << missing.err;
  fs::rename(s.dir() / "forces.csv", s.dir() / "r/forces.csv");
  {  // the first band's level_dBA (5th field of line 2) made unreadable
    std::string spectra = ReadFile(s.dir() / "r/spectra.csv");
    std::size_t at = spectra.find('\n');
    for (int comma = 0; comma < 4; ++comma) at = spectra.find(',', at + 1);
    spectra.replace(at + 1, spectra.find(',', at + 1) - at - 1, "loud");
    std::ofstream(s.dir() / "r/spectra.csv", std::ios::binary) << spectra;
  }
  const CommandResult malformed = Tpn("report r", s.dir());
  EXPECT_EQ(malformed.status, 2);
  EXPECT_NE(malformed.err.find("spectra.csv:2:"), std::string::npos) << malformed.err;
  EXPECT_NE(malformed.err.find("'level_dBA' = 'loud': not a number"), std::string::npos)
      << malformed.err;
  EXPECT_EQ(ReadFile(page), html) << "a failed report leaves the previous one as it was";
  const CommandResult absent = Tpn("report nowhere", s.dir());
  EXPECT_EQ(absent.status, 2);
  EXPECT_NE(absent.err.find("nowhere/summary.json: missing"), std::string::npos) << absent.err;
}

TEST(TpnCli, RunRejectsABadThreadCountAndWritesNothing) {
  Scratch s("run_bad");
  const CommandResult run =
      Tpn("run '" + Source("data/cases/quick_70kmh.toml") + "' --threads -1 --out out", s.dir());
  EXPECT_EQ(run.status, 2);
  EXPECT_NE(run.err.find("--threads"), std::string::npos) << run.err;
  EXPECT_FALSE(fs::exists(s.dir() / "out"));
}

TEST(TpnCli, RunRejectsAnUnknownCouplingAndWritesNothing) {
  Scratch s("run_bad_coupling");
  const CommandResult run =
      Tpn("run '" + Source("data/cases/quick_70kmh.toml") + "' --coupling both --out out", s.dir());
  EXPECT_EQ(run.status, 2);
  EXPECT_NE(run.err.find("--coupling"), std::string::npos) << run.err;
  EXPECT_NE(run.err.find("one-way or two-way"), std::string::npos) << run.err;
  EXPECT_FALSE(fs::exists(s.dir() / "out"));
}

TEST(TpnCli, RunTwoWayLogsAndSummarisesTheCouplingIterations) {
  Scratch s("run_two_way");
  const CommandResult run = Tpn("run '" + Source("data/cases/quick_70kmh.toml") +
                                    "' --coupling two-way --revolutions 0.05 "
                                    "--settle-revolutions 0 --out out",
                                s.dir());
  ASSERT_EQ(run.status, 0) << run.err;
  EXPECT_NE(run.out.find("coupling: step "), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("iterations per step"), std::string::npos) << run.out;
  std::ifstream in(s.dir() / "out/summary.json");
  const auto summary = nlohmann::json::parse(in);
  EXPECT_EQ(summary["inputs"]["coupling"], "two-way");
  EXPECT_GE(summary["coupling"]["mean_iterations"].get<double>(), 1.0);
  EXPECT_LE(summary["coupling"]["most_iterations"].get<int>(), 15);
  EXPECT_EQ(summary["coupling"]["not_converged"].get<int>(), 0);
  EXPECT_GT(summary["coupling"]["steps"].get<int>(), 10);
}

TEST(TpnCli, RunOfTheStandardCaseOnTheQuickPresetCutsTheBandAndSaysSo) {
  // make run's command, shortened: the standard case's 2500 Hz band needs 219 067 air cells;
  // --preset quick has 30 000 and cuts the band to 1000 Hz, printing a note.
  Scratch s("run_standard_quick");
  const CommandResult run = Tpn("run '" + Source("data/cases/standard_70kmh.toml") +
                                    "' --preset quick --revolutions 0.05 --settle-revolutions "
                                    "0.05 --out out",
                                s.dir());
  ASSERT_EQ(run.status, 0) << run.err;
  EXPECT_NE(run.out.find("band is cut from 2500 to 1000 Hz"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("report: "), std::string::npos) << run.out;
  std::ifstream in(s.dir() / "out/summary.json");
  const auto summary = nlohmann::json::parse(in);
  EXPECT_EQ(summary["inputs"]["fmax_Hz"].get<double>(), 1000.0);
  EXPECT_EQ(summary["inputs"]["preset"], "quick");
  EXPECT_TRUE(std::isfinite(summary["microphones"]["cpx_rear"]["overall_dBA"].get<double>()));
}

TEST(TpnCli, RunInAirTurnsTheTireWithoutContactAndReportsIt) {
  Scratch s("run_in_air");
  const CommandResult run = Tpn("run '" + Source("data/cases/in_air_70kmh.toml") +
                                    "' --preset quick --revolutions 0.05 --settle-revolutions "
                                    "0.05 --out out",
                                s.dir());
  ASSERT_EQ(run.status, 0) << run.err;
  EXPECT_NE(run.out.find("rolling in air"), std::string::npos) << run.out;
  std::ifstream in(s.dir() / "out/summary.json");
  const auto summary = nlohmann::json::parse(in);
  EXPECT_TRUE(summary["inputs"]["in_air"].get<bool>());
  EXPECT_FALSE(summary.contains("footprint"));
  EXPECT_FALSE(fs::exists(s.dir() / "out/forces.csv"));
  EXPECT_FALSE(fs::exists(s.dir() / "out/footprint.csv"));
  for (const char* mic : {"cpx_rear", "cpx_front"})
    EXPECT_TRUE(std::isfinite(summary["microphones"][mic]["overall_dBA"].get<double>())) << mic;
  const std::string page = ReadFile(s.dir() / "out/report.html");
  EXPECT_NE(page.find("id=\"in-air\""), std::string::npos);
  EXPECT_NE(page.find("id=\"spectra\""), std::string::npos);
}

TEST(TpnCli, RollWritesForcesTreadMotionSummaryAndTheFieldSeries) {
  Scratch s("roll_quick");
  const CommandResult run = Tpn("roll '" + Source("data/cases/quick_70kmh.toml") +
                                    "' --revolutions 0.1 --settle-revolutions 0 --snapshots 10 "
                                    "--out out",
                                s.dir());
  ASSERT_EQ(run.status, 0) << run.err;
  std::ifstream in(s.dir() / "out/forces.csv");
  std::string header;
  std::getline(in, header);
  EXPECT_EQ(header.rfind("t_s,Fx_N,Fy_N,Fz_N,Mz_Nm,", 0), 0U) << header;
  int rows = 0;
  for (std::string line; std::getline(in, line);) ++rows;
  // 0.1 revolution at 70 km/h ≈ 10.7 ms sampled every 2e-5 s or every step (4.4e-5 s): > 200.
  EXPECT_GT(rows, 200);
  std::ifstream summary_in(s.dir() / "out/summary.json");
  const auto summary = nlohmann::json::parse(summary_in);
  EXPECT_NEAR(summary["rolling"]["mean_Fz_N"].get<double>(), 3000.0, 300.0);
  EXPECT_TRUE(fs::exists(s.dir() / "out/tread_motion.csv"));
  EXPECT_TRUE(fs::exists(s.dir() / "out/patch.csv"));
  EXPECT_TRUE(fs::exists(s.dir() / "out/fields/roll.pvd"));
  EXPECT_TRUE(fs::exists(s.dir() / "out/fields/roll_0000.vtu"));
}

}  // namespace

namespace {

TEST(TpnCli, MeshWritesTheStandardTireMesh) {
  Scratch s("mesh_standard");
  const CommandResult run =
      Tpn("mesh '" + Source("data/cases/standard_70kmh.toml") + "' --out out", s.dir());
  ASSERT_EQ(run.status, 0) << run.err;
  std::ifstream in(s.dir() / "out/mesh_summary.json");
  const auto summary = nlohmann::json::parse(in);
  // Thesis §3.4.2: 51 meridional nodes × 80 circumferential divisions (standard preset).
  EXPECT_EQ(summary["meridional_nodes"].get<int>(), 51);
  EXPECT_EQ(summary["circumferential_divisions"].get<int>(), 80);
  EXPECT_EQ(summary["nodes"].get<int>(), 80 * 51);
  EXPECT_EQ(summary["shell_elements"].get<int>(), 80 * 50);
  EXPECT_TRUE(fs::exists(s.dir() / "out/tire_shell.vtu"));
  EXPECT_TRUE(fs::exists(s.dir() / "out/outer_surface.vtu"));
  const CommandResult quick =
      Tpn("mesh '" + Source("data/cases/standard_70kmh.toml") + "' --preset quick --out quick",
          s.dir());
  ASSERT_EQ(quick.status, 0) << quick.err;
  EXPECT_NE(quick.out.find("24 circumferential × 21 meridional"), std::string::npos) << quick.out;
  EXPECT_EQ(
      Tpn("mesh '" + Source("data/cases/standard_70kmh.toml") + "' --preset huge", s.dir()).status,
      2);
}

TEST(TpnCli, CheckRejectsAnImpossibleMaterial) {
  Scratch s("check_material");
  std::ifstream tire_in(Source("data/tires/piarc_smooth.toml"));
  std::string tire((std::istreambuf_iterator<char>(tire_in)), std::istreambuf_iterator<char>());
  // Eq 3.4: |ν12| < √(E1/E2) = √(100/90) = 1.054 for the tread; 1.2 is impossible.
  const auto at = tire.find("nu = 0.45");
  ASSERT_NE(at, std::string::npos);
  tire.replace(at, 9, "nu = 1.2");
  s.Write("tire.toml", tire);
  s.Write("case.toml", "[tire]\nfile = \"tire.toml\"\n");
  const CommandResult run = Tpn("check case.toml", s.dir());
  EXPECT_EQ(run.status, 2);
  EXPECT_NE(run.err.find("materials.tread.nu"), std::string::npos) << run.err;
  EXPECT_NE(run.err.find("1.2"), std::string::npos) << run.err;
}

}  // namespace

namespace {

TEST(TpnCli, ModesWritesTheTableCsvSummaryAndShapes) {
  Scratch s("modes_quick");
  const CommandResult run =
      Tpn("modes '" + Source("data/cases/quick_70kmh.toml") + "' --modes 8 --out out", s.dir());
  ASSERT_EQ(run.status, 0) << run.err;
  EXPECT_NE(run.out.find("inflation (190 kPa, follower pressure"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("Lanczos"), std::string::npos) << run.out;
  std::ifstream in(s.dir() / "out/modes.csv");
  std::string header;
  std::getline(in, header);
  EXPECT_EQ(header.rfind("n,m,frequency_Hz,", 0), 0U) << header;
  int rows = 0;
  double previous_Hz = 0.0;
  for (std::string line; std::getline(in, line);) {
    ++rows;
    std::stringstream fields(line);
    std::string n, m, f;
    std::getline(fields, n, ',');
    std::getline(fields, m, ',');
    std::getline(fields, f, ',');
    EXPECT_GE(std::stod(f), previous_Hz) << line;
    previous_Hz = std::stod(f);
  }
  EXPECT_EQ(rows, 8);
  EXPECT_GT(previous_Hz, 0.0);
  std::ifstream summary_in(s.dir() / "out/modes_summary.json");
  const auto summary = nlohmann::json::parse(summary_in);
  EXPECT_EQ(summary["modes"].size(), 8U);
  EXPECT_TRUE(summary["prestressed"].get<bool>());
  EXPECT_TRUE(fs::exists(s.dir() / "out/modes.vtu"));
  std::ifstream vtu_in(s.dir() / "out/modes.vtu");
  const std::string vtu((std::istreambuf_iterator<char>(vtu_in)), std::istreambuf_iterator<char>());
  EXPECT_NE(vtu.find("\"mode_01\""), std::string::npos);
  EXPECT_NE(vtu.find("\"mode_08\""), std::string::npos);
}

TEST(TpnCli, ModesRejectsABadPresetAndModeCountWithExitTwo) {
  Scratch s("modes_bad");
  const std::string quick = "modes '" + Source("data/cases/quick_70kmh.toml") + "'";
  const CommandResult preset = Tpn(quick + " --preset huge --out out", s.dir());
  EXPECT_EQ(preset.status, 2);
  EXPECT_NE(preset.err.find("--preset"), std::string::npos) << preset.err;
  EXPECT_EQ(Tpn(quick + " --modes 0 --out out", s.dir()).status, 2);
  EXPECT_FALSE(fs::exists(s.dir() / "out"));
}

}  // namespace

namespace {

TEST(TpnCli, FrfWritesCsvSvgAndSummaryWithOneRowPerFrequency) {
  Scratch s("frf_quick");
  const CommandResult run = Tpn("frf '" + Source("data/cases/quick_70kmh.toml") +
                                    "' --method modal --modes 40 --fmax 500 --points 50 --out out",
                                s.dir());
  ASSERT_EQ(run.status, 0) << run.err;
  EXPECT_NE(run.out.find("Lanczos"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("peak"), std::string::npos) << run.out;
  std::ifstream in(s.dir() / "out/frf.csv");
  std::string header;
  std::getline(in, header);
  EXPECT_EQ(header, "f_Hz,receptance_re,receptance_im,mobility_abs_m_s_N,mobility_dB_re_1m_s_N");
  int rows = 0;
  double previous_Hz = 0.0;
  for (std::string line; std::getline(in, line);) {
    ++rows;
    std::stringstream fields(line);
    std::string f, re, im, abs_Y, dB;
    std::getline(fields, f, ',');
    std::getline(fields, re, ',');
    std::getline(fields, im, ',');
    std::getline(fields, abs_Y, ',');
    std::getline(fields, dB, ',');
    EXPECT_GT(std::stod(f), previous_Hz) << line;
    previous_Hz = std::stod(f);
    EXPECT_GT(std::stod(abs_Y), 0.0) << line;
    // Reference: the dB column is 20·log10 of the magnitude column (printed to 1e-3 dB).
    EXPECT_NEAR(std::stod(dB), 20.0 * std::log10(std::stod(abs_Y)), 2e-3) << line;
  }
  EXPECT_EQ(rows, 50);
  EXPECT_NEAR(previous_Hz, 500.0, 1e-9);
  std::ifstream summary_in(s.dir() / "out/frf_summary.json");
  const auto summary = nlohmann::json::parse(summary_in);
  EXPECT_EQ(summary["command"], "frf");
  EXPECT_EQ(summary["method"], "modal");
  EXPECT_EQ(summary["damping"]["form"], "viscous");  // the modal method's default, as before
  EXPECT_EQ(summary["modes"]["used"].get<int>(), 40);
  EXPECT_FALSE(summary["peaks"].empty());
  std::ifstream svg_in(s.dir() / "out/frf.svg");
  const std::string svg((std::istreambuf_iterator<char>(svg_in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(svg.rfind("<?xml", 0), 0U);
  EXPECT_NE(svg.find("<path class=\"series\""), std::string::npos);
  EXPECT_EQ(svg.substr(svg.size() - 7), "</svg>\n");
}

TEST(TpnCli, FrfRejectsABadZetaWithExitTwoAndWritesNothing) {
  Scratch s("frf_bad");
  const std::string quick = "frf '" + Source("data/cases/quick_70kmh.toml") + "'";
  const CommandResult zeta = Tpn(quick + " --zeta 1.5 --out out", s.dir());
  EXPECT_EQ(zeta.status, 2);
  EXPECT_NE(zeta.err.find("--zeta"), std::string::npos) << zeta.err;
  EXPECT_EQ(Tpn(quick + " --fmin 100 --fmax 50 --out out", s.dir()).status, 2);
  EXPECT_EQ(Tpn(quick + " --points 1 --out out", s.dir()).status, 2);
  const CommandResult method = Tpn(quick + " --method fem --out out", s.dir());
  EXPECT_EQ(method.status, 2);
  EXPECT_NE(method.err.find("--method"), std::string::npos) << method.err;
  // --modes and viscous damping belong to the modal method: with --method direct they are
  // errors, not silently ignored (with the default --method auto they select the modal method).
  const CommandResult modes = Tpn(quick + " --method direct --modes 40 --out out", s.dir());
  EXPECT_EQ(modes.status, 2);
  EXPECT_NE(modes.err.find("--method modal"), std::string::npos) << modes.err;
  EXPECT_EQ(Tpn(quick + " --method direct --damping viscous --out out", s.dir()).status, 2);
  EXPECT_FALSE(fs::exists(s.dir() / "out"));
}

// Reads frf.csv: (f_Hz, mobility dB) per row.
std::vector<std::pair<double, double>> ReadFrfCsv(const fs::path& file) {
  std::ifstream in(file);
  std::string line;
  std::getline(in, line);  // header
  std::vector<std::pair<double, double>> rows;
  while (std::getline(in, line)) {
    std::stringstream fields(line);
    std::string f, re, im, abs_Y, dB;
    std::getline(fields, f, ',');
    std::getline(fields, re, ',');
    std::getline(fields, im, ',');
    std::getline(fields, abs_Y, ',');
    std::getline(fields, dB, ',');
    rows.emplace_back(std::stod(f), std::stod(dB));
  }
  return rows;
}

TEST(TpnCli, FrfDirectCoversTheWholeBandAndAgreesWithTheModalSumWellBelowItsTopMode) {
  if (tpn::testing::kSanitizedBuild) {
    GTEST_SKIP() << "6 s in Release; DirectPointFrf.* and TpnCli.FrfWrites* run the direct and "
                    "modal FRF under the sanitizers";
  }
  // The pid in the name: other build trees may run this test at the same time on the same /tmp.
  Scratch s("frf_direct_" + std::to_string(getpid()));
  const std::string quick = "frf '" + Source("data/cases/quick_70kmh.toml") + "' --points 40";
  const CommandResult direct = Tpn(quick + " --out direct", s.dir());  // the default method
  ASSERT_EQ(direct.status, 0) << direct.err;
  EXPECT_NE(direct.out.find("method direct, damping hysteretic"), std::string::npos) << direct.out;
  EXPECT_NE(direct.out.find("direct sweep: 40/40 frequencies"), std::string::npos) << direct.out;
  const auto d = ReadFrfCsv(s.dir() / "direct/frf.csv");
  ASSERT_EQ(d.size(), 40U);
  EXPECT_NEAR(d.front().first, 20.0, 1e-9);
  EXPECT_NEAR(d.back().first, 2500.0, 1e-9);
  std::ifstream summary_in(s.dir() / "direct/frf_summary.json");
  const auto summary = nlohmann::json::parse(summary_in);
  EXPECT_EQ(summary["method"], "direct");
  EXPECT_EQ(summary["damping"]["form"], "hysteretic");
  EXPECT_DOUBLE_EQ(summary["damping"]["loss_factor_eta"].get<double>(), 0.08);
  EXPECT_FALSE(summary.contains("modes"));
  EXPECT_TRUE(summary["warnings"].empty());  // no truncation warning: nothing is truncated
  // Resonances over the whole band, above the ≈ 1.1 kHz the 400-mode modal sum reaches as well.
  int peaks_above_1100_Hz = 0;
  for (const auto& peak : summary["peaks"])
    peaks_above_1100_Hz += peak["f_Hz"].get<double>() > 1100.0 ? 1 : 0;
  EXPECT_GE(summary["peaks"].size(), 5U);
  EXPECT_GE(peaks_above_1100_Hz, 1);

  // The modal sum with the same (hysteretic) damping on the same frequencies, over 500 modes
  // (the --modes maximum; up to ≈ 1.2 kHz on the quick mesh). It lacks the residual flexibility
  // of the higher modes, which for a point force on a shell converges slowly with the mode count:
  // the modal level is low by ≈ 2.4 dB at 20 Hz with 150 modes (≈ 490 Hz), 1.0 dB with 300
  // (≈ 860 Hz), 0.8 dB with 400 (≈ 1.1 kHz), 0.7 dB with 500 (measured). Hence the comparison
  // band 50–400 Hz, whose top is a third of the highest mode: measured worst difference there
  // 0.63 dB with 500 modes. Above it the modal curve misses resonances near and beyond its top
  // mode (2.5 dB at 1.35 kHz, more higher up).
  const CommandResult modal =
      Tpn(quick + " --method modal --damping hysteretic --modes 500 --out modal", s.dir());
  ASSERT_EQ(modal.status, 0) << modal.err;
  const auto m = ReadFrfCsv(s.dir() / "modal/frf.csv");
  ASSERT_EQ(m.size(), d.size());
  int compared = 0;
  for (std::size_t k = 0; k < d.size(); ++k) {
    ASSERT_DOUBLE_EQ(m[k].first, d[k].first);
    if (d[k].first < 50.0 || d[k].first > 400.0) continue;
    ++compared;
    // Reference: the direct solve (no truncation); 1 dB (the truncation above).
    EXPECT_NEAR(m[k].second, d[k].second, 1.0) << d[k].first << " Hz";
  }
  EXPECT_GE(compared, 15);
}

// The data lines of a verify_<suite>.csv ending in ",true" and in anything else.
std::pair<int, int> PassedAndFailedRows(const fs::path& csv) {
  std::ifstream in(csv);
  EXPECT_TRUE(in) << csv;
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line,
            "case,quantity,computed,reference,reference_source,error,error_unit,tolerance,passed");
  int passed = 0, failed = 0;
  while (std::getline(in, line)) {
    if (line.ends_with(",true")) {
      ++passed;
    } else {
      ADD_FAILURE() << "failed check: " << line;
      ++failed;
    }
  }
  return {passed, failed};
}

TEST(TpnCli, VerifyAcousticsQuickPassesEveryCheckAndWritesCsvAndSummary) {
  if (tpn::testing::kSanitizedBuild) {
    GTEST_SKIP() << "13 s in Release; the verification_acoustics suite runs the same checks under "
                    "the sanitizers";
  }
  // The whole quick preset (the sizes of tests/verification/fluid, ≈ 10 s on two cores): every
  // check within the tests' tolerances, one CSV row and one summary row per check.
  Scratch s("verify_acoustics");
  const CommandResult run = Tpn("verify acoustics --preset quick --out v", s.dir());
  ASSERT_EQ(run.status, 0) << run.out << run.err;
  EXPECT_NE(run.out.find("[1/6] acoustics: Tam pulse, 10, 20 cells per wavelength"),
            std::string::npos)
      << run.out;
  EXPECT_NE(run.out.find("L2 order, 10->20 ppw"), std::string::npos) << run.out;
  const auto [passed, failed] = PassedAndFailedRows(s.dir() / "v/verify_acoustics.csv");
  EXPECT_EQ(failed, 0);
  // Pulse 2 peaks + order, sponge 2, ground monopole 3 receivers × 4 tones, sphere 4 tones,
  // Taylor–Green 1, Smagorinsky 2.
  EXPECT_EQ(passed, 24);
  std::ifstream in(s.dir() / "v/summary.json");
  const nlohmann::json j = nlohmann::json::parse(in);
  EXPECT_EQ(j["preset"], "quick");
  EXPECT_TRUE(j["passed"].get<bool>());
  EXPECT_EQ(j["rows"].size(), 24U);
  EXPECT_EQ(j["cases"].size(), 6U);
  EXPECT_GT(j["total_seconds"].get<double>(), 0.0);
  EXPECT_FALSE(j["tpn_version"].get<std::string>().empty());
}

TEST(TpnCli, VerifyCouplingPassesThePistonAirChecksAndWritesCsv) {
  Scratch s("verify_coupling");
  const CommandResult run = Tpn("verify coupling --out v", s.dir());
  ASSERT_EQ(run.status, 0) << run.out << run.err;
  std::ifstream csv(s.dir() / "v/verify_coupling.csv");
  std::string line;
  int rows = -1;  // the header
  while (std::getline(csv, line)) ++rows;
  EXPECT_EQ(rows, 5);  // error, convergence, order, two accelerations
  EXPECT_NE(run.out.find("5 of 5 checks passed"), std::string::npos) << run.out;
  const CommandResult only = Tpn("verify coupling --only pulse", s.dir());
  EXPECT_EQ(only.status, 2);
  EXPECT_NE(only.err.find("piston-order"), std::string::npos) << only.err;
}

TEST(TpnCli, VerifyRejectsUnknownTargetsPresetsAndCasesWithExitTwo) {
  Scratch s("verify_bad");
  const CommandResult what = Tpn("verify nonsense", s.dir());
  EXPECT_EQ(what.status, 2);
  EXPECT_NE(what.err.find("nonsense"), std::string::npos) << what.err;
  EXPECT_NE(what.err.find("accepted: all, structure, contact, acoustics, coupling"),
            std::string::npos)
      << what.err;
  const CommandResult preset = Tpn("verify acoustics --preset fine", s.dir());
  EXPECT_EQ(preset.status, 2);
  EXPECT_NE(preset.err.find("quick or standard"), std::string::npos) << preset.err;
  const CommandResult only = Tpn("verify acoustics --only pulse,vortex", s.dir());
  EXPECT_EQ(only.status, 2);
  EXPECT_NE(only.err.find("'--only' = vortex"), std::string::npos) << only.err;
  EXPECT_NE(only.err.find("taylor-green"), std::string::npos) << only.err;
  const CommandResult all = Tpn("verify all --only patch,vortex", s.dir());
  EXPECT_EQ(all.status, 2);
  EXPECT_NE(all.err.find("sliding-node"), std::string::npos) << all.err;  // every suite's cases
  const CommandResult tire = Tpn("verify contact --tire-case missing.toml", s.dir());
  EXPECT_EQ(tire.status, 2);
  EXPECT_NE(tire.err.find("missing.toml"), std::string::npos) << tire.err;
  EXPECT_EQ(all.out.find("[1/"), std::string::npos) << "nothing may run: " << all.out;
  EXPECT_FALSE(fs::exists(s.dir() / "results"));  // nothing run, nothing written
  // --only runs the named cases alone.
  const CommandResult smagorinsky = Tpn("verify acoustics --only smagorinsky --out v", s.dir());
  EXPECT_EQ(smagorinsky.status, 0) << smagorinsky.err;
  EXPECT_EQ(PassedAndFailedRows(s.dir() / "v/verify_acoustics.csv"), std::make_pair(2, 0));
}

// The text of a file.
std::string Slurp(const fs::path& file) {
  std::ifstream in(file);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

TEST(TpnCli, VerifyStructureQuickPassesAndWritesTheReportWithEveryCheck) {
  // The whole structure suite at the quick sizes (the meshes of tests/verification/structure,
  // ≈ 5 s on two cores): every check passes, and verification_report.html holds one table row
  // per CSV row, the references' sources, the run's identity and the convergence plots.
  Scratch s("verify_structure");
  const CommandResult run = Tpn("verify structure --preset quick --out v", s.dir());
  ASSERT_EQ(run.status, 0) << run.out << run.err;
  EXPECT_NE(run.out.find("[1/10] structure: MacNeal-Harder patch test"), std::string::npos)
      << run.out;
  EXPECT_NE(run.out.find("[10/10] structure: free ring frequencies"), std::string::npos);
  const auto [passed, failed] = PassedAndFailedRows(s.dir() / "v/verify_structure.csv");
  EXPECT_EQ(failed, 0);
  // Patch 6, Scordelis-Lo 1, pinched cylinder 1, hemisphere 1, twisted beam 2, end moment 4,
  // pressurised cylinder 6, plate 4, tensioned plate 4 + membrane limit 4, ring 3.
  EXPECT_EQ(passed, 36);
  const std::string html = Slurp(s.dir() / "v/verification_report.html");
  ASSERT_EQ(html.rfind("<!DOCTYPE html>", 0), 0u);
  EXPECT_NE(html.find("</html>"), std::string::npos);
  std::size_t rows = 0;
  for (std::size_t at = html.find("<tr class=\"check\">"); at != std::string::npos;
       at = html.find("<tr class=\"check\">", at + 1))
    ++rows;
  EXPECT_EQ(rows, 36u);
  for (const char* piece :
       {"0.3024, MacNeal &amp; Harder 1985 test 6", "Navier, Leissa 1969", "preset <b>quick</b>",
        "tpn verify structure --preset quick", "total wall time", "class=\"pass\"",
        "<svg xmlns=\"http://www.w3.org/2000/svg\"", ">Scordelis-Lo roof</text>",
        "observed order 2.0"}) {
    EXPECT_NE(html.find(piece), std::string::npos) << piece;
  }
  EXPECT_EQ(html.find("class=\"fail\""), std::string::npos);
  // Self-contained: no scripts, images, style sheets or links to anything outside the page.
  for (const char* external : {"<script", "<img", "<link", "src=", "href=\"http"})
    EXPECT_EQ(html.find(external), std::string::npos) << external;
  std::ifstream in(s.dir() / "v/summary.json");
  const nlohmann::json j = nlohmann::json::parse(in);
  EXPECT_EQ(j["rows"].size(), 36U);
  // Each check's quantity is in the report (none has characters that HTML escapes).
  for (const auto& row : j["rows"]) {
    std::string cell = ">";
    cell += row["quantity"].get<std::string>();
    cell += "</td>";
    EXPECT_NE(html.find(cell), std::string::npos) << cell;
  }
  EXPECT_EQ(j["suites"].size(), 1U);
  EXPECT_EQ(j["report"], "verification_report.html");
  EXPECT_TRUE(j["passed"].get<bool>());
}

TEST(TpnCli, VerifyContactChecksThePenaltyCoulombPatchAndEnergyBalance) {
  // Four of the contact suite's cases (≈ 3 s): the one-node laws, the patch tracer, the quick
  // tire's footprint and one frictionless revolution (the whole suite rolls four more runs).
  Scratch s("verify_contact");
  const CommandResult run =
      Tpn("verify contact --only sliding-node,patch-outline,footprint,frictionless-rolling --out v",
          s.dir());
  ASSERT_EQ(run.status, 0) << run.out << run.err;
  // Sliding node 6, patch outline 4, footprint 4, frictionless rolling 4.
  EXPECT_EQ(PassedAndFailedRows(s.dir() / "v/verify_contact.csv"), std::make_pair(18, 0));
  const std::string html = Slurp(s.dir() / "v/verification_report.html");
  EXPECT_NE(html.find("max energy balance error / energy"), std::string::npos);
  EXPECT_NE(html.find("Coulomb: |t| &lt;= mu p"), std::string::npos);
}

TEST(TpnCli, VerifyAllRunsEverySuiteInOrderAndReportsEach) {
  // No suite name: all four, in order; --only picks one quick case of each.
  Scratch s("verify_all");
  const CommandResult run =
      Tpn("verify --only smagorinsky,piston,sliding-node,patch --out v", s.dir());
  ASSERT_EQ(run.status, 0) << run.out << run.err;
  const std::size_t structure = run.out.find("[1/4] structure:");
  const std::size_t contact = run.out.find("[2/4] contact:");
  const std::size_t acoustics = run.out.find("[3/4] acoustics:");
  const std::size_t coupling = run.out.find("[4/4] coupling:");
  ASSERT_NE(coupling, std::string::npos) << run.out;
  EXPECT_LT(structure, contact);
  EXPECT_LT(contact, acoustics);
  EXPECT_LT(acoustics, coupling);
  EXPECT_EQ(PassedAndFailedRows(s.dir() / "v/verify_structure.csv"), std::make_pair(6, 0));
  EXPECT_EQ(PassedAndFailedRows(s.dir() / "v/verify_contact.csv"), std::make_pair(6, 0));
  EXPECT_EQ(PassedAndFailedRows(s.dir() / "v/verify_acoustics.csv"), std::make_pair(2, 0));
  EXPECT_EQ(PassedAndFailedRows(s.dir() / "v/verify_coupling.csv"), std::make_pair(2, 0));
  const std::string html = Slurp(s.dir() / "v/verification_report.html");
  for (const char* id : {"id=\"suite-structure\"", "id=\"suite-contact\"", "id=\"suite-acoustics\"",
                         "id=\"suite-coupling\""})
    EXPECT_NE(html.find(id), std::string::npos) << id;
  std::ifstream in(s.dir() / "v/summary.json");
  const nlohmann::json j = nlohmann::json::parse(in);
  ASSERT_EQ(j["suites"].size(), 4U);
  EXPECT_EQ(j["suites"][0]["suite"], "structure");
  EXPECT_EQ(j["suites"][3]["suite"], "coupling");
  EXPECT_EQ(j["rows"].size(), 16U);
}

// ---- tpn calibrate stiffness (issue 7) ----

// The calibration's command line on the quick mesh with a small genetic search (8 individuals).
std::string CalibrateArgs(const std::string& out, int generations) {
  return "calibrate stiffness --footprints '" +
         Source("data/measurements/footprints_table_3_4.csv") +
         "' --preset quick --method ga --population 8 --max-generations " +
         std::to_string(generations) + " --window 10 --seed 5 --threads 2 --out '" + out + "'";
}

nlohmann::json ReadJson(const fs::path& file) {
  std::ifstream in(file);
  return nlohmann::json::parse(in);
}

TEST(TpnCli, CalibrateStiffnessWritesTheTireHistoryComparisonAndReport) {
  if (tpn::testing::kSanitizedBuild) {
    GTEST_SKIP()
        << "7 s in Release; GeneticSearch.OneAndTwoThreads* and TpnCli.CalibrateStiffnessRejects* "
           "run the search and the command under the sanitizers";
  }
  Scratch s("calibrate");
  const CommandResult r = Tpn(CalibrateArgs((s.dir() / "cal").string(), 1), s.dir());
  ASSERT_EQ(r.status, 0) << r.err;
  // The terminal ends with the Table 3.4-style comparison and its worst error.
  const std::size_t at = r.out.rfind("worst relative error: ");
  ASSERT_NE(at, std::string::npos) << r.out;
  EXPECT_EQ(r.out.find('\n', at), r.out.size() - 1) << "not the last line";
  EXPECT_NE(r.out.find("Jacobian singular values"), std::string::npos);
  for (const char* f : {"calibrated_tire.toml", "calibration.csv", "comparison.csv", "summary.json",
                        "calibration_report.html"}) {
    EXPECT_TRUE(fs::exists(s.dir() / "cal" / f)) << f;
  }
  EXPECT_FALSE(fs::exists(s.dir() / "cal/ga_state.json"));  // complete: nothing to resume
  const nlohmann::json j = ReadJson(s.dir() / "cal/summary.json");
  ASSERT_EQ(j["parameters"].size(), 8U);
  ASSERT_EQ(j["footprints_compared"].size(), 3U);
  EXPECT_EQ(j["footprints_compared"][0]["load_N"], 1980.0);
  EXPECT_EQ(j["sensitivity"]["singular_values"].size(), 8U);
  // The printed worst error is the summary's, and the genetic search did not make it worse than
  // at the expected constants (its initial population is around them; elitism keeps the best).
  const double worst = j["worst_error_percent"].get<double>();
  std::array<char, 64> line{};
  std::snprintf(line.data(), line.size(), "worst relative error: %.1f %%", worst);
  EXPECT_NE(r.out.find(line.data()), std::string::npos) << line.data();
  EXPECT_LE(worst, j["worst_error_percent_at_expected"].get<double>() + 1e-9);
  // calibrated_tire.toml is a tire file: a case naming it passes `tpn check`.
  const std::string tire = ReadFile(s.dir() / "cal/calibrated_tire.toml");
  EXPECT_NE(tire.find("[materials.tread]"), std::string::npos);
  std::string case_text = ReadFile(Source("data/cases/standard_70kmh.toml"));
  const std::size_t file_at = case_text.find("file = ");
  ASSERT_NE(file_at, std::string::npos);
  case_text.replace(file_at, case_text.find('\n', file_at) - file_at,
                    "file = '" + (s.dir() / "cal/calibrated_tire.toml").string() + "'");
  s.Write("with_calibrated.toml", case_text);
  const CommandResult check = Tpn("check with_calibrated.toml", s.dir());
  EXPECT_EQ(check.status, 0) << check.err;
  // The history: the start, then one line per generation.
  const std::string history = ReadFile(s.dir() / "cal/calibration.csv");
  EXPECT_EQ(history.rfind("stage,iteration,evaluations,worst_error_percent", 0), 0U);
  EXPECT_NE(history.find("\nstart,0,"), std::string::npos);
  EXPECT_NE(history.find("\nga,1,"), std::string::npos);
  const std::string report = ReadFile(s.dir() / "cal/calibration_report.html");
  EXPECT_NE(report.find("Footprint at 3980 N"), std::string::npos);
  EXPECT_NE(report.find("Convergence"), std::string::npos);
}

TEST(TpnCli, CalibrateStiffnessKilledAfterAGenerationAndAtRandomMomentsResumesToTheSameAnswer) {
  if (tpn::testing::kSanitizedBuild) {
    GTEST_SKIP()
        << "25 s in Release; GeneticSearch.OneAndTwoThreads* and TpnCli.CalibrateStiffnessRejects* "
           "run the search and the command under the sanitizers";
  }
  // Issue 7: resumable from the last completed generation. Killed (SIGKILL) as soon as the first
  // checkpoint (after the initial population) is written, then resumed and killed again at three
  // moments drawn (seed 4, issue 9), and resumed to the end: the same constants as an
  // uninterrupted run to 1e-9 relative (issue 9 asks 1e-6; each generation's seed is fixed, so
  // they agree to the bit).
  Scratch s("calibrate_resume");
  const auto start = std::chrono::steady_clock::now();
  const CommandResult whole =
      Tpn(CalibrateArgs((s.dir() / "whole").string(), 3) + " --no-sensitivity", s.dir());
  ASSERT_EQ(whole.status, 0) << whole.err;
  const double whole_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const fs::path killed = s.dir() / "killed";
  const std::string command = "exec '" + std::string(TPN_EXECUTABLE) + "' " +
                              CalibrateArgs(killed.string(), 3) + " --no-sensitivity";
  const int raw = RunUntilFileAppears(command + " >/dev/null 2>&1", killed / "ga_state.json");
  ASSERT_TRUE(WIFSIGNALED(raw)) << "the calibration ended before its first checkpoint";
  ASSERT_FALSE(fs::exists(killed / "summary.json"));
  int kills = 1;
  for (const double delay_s : KillDelays(4, 3, 0.05 * whole_s, 0.6 * whole_s)) {
    const int again = RunAndKillAfter(command + " --resume >/dev/null 2>&1", delay_s);
    std::printf("resume killed after %.2f s: %s\n", delay_s,
                WIFSIGNALED(again) ? "yes" : "it ended first");
    if (!WIFSIGNALED(again)) break;
    ++kills;
  }
  EXPECT_GE(kills, 2) << "no resume was interrupted";
  if (fs::exists(killed / "ga_state.json")) {  // not yet complete
    const CommandResult resumed =
        Tpn(CalibrateArgs(killed.string(), 3) + " --no-sensitivity --resume", s.dir());
    ASSERT_EQ(resumed.status, 0) << resumed.err;
    EXPECT_NE(resumed.out.find("resuming the genetic search after generation "), std::string::npos)
        << resumed.out;
  }
  const nlohmann::json a = ReadJson(s.dir() / "whole/summary.json");
  const nlohmann::json b = ReadJson(killed / "summary.json");
  ASSERT_EQ(a["parameters"].size(), b["parameters"].size());
  for (std::size_t i = 0; i < a["parameters"].size(); ++i) {
    const double x = a["parameters"][i]["calibrated"].get<double>();
    const double y = b["parameters"][i]["calibrated"].get<double>();
    EXPECT_NEAR(y, x, 1e-9 * std::abs(x)) << a["parameters"][i]["name"];
  }
  // The whole summary, byte for byte: no wall-clock time is in it (issue 9; timings.json).
  EXPECT_EQ(FirstDifference(killed / "summary.json", s.dir() / "whole/summary.json"), "");
  EXPECT_FALSE(fs::exists(killed / "ga_state.json"));  // complete: removed
}

TEST(TpnCli, CalibrateStiffnessRejectsBadFootprintsAndOptionsWithExitTwo) {
  Scratch s("calibrate_bad");
  s.Write("bad.csv", "load_N,length_mm,width_mm,area_mm2\n1980,110,-75,7800\n");
  CommandResult r = Tpn("calibrate stiffness --footprints bad.csv --preset quick --out o", s.dir());
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("bad.csv:2: key 'width_mm' = -75"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(s.dir() / "o"));
  r = Tpn("calibrate stiffness --footprints missing.csv --preset quick --out o", s.dir());
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("missing.csv"), std::string::npos) << r.err;
  r = Tpn("calibrate stiffness --footprints '" +
              Source("data/measurements/footprints_table_3_4.csv") + "' --method simplex --out o",
          s.dir());
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("ga, ceres, ipopt or ga+ipopt"), std::string::npos) << r.err;
  r = Tpn("calibrate stiffness --footprints '" +
              Source("data/measurements/footprints_table_3_4.csv") + "' --population 7 --out o",
          s.dir());
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("population = 7"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(s.dir() / "o"));
  // A checkpoint written by other inputs is refused.
  fs::create_directories(s.dir() / "o");
  s.Write("o/ga_state.json", "{\"inputs\": \"something else\"}\n");
  r = Tpn("calibrate stiffness --footprints '" +
              Source("data/measurements/footprints_table_3_4.csv") +
              "' --preset quick --resume --out o",
          s.dir());
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("other inputs"), std::string::npos) << r.err;
}

}  // namespace

namespace {

std::string FrictionArgs(const std::string& out) {
  // Out of reach (150 dB(A)): the search runs its two evaluations (0.7, then 0.8: a level too
  // quiet is looked for at higher friction first) and ends without a match. 0.1 revolution
  // settled with the air (before its first regrid, at 1/8) and 0.5 recorded: ≈ 7 s a run, against
  // 20 s settled 0.25 with the regrid.
  return "calibrate friction --case '" + Source("data/cases/quick_70kmh.toml") +
         "' --measured-dBA 150 --starts 0.7 --max-evaluations 2 --settle-revolutions 0.1 "
         "--revolutions 0.5 --threads 2 --out '" +
         out + "'";
}

TEST(TpnCli, CalibrateFrictionKilledAfterARunResumesWithoutRepeatingItAndReportsNoMatch) {
  if (tpn::testing::kSanitizedBuild) {
    GTEST_SKIP() << "45 s in Release; FrictionSearch.* and "
                    "TpnCli.CalibrateFrictionRejectsBadInputs* run its code under the sanitizers";
  }
  // Issue 7: every evaluation is reported and kept; a killed search resumes from the levels it
  // computed; a level out of reach ends with exit 1 and the closest friction named.
  Scratch s("friction_resume");
  const fs::path killed = s.dir() / "killed";
  const std::string command = "exec '" + std::string(TPN_EXECUTABLE) + "' " +
                              FrictionArgs(killed.string()) + " >/dev/null 2>&1";
  const int raw = RunUntilFileAppears(command, killed / "friction_state.json");
  ASSERT_TRUE(WIFSIGNALED(raw)) << "the search ended before its first level was kept";
  ASSERT_FALSE(fs::exists(killed / "summary.json"));

  const CommandResult r = Tpn(FrictionArgs(killed.string()) + " --resume", s.dir());
  EXPECT_EQ(r.status, 1) << r.err;  // no match
  EXPECT_NE(r.out.find("resuming: 1 levels already computed"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("at μ = 0.7000 ..."), std::string::npos) << r.out;  // not run again
  EXPECT_NE(r.out.find("run 1 at μ = 0.8000 ..."), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("start 0.7, step 0: μ = 0.7000"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("no friction in [0, 1.5] matches 150.0 dB(A) within 3 dB"),
            std::string::npos)
      << r.out;
  const nlohmann::json j = ReadJson(killed / "summary.json");
  EXPECT_FALSE(j["matched"].get<bool>());
  EXPECT_EQ(j["evaluations"].get<int>(), 2);
  EXPECT_EQ(j["runs"].get<int>(), 1);  // the other was the killed process's
  ASSERT_EQ(j["starts"].size(), 1U);
  EXPECT_EQ(j["starts"][0]["stop"].get<std::string>(), "2 evaluations, the limit");
  // The level is the quick case's CPX rear level without the tones: ≈ 83 dB(A) (83.45 at 0.7).
  const double level = j["level_dBA"].get<double>();
  EXPECT_GT(level, 70.0);
  EXPECT_LT(level, 100.0);
  const std::string csv = ReadFile(killed / "friction_calibration.csv");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 3);  // header and two evaluations
  EXPECT_NE(csv.find("start,step,friction,level_dBA,gap_dB"), std::string::npos) << csv;
  EXPECT_NE(ReadFile(killed / "friction_calibration.svg").find("<svg"), std::string::npos);
  EXPECT_FALSE(fs::exists(killed / "friction_state.json"));  // complete: removed
}

TEST(TpnCli, CalibrateFrictionRejectsBadInputsWithExitTwoAndWritesNothing) {
  Scratch s("friction_bad");
  const std::string quick = "--case '" + Source("data/cases/quick_70kmh.toml") + "' ";
  const std::pair<std::string, std::string> cases[] = {
      {quick + "--measured-dBA nan", "key '--measured-dBA' = nan: out of range"},
      {quick + "--measured-dBA 88 --starts 2", "start 2: within the bounds [0, 1.5]"},
      {quick + "--measured-dBA 88 --tolerance-dB 0", "tolerance_dB: > 0 dB"},
      {quick + "--measured-dBA 88 --microphone nowhere",
       "key 'microphone' = nowhere: not a microphone of the case; accepted: one of the "
       "case's: cpx_rear, cpx_front"},
      {quick + "--measured-dBA 88 --revolutions 0", "key 'revolutions' = 0: out of range"},
      {"--case '" + Source("data/cases/in_air_70kmh.toml") + "' --measured-dBA 88",
       "a case in air (operating.in_air): no friction acts"},
      {"--case missing.toml --measured-dBA 88", "missing.toml"},
  };
  for (const auto& [args, message] : cases) {
    const CommandResult r = Tpn("calibrate friction " + args + " --out o", s.dir());
    EXPECT_EQ(r.status, 2) << args;
    EXPECT_NE(r.err.find(message), std::string::npos) << args << "\n" << r.err;
    EXPECT_FALSE(fs::exists(s.dir() / "o")) << args;
  }
  // A state written by another search is refused.
  fs::create_directories(s.dir() / "o");
  s.Write("o/friction_state.json", "{\"inputs\": \"something else\", \"evaluations\": []}\n");
  const CommandResult r =
      Tpn("calibrate friction " + quick + "--measured-dBA 88 --resume --out o", s.dir());
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("written by a friction search of another case"), std::string::npos) << r.err;
}

}  // namespace
