// Reading back the small CSV tables that tpn writes (io::FormatCsv: spectra.csv, forces.csv,
// footprint.csv, spl_map.csv …), e.g. for the run report: RFC 4180 fields (quoted fields, doubled
// quotes, CRLF line ends), one header line naming the columns, and messages that name the file,
// line, column and value. Pressure records have their own, faster reader (record.hpp).
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace tpn::io {

struct CsvTable {
  std::string file;      // the path as given, for messages
  std::string accepted;  // what the file should be, for messages ("spectra.csv as tpn run …")
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;  // each with header.size() fields
  std::vector<int> lines;                      // 1-based line where each row starts

  [[nodiscard]] bool HasColumn(std::string_view name) const;
  // The index of column `name`. Throws core::InputError (file, key = name, "missing column",
  // the header found and `accepted`) if the header does not name it.
  [[nodiscard]] std::size_t Column(std::string_view name) const;
  // rows[row][column] as a number: the whole field must parse with std::from_chars (decimal or
  // exponent form, "nan", "inf", "-inf", which tpn writes for blank and constant map points).
  // Throws core::InputError naming file, line, column and the text otherwise.
  [[nodiscard]] double Number(std::size_t row, std::size_t column) const;
  // The whole column as numbers (Number for each row).
  [[nodiscard]] std::vector<double> Numbers(std::string_view name) const;
};

// The table in `path`; blank lines are skipped, fields are kept as written (no trimming, since
// FormatCsv quotes fields with leading or trailing blanks). Throws core::InputError naming the path
// and `accepted` if the file cannot be read, has no header line, has an unterminated quoted field,
// or a row whose field count differs from the header's (naming the line and both counts).
CsvTable ReadCsvTable(const std::filesystem::path& path, std::string_view accepted);

}  // namespace tpn::io
