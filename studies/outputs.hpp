// What a finished study writes beside its cases: results.csv (one row per case: its factors,
// whether it ran, its metrics), failures.csv, each analysis's tables (analysis.hpp),
// study_report.html (report.hpp) and study_summary.json. Every file is written atomically.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "studies/analysis.hpp"
#include "studies/plan.hpp"
#include "studies/results.hpp"

namespace tpn::studies {

struct StudyOutputs {
  std::vector<AnalysisOutput> analyses;
  std::vector<std::string> files;  // written, relative to the study folder
  int ok = 0, failed = 0, not_run = 0;
  // The records that had not settled (acoustics::kUnsettledChange_dB): in study_summary.json's
  // "unsettled" and the report's note.
  std::vector<UnsettledRecord> unsettled;
};

// Writes the study's outputs in OUT from the results of its cases. `wall_s` is the study's
// time (for the report and summary.json).
StudyOutputs WriteStudyOutputs(const StudyPlan& plan, const std::vector<CaseResult>& results,
                               const std::filesystem::path& out, double wall_s,
                               const std::string& tpn_version);

// results.csv: id, one column per factor (named by the key's last part when that is unique),
// ok, message, then the study's metrics (empty where a case has none).
std::string ResultsCsv(const StudyPlan& plan, const std::vector<CaseResult>& results);

}  // namespace tpn::studies
