// The study report of studies/report.hpp: every case listed, text escaped, figures inlined, CSV
// files as tables, the unsettled records named, and the same page for the same inputs; and the
// unsettled records found in the cases' settling figures (studies/results.hpp).
#include <gtest/gtest.h>

#include <string>

#include "studies/analysis.hpp"
#include "studies/report.hpp"

namespace tpn::studies {
namespace {

constexpr const char* kMetric = "microphones.cpx_rear.overall_dBA_without_tones";

CaseResult OkCase(std::string id, double speed, double level) {
  CaseResult c;
  c.id = std::move(id);
  c.factors = {{"operating.speed_kmh", {std::to_string(static_cast<int>(speed)), speed}}};
  c.ok = true;
  c.metrics[kMetric] = level;
  c.spectrum = {{500, level - 5}, {1000, level - 3}, {2000, level - 8}};
  return c;
}

std::vector<CaseResult> Cases() {
  CaseResult failed;
  failed.id = "c003";
  failed.factors = {{"operating.speed_kmh", {"90", 90.0}}};
  failed.message = "mesh <too> coarse & slow";
  return {OkCase("c001", 30, 75.2), OkCase("c002", 50, 78.8), failed};
}

StudyReportInfo Info() {
  StudyReportInfo info;
  info.name = "speed <sweep>";
  info.description = "Table 7.4's 1000 N row";
  info.analysis = "speed_fit";
  info.preset = "quick";
  info.metric = kMetric;
  info.cases_total = 3;
  info.cases_failed = 1;
  info.wall_s = 12.5;
  return info;
}

std::vector<AnalysisOutput> Analyses(const std::vector<CaseResult>& cases) {
  AnalysisSpec spec;
  spec.type = "speed_fit";
  spec.metric = kMetric;
  AnalysisOutput extra;
  extra.type = "custom";
  extra.title = "A table with a quoted field";
  extra.files = {{"extra.csv", "a,b\n\"1,5\",x<y\n"}, {"extra.md", "| a |\n"}};
  return {RunAnalysis(spec, cases), extra};
}

TEST(StudyReport, ListsEveryCaseAndEscapesTheFailureMessage) {
  const auto cases = Cases();
  const std::string html = StudyReportHtml(Info(), cases, Analyses(cases));
  for (const char* id : {"<td>c001</td>", "<td>c002</td>", "<td>c003</td>"}) {
    EXPECT_NE(html.find(id), std::string::npos) << id;
  }
  EXPECT_NE(html.find("mesh &lt;too&gt; coarse &amp; slow"), std::string::npos);
  EXPECT_EQ(html.find("<too>"), std::string::npos);
  EXPECT_NE(html.find("speed &lt;sweep&gt;"), std::string::npos);
  EXPECT_NE(html.find("<td class=\"num\">75.20</td>"), std::string::npos);  // c001's metric
}

TEST(StudyReport, InlinesTheFiguresAndRendersTheCsvFilesAsTables) {
  const auto cases = Cases();
  const std::string html = StudyReportHtml(Info(), cases, Analyses(cases));
  EXPECT_NE(html.find("<svg"), std::string::npos);
  EXPECT_EQ(html.find("<?xml"), std::string::npos);                 // declarations dropped
  EXPECT_NE(html.find("Spectra of the cases"), std::string::npos);  // the overlay
  EXPECT_NE(html.find("<th>load_N</th><th>A</th><th>B</th><th>R2</th>"), std::string::npos);
  // The quoted field holds a comma; the other an unescaped '<'.
  EXPECT_NE(html.find("<td>1,5</td><td>x&lt;y</td>"), std::string::npos);
  EXPECT_NE(html.find("Also written: <code>extra.md</code>"), std::string::npos);
  EXPECT_NE(html.find("L = "), std::string::npos);  // the analysis's printed lines
}

TEST(UnsettledRecords, NamesEachMicrophoneWhoseHalvesMovedPastTheThreshold) {
  auto cases = Cases();
  // c001: the rear microphone fell 1.6 dB, the front moved 0.4; c002: the front rose by exactly
  // the threshold (not past it), the rear by 2.5. The failed c003 has no figures to read.
  cases[0].metrics["microphones.cpx_rear.settling.change_dB"] = -1.6;
  cases[0].metrics["microphones.cpx_front.settling.change_dB"] = 0.4;
  cases[1].metrics["microphones.cpx_front.settling.change_dB"] = 1.0;
  cases[1].metrics["microphones.cpx_rear.settling.change_dB"] = 2.5;
  cases[1].metrics["microphones.cpx_rear.settling.first_half_dBA_without_tones"] = 60.0;
  cases[2].metrics["microphones.cpx_rear.settling.change_dB"] = 9.0;
  const std::vector<UnsettledRecord> u = UnsettledRecords(cases, 1.0);
  ASSERT_EQ(u.size(), 2U);
  EXPECT_EQ(u[0].id, "c001");
  EXPECT_EQ(u[0].microphone, "cpx_rear");
  EXPECT_DOUBLE_EQ(u[0].change_dB, -1.6);
  EXPECT_EQ(u[1].id, "c002");
  EXPECT_EQ(u[1].microphone, "cpx_rear");
  EXPECT_DOUBLE_EQ(u[1].change_dB, 2.5);
  EXPECT_TRUE(UnsettledRecords(cases, 3.0).empty());
}

TEST(StudyReport, NamesTheUnsettledRecordsInANote) {
  const auto cases = Cases();
  StudyReportInfo info = Info();
  EXPECT_EQ(StudyReportHtml(info, cases, {}).find("Not settled"), std::string::npos);
  info.unsettled = {{"c001", "cpx_rear", -1.63}, {"c002", "cpx_<front>", 2.5}};
  info.unsettled_threshold_dB = 1.0;
  const std::string html = StudyReportHtml(info, cases, {});
  EXPECT_NE(html.find("more than 1 dB between the first and the second half"), std::string::npos);
  EXPECT_NE(html.find("c001 cpx_rear -1.6 dB; c002 cpx_&lt;front&gt; +2.5 dB"), std::string::npos);
}

TEST(StudyReport, IsIdenticalForIdenticalInputs) {
  const auto cases = Cases();
  EXPECT_EQ(StudyReportHtml(Info(), cases, Analyses(cases)),
            StudyReportHtml(Info(), Cases(), Analyses(Cases())));
}

}  // namespace
}  // namespace tpn::studies
