#include "io/archive.hpp"

#include <fmt/format.h>

#include <bit>
#include <cstring>
#include <limits>
#include <utility>

#include "core/error.hpp"
#include "io/atomic_file.hpp"
#include "io/file_bytes.hpp"

namespace tpn::io {

// Doubles and integers are stored as the host's bytes; the format is little-endian.
static_assert(std::endian::native == std::endian::little, "the archive format is little-endian");

namespace {

constexpr std::string_view kMagic = "TPNARCH\n";

// Value tags.
constexpr char kDouble = 'd';
constexpr char kInt = 'i';
constexpr char kBool = 'b';
constexpr char kString = 's';
constexpr char kDoubles = 'D';
constexpr char kInts = 'I';
constexpr char kMatrix = 'M';
constexpr char kVectors3 = 'V';
constexpr char kMatrices3 = 'R';

std::string_view TagName(char tag) {
  switch (tag) {
    case kDouble:
      return "a number";
    case kInt:
      return "an integer";
    case kBool:
      return "a flag";
    case kString:
      return "a string";
    case kDoubles:
      return "an array of numbers";
    case kInts:
      return "an array of integers";
    case kMatrix:
      return "a matrix";
    case kVectors3:
      return "an array of 3-vectors";
    case kMatrices3:
      return "an array of 3×3 matrices";
    default:
      return "an unknown value type";
  }
}

template <typename T>
void Append(std::string& out, const T& value) {
  out.append(reinterpret_cast<const char*>(&value), sizeof(T));
}

void AppendString(std::string& out, std::string_view s) {
  Append(out, static_cast<std::uint32_t>(s.size()));
  out.append(s);
}

}  // namespace

std::uint64_t Fnv1a64(std::string_view bytes) {
  std::uint64_t h = 14695981039346656037ULL;
  for (const char c : bytes) {
    h ^= static_cast<unsigned char>(c);
    h *= 1099511628211ULL;
  }
  return h;
}

// ArchiveWriter

ArchiveWriter::ArchiveWriter(std::string kind) : kind_(std::move(kind)) {}

void ArchiveWriter::Tag(char tag, std::string_view key) {
  payload_.push_back(tag);
  AppendString(payload_, key);
}

void ArchiveWriter::PutDouble(std::string_view key, double value) {
  Tag(kDouble, key);
  Append(payload_, value);
}

void ArchiveWriter::PutInt(std::string_view key, std::int64_t value) {
  Tag(kInt, key);
  Append(payload_, value);
}

void ArchiveWriter::PutBool(std::string_view key, bool value) {
  Tag(kBool, key);
  payload_.push_back(value ? '\1' : '\0');
}

void ArchiveWriter::PutString(std::string_view key, std::string_view value) {
  Tag(kString, key);
  Append(payload_, static_cast<std::uint64_t>(value.size()));
  payload_.append(value);
}

void ArchiveWriter::PutDoubles(std::string_view key, std::span<const double> values) {
  Tag(kDoubles, key);
  Append(payload_, static_cast<std::uint64_t>(values.size()));
  payload_.append(reinterpret_cast<const char*>(values.data()), values.size_bytes());
}

void ArchiveWriter::PutInts(std::string_view key, std::span<const std::int64_t> values) {
  Tag(kInts, key);
  Append(payload_, static_cast<std::uint64_t>(values.size()));
  payload_.append(reinterpret_cast<const char*>(values.data()), values.size_bytes());
}

void ArchiveWriter::PutMatrix(std::string_view key, const Eigen::MatrixXd& value) {
  Tag(kMatrix, key);
  Append(payload_, static_cast<std::uint64_t>(value.rows()));
  Append(payload_, static_cast<std::uint64_t>(value.cols()));
  payload_.append(reinterpret_cast<const char*>(value.data()),
                  static_cast<std::size_t>(value.size()) * sizeof(double));
}

void ArchiveWriter::PutVector(std::string_view key, const Eigen::VectorXd& value) {
  PutDoubles(key, std::span<const double>(value.data(), static_cast<std::size_t>(value.size())));
}

void ArchiveWriter::PutVector3(std::string_view key, const Eigen::Vector3d& value) {
  PutVectors3(key, std::span<const Eigen::Vector3d>(&value, 1));
}

void ArchiveWriter::PutVectors3(std::string_view key, std::span<const Eigen::Vector3d> values) {
  Tag(kVectors3, key);
  Append(payload_, static_cast<std::uint64_t>(values.size()));
  for (const auto& v : values) payload_.append(reinterpret_cast<const char*>(v.data()), 24);
}

void ArchiveWriter::PutMatrices3(std::string_view key, std::span<const Eigen::Matrix3d> values) {
  Tag(kMatrices3, key);
  Append(payload_, static_cast<std::uint64_t>(values.size()));
  for (const auto& m : values) payload_.append(reinterpret_cast<const char*>(m.data()), 72);
}

std::string ArchiveWriter::Bytes() const {
  std::string out(kMagic);
  Append(out, kArchiveFormatVersion);
  AppendString(out, kind_);
  Append(out, static_cast<std::uint64_t>(payload_.size()));
  out.append(payload_);
  Append(out, Fnv1a64(out));
  return out;
}

void ArchiveWriter::WriteTo(const std::filesystem::path& path) const {
  if (path.has_parent_path()) CreateOutputDirectory(path.parent_path());
  WriteFileAtomically(path, Bytes());
}

// ArchiveReader

ArchiveReader::ArchiveReader(const std::filesystem::path& path, std::string_view kind)
    : name_(path.string()) {
  const FileBytes file(path, "a " + std::string(kind) + " file");
  bytes_ = std::string(file.view());
  CheckHeader(kind);
}

ArchiveReader::ArchiveReader(std::string bytes, std::string name, std::string_view kind)
    : bytes_(std::move(bytes)), name_(std::move(name)) {
  CheckHeader(kind);
}

void ArchiveReader::Fail(std::string key, std::string problem, std::string accepted) const {
  core::InputErrorInfo info;
  info.file = name_;
  info.key = std::move(key);
  info.problem = std::move(problem);
  info.accepted = std::move(accepted);
  throw core::InputError(info);
}

void ArchiveReader::CheckHeader(std::string_view kind) {
  const std::string accepted =
      fmt::format("a {} of format version {}", kind, kArchiveFormatVersion);
  if (bytes_.size() < kMagic.size() || std::string_view(bytes_).substr(0, kMagic.size()) != kMagic)
    Fail("", "not a tpn archive (no TPNARCH header)", accepted);
  position_ = kMagic.size();
  payload_end_ = bytes_.size();  // for the header's reads, bounded by the file
  std::uint32_t version = 0;
  Raw(&version, sizeof version, "format version");
  if (version != kArchiveFormatVersion)
    Fail("format version", fmt::format("format version {} (written by another tpn)", version),
         accepted);
  std::uint32_t kind_size = 0;
  Raw(&kind_size, sizeof kind_size, "kind");
  if (kind_size > bytes_.size() - position_) Fail("kind", "truncated file", accepted);
  const std::string found = bytes_.substr(position_, kind_size);
  position_ += kind_size;
  if (found != kind) Fail("kind", fmt::format("holds a {}", found), accepted);
  std::uint64_t payload = 0;
  Raw(&payload, sizeof payload, "payload length");
  const std::size_t expected = position_ + payload + sizeof(std::uint64_t);
  if (payload > bytes_.size() || expected != bytes_.size())
    Fail("",
         fmt::format("truncated or padded: {} bytes, the header announces {}", bytes_.size(),
                     position_ + payload + sizeof(std::uint64_t)),
         accepted + " written completely");
  std::uint64_t checksum = 0;
  std::memcpy(&checksum, bytes_.data() + bytes_.size() - sizeof checksum, sizeof checksum);
  if (checksum != Fnv1a64(std::string_view(bytes_).substr(0, bytes_.size() - sizeof checksum)))
    Fail("", "corrupted (checksum mismatch)", accepted + " with an intact checksum");
  payload_end_ = position_ + payload;
}

void ArchiveReader::Raw(void* out, std::size_t bytes, std::string_view key) {
  if (bytes == 0) return;  // an empty array's data() may be null
  if (bytes > payload_end_ - position_)
    Fail(std::string(key), "ends before this value", "a complete archive");
  std::memcpy(out, bytes_.data() + position_, bytes);
  position_ += bytes;
}

void ArchiveReader::Expect(char tag, std::string_view key) {
  if (position_ >= payload_end_)
    Fail(std::string(key), "ends before this value", "an archive of this tpn's layout");
  const char found = bytes_[position_++];
  std::uint32_t size = 0;
  Raw(&size, sizeof size, key);
  if (size > payload_end_ - position_)
    Fail(std::string(key), "ends in a key", "a complete archive");
  const std::string_view found_key(bytes_.data() + position_, size);
  position_ += size;
  if (found_key != key || found != tag)
    Fail(std::string(key),
         fmt::format("found '{}' ({}) where '{}' ({}) belongs: the archive has another layout",
                     found_key, TagName(found), key, TagName(tag)),
         "an archive of this tpn's layout");
}

std::uint64_t ArchiveReader::Count(std::string_view key, std::size_t item_bytes) {
  std::uint64_t n = 0;
  Raw(&n, sizeof n, key);
  if (n > (payload_end_ - position_) / item_bytes)
    Fail(std::string(key), fmt::format("announces {} entries beyond the end", n),
         "a complete archive");
  return n;
}

double ArchiveReader::GetDouble(std::string_view key) {
  Expect(kDouble, key);
  double v = 0;
  Raw(&v, sizeof v, key);
  return v;
}

std::int64_t ArchiveReader::GetInt(std::string_view key) {
  Expect(kInt, key);
  std::int64_t v = 0;
  Raw(&v, sizeof v, key);
  return v;
}

int ArchiveReader::GetInt32(std::string_view key) {
  const std::int64_t v = GetInt(key);
  if (v < std::numeric_limits<int>::min() || v > std::numeric_limits<int>::max())
    Fail(std::string(key), fmt::format("{} is out of range", v), "a 32-bit integer");
  return static_cast<int>(v);
}

bool ArchiveReader::GetBool(std::string_view key) {
  Expect(kBool, key);
  char v = 0;
  Raw(&v, 1, key);
  return v != 0;
}

std::string ArchiveReader::GetString(std::string_view key) {
  Expect(kString, key);
  const std::uint64_t n = Count(key, 1);
  std::string s = bytes_.substr(position_, n);
  position_ += n;
  return s;
}

std::vector<double> ArchiveReader::GetDoubles(std::string_view key) {
  Expect(kDoubles, key);
  std::vector<double> v(Count(key, sizeof(double)));
  Raw(v.data(), v.size() * sizeof(double), key);
  return v;
}

std::vector<std::int64_t> ArchiveReader::GetInts(std::string_view key) {
  Expect(kInts, key);
  std::vector<std::int64_t> v(Count(key, sizeof(std::int64_t)));
  Raw(v.data(), v.size() * sizeof(std::int64_t), key);
  return v;
}

Eigen::MatrixXd ArchiveReader::GetMatrix(std::string_view key) {
  Expect(kMatrix, key);
  std::uint64_t rows = 0;
  Raw(&rows, sizeof rows, key);
  const std::uint64_t cols = Count(key, sizeof(double));
  if (rows > 0 && cols > (payload_end_ - position_) / sizeof(double) / rows)
    Fail(std::string(key), fmt::format("announces {} × {} entries beyond the end", rows, cols),
         "a complete archive");
  Eigen::MatrixXd m(static_cast<Eigen::Index>(rows), static_cast<Eigen::Index>(cols));
  Raw(m.data(), static_cast<std::size_t>(m.size()) * sizeof(double), key);
  return m;
}

Eigen::VectorXd ArchiveReader::GetVector(std::string_view key) {
  const std::vector<double> v = GetDoubles(key);
  return Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size()));
}

Eigen::Vector3d ArchiveReader::GetVector3(std::string_view key) {
  const std::vector<Eigen::Vector3d> v = GetVectors3(key, 1);
  return v.front();
}

std::vector<Eigen::Vector3d> ArchiveReader::GetVectors3(std::string_view key) {
  Expect(kVectors3, key);
  std::vector<Eigen::Vector3d> v(Count(key, 24));
  for (auto& x : v) Raw(x.data(), 24, key);
  return v;
}

std::vector<Eigen::Matrix3d> ArchiveReader::GetMatrices3(std::string_view key) {
  Expect(kMatrices3, key);
  std::vector<Eigen::Matrix3d> v(Count(key, 72));
  for (auto& m : v) Raw(m.data(), 72, key);
  return v;
}

std::vector<double> ArchiveReader::GetDoubles(std::string_view key, std::size_t size) {
  std::vector<double> v = GetDoubles(key);
  if (v.size() != size)
    Fail(std::string(key), fmt::format("{} entries", v.size()), fmt::format("{}", size));
  return v;
}

std::vector<Eigen::Vector3d> ArchiveReader::GetVectors3(std::string_view key, std::size_t size) {
  std::vector<Eigen::Vector3d> v = GetVectors3(key);
  if (v.size() != size)
    Fail(std::string(key), fmt::format("{} entries", v.size()), fmt::format("{}", size));
  return v;
}

Eigen::VectorXd ArchiveReader::GetVector(std::string_view key, Eigen::Index size) {
  Eigen::VectorXd v = GetVector(key);
  if (v.size() != size)
    Fail(std::string(key), fmt::format("{} entries", v.size()), fmt::format("{}", size));
  return v;
}

}  // namespace tpn::io
