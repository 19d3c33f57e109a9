// Strict reading of TOML config files (case files, tire files) against a schema of sections.
// Any unknown section or key (with a "did you mean" suggestion), wrong type, value out of range,
// key given where it does not apply, or missing required key ends with ONE InputError naming the
// file, the line, the dotted key, the value given and what is accepted.
#pragma once

#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/schema.hpp"

namespace tpn::core {

// A [section] or an [[array]] of tables. Dotted names ("materials.tread") are nested tables.
struct SectionSpec {
  std::string name;
  std::string doc;
  // A plain section: the struct its keys are written into (present even when the file omits
  // the section, so that defaults apply).
  std::unique_ptr<SectionBinding> binding;
  // An array of tables: called once per element to append a new element and bind to it.
  // `prototype` binds a default element, for documentation and printing.
  std::function<std::unique_ptr<SectionBinding>()> append;
  std::function<std::unique_ptr<SectionBinding>(std::size_t element)> element;
  std::function<std::size_t()> size;
  std::unique_ptr<SectionBinding> prototype;
  bool required = false;

  [[nodiscard]] bool IsArray() const { return static_cast<bool>(append); }
};

// A plain [section] bound to `binding`.
SectionSpec PlainSection(std::string name, std::string doc, std::unique_ptr<SectionBinding> binding,
                         bool required = false);

// An [[array]] of tables whose elements are the items of `items`, each bound with `keys()` (a
// function returning the key bindings of T). `items` must outlive the schema.
template <class T, class KeysFn>
SectionSpec ArraySection(std::string name, std::string doc, std::vector<T>* items, KeysFn keys) {
  SectionSpec s;
  s.name = std::move(name);
  s.doc = std::move(doc);
  s.append = [items, keys] {
    items->emplace_back();
    return MakeSection(&items->back(), keys());
  };
  s.element = [items, keys](std::size_t i) { return MakeSection(&(*items)[i], keys()); };
  s.size = [items] { return items->size(); };
  static T prototype{};  // never written: only documents the defaults of an element
  s.prototype = MakeSection(&prototype, keys());
  return s;
}

struct DocumentSchema {
  std::string kind;  // "case file", "tire file": used in messages and headings
  std::vector<SectionSpec> sections;
};

// Where things were found in the file: dotted key (or section name, or "array[i].key") → line.
struct DocumentSource {
  std::filesystem::path file;
  std::map<std::string, int> lines;
  [[nodiscard]] int LineOf(const std::string& dotted) const;
  [[nodiscard]] bool Given(const std::string& dotted) const { return lines.contains(dotted); }
};

// Parses `file` and writes every key into the bound structs. Throws InputError.
DocumentSource ReadDocument(const std::filesystem::path& file, DocumentSchema& schema);

// What keeps `path` from being read as a file: "" when it is a regular file, else "file not
// found", "not a regular file" or the system's reason ("File name too long"). Never throws: the
// throwing std::filesystem queries turn a name the system refuses into an internal error, where
// it is the user's bad input (found by fuzzing, issue 9).
std::string RegularFileProblem(const std::filesystem::path& path);

// The document with every key resolved: given values and defaults, each with its unit, as valid
// TOML that reads back to the same result.
std::string FormatResolved(const DocumentSchema& schema, const DocumentSource& source);

// A Markdown reference of every section and key: type, unit, default, accepted values, doc.
std::string SchemaMarkdown(const DocumentSchema& schema);

// The first value of `binding` (among the keys that apply) outside its range or choices, as
// "section.key = value: problem; accepted: …"; nullopt when all are acceptable.
std::optional<std::string> FirstBadValue(const SectionBinding& binding, const std::string& section);

// The known name closest to `given` (edit distance, unit-suffix aware), or empty if none is close.
std::string ClosestName(const std::string& given, const std::vector<std::string>& known);

}  // namespace tpn::core
