// The checkpoint archive: every value type round-trips bit for bit, and a truncated, corrupted,
// foreign or differently laid-out file is refused with a message naming the file and the key.
#include "io/archive.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>

#include "io_test_support.hpp"

namespace tpn::io {
namespace {

using testing::ExpectInputError;

constexpr const char* kKind = "test archive";

class Archive : public testing::ScratchDir {};

ArchiveWriter Sample() {
  ArchiveWriter w(kKind);
  w.PutDouble("time_s", 0.1 + 0.2);  // not a short decimal: a text format would round it
  w.PutDouble("nan", std::numeric_limits<double>::quiet_NaN());
  w.PutInt("step", -1234567890123);
  w.PutBool("two_way", true);
  w.PutString("case", std::string("a\0b", 3));
  const std::vector<double> doubles = {1.0, -0.0, 1e-300, std::numeric_limits<double>::infinity()};
  w.PutDoubles("doubles", doubles);
  const std::vector<std::int64_t> ints = {3, -4, 5};
  w.PutInts("ints", ints);
  Eigen::MatrixXd m(2, 3);
  m << 1, 2, 3, 4, 5, 6;
  w.PutMatrix("matrix", m);
  w.PutMatrix("empty", Eigen::MatrixXd(0, 4));
  w.PutVector("vector", Eigen::VectorXd::LinSpaced(5, 0.0, 1.0));
  const std::vector<Eigen::Vector3d> v = {{1, 2, 3}, {4, 5, 6}};
  w.PutVectors3("vectors", v);
  const std::vector<Eigen::Matrix3d> r = {Eigen::Matrix3d::Identity() * 0.5};
  w.PutMatrices3("rotations", r);
  return w;
}

TEST_F(Archive, EveryTypeRoundTripsBitForBit) {
  const auto path = Path("a.tpnck");
  Sample().WriteTo(path);
  ArchiveReader in(path, kKind);
  EXPECT_EQ(in.GetDouble("time_s"), 0.1 + 0.2);
  EXPECT_TRUE(std::isnan(in.GetDouble("nan")));
  EXPECT_EQ(in.GetInt("step"), -1234567890123);
  EXPECT_TRUE(in.GetBool("two_way"));
  EXPECT_EQ(in.GetString("case"), std::string("a\0b", 3));
  const std::vector<double> d = in.GetDoubles("doubles", 4);
  EXPECT_EQ(d[0], 1.0);
  EXPECT_TRUE(std::signbit(d[1]));
  EXPECT_EQ(d[2], 1e-300);
  EXPECT_EQ(d[3], std::numeric_limits<double>::infinity());
  EXPECT_EQ(in.GetInts("ints"), (std::vector<std::int64_t>{3, -4, 5}));
  const Eigen::MatrixXd m = in.GetMatrix("matrix");
  ASSERT_EQ(m.rows(), 2);
  ASSERT_EQ(m.cols(), 3);
  EXPECT_EQ(m(1, 2), 6.0);
  EXPECT_EQ(m(0, 1), 2.0);
  EXPECT_EQ(in.GetMatrix("empty").cols(), 4);
  EXPECT_EQ(in.GetVector("vector", 5)(3), 0.75);
  const auto v = in.GetVectors3("vectors", 2);
  EXPECT_EQ(v[1], Eigen::Vector3d(4, 5, 6));
  EXPECT_EQ(in.GetMatrices3("rotations").front()(2, 2), 0.5);
  EXPECT_TRUE(in.AtEnd());
}

TEST_F(Archive, TruncatedFileIsRefusedNamingTheFile) {
  const std::string bytes = Sample().Bytes();
  const auto path = Write("cut.tpnck", bytes.substr(0, bytes.size() - 100));
  ExpectInputError([&] { ArchiveReader(path, kKind); },
                   {path.string(), "truncated", "written completely"});
  const auto header_only = Write("header.tpnck", bytes.substr(0, 10));
  ExpectInputError([&] { ArchiveReader(header_only, kKind); }, {header_only.string()});
}

TEST_F(Archive, CorruptedByteIsCaughtByTheChecksum) {
  std::string bytes = Sample().Bytes();
  bytes[bytes.size() / 2] ^= 0x10;
  const auto path = Write("flipped.tpnck", bytes);
  ExpectInputError([&] { ArchiveReader(path, kKind); }, {path.string(), "checksum"});
}

TEST_F(Archive, OtherFormatVersionOrKindOrNoArchiveIsRefused) {
  std::string bytes = Sample().Bytes();
  const std::uint32_t other = kArchiveFormatVersion + 1;
  std::memcpy(bytes.data() + 8, &other, sizeof other);
  const auto path = Write("v2.tpnck", bytes);
  ExpectInputError([&] { ArchiveReader(path, kKind); },
                   {path.string(), "format version", std::to_string(other),
                    "format version " + std::to_string(kArchiveFormatVersion)});
  const auto ours = Path("ours.tpnck");
  Sample().WriteTo(ours);
  ExpectInputError([&] { ArchiveReader(ours, "tpn coupled-run checkpoint"); },
                   {"holds a test archive", "tpn coupled-run checkpoint"});
  const auto text = Write("text.tpnck", "time_s = 1\n");
  ExpectInputError([&] { ArchiveReader(text, kKind); }, {"not a tpn archive"});
  ExpectInputError([&] { ArchiveReader(Path("missing.tpnck"), kKind); }, {"missing.tpnck"});
}

TEST_F(Archive, ValueOfAnotherKeyOrTypeNamesBoth) {
  ArchiveReader in(Sample().Bytes(), "mem", kKind);
  ExpectInputError([&] { (void)in.GetInt("time_s"); },
                   {"mem", "'time_s' (a number)", "'time_s' (an integer)"});
  ArchiveReader again(Sample().Bytes(), "mem", kKind);
  ExpectInputError([&] { (void)again.GetDouble("dt_s"); }, {"found 'time_s'", "'dt_s'"});
  ArchiveReader sized(Sample().Bytes(), "mem", kKind);
  (void)sized.GetDouble("time_s");
  (void)sized.GetDouble("nan");
  (void)sized.GetInt("step");
  (void)sized.GetBool("two_way");
  (void)sized.GetString("case");
  ExpectInputError([&] { (void)sized.GetDoubles("doubles", 7); }, {"doubles", "4 entries", "7"});
}

TEST_F(Archive, ReadingPastTheLastValueIsRefused) {
  ArchiveWriter w(kKind);
  w.PutInt("only", 1);
  ArchiveReader in(w.Bytes(), "mem", kKind);
  EXPECT_EQ(in.GetInt("only"), 1);
  EXPECT_TRUE(in.AtEnd());
  ExpectInputError([&] { (void)in.GetInt("more"); }, {"more", "ends before this value"});
}

}  // namespace
}  // namespace tpn::io
