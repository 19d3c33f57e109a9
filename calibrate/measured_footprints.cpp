#include "calibrate/measured_footprints.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "core/error.hpp"
#include "io/csv_table.hpp"

namespace tpn::calibrate {
namespace {

constexpr const char* kAccepted =
    "a CSV with columns load_N, length_mm, width_mm, area_mm2 (one row per load), e.g. "
    "data/measurements/footprints_table_3_4.csv";

core::InputError RowError(const io::CsvTable& table, std::size_t row, std::string key, double value,
                          std::string problem, std::string accepted) {
  core::InputErrorInfo info =
      core::ValueError(std::move(key), value, std::move(problem), std::move(accepted));
  info.file = table.file;
  info.line = table.lines[row];
  return core::InputError(info);
}

double Positive(const io::CsvTable& table, std::size_t row, std::string_view column, double upper,
                std::string_view unit) {
  const double v = table.Number(row, table.Column(column));
  if (!(std::isfinite(v) && v > 0.0 && v <= upper)) {
    throw RowError(table, row, std::string(column), v, "out of range",
                   fmt::format("0 < {} ≤ {:g} {}", column, upper, unit));
  }
  return v;
}

}  // namespace

std::vector<MeasuredFootprint> ReadMeasuredFootprints(const std::filesystem::path& path) {
  const io::CsvTable table = io::ReadCsvTable(path, kAccepted);
  for (const char* column : {"load_N", "length_mm", "width_mm", "area_mm2"}) {
    (void)table.Column(column);  // names the missing column before any row is read
  }
  if (table.rows.empty()) {
    core::InputErrorInfo info;
    info.file = table.file;
    info.problem = "no footprints (the header only)";
    info.accepted = kAccepted;
    throw core::InputError(info);
  }
  std::vector<MeasuredFootprint> out;
  for (std::size_t r = 0; r < table.rows.size(); ++r) {
    MeasuredFootprint f;
    f.load_N = Positive(table, r, "load_N", 20000.0, "N");
    f.length_m = Positive(table, r, "length_mm", 1000.0, "mm") * 1e-3;
    f.width_m = Positive(table, r, "width_mm", 1000.0, "mm") * 1e-3;
    const double area_mm2 = Positive(table, r, "area_mm2", 1e6, "mm²");
    f.area_m2 = area_mm2 * 1e-6;
    if (f.area_m2 > f.length_m * f.width_m * (1.0 + 1e-9)) {
      throw RowError(table, r, "area_mm2", area_mm2, "larger than length × width",
                     fmt::format("area ≤ length × width = {:g} mm²", f.length_m * f.width_m * 1e6));
    }
    for (const MeasuredFootprint& g : out) {
      if (g.load_N == f.load_N) {
        throw RowError(table, r, "load_N", f.load_N, "the same load twice", "one row per load");
      }
    }
    out.push_back(f);
  }
  std::sort(out.begin(), out.end(), [](const MeasuredFootprint& a, const MeasuredFootprint& b) {
    return a.load_N < b.load_N;
  });
  return out;
}

}  // namespace tpn::calibrate
