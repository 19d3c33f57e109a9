// The measured-footprint reader: Table 3.4 as shipped, and one clear message per bad file.
#include "calibrate/measured_footprints.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "core/error.hpp"

namespace tpn::calibrate {
namespace {

namespace fs = std::filesystem;

fs::path Write(const std::string& name, const std::string& text) {
  const fs::path p = fs::temp_directory_path() / ("tpn_footprints_" + name + ".csv");
  std::ofstream(p) << text;
  return p;
}

// The message of the InputError that reading `text` throws ("" if none).
std::string ErrorOf(const std::string& name, const std::string& text) {
  try {
    (void)ReadMeasuredFootprints(Write(name, text));
  } catch (const core::InputError& e) {
    return e.what();
  }
  return "";
}

TEST(MeasuredFootprints, TableThreeFourAsShippedInAscendingLoadOrder) {
  // Thesis Table 3.4 (Andrén and Jolkin 2003): 1980 N 110 × 75 mm, 7800 mm²; 2920 N 130 × 90,
  // 11000; 3980 N 162 × 99, 14000. Exact: the file holds these numbers.
  const auto f = ReadMeasuredFootprints(fs::path(TPN_SOURCE_DIR) /
                                        "data/measurements/footprints_table_3_4.csv");
  ASSERT_EQ(f.size(), 3u);
  EXPECT_EQ(f[0].load_N, 1980.0);
  EXPECT_DOUBLE_EQ(f[0].length_m, 0.110);
  EXPECT_DOUBLE_EQ(f[1].width_m, 0.090);
  EXPECT_DOUBLE_EQ(f[2].area_m2, 14000e-6);
}

TEST(MeasuredFootprints, RowsAreSortedByLoad) {
  const auto f = ReadMeasuredFootprints(Write(
      "unsorted", "load_N,length_mm,width_mm,area_mm2\n3000,150,90,10000\n1000,90,70,5000\n"));
  ASSERT_EQ(f.size(), 2u);
  EXPECT_EQ(f[0].load_N, 1000.0);
  EXPECT_EQ(f[1].load_N, 3000.0);
}

TEST(MeasuredFootprints, BadFilesNameTheFileLineColumnAndValue) {
  const std::string header = "load_N,length_mm,width_mm,area_mm2\n";
  std::string m = ErrorOf("missing_column", "load_N,length_mm,area_mm2\n1000,90,5000\n");
  EXPECT_NE(m.find("width_mm"), std::string::npos) << m;
  EXPECT_NE(m.find("tpn_footprints_missing_column.csv"), std::string::npos) << m;

  m = ErrorOf("negative", header + "1000,-90,70,5000\n");
  EXPECT_NE(m.find("length_mm"), std::string::npos) << m;
  EXPECT_NE(m.find(":2:"), std::string::npos) << m;  // line 2
  EXPECT_NE(m.find("-90"), std::string::npos) << m;

  m = ErrorOf("text", header + "1000,90,seventy,5000\n");
  EXPECT_NE(m.find("seventy"), std::string::npos) << m;

  m = ErrorOf("duplicate", header + "1000,90,70,5000\n1000,95,72,5200\n");
  EXPECT_NE(m.find("the same load twice"), std::string::npos) << m;
  EXPECT_NE(m.find(":3:"), std::string::npos) << m;

  m = ErrorOf("too_large", header + "1000,90,70,7000\n");  // 7000 > 90 × 70 = 6300
  EXPECT_NE(m.find("larger than length × width"), std::string::npos) << m;

  m = ErrorOf("empty", header);
  EXPECT_NE(m.find("no footprints"), std::string::npos) << m;

  m = ErrorOf("nan", header + "1000,nan,70,5000\n");
  EXPECT_NE(m.find("out of range"), std::string::npos) << m;

  try {
    (void)ReadMeasuredFootprints("/nonexistent/footprints.csv");
    ADD_FAILURE() << "a missing file was read";
  } catch (const core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/footprints.csv"), std::string::npos);
  }
}

}  // namespace
}  // namespace tpn::calibrate
