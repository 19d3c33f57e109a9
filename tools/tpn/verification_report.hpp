// verification_report.html of `tpn verify`: one self-contained page (inline CSS and SVG, no
// external resources, opens offline in any browser) with, per suite, the table of checks —
// case, quantity, computed, reference and its source, error, tolerance, pass/fail — the cases'
// times, and a log–log convergence plot (io::LineChartSvg) of every refinement study with its
// observed order; above them the tpn version, the preset, the command and the total wall time.
#pragma once

#include <string>
#include <vector>

#include "verify_checks.hpp"

namespace tpn::cli::verify {

struct CaseTiming {
  std::string key, description;
  double seconds = 0;
  bool passed = false;
};

struct SuiteRun {
  std::string name;  // "structure", "contact", "acoustics", "coupling"
  std::vector<CaseTiming> cases;
  std::vector<Row> rows;
  std::vector<Refinement> refinements;
  double seconds = 0;
};

struct VerificationReport {
  std::string version;
  std::string preset;
  std::string command;  // as typed, e.g. "tpn verify structure --preset quick"
  double total_seconds = 0;
  std::vector<SuiteRun> suites;
};

// The page. All text is HTML-escaped; numbers have fixed formats, so equal reports give equal
// pages.
std::string VerificationReportHtml(const VerificationReport& report);

}  // namespace tpn::cli::verify
