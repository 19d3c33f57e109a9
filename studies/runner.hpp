// Running a study's cases, resumably, and reading their results back.
//
// Layout of a study folder OUT:
//   OUT/cases/<id>/case.toml     the case file (plan.hpp)
//   OUT/cases/<id>/…             what the case's analysis wrote (summary.json, spectra.csv,
//   log.txt) OUT/cases/<id>/status.json   written last, atomically: input hash, ok or the failure
//   message,
//                                seconds. A case whose status has the plan's hash is done: a killed
//                                study run again with the same folder runs only what is left.
//
// Call order: MakePlan (plan.hpp), RunCases in every process (each runs its share), then, in
// one process once all have finished, CollectResults and WriteStudyOutputs (outputs.hpp).
#pragma once

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "studies/plan.hpp"
#include "studies/results.hpp"

namespace tpn::studies {

struct RunnerOptions {
  // Cases at a time in this process, in a oneTBB arena of this many slots. Each case's own
  // threads come from the CaseRunner; jobs × its threads ≈ the cores is the sensible choice.
  int jobs = 1;
  // This process runs the cases k (0-based, in plan order) with k % ranks == rank: the share of
  // MPI rank `rank` of `ranks`. All ranks write to one shared folder.
  int rank = 0;
  int ranks = 1;
  // A failed case whose inputs did not change is reported again without running, unless this is
  // set (a failure is the case's result, as deterministic as a level).
  bool retry_failed = false;
  double progress_interval_s = 10;  // a line per running case at least this often

  bool IsValid(std::string* why) const;
};

// Runs one case into `folder`, which holds case.toml; throws (any std::exception) on failure,
// and the exception's message is recorded as the case's.
using CaseRunner =
    std::function<void(const PlannedCase& planned, const std::filesystem::path& folder)>;

struct RunSummary {
  int total = 0;       // cases in the plan
  int mine = 0;        // this process's share
  int reused = 0;      // of the share, found done (or failed) with the same inputs
  int ran = 0;         // of the share, run now
  int failed = 0;      // of the share, failed (now or before)
  double wall_s = 0;   // the whole RunCases
  double cases_s = 0;  // the cases' own time, summed over those run now
  // What the runner spent per case run beyond the case itself (planning excluded):
  // (wall × jobs − cases) / ran; 0 when nothing ran.
  [[nodiscard]] double OverheadPerCase_s(int jobs) const;
};

// Runs this process's share of the plan's cases in OUT (created if missing). `say` gets the
// progress lines: one per finished case (done/total, failures, ETA) and, every
// progress_interval_s, one per running case with its time so far and the last line of its
// log.txt (the case's own progress). Calls `runner` from the arena's threads; `say` is called
// under a lock.
RunSummary RunCases(const StudyPlan& plan, const std::filesystem::path& out,
                    const CaseRunner& runner, const RunnerOptions& options,
                    const std::function<void(const std::string&)>& say);

// Every case of the plan as its folder has it now: done (metrics from summary.json, the
// study microphone's spectrum from spectra.csv), failed (the message), or not run yet.
std::vector<CaseResult> CollectResults(const StudyPlan& plan, const std::filesystem::path& out);

inline constexpr const char* kStatusFileName = "status.json";

}  // namespace tpn::studies
