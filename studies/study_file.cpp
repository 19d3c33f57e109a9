#include "studies/study_file.hpp"

#include <fmt/format.h>

#include <toml++/toml.h>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <set>
#include <sstream>

#include "core/config.hpp"
#include "core/error.hpp"
#include "studies/toml_file.hpp"

namespace tpn::studies {
namespace {

// Reads one study file, remembering where it is for the messages.
class StudyReader {
 public:
  explicit StudyReader(std::filesystem::path file) : file_(std::move(file)) {}

  [[noreturn]] void Fail(const toml::node* node, const std::string& key, std::string value,
                         std::string problem, std::string accepted, std::string hint = "") const {
    core::InputErrorInfo info;
    info.file = file_.string();
    info.line = node ? static_cast<int>(node->source().begin.line) : 0;
    info.key = key;
    info.value = std::move(value);
    info.problem = std::move(problem);
    info.accepted = std::move(accepted);
    info.hint = std::move(hint);
    throw core::InputError(info);
  }

  // Every key of the table is one of `known`, else the message names it and the closest one.
  void CheckKeys(const toml::table& table, const std::string& section,
                 const std::vector<std::string>& known) const {
    for (const auto& [k, node] : table) {
      const std::string name(k.str());
      if (std::find(known.begin(), known.end(), name) != known.end()) continue;
      std::string accepted;
      for (const auto& n : known) accepted += (accepted.empty() ? "" : ", ") + n;
      const std::string close = core::ClosestName(name, known);
      Fail(&node, section.empty() ? name : section + "." + name, "", "unknown key", accepted,
           close.empty() ? "" : "did you mean '" + close + "'?");
    }
  }

  [[nodiscard]] std::string Text(const toml::table& t, const std::string& section,
                                 const std::string& key, std::string fallback) const {
    const toml::node* node = t.get(key);
    if (!node) return fallback;
    if (const auto* s = node->as_string()) return s->get();
    Fail(node, section + "." + key, ValueText(*node), "wrong type", "a string");
  }

  [[nodiscard]] std::int64_t Integer(const toml::table& t, const std::string& section,
                                     const std::string& key, std::int64_t fallback, std::int64_t lo,
                                     std::int64_t hi) const {
    const toml::node* node = t.get(key);
    if (!node) return fallback;
    const auto* i = node->as_integer();
    if (!i) Fail(node, section + "." + key, ValueText(*node), "wrong type", "an integer");
    if (i->get() < lo || i->get() > hi)
      Fail(node, section + "." + key, ValueText(*node), "out of range",
           fmt::format("{} to {}", lo, hi));
    return i->get();
  }

  // A case value as written: integer, real, text or boolean.
  [[nodiscard]] CaseValue Value(const toml::node& node, const std::string& key) const {
    CaseValue v;
    if (const auto* i = node.as_integer()) {
      v.kind = CaseValue::Kind::kInteger;
      v.number = static_cast<double>(i->get());
    } else if (const auto* f = node.as_floating_point()) {
      v.kind = CaseValue::Kind::kReal;
      v.number = f->get();
      if (!std::isfinite(v.number)) Fail(&node, key, ValueText(node), "not finite", "a number");
    } else if (const auto* s = node.as_string()) {
      v.kind = CaseValue::Kind::kText;
      v.text = s->get();
    } else if (const auto* b = node.as_boolean()) {
      v.kind = CaseValue::Kind::kBoolean;
      v.number = b->get() ? 1 : 0;
    } else {
      Fail(&node, key, ValueText(node), "wrong type", "a number, a string or a boolean");
    }
    return v;
  }

  // A case-file key: "section.key", one dot, as in `tpn check --schema`.
  void CheckCaseKey(const toml::node* node, const std::string& where,
                    const std::string& key) const {
    const auto dot = key.find('.');
    if (dot == std::string::npos || dot == 0 || dot + 1 == key.size() ||
        key.find('.', dot + 1) != std::string::npos)
      Fail(node, where, "\"" + key + "\"", "not a case key",
           "section.key of a case file, e.g. \"operating.speed_kmh\" (tpn check --schema)");
    if (key.starts_with("microphones.") || key.starts_with("case."))
      Fail(node, where, "\"" + key + "\"", "not a key a study may vary",
           "a key of [tire], [operating], [pavement], [air], [mesh], [run] or [output]");
  }

  [[nodiscard]] Factor ReadFactor(const toml::table& t, const std::string& section,
                                  DesignType type) const {
    CheckKeys(t, section, {"key", "values", "range", "log_range", "steps", "with"});
    Factor f;
    const toml::node* key_node = t.get("key");
    if (!key_node)
      Fail(nullptr, section + ".key", "", "missing", "a case key, e.g. \"operating.load_N\"");
    f.key = Text(t, section, "key", "");
    CheckCaseKey(key_node, section + ".key", f.key);
    const std::string where = section + " (" + f.key + ")";
    const toml::node* values = t.get("values");
    const toml::node* range = t.get("range");
    const toml::node* log_range = t.get("log_range");
    if ((values ? 1 : 0) + (range ? 1 : 0) + (log_range ? 1 : 0) != 1)
      Fail(key_node, where, "", "needs exactly one of values, range, log_range",
           "values = [..], or range = [lo, hi] / log_range = [lo, hi] with steps = n");
    if (values) {
      const auto* list = values->as_array();
      if (!list || list->empty())
        Fail(values, where + ".values", ValueText(*values), "not a non-empty list", "[v1, v2, …]");
      for (const auto& v : *list) f.levels.push_back(Value(v, where + ".values"));
      if (t.get("steps")) Fail(t.get("steps"), where + ".steps", "", "only with a range", "");
      if (const toml::node* with = t.get("with")) ReadWith(*with, where + ".with", f);
      return f;
    }
    if (const toml::node* with = t.get("with"))
      Fail(with, where + ".with", "", "only with values", "with = { … } beside values = [..]");
    const toml::node* r = range ? range : log_range;
    const std::string rkey = where + (range ? ".range" : ".log_range");
    const auto* pair = r->as_array();
    if (!pair || pair->size() != 2 || !(*pair)[0].is_number() || !(*pair)[1].is_number())
      Fail(r, rkey, ValueText(*r), "not a range", "[lower, upper], two numbers");
    f.lower = (*pair)[0].value<double>().value();
    f.upper = (*pair)[1].value<double>().value();
    f.logarithmic = log_range != nullptr;
    f.integer = (*pair)[0].is_integer() && (*pair)[1].is_integer();
    if (!(*f.lower < *f.upper) || !std::isfinite(*f.upper) || (f.logarithmic && !(*f.lower > 0)))
      Fail(r, rkey, ValueText(*r), "not an increasing range",
           f.logarithmic ? "0 < lower < upper" : "lower < upper");
    const std::int64_t steps =
        Integer(t, where, "steps", type == DesignType::kLatinHypercube ? 0 : -1, 2, 1000);
    if (steps == -1)
      Fail(r, where + ".steps", "", "missing", "steps = n ≥ 2 levels over the range");
    for (std::int64_t s = 0; s < steps; ++s) {
      const double u = static_cast<double>(s) / static_cast<double>(steps - 1);
      CaseValue v;
      v.number = f.logarithmic ? *f.lower * std::pow(*f.upper / *f.lower, u)
                               : *f.lower + u * (*f.upper - *f.lower);
      if (f.integer && std::abs(v.number - std::round(v.number)) < 1e-9) {
        v.kind = CaseValue::Kind::kInteger;
        v.number = std::round(v.number);
      }
      f.levels.push_back(v);
    }
    return f;
  }

  // `with = { "section.key" = [v1, v2, …], … }`: for each key one value per level of f.
  void ReadWith(const toml::node& node, const std::string& where, Factor& f) const {
    const auto* table = node.as_table();
    if (!table || table->empty())
      Fail(&node, where, ValueText(node), "not a table of keys",
           "with = { \"section.key\" = [one value per level], … }");
    for (const auto& [k, list_node] : *table) {
      const std::string key(k.str());
      const std::string at = fmt::format("{}.{}", where, key);
      CheckCaseKey(&list_node, at, key);
      if (key == f.key) Fail(&list_node, at, "", "the factor's own key", "another case key");
      const auto* list = list_node.as_array();
      if (!list || list->size() != f.levels.size())
        Fail(&list_node, at, ValueText(list_node),
             fmt::format("not a list of {} values", f.levels.size()),
             fmt::format("one value per level of {} ({} values)", f.key, f.levels.size()));
      std::vector<CaseValue> values;
      for (const auto& v : *list) values.push_back(Value(v, at));
      f.with.emplace_back(key, std::move(values));
    }
  }

  [[nodiscard]] Design ReadDesign(const toml::table& t, const std::string& section) const {
    CheckKeys(t, section, {"type", "samples", "seed", "factors"});
    Design d;
    const std::string type = Text(t, section, "type", "full_factorial");
    if (type == "full_factorial")
      d.type = DesignType::kFullFactorial;
    else if (type == "one_at_a_time")
      d.type = DesignType::kOneAtATime;
    else if (type == "latin_hypercube")
      d.type = DesignType::kLatinHypercube;
    else
      Fail(t.get("type"), section + ".type", "\"" + type + "\"", "not a design",
           "full_factorial, one_at_a_time or latin_hypercube");
    if (d.type != DesignType::kLatinHypercube && (t.get("samples") || t.get("seed")))
      Fail(t.get("samples") ? t.get("samples") : t.get("seed"), section + ".samples", "",
           "only for latin_hypercube", "no samples/seed for a " + type + " design");
    d.samples = static_cast<int>(Integer(t, section, "samples", 10, 2, 100000));
    d.seed = Integer(t, section, "seed", 1, 0, INT64_MAX);
    const auto* factors = t.get_as<toml::array>("factors");
    if (!factors || factors->empty())
      Fail(t.get("factors"), section + ".factors", "", "missing",
           "one or more [[designs.factors]] tables");
    std::set<std::string> keys;
    for (std::size_t k = 0; k < factors->size(); ++k) {
      const auto* ft = (*factors)[k].as_table();
      const std::string fs = fmt::format("{}.factors[{}]", section, k + 1);
      if (!ft) Fail(&(*factors)[k], fs, "", "not a table", "[[designs.factors]]");
      d.factors.push_back(ReadFactor(*ft, fs, d.type));
      if (!keys.insert(d.factors.back().key).second)
        Fail(ft->get("key"), fs + ".key", d.factors.back().key, "a factor twice in one design",
             "each key once per design");
      for (const auto& [key, values] : d.factors.back().with)
        if (!keys.insert(key).second)
          Fail(ft->get("with"), fmt::format("{}.with.{}", fs, key), "", "a key twice in one design",
               "each key once per design, as a factor or in one factor's with");
      if (d.type == DesignType::kLatinHypercube && !d.factors.back().lower &&
          d.factors.back().levels.empty())
        Fail(ft, fs, "", "no levels", "values or a range");
    }
    return d;
  }

  static std::string ValueText(const toml::node& node) {
    std::ostringstream s;
    node.visit([&](const auto& v) { s << v; });
    return s.str();
  }

 private:
  std::filesystem::path file_;
};

AnalysisSpec ReadAnalysis(const StudyReader& reader, const toml::table& t,
                          const std::string& section, const std::filesystem::path& folder,
                          const std::string& metric) {
  reader.CheckKeys(t, section,
                   {"type", "metric", "x", "group", "rows", "columns", "reference",
                    "low_band_upper_Hz", "high_band_lower_Hz"});
  AnalysisSpec a;
  a.type = reader.Text(t, section, "type", "");
  a.metric = reader.Text(t, section, "metric", metric);
  a.x = reader.Text(t, section, "x", "");
  a.group = reader.Text(t, section, "group", "");
  a.rows = reader.Text(t, section, "rows", "");
  a.columns = reader.Text(t, section, "columns", "");
  if (const std::string ref = reader.Text(t, section, "reference", ""); !ref.empty()) {
    a.reference = folder / ref;
    if (const std::string problem = core::RegularFileProblem(a.reference); !problem.empty())
      reader.Fail(t.get("reference"), section + ".reference", "\"" + ref + "\"",
                  fmt::format("{} ({})", problem, a.reference.string()),
                  "a CSV file relative to the study file");
  }
  for (const auto& [key, target] : {std::pair{"low_band_upper_Hz", &a.low_band_upper_Hz},
                                    std::pair{"high_band_lower_Hz", &a.high_band_lower_Hz}})
    if (const toml::node* n = t.get(key)) {
      if (!n->is_number())
        reader.Fail(n, section + "." + key, StudyReader::ValueText(*n), "wrong type",
                    "a number (Hz)");
      *target = n->value<double>().value();
    }
  if (std::string why; !a.IsValid(&why)) reader.Fail(t.get("type"), section, a.type, why, "");
  return a;
}

}  // namespace

std::string CaseValue::Toml() const {
  switch (kind) {
    case Kind::kInteger:
      return fmt::format("{}", static_cast<std::int64_t>(number));
    case Kind::kReal: {
      std::string s = fmt::format("{:.17g}", number);
      if (s.find_first_of(".eEn") == std::string::npos) s += ".0";
      return s;
    }
    case Kind::kText: {
      std::string s = "\"";
      for (const char ch : text) {
        if (ch == '"' || ch == '\\') s += '\\';
        s += ch;
      }
      return s + "\"";
    }
    case Kind::kBoolean:
      return number != 0 ? "true" : "false";
  }
  return "";
}

std::string CaseValue::Label() const {
  if (kind == Kind::kText) return text;
  if (kind == Kind::kBoolean) return number != 0 ? "true" : "false";
  return fmt::format("{:g}", number);
}

std::string_view CaseAnalysisName(CaseAnalysis analysis) {
  switch (analysis) {
    case CaseAnalysis::kRun:
      return "run";
    case CaseAnalysis::kFootprint:
      return "footprint";
    case CaseAnalysis::kModes:
      return "modes";
    case CaseAnalysis::kRoll:
      return "roll";
  }
  return "";
}

std::string DefaultMetric(CaseAnalysis analysis, const std::string& microphone) {
  switch (analysis) {
    case CaseAnalysis::kRun:  // the element-passing tones are the mesh's, never physics (§5 (e))
      return "microphones." + microphone + ".overall_dBA_without_tones";
    case CaseAnalysis::kFootprint:
      return "footprints.0.area_mm2";
    case CaseAnalysis::kModes:
      return "modes.0.frequency_Hz";
    case CaseAnalysis::kRoll:
      return "rolling.mean_Fy_N";
  }
  return "";
}

std::vector<std::string> DefaultMetrics(CaseAnalysis analysis, const std::string& microphone) {
  switch (analysis) {
    case CaseAnalysis::kRun: {
      const std::string m = "microphones." + microphone + ".";
      return {m + "overall_dBA_without_tones",
              m + "overall_dBA",
              m + "overall_dBA_500_2500Hz_without_tones",
              "footprint.length_mm",
              "footprint.width_mm",
              "footprint.area_mm2",
              "forces.mean_Fy_N"};
    }
    case CaseAnalysis::kFootprint:
      return {"footprints.0.length_mm", "footprints.0.width_mm", "footprints.0.area_mm2",
              "footprints.0.peak_kPa", "footprints.0.deflection_mm"};
    case CaseAnalysis::kModes:
      return {"modes.0.frequency_Hz", "modes.1.frequency_Hz", "modes.2.frequency_Hz"};
    case CaseAnalysis::kRoll:
      return {"rolling.mean_Fx_N", "rolling.mean_Fy_N", "rolling.mean_Fz_N", "rolling.mean_Mz_Nm",
              "rolling.mean_omega_rad_s"};
  }
  return {};
}

toml::table ParseTomlFile(const std::filesystem::path& file) {
  try {
    return toml::parse_file(file.string());
  } catch (const toml::parse_error& e) {
    core::InputErrorInfo info;
    info.file = file.string();
    info.line = static_cast<int>(e.source().begin.line);
    info.problem = fmt::format("malformed TOML: {}", e.description());
    info.accepted = "TOML 1.0 (https://toml.io)";
    throw core::InputError(info);
  }
}

StudySpec LoadStudy(const std::filesystem::path& file) {
  StudyReader reader(file);
  if (const std::string problem = core::RegularFileProblem(file); !problem.empty())
    reader.Fail(nullptr, "", "", problem, "a study file (TOML), e.g. data/studies/speed_load.toml");
  const toml::table root = ParseTomlFile(file);
  reader.CheckKeys(root, "", {"study", "set", "designs", "analyses"});
  const auto* study = root.get_as<toml::table>("study");
  if (!study) reader.Fail(nullptr, "study", "", "missing section", "a [study] table");
  reader.CheckKeys(*study, "study",
                   {"name", "description", "base_case", "analysis", "preset", "microphone",
                    "metric", "metrics"});
  StudySpec s;
  s.file = file;
  const std::filesystem::path folder = file.parent_path();
  s.name = reader.Text(*study, "study", "name", file.stem().string());
  s.description = reader.Text(*study, "study", "description", "");
  const std::string base = reader.Text(*study, "study", "base_case", "");
  if (base.empty())
    reader.Fail(study->get("base_case"), "study.base_case", "", "missing",
                "a case file relative to the study file");
  s.base_case = folder / base;
  if (const std::string problem = core::RegularFileProblem(s.base_case); !problem.empty())
    reader.Fail(study->get("base_case"), "study.base_case", "\"" + base + "\"",
                fmt::format("{} ({})", problem, s.base_case.string()),
                "a case file relative to the study file");
  const std::string analysis = reader.Text(*study, "study", "analysis", "run");
  const std::pair<const char*, CaseAnalysis> analyses[] = {{"run", CaseAnalysis::kRun},
                                                           {"footprint", CaseAnalysis::kFootprint},
                                                           {"modes", CaseAnalysis::kModes},
                                                           {"roll", CaseAnalysis::kRoll}};
  bool known = false;
  for (const auto& [name, value] : analyses)
    if (analysis == name) s.analysis = value, known = true;
  if (!known)
    reader.Fail(study->get("analysis"), "study.analysis", "\"" + analysis + "\"", "not an analysis",
                "run, footprint, modes or roll");
  s.preset = reader.Text(*study, "study", "preset", "quick");
  if (s.preset != "quick" && s.preset != "standard" && s.preset != "fine" && s.preset != "case")
    reader.Fail(study->get("preset"), "study.preset", "\"" + s.preset + "\"", "not a preset",
                "quick, standard, fine or case (the base case's [mesh])");
  s.microphone = reader.Text(*study, "study", "microphone", "cpx_rear");
  s.metric = reader.Text(*study, "study", "metric", DefaultMetric(s.analysis, s.microphone));
  s.metrics = DefaultMetrics(s.analysis, s.microphone);
  if (const toml::node* m = study->get("metrics")) {
    const auto* list = m->as_array();
    if (!list || list->empty() || !list->is_homogeneous(toml::node_type::string))
      reader.Fail(m, "study.metrics", StudyReader::ValueText(*m), "not a list of names",
                  "[\"summary.json path\", …], e.g. [\"footprints.0.area_mm2\"]");
    s.metrics.clear();
    for (const auto& v : *list) s.metrics.push_back(v.as_string()->get());
  }
  if (std::find(s.metrics.begin(), s.metrics.end(), s.metric) == s.metrics.end())
    s.metrics.insert(s.metrics.begin(), s.metric);

  if (const toml::node* set = root.get("set")) {
    const auto* t = set->as_table();
    if (!t) reader.Fail(set, "set", "", "not a table", "[set] with \"section.key\" = value");
    for (const auto& [k, node] : *t) {
      const std::string key(k.str());
      reader.CheckCaseKey(&node, "set", key);
      s.set.emplace_back(key, reader.Value(node, "set." + key));
    }
  }
  const auto* designs = root.get_as<toml::array>("designs");
  if (!designs || designs->empty())
    reader.Fail(root.get("designs"), "designs", "", "missing",
                "one or more [[designs]] tables with [[designs.factors]]");
  for (std::size_t k = 0; k < designs->size(); ++k) {
    const auto* t = (*designs)[k].as_table();
    const std::string section = fmt::format("designs[{}]", k + 1);
    if (!t) reader.Fail(&(*designs)[k], section, "", "not a table", "[[designs]]");
    s.designs.push_back(reader.ReadDesign(*t, section));
    for (const Factor& f : s.designs.back().factors)
      for (const auto& [key, value] : s.set) {
        bool with = false;
        for (const auto& w : f.with) with = with || w.first == key;
        if (key == f.key || with)
          reader.Fail(t, section, key, "a factor also in [set]", "a key in one of them");
      }
  }
  if (const toml::node* list = root.get("analyses")) {
    const auto* a = list->as_array();
    if (!a) reader.Fail(list, "analyses", "", "not a list of tables", "[[analyses]]");
    for (std::size_t k = 0; k < a->size(); ++k) {
      const auto* t = (*a)[k].as_table();
      const std::string section = fmt::format("analyses[{}]", k + 1);
      if (!t) reader.Fail(&(*a)[k], section, "", "not a table", "[[analyses]]");
      s.analyses.push_back(ReadAnalysis(reader, *t, section, folder, s.metric));
    }
  }
  return s;
}

}  // namespace tpn::studies
