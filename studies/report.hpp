// The study report: one standalone HTML page (inline SVG, no external files) with the study's
// facts, every case's factors and metric (or why it failed), an overlay of the cases' spectra and
// each analysis's lines, figures, notes and tables (analysis.hpp).
#pragma once

#include <string>
#include <vector>

#include "studies/analysis.hpp"
#include "studies/results.hpp"

namespace tpn::studies {

// The facts of the study shown in the page header.
struct StudyReportInfo {
  std::string name;         // the study's name
  std::string description;  // free text from the study file (may be empty)
  std::string analysis;     // the analysis types run, as the study file names them
  std::string preset;       // the case preset the study's cases start from
  std::string metric;       // the metrics path shown per case in the table of cases
  int cases_total = 0;
  int cases_failed = 0;
  double wall_s = 0;  // wall-clock time of the study's run
  // The cases' microphones whose records had not settled (UnsettledRecords, at this threshold).
  std::vector<UnsettledRecord> unsettled;
  double unsettled_threshold_dB = 0;
};

// The page: a header with the facts (and a note naming the unsettled records); a table of all cases
// (id, factor values, info.metric or the failure message); a LineChart of every ok case's spectrum
// (log frequency axis; one series per case named by its id and factor values) when any case has
// one; then per analysis its title, printed lines, figures, notes and its CSV files as tables
// (Markdown files are named only: they hold the same tables). All text is XML-escaped; the output
// depends only on the arguments, so identical inputs give identical pages.
std::string StudyReportHtml(const StudyReportInfo& info, const std::vector<CaseResult>& cases,
                            const std::vector<AnalysisOutput>& analyses);

}  // namespace tpn::studies
