#include "studies/outputs.hpp"

#include <fmt/format.h>

#include <nlohmann/json.hpp>

#include "acoustics/analysis.hpp"
#include "io/atomic_file.hpp"
#include "io/csv_writer.hpp"
#include "studies/report.hpp"

namespace tpn::studies {
namespace {

// "operating.speed_kmh" → "speed_kmh" when no other factor ends the same way.
std::vector<std::string> ColumnNames(const std::vector<std::string>& keys) {
  std::vector<std::string> names;
  for (const std::string& k : keys) {
    const std::string last = k.substr(k.find('.') + 1);
    int same = 0;
    for (const std::string& o : keys) same += o.substr(o.find('.') + 1) == last ? 1 : 0;
    names.push_back(same == 1 ? last : k);
  }
  return names;
}

std::string Number(double x) {
  return fmt::format("{:.6g}", x);
}

}  // namespace

std::string ResultsCsv(const StudyPlan& plan, const std::vector<CaseResult>& results) {
  std::vector<std::string> header{"id"};
  for (const std::string& n : ColumnNames(plan.factor_keys)) header.push_back(n);
  header.insert(header.end(), {"ok", "message"});
  for (const std::string& m : plan.spec.metrics) header.push_back(m);
  std::vector<std::vector<std::string>> rows;
  for (const CaseResult& r : results) {
    std::vector<std::string> row{r.id};
    for (const std::string& key : plan.factor_keys) {
      const FactorValue* v = r.Factor(key);
      row.push_back(v ? v->text : "");
    }
    row.push_back(r.ok ? "true" : "false");
    row.push_back(r.message);
    for (const std::string& m : plan.spec.metrics) {
      const auto value = r.Metric(m);
      row.push_back(value ? Number(*value) : "");
    }
    rows.push_back(std::move(row));
  }
  return io::FormatCsv(header, rows);
}

StudyOutputs WriteStudyOutputs(const StudyPlan& plan, const std::vector<CaseResult>& results,
                               const std::filesystem::path& out, double wall_s,
                               const std::string& tpn_version) {
  StudyOutputs o;
  auto write = [&](const std::string& name, const std::string& content) {
    io::WriteFileAtomically(out / name, content);
    o.files.push_back(name);
  };
  std::vector<std::vector<std::string>> failures;
  for (const CaseResult& r : results) {
    if (r.ok) {
      ++o.ok;
    } else if (r.message == "not run") {
      ++o.not_run;
    } else {
      ++o.failed;
      failures.push_back({r.id, r.message});
    }
  }
  o.unsettled = UnsettledRecords(results, acoustics::kUnsettledChange_dB);
  write("results.csv", ResultsCsv(plan, results));
  write("failures.csv", io::FormatCsv({"id", "message"}, failures));
  for (const AnalysisSpec& spec : plan.spec.analyses) {
    o.analyses.push_back(RunAnalysis(spec, results));
    for (const auto& [name, content] : o.analyses.back().files) write(name, content);
  }

  StudyReportInfo info;
  info.name = plan.spec.name;
  info.description = plan.spec.description;
  info.analysis = std::string(CaseAnalysisName(plan.spec.analysis));
  info.preset = plan.spec.preset;
  info.metric = plan.spec.metric;
  info.cases_total = static_cast<int>(results.size());
  info.cases_failed = o.failed;
  info.wall_s = wall_s;
  info.unsettled = o.unsettled;
  info.unsettled_threshold_dB = acoustics::kUnsettledChange_dB;
  write("study_report.html", StudyReportHtml(info, results, o.analyses));

  nlohmann::ordered_json j;
  j["tpn_version"] = tpn_version;
  j["study"] = {{"name", plan.spec.name},
                {"file", plan.spec.file.string()},
                {"base_case", plan.spec.base_case.string()},
                {"analysis", info.analysis},
                {"preset", plan.spec.preset},
                {"metric", plan.spec.metric}};
  j["cases"] = {
      {"total", results.size()}, {"ok", o.ok}, {"failed", o.failed}, {"not_run", o.not_run}};
  nlohmann::ordered_json list = nlohmann::ordered_json::array();
  for (const AnalysisOutput& a : o.analyses) {
    nlohmann::ordered_json figures;
    for (const auto& [name, value] : a.figures_of_merit) figures[name] = value;
    list.push_back(
        {{"type", a.type}, {"title", a.title}, {"lines", a.lines}, {"figures_of_merit", figures}});
  }
  j["analyses"] = std::move(list);
  j["failures"] = nlohmann::ordered_json::array();
  for (const auto& f : failures) j["failures"].push_back({{"id", f[0]}, {"message", f[1]}});
  j["unsettled"] = {{"threshold_dB", acoustics::kUnsettledChange_dB},
                    {"records", nlohmann::ordered_json::array()}};
  for (const UnsettledRecord& u : o.unsettled)
    j["unsettled"]["records"].push_back(
        {{"id", u.id}, {"microphone", u.microphone}, {"change_dB", u.change_dB}});
  // The study's wall time is not in here: equal inputs give a byte-identical summary.
  write("study_summary.json", j.dump(2) + "\n");
  return o;
}

}  // namespace tpn::studies
