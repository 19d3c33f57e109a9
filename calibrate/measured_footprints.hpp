// Measured static footprints, the data the stiffness calibration fits (thesis §3.5, Table 3.4):
// a CSV with one row per wheel load and the columns load_N, length_mm, width_mm, area_mm2 (any
// further columns, e.g. a `source`, are ignored), as data/measurements/footprints_table_3_4.csv.
#pragma once

#include <filesystem>
#include <vector>

namespace tpn::calibrate {

struct MeasuredFootprint {
  double load_N = 0.0;
  double length_m = 0.0;  // along the direction of travel
  double width_m = 0.0;   // across it
  double area_m2 = 0.0;
};

// The footprints in `path`, in ascending load order. Throws core::InputError naming the file,
// line, column and value when the file is missing or unreadable, a column is missing, a value is
// not a positive finite number (loads up to 20 000 N, lengths and widths up to 1 000 mm), a load
// appears twice, the area exceeds length × width (no patch is larger than its bounding box), or
// the file has no rows.
std::vector<MeasuredFootprint> ReadMeasuredFootprints(const std::filesystem::path& path);

}  // namespace tpn::calibrate
