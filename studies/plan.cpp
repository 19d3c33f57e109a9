#include "studies/plan.hpp"

#include <fmt/format.h>

#include <unistd.h>

#include <toml++/toml.h>
#include <algorithm>
#include <cstdint>
#include <sstream>

#include "core/case.hpp"
#include "core/error.hpp"
#include "io/atomic_file.hpp"
#include "studies/toml_file.hpp"

namespace tpn::studies {
namespace {

// Writes `value` at `key` ("section.key") of the case document, as the case file's own text.
void Assign(toml::table& root, const std::string& key, const CaseValue& value) {
  const auto dot = key.find('.');
  const std::string section = key.substr(0, dot);
  const std::string name = key.substr(dot + 1);
  if (!root.contains(section)) root.insert(section, toml::table{});
  toml::table* t = root[section].as_table();
  if (!t) {
    core::InputErrorInfo info;
    info.key = key;
    info.problem = "[" + section + "] of the base case is not a table";
    info.accepted = "a case file whose sections are tables";
    throw core::InputError(info);
  }
  switch (value.kind) {
    case CaseValue::Kind::kInteger:
      t->insert_or_assign(name, static_cast<std::int64_t>(value.number));
      break;
    case CaseValue::Kind::kReal:
      t->insert_or_assign(name, value.number);
      break;
    case CaseValue::Kind::kText:
      t->insert_or_assign(name, value.text);
      break;
    case CaseValue::Kind::kBoolean:
      t->insert_or_assign(name, value.number != 0);
      break;
  }
}

// A path key of the base case made absolute, so that the case file reads from its own folder.
void Absolute(toml::table& root, const std::filesystem::path& folder, const char* section,
              const char* key) {
  toml::table* t = root[section].as_table();
  if (!t) return;
  if (const auto* s = t->get_as<std::string>(key); s && !s->get().empty()) {
    const std::filesystem::path p(s->get());
    if (p.is_relative())
      t->insert_or_assign(key, std::filesystem::weakly_canonical(folder / p).string());
  }
}

std::string CaseText(const StudySpec& spec, const toml::table& base, const std::string& id,
                     const Settings& settings, const std::string& label) {
  toml::table root = base;
  for (const auto& [key, value] : spec.set) Assign(root, key, value);
  for (const auto& [key, value] : settings) Assign(root, key, value);
  if (!root.contains("case")) root.insert("case", toml::table{});
  root["case"].as_table()->insert_or_assign("name", spec.name + "_" + id);
  root["case"].as_table()->insert_or_assign(
      "description", fmt::format("study {} case {}: {}", spec.name, id, label));
  Absolute(root, spec.base_case.parent_path(), "tire", "file");
  Absolute(root, spec.base_case.parent_path(), "pavement", "texture_file");
  std::ostringstream out;
  out << fmt::format("# {}: case {} of study {} ({}); written by tpn study\n",
                     spec.base_case.filename().string(), id, spec.name, label)
      << root << "\n";
  return out.str();
}

// The resolved case without its comments: the comment lines name the file it was read from, and
// a value's trailing comment says whether it was given or is the default, which does not change
// the case. Its name and description are the study's labels, not inputs: left out too.
std::string HashedText(core::Case c) {
  c.name.clear();
  c.description.clear();
  std::istringstream in(core::ResolvedCaseText(c));
  std::string kept;
  std::string line;
  while (std::getline(in, line)) {
    if (line.starts_with("#")) continue;
    // "key = value   # unit, given": the comment starts at the last '#' with no quote after it.
    if (const auto hash = line.rfind('#');
        hash != std::string::npos && line.find('"', hash) == std::string::npos)
      line.erase(line.find_last_not_of(' ', hash == 0 ? 0 : hash - 1) + 1);
    kept += line + "\n";
  }
  return kept;
}

}  // namespace

std::string Fnv1aHex(std::string_view text) {
  std::uint64_t h = 14695981039346656037ULL;
  for (const unsigned char ch : text) {
    h ^= ch;
    h *= 1099511628211ULL;
  }
  return fmt::format("{:016x}", h);
}

StudyPlan MakePlan(const StudySpec& spec, std::string_view tpn_version) {
  const toml::table base = ParseTomlFile(spec.base_case);
  StudyPlan plan;
  plan.spec = spec;
  const std::vector<Settings> settings = ExpandDesigns(spec.designs);
  // Each case is checked as a file of its own, in a scratch folder that is removed after.
  const std::filesystem::path scratch =
      std::filesystem::temp_directory_path() /
      fmt::format("tpn-study-{}-{}", Fnv1aHex(std::filesystem::absolute(spec.file).string()),
                  static_cast<long>(::getpid()));
  std::filesystem::create_directories(scratch);
  struct Cleanup {
    std::filesystem::path dir;
    ~Cleanup() {
      std::error_code ignored;
      std::filesystem::remove_all(dir, ignored);
    }
  } cleanup{scratch};
  for (std::size_t k = 0; k < settings.size(); ++k) {
    PlannedCase pc;
    pc.id = fmt::format("c{:03d}", k + 1);
    pc.factors = settings[k];
    for (const auto& [key, value] : pc.factors)
      pc.label +=
          (pc.label.empty() ? "" : ", ") + key.substr(key.find('.') + 1) + " = " + value.Label();
    const std::filesystem::path file = scratch / (pc.id + ".toml");
    try {
      pc.case_toml = CaseText(spec, base, pc.id, pc.factors, pc.label);
      io::WriteFileAtomically(file, pc.case_toml);
      const core::Case c = core::LoadCase(file);
      pc.input_hash =
          Fnv1aHex(fmt::format("tpn {}\nanalysis {}\npreset {}\n{}", tpn_version,
                               CaseAnalysisName(spec.analysis), spec.preset, HashedText(c)));
    } catch (const core::InputError& e) {
      core::InputErrorInfo info = e.info();
      info.file = spec.file.string();
      info.line = 0;
      info.problem =
          fmt::format("case {} ({}) is not a valid case: {}", pc.id, pc.label, e.info().problem);
      throw core::InputError(info);
    }
    // The same inputs from two designs: one case, with the factors of both.
    bool merged = false;
    for (PlannedCase& other : plan.cases)
      if (other.input_hash == pc.input_hash) {
        for (const auto& kv : pc.factors) {
          bool has = false;
          for (const auto& o : other.factors) has = has || o.first == kv.first;
          if (!has) {
            other.factors.push_back(kv);
            other.label +=
                ", " + kv.first.substr(kv.first.find('.') + 1) + " = " + kv.second.Label();
          }
        }
        other.case_toml = CaseText(spec, base, other.id, other.factors, other.label);
        merged = true;
      }
    if (merged) continue;
    pc.id = fmt::format("c{:03d}", plan.cases.size() + 1);
    if (pc.id != file.stem().string()) {  // renumbered after a merge: rewrite its name
      pc.case_toml = CaseText(spec, base, pc.id, pc.factors, pc.label);
    }
    plan.cases.push_back(std::move(pc));
  }
  for (const PlannedCase& pc : plan.cases)
    for (const auto& kv : pc.factors)
      if (std::find(plan.factor_keys.begin(), plan.factor_keys.end(), kv.first) ==
          plan.factor_keys.end())
        plan.factor_keys.push_back(kv.first);
  return plan;
}

}  // namespace tpn::studies
