// ReadCsvTable: what FormatCsv writes reads back field for field (quotes, doubled quotes, commas
// and line ends inside quotes, CRLF); numbers parse strictly, with nan and ±inf; every rejection
// names the file, the line and the column.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "io/csv_table.hpp"
#include "io/csv_writer.hpp"
#include "io_test_support.hpp"

namespace tpn::io {
namespace {

using CsvTableTest = testing::ScratchDir;
using testing::ExpectInputError;

constexpr const char* kAccepted = "a test table";

TEST_F(CsvTableTest, ReadsBackWhatFormatCsvWrites) {
  const std::vector<std::string> header = {"microphone", "band_Hz", "artefact"};
  const std::vector<std::vector<std::string>> rows = {{"cpx_rear", "250", "element passing ×1"},
                                                      {"a, \"quoted\" name", "500", "two; tones"},
                                                      {" padded ", "630", ""},
                                                      {"line\nbreak", "800", "x"}};
  const auto path = Write("t.csv", FormatCsv(header, rows));
  const CsvTable t = ReadCsvTable(path, kAccepted);
  EXPECT_EQ(t.header, header);
  EXPECT_EQ(t.rows, rows);
  EXPECT_EQ(t.lines, (std::vector<int>{2, 3, 4, 5}));
  EXPECT_TRUE(t.HasColumn("artefact"));
  EXPECT_FALSE(t.HasColumn("level_dBA"));
  EXPECT_EQ(t.Column("band_Hz"), 1u);
  EXPECT_EQ(t.Numbers("band_Hz"), (std::vector<double>{250, 500, 630, 800}));
}

TEST_F(CsvTableTest, AcceptsCrlfABomAndBlankLines) {
  const auto path =
      Write("t.csv", "\xEF\xBB\xBFx_m,spl_dB\r\n\r\n0.1,nan\r\n0.2,-inf\r\n0.3,1e2\r\n");
  const CsvTable t = ReadCsvTable(path, kAccepted);
  EXPECT_EQ(t.header, (std::vector<std::string>{"x_m", "spl_dB"}));
  ASSERT_EQ(t.rows.size(), 3u);
  EXPECT_EQ(t.lines, (std::vector<int>{3, 4, 5}));
  const std::vector<double> spl = t.Numbers("spl_dB");
  EXPECT_TRUE(std::isnan(spl[0]));
  EXPECT_EQ(spl[1], -INFINITY);
  EXPECT_EQ(spl[2], 100.0);
}

TEST_F(CsvTableTest, RejectionsNameFileLineColumnAndWhatIsAccepted) {
  const auto bad_number = Write("n.csv", "t_s,Fz_N\n0.1,3000\n0.2,30O0\n");
  ExpectInputError([&] { (void)ReadCsvTable(bad_number, kAccepted).Numbers("Fz_N"); },
                   {"n.csv:3: key 'Fz_N' = '30O0': not a number; accepted: a test table"});
  const auto partial = Write("p.csv", "t_s\n1.5x\n");
  ExpectInputError([&] { (void)ReadCsvTable(partial, kAccepted).Numbers("t_s"); },
                   {"p.csv:2", "'1.5x': not a number"});
  const auto huge = Write("h.csv", "t_s\n1e999\n");
  ExpectInputError([&] { (void)ReadCsvTable(huge, kAccepted).Numbers("t_s"); },
                   {"h.csv:2", "number out of range"});
  const auto missing_column = Write("c.csv", "t_s,Fx_N\n0,1\n");
  ExpectInputError([&] { (void)ReadCsvTable(missing_column, kAccepted).Column("Fz_N"); },
                   {"c.csv:1: key 'Fz_N': missing column (the header is 't_s,Fx_N')"});
  const auto short_row = Write("s.csv", "a,b,c\n1,2,3\n4,5\n");
  ExpectInputError([&] { (void)ReadCsvTable(short_row, kAccepted); },
                   {"s.csv:3: 2 fields where the header has 3"});
  const auto open_quote = Write("q.csv", "a,b\n1,\"two\n3,4\n");
  ExpectInputError([&] { (void)ReadCsvTable(open_quote, kAccepted); },
                   {"q.csv:2: a quoted field is not closed"});
  const auto empty = Write("e.csv", "\n\n");
  ExpectInputError([&] { (void)ReadCsvTable(empty, kAccepted); },
                   {"e.csv: is empty (no header line); accepted: a test table"});
  ExpectInputError([&] { (void)ReadCsvTable(Path("absent.csv"), kAccepted); },
                   {"absent.csv: cannot read (No such file or directory)"});
}

}  // namespace
}  // namespace tpn::io
