#include "io/csv_table.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <charconv>
#include <system_error>

#include "core/error.hpp"
#include "io/file_bytes.hpp"

namespace tpn::io {
namespace {

// A field or header short enough to quote in a one-line message.
std::string Shorten(std::string_view text) {
  constexpr std::size_t kMax = 60;
  return text.size() <= kMax ? std::string(text) : std::string(text.substr(0, kMax)) + "...";
}

// Splits RFC 4180 text into records of fields, with the 1-based line each record starts on.
// A quoted field may hold commas, doubled quotes and line ends; outside quotes, CR before LF is
// dropped. Empty lines give no record.
class RecordSplitter {
 public:
  RecordSplitter(std::string_view text, const std::string& file, std::string_view accepted)
      : rest_(text), file_(file), accepted_(accepted) {
    if (rest_.starts_with("\xEF\xBB\xBF")) rest_.remove_prefix(3);  // UTF-8 byte-order mark
  }

  // The next non-empty record, or false at the end of the text.
  bool Next(std::vector<std::string>& fields, int& first_line) {
    while (!rest_.empty()) {
      fields.assign(1, std::string());
      first_line = line_;
      bool quoted = false;
      std::size_t i = 0;
      for (; i < rest_.size(); ++i) {
        const char c = rest_[i];
        if (quoted) {
          if (c == '"' && i + 1 < rest_.size() && rest_[i + 1] == '"') {
            fields.back() += '"';
            ++i;
          } else if (c == '"') {
            quoted = false;
          } else {
            if (c == '\n') ++line_;
            fields.back() += c;
          }
        } else if (c == '"') {
          quoted = true;
        } else if (c == ',') {
          fields.emplace_back();
        } else if (c == '\n') {
          break;
        } else if (c != '\r') {
          fields.back() += c;
        }
      }
      if (quoted) {
        throw core::InputError(
            {.file = file_,
             .line = first_line,
             .problem = "a quoted field is not closed before the end of the file",
             .accepted = std::string(accepted_)});
      }
      rest_.remove_prefix(std::min(i + 1, rest_.size()));
      ++line_;
      if (fields.size() > 1 || !fields.front().empty()) return true;
    }
    return false;
  }

 private:
  std::string_view rest_;
  const std::string& file_;
  std::string_view accepted_;
  int line_ = 1;
};

}  // namespace

bool CsvTable::HasColumn(std::string_view name) const {
  return std::find(header.begin(), header.end(), name) != header.end();
}

std::size_t CsvTable::Column(std::string_view name) const {
  const auto it = std::find(header.begin(), header.end(), name);
  if (it != header.end()) return static_cast<std::size_t>(it - header.begin());
  throw core::InputError(
      {.file = file,
       .line = 1,
       .key = std::string(name),
       .problem = fmt::format("missing column (the header is '{}')",
                              Shorten(fmt::format("{}", fmt::join(header, ",")))),
       .accepted = accepted});
}

double CsvTable::Number(std::size_t row, std::size_t column) const {
  const std::string& text = rows.at(row).at(column);
  double value = 0.0;
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, value);
  if (ec == std::errc() && ptr == end && !text.empty()) return value;
  throw core::InputError(
      {.file = file,
       .line = lines.at(row),
       .key = header.at(column),
       .value = fmt::format("'{}'", Shorten(text)),
       .problem = ec == std::errc::result_out_of_range ? "number out of range" : "not a number",
       .accepted = accepted});
}

std::vector<double> CsvTable::Numbers(std::string_view name) const {
  const std::size_t column = Column(name);
  std::vector<double> values;
  values.reserve(rows.size());
  for (std::size_t r = 0; r < rows.size(); ++r) values.push_back(Number(r, column));
  return values;
}

CsvTable ReadCsvTable(const std::filesystem::path& path, std::string_view accepted) {
  CsvTable table;
  table.file = path.string();
  table.accepted = std::string(accepted);
  const FileBytes bytes(path, accepted);
  RecordSplitter splitter(bytes.view(), table.file, accepted);
  int line = 0;
  if (!splitter.Next(table.header, line)) {
    throw core::InputError(
        {.file = table.file, .problem = "is empty (no header line)", .accepted = table.accepted});
  }
  std::vector<std::string> fields;
  while (splitter.Next(fields, line)) {
    if (fields.size() != table.header.size()) {
      throw core::InputError({.file = table.file,
                              .line = line,
                              .problem = fmt::format("{} fields where the header has {}",
                                                     fields.size(), table.header.size()),
                              .accepted = table.accepted});
    }
    table.rows.push_back(std::move(fields));
    table.lines.push_back(line);
  }
  return table;
}

}  // namespace tpn::io
