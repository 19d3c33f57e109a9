#include "core/config.hpp"

#include <fmt/format.h>

#include <toml++/toml.h>
#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/error.hpp"

namespace tpn::core {
namespace {

std::size_t EditDistance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      const bool same = std::tolower(a[i - 1]) == std::tolower(b[j - 1]);
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (same ? 0 : 1)});
      diagonal = up;
    }
  }
  return row[b.size()];
}

// "speed_kmh" → "speed": the part before a unit suffix.
std::string Stem(const std::string& key) {
  const auto pos = key.rfind('_');
  return pos == std::string::npos ? key : key.substr(0, pos);
}

std::string ValueText(const toml::node& node) {
  if (node.is_table()) return "(a table)";
  if (node.is_array()) return "(an array)";
  if (const auto* s = node.as_string()) return FormatConfigValue(ConfigValue{s->get()});
  std::ostringstream os;
  node.visit([&](const auto& value) { os << value; });
  return os.str();
}

int LineOf(const toml::source_region& region) {
  return static_cast<int>(region.begin.line);
}

std::string TypeName(ValueType type) {
  switch (type) {
    case ValueType::kReal:
      return "a number";
    case ValueType::kInteger:
      return "a whole number";
    case ValueType::kBoolean:
      return "true or false";
    case ValueType::kString:
    case ValueType::kChoice:
      return "a string";
  }
  return "";
}

// Reads one TOML value as the key's type, or throws naming what was expected.
ConfigValue ConvertValue(const toml::node& node, const KeySpec& spec, InputErrorInfo info) {
  info.value = ValueText(node);
  auto wrong_type = [&] {
    info.problem = "wrong type";
    info.accepted = TypeName(spec.type) + (spec.type == ValueType::kChoice ? ": " : "");
    if (spec.type == ValueType::kChoice)
      info.accepted += spec.AcceptedText();
    else if (spec.min || spec.max)
      info.accepted += ", " + spec.AcceptedText();
    return InputError(info);
  };
  auto check_range = [&](double x) {
    if (!std::isfinite(x) || (spec.min && x < *spec.min) || (spec.max && x > *spec.max)) {
      info.problem = "out of range";
      info.accepted = spec.AcceptedText();
      throw InputError(info);
    }
  };
  switch (spec.type) {
    case ValueType::kReal: {
      double x = 0;
      if (const auto* i = node.as_integer())
        x = static_cast<double>(i->get());
      else if (const auto* f = node.as_floating_point())
        x = f->get();
      else
        throw wrong_type();
      check_range(x);
      return x;
    }
    case ValueType::kInteger: {
      const auto* i = node.as_integer();
      if (!i) throw wrong_type();
      check_range(static_cast<double>(i->get()));
      return static_cast<std::int64_t>(i->get());
    }
    case ValueType::kBoolean: {
      const auto* b = node.as_boolean();
      if (!b) throw wrong_type();
      return b->get();
    }
    case ValueType::kString: {
      const auto* s = node.as_string();
      if (!s) throw wrong_type();
      return s->get();
    }
    case ValueType::kChoice: {
      const auto* s = node.as_string();
      if (!s) throw wrong_type();
      if (std::find(spec.choices.begin(), spec.choices.end(), s->get()) == spec.choices.end()) {
        info.problem = "not one of the accepted choices";
        info.accepted = spec.AcceptedText();
        const auto close = ClosestName(s->get(), spec.choices);
        if (!close.empty()) info.hint = fmt::format("did you mean \"{}\"?", close);
        throw InputError(info);
      }
      return s->get();
    }
  }
  return {};
}

struct Reader {
  std::filesystem::path file;
  DocumentSchema& schema;
  DocumentSource source;

  [[nodiscard]] InputErrorInfo Info(int line, std::string key) const {
    InputErrorInfo info;
    info.file = file.string();
    info.line = line;
    info.key = std::move(key);
    return info;
  }

  [[nodiscard]] std::vector<std::string> SectionNames() const {
    std::vector<std::string> names;
    for (const auto& s : schema.sections) names.push_back(s.name);
    return names;
  }

  // Reads the keys of one table into a binding; `prefix` is the dotted name used in messages.
  void ReadKeys(const toml::table& table, SectionBinding& binding, const std::string& prefix) {
    const auto& keys = binding.Keys();
    std::vector<std::string> names;
    for (const auto& k : keys) names.push_back(k.key);
    for (auto&& [key, node] : table) {
      const std::string name(key.str());
      const auto it = std::find(names.begin(), names.end(), name);
      auto info = Info(LineOf(key.source()), prefix + "." + name);
      if (it == names.end()) {
        info.value = ValueText(node);
        info.problem = fmt::format("unknown key in [{}]", prefix);
        info.accepted = "the keys of [" + prefix + "] listed by `tpn check --schema`";
        const auto close = ClosestName(name, names);
        if (!close.empty()) {
          const auto& spec = keys[static_cast<std::size_t>(
              std::find(names.begin(), names.end(), close) - names.begin())];
          const bool unit = Stem(close) == Stem(name) || Stem(close) == name;
          info.hint = unit && !spec.unit.empty()
                          ? fmt::format("did you mean '{}' (in {})?", close, spec.unit)
                          : fmt::format("did you mean '{}'?", close);
          if (unit && !spec.unit.empty()) info.problem += " (wrong unit?)";
        }
        throw InputError(info);
      }
      const auto index = static_cast<std::size_t>(it - names.begin());
      binding.Set(index, ConvertValue(node, keys[index], info));
      source.lines[prefix + "." + name] = info.line;
    }
    CheckApplicability(binding, prefix, LineOf(table.source()));
  }

  // Keys given where they mean nothing, and required keys missing, once all keys are read.
  void CheckApplicability(const SectionBinding& binding, const std::string& prefix,
                          int section_line) const {
    const auto& keys = binding.Keys();
    for (std::size_t i = 0; i < keys.size(); ++i) {
      const std::string dotted = prefix + "." + keys[i].key;
      const bool given = source.Given(dotted);
      const bool applies = binding.Applies(i);
      if (given && !applies) {
        auto info = Info(source.LineOf(dotted), dotted);
        info.value = FormatConfigValue(*binding.Get(i));
        info.problem = "this key only applies when " + keys[i].applies_when;
        info.accepted = "remove the key, or set " + keys[i].applies_when;
        throw InputError(info);
      }
      if (!given && applies && keys[i].required) {
        auto info = Info(section_line, dotted);
        info.problem = "required key missing";
        info.accepted = keys[i].AcceptedText() + " (" + keys[i].doc + ")";
        throw InputError(info);
      }
    }
  }

  SectionSpec* Find(const std::string& name) {
    for (auto& s : schema.sections)
      if (s.name == name) return &s;
    return nullptr;
  }

  [[nodiscard]] bool IsPrefixOfSection(const std::string& name) const {
    return std::any_of(schema.sections.begin(), schema.sections.end(),
                       [&](const SectionSpec& s) { return s.name.rfind(name + ".", 0) == 0; });
  }

  void ReadArray(const toml::node& node, SectionSpec& spec, int line) {
    const auto* array = node.as_array();
    if (!array || !array->is_array_of_tables()) {
      auto info = Info(line, spec.name);
      info.value = ValueText(node);
      info.problem = "must be an array of tables";
      info.accepted = fmt::format("one [[{}]] block per element", spec.name);
      throw InputError(info);
    }
    for (std::size_t i = 0; i < array->size(); ++i) {
      const auto& element = *array->get(i)->as_table();
      auto binding = spec.append();
      const std::string prefix = fmt::format("{}[{}]", spec.name, i);
      source.lines[prefix] = LineOf(element.source());
      ReadKeys(element, *binding, prefix);
    }
  }

  void ReadTable(const toml::table& table, const std::string& path) {
    for (auto&& [key, node] : table) {
      const std::string name =
          path.empty() ? std::string(key.str()) : path + "." + std::string(key.str());
      const int line = LineOf(key.source());
      if (SectionSpec* spec = Find(name)) {
        source.lines[name] = line;
        if (spec->IsArray()) {
          ReadArray(node, *spec, line);
        } else if (const auto* t = node.as_table()) {
          ReadKeys(*t, *spec->binding, name);
        } else {
          auto info = Info(line, name);
          info.value = ValueText(node);
          info.problem = "must be a section";
          info.accepted = fmt::format("a [{}] table", name);
          throw InputError(info);
        }
      } else if (node.is_table() && IsPrefixOfSection(name)) {
        ReadTable(*node.as_table(), name);
      } else {
        auto info = Info(line, name);
        info.value = ValueText(node);
        info.problem = node.is_table() || node.is_array_of_tables() ? "unknown section"
                                                                    : "a key outside any section";
        info.accepted = "the sections of a " + schema.kind + ": " +
                        fmt::format("{}", fmt::join(SectionNames(), ", "));
        const auto close = ClosestName(name, SectionNames());
        if (!close.empty()) info.hint = fmt::format("did you mean [{}]?", close);
        throw InputError(info);
      }
    }
  }

  void CheckRequiredSections() const {
    for (const auto& s : schema.sections) {
      if (s.required && !source.Given(s.name)) {
        auto info = Info(1, s.name);
        info.problem = fmt::format("required section [{}] missing", s.name);
        info.accepted = s.doc;
        throw InputError(info);
      }
      // Omitted plain sections still owe their required keys.
      if (!s.IsArray() && !source.Given(s.name)) CheckApplicability(*s.binding, s.name, 1);
    }
  }
};

}  // namespace

std::string KeySpec::AcceptedText() const {
  switch (type) {
    case ValueType::kBoolean:
      return "true or false";
    case ValueType::kString:
      return "a string";
    case ValueType::kChoice: {
      std::string out = "one of ";
      for (std::size_t i = 0; i < choices.size(); ++i)
        out += (i ? ", \"" : "\"") + choices[i] + "\"";
      return out;
    }
    case ValueType::kReal:
    case ValueType::kInteger: {
      const std::string u = unit.empty() ? "" : " " + unit;
      const std::string kind = type == ValueType::kInteger ? "a whole number " : "";
      if (min && max) return fmt::format("{}{:g} to {:g}{}", kind, *min, *max, u);
      if (min) return fmt::format("{}at least {:g}{}", kind, *min, u);
      if (max) return fmt::format("{}at most {:g}{}", kind, *max, u);
      return type == ValueType::kInteger ? "a whole number" : "a number" + u;
    }
  }
  return "";
}

std::string FormatConfigValue(const ConfigValue& value) {
  return std::visit(
      [](const auto& v) -> std::string {
        using V = std::decay_t<decltype(v)>;
        if constexpr (std::is_same_v<V, bool>)
          return v ? "true" : "false";
        else if constexpr (std::is_same_v<V, std::int64_t>)
          return fmt::format("{}", v);
        else if constexpr (std::is_same_v<V, double>) {
          // Shortest text that reads back to the same double, always with a decimal point or
          // exponent so TOML keeps it a float.
          std::string s = fmt::format("{}", v);
          if (s.find_first_of(".eEn") == std::string::npos) s += ".0";
          return s;
        } else {
          std::string quoted = "\"";
          for (const char c : v)
            quoted += (c == '"' || c == '\\') ? std::string{'\\', c} : std::string{c};
          return quoted + "\"";
        }
      },
      value);
}

SectionSpec PlainSection(std::string name, std::string doc, std::unique_ptr<SectionBinding> binding,
                         bool required) {
  SectionSpec s;
  s.name = std::move(name);
  s.doc = std::move(doc);
  s.binding = std::move(binding);
  s.required = required;
  return s;
}

std::optional<std::string> FirstBadValue(const SectionBinding& binding,
                                         const std::string& section) {
  const auto& keys = binding.Keys();
  for (std::size_t i = 0; i < keys.size(); ++i) {
    if (!binding.Applies(i)) continue;
    const auto value = binding.Get(i);
    if (!value) continue;
    const auto& spec = keys[i];
    bool bad = false;
    if (const auto* x = std::get_if<double>(&*value))
      bad = !std::isfinite(*x) || (spec.min && *x < *spec.min) || (spec.max && *x > *spec.max);
    if (const auto* n = std::get_if<std::int64_t>(&*value))
      bad = (spec.min && double(*n) < *spec.min) || (spec.max && double(*n) > *spec.max);
    if (bad)
      return fmt::format("{}.{} = {}: out of range; accepted: {}", section, spec.key,
                         FormatConfigValue(*value), spec.AcceptedText());
  }
  return std::nullopt;
}

int DocumentSource::LineOf(const std::string& dotted) const {
  const auto it = lines.find(dotted);
  return it == lines.end() ? 0 : it->second;
}

std::string ClosestName(const std::string& given, const std::vector<std::string>& known) {
  for (const auto& k : known)  // a known key with the same stem: most likely a wrong unit
    if (Stem(k) == given || (Stem(k) == Stem(given) && Stem(given) != given)) return k;
  std::string best;
  std::size_t best_distance = std::max<std::size_t>(2, given.size() / 3) + 1;
  for (const auto& k : known) {
    const auto d = EditDistance(given, k);
    if (d < best_distance) best_distance = d, best = k;
  }
  return best;
}

std::string RegularFileProblem(const std::filesystem::path& path) {
  std::error_code ec;
  const std::filesystem::file_status status = std::filesystem::status(path, ec);
  if (status.type() == std::filesystem::file_type::not_found) return "file not found";
  if (ec) return ec.message();
  if (status.type() != std::filesystem::file_type::regular) return "not a regular file";
  return "";
}

DocumentSource ReadDocument(const std::filesystem::path& file, DocumentSchema& schema) {
  Reader reader{file, schema, {file, {}}};
  if (const std::string problem = RegularFileProblem(file); !problem.empty()) {
    InputErrorInfo info;
    info.file = file.string();
    info.problem = problem;
    info.accepted = "a readable " + schema.kind + " (TOML)";
    throw InputError(info);
  }
  toml::table root;
  try {
    root = toml::parse_file(file.string());
  } catch (const toml::parse_error& e) {
    auto info = reader.Info(static_cast<int>(e.source().begin.line), "");
    info.problem = fmt::format("malformed TOML: {}", e.description());
    info.accepted = "TOML 1.0 (https://toml.io)";
    throw InputError(info);
  }
  reader.ReadTable(root, "");
  reader.CheckRequiredSections();
  return reader.source;
}

}  // namespace tpn::core
