// `tpn study STUDY.toml`: a design of experiments over whole analyses (studies/): the cases of
// the study's designs, each run as `tpn run|footprint|modes|roll` in its own folder and process,
// several at a time in a oneTBB arena (--jobs) and across the ranks of `mpirun -n N tpn study`;
// then results.csv, the analyses' tables, study_summary.json and study_report.html. A killed
// study run again with the same folder reruns only the cases without a result for their inputs.
#include <fmt/format.h>

#include <chrono>
#include <cstdio>
#include <memory>
#include <stdexcept>
#include <thread>

#include "acoustics/analysis.hpp"
#include "child_process.hpp"
#include "cli_options.hpp"
#include "commands.hpp"
#include "studies/outputs.hpp"
#include "studies/plan.hpp"
#include "studies/process_group.hpp"
#include "studies/runner.hpp"
#include "studies/study_file.hpp"
#include "tpn_version.hpp"

namespace tpn::cli {
namespace {

struct StudyArgs {
  std::string study_file;
  std::string preset;
  std::string out;
  int jobs = 1;
  int threads = 0;  // per case; 0: the cores shared among the jobs
  bool retry_failed = false;
  bool dry_run = false;
  double progress_interval_s = 10;
};

// How one case is run: `tpn ANALYSIS case.toml --out FOLDER [--preset P] [--threads T]`.
studies::CaseRunner ChildRunner(const studies::StudySpec& spec, int threads) {
  return [&spec, threads](const studies::PlannedCase&, const std::filesystem::path& folder) {
    std::vector<std::string> args{std::string(studies::CaseAnalysisName(spec.analysis)),
                                  (folder / "case.toml").string(), "--out", folder.string()};
    if (spec.preset != "case") args.insert(args.end(), {"--preset", spec.preset});
    if (spec.analysis == studies::CaseAnalysis::kRun)
      args.insert(args.end(), {"--threads", std::to_string(threads)});
    const ChildOutcome outcome = RunSelf(args, folder / "log.txt");
    if (outcome.exit_status == 0) return;
    const char* kind = outcome.exit_status == 2    ? "bad input"
                       : outcome.exit_status == 3  ? "numerical trouble"
                       : outcome.exit_status > 128 ? "killed by a signal"
                                                   : "failed";
    throw std::runtime_error(fmt::format("{} (exit {}): {} (log: {})", kind, outcome.exit_status,
                                         outcome.message.empty() ? "no message" : outcome.message,
                                         (folder / "log.txt").string()));
  };
}

void Say(const studies::ProcessGroup& group, const std::string& line) {
  if (group.distributed())
    fmt::print("[rank {}] {}\n", group.rank(), line);
  else
    fmt::print("{}\n", line);
  std::fflush(stdout);
}

int RunStudyCommand(const StudyArgs& args) {
  const auto t0 = std::chrono::steady_clock::now();
  studies::ProcessGroup group(nullptr, nullptr);
  studies::StudySpec spec = studies::LoadStudy(args.study_file);
  if (!args.preset.empty()) {
    if (args.preset != "quick" && args.preset != "standard" && args.preset != "fine" &&
        args.preset != "case")
      throw OptionError("--preset", args.preset, "not a preset",
                        "quick, standard, fine or case (the base case's [mesh])");
    spec.preset = args.preset;
  }
  studies::RunnerOptions ro;
  ro.jobs = args.jobs;
  ro.rank = group.rank();
  ro.ranks = group.size();
  ro.retry_failed = args.retry_failed;
  ro.progress_interval_s = args.progress_interval_s;
  if (std::string why; !ro.IsValid(&why))
    throw OptionError(args.jobs < 1 || args.jobs > 1024 ? "--jobs" : "--progress-interval",
                      args.jobs < 1 || args.jobs > 1024
                          ? std::to_string(args.jobs)
                          : fmt::format("{:g}", args.progress_interval_s),
                      "out of range", why);
  const int cores = static_cast<int>(std::max(1U, std::thread::hardware_concurrency()));
  if (args.threads < 0 || args.threads > 1024)
    throw OptionError("--threads", std::to_string(args.threads), "out of range",
                      "0 (the cores shared among the jobs) to 1024");
  const int threads = args.threads > 0 ? args.threads : std::max(1, cores / args.jobs);

  const studies::StudyPlan plan = studies::MakePlan(spec, kVersion);
  const std::filesystem::path out = args.out.empty()
                                        ? std::filesystem::path("results") / "studies" / spec.name
                                        : std::filesystem::path(args.out);
  if (group.rank() == 0)
    fmt::print("{}: study {} — {} cases of `tpn {}` on the {} preset{}, {} at a time{}\n",
               args.study_file, spec.name, plan.cases.size(), CaseAnalysisName(spec.analysis),
               spec.preset,
               spec.analysis == studies::CaseAnalysis::kRun
                   ? fmt::format(" ({} thread{} each)", threads, threads == 1 ? "" : "s")
                   : "",
               args.jobs,
               group.distributed() ? fmt::format(" in each of {} MPI ranks", group.size()) : "");
  if (args.dry_run) {
    if (group.rank() == 0)
      for (const studies::PlannedCase& c : plan.cases)
        fmt::print("  {} {} (inputs {})\n", c.id, c.label, c.input_hash);
    return 0;
  }
  const studies::RunSummary run =
      studies::RunCases(plan, out, ChildRunner(plan.spec, threads), ro,
                        [&](const std::string& line) { Say(group, line); });
  // Every rank's cases are on disk before one process reads them all back.
  group.Barrier();
  const double ran = group.Sum(run.ran);
  const double cases_s = group.Sum(run.cases_s);
  if (group.rank() != 0) return 0;

  const double wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const auto results = studies::CollectResults(plan, out);
  const studies::StudyOutputs written =
      studies::WriteStudyOutputs(plan, results, out, wall_s, kVersion);
  for (const studies::AnalysisOutput& a : written.analyses) {
    fmt::print("\n{}\n", a.title);
    for (const std::string& line : a.lines) fmt::print("  {}\n", line);
  }
  // The job slots' time outside the cases: the runner's own, and slots left idle once fewer
  // cases remain than jobs (bench_study overhead measures the runner's alone).
  const double outside_s =
      ran > 0 ? std::max(0.0, run.wall_s * args.jobs * group.size() - cases_s) / ran : 0.0;
  fmt::print(
      "\n{} cases: {} ok, {} failed, {} not run; {} run now in {:.1f} s ({:.1f} s in the cases, "
      "{:.2f} s per case outside them: the runner and idle job slots)\nwrote {}/results.csv, "
      "failures.csv, study_summary.json{}\n"
      "report: {}\n",
      results.size(), written.ok, written.failed, written.not_run, static_cast<int>(ran), wall_s,
      cases_s, outside_s, out.string(), written.analyses.empty() ? "" : " and the analyses' tables",
      (std::filesystem::absolute(out) / "study_report.html").lexically_normal().string());
  for (const studies::CaseResult& r : results)
    if (!r.ok && r.message != "not run") fmt::print("  {} failed: {}\n", r.id, r.message);
  if (!written.unsettled.empty()) {
    fmt::print(
        "note: {} record{} had not settled: the level without the tones moved by more than {:g} "
        "dB between the record's halves, so the case's level depends on how long it was "
        "recorded (more run.settle_revolutions; study_summary.json's \"unsettled\"):\n",
        written.unsettled.size(), written.unsettled.size() == 1 ? "" : "s",
        acoustics::kUnsettledChange_dB);
    for (const studies::UnsettledRecord& u : written.unsettled)
      fmt::print("  {} {}: {:+.1f} dB\n", u.id, u.microphone, u.change_dB);
  }
  return written.failed > 0 || written.not_run > 0 ? 1 : 0;
}

}  // namespace

Runner AddStudyCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "study",
      "A design of experiments over whole analyses (thesis Ch 5–7): the cases of STUDY's designs\n"
      "(full factorial, one factor at a time, Latin hypercube over any case key), each run as\n"
      "`tpn run|footprint|modes|roll` in OUT/cases/<id>/ (its own process and log.txt), --jobs\n"
      "at a time, and shared among the ranks of `mpirun -n N tpn study …` (one shared OUT).\n"
      "Then results.csv, failures.csv, the analyses' tables (pivot.csv|md, fits.csv, …),\n"
      "study_summary.json and study_report.html. A case whose folder holds a result for its\n"
      "inputs is not run again: a killed study continues where it stopped. Exit 1 when a case\n"
      "failed (its message is in failures.csv; the others still ran). Built-in studies:\n"
      "data/studies/*.toml.");
  auto a = std::make_shared<StudyArgs>();
  cmd->add_option("STUDY", a->study_file, "Study file (TOML), e.g. data/studies/speed_load.toml")
      ->required();
  cmd->add_option("--preset", a->preset,
                  "Mesh preset of every case, overriding the study's: quick, standard, fine, or "
                  "case (the base case's [mesh])");
  cmd->add_option("--jobs", a->jobs, "Cases at a time in this process (default 1)");
  cmd->add_option("--threads", a->threads,
                  "Threads of each `run` case (default 0: the cores divided among the jobs)");
  cmd->add_option("--out", a->out, "Study folder (default: results/studies/<study name>/)");
  cmd->add_flag("--retry-failed", a->retry_failed,
                "Run again the cases that failed with the same inputs (default: report them)");
  cmd->add_flag("--dry-run", a->dry_run, "List the cases and their input hashes; run nothing");
  cmd->add_option("--progress-interval", a->progress_interval_s,
                  "Seconds between the lines naming the running cases (default 10)");
  return [a]() { return RunStudyCommand(*a); };
}

}  // namespace tpn::cli
