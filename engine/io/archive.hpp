// A small binary archive for checkpoints: named, typed values written in order and read back in
// the same order, so that a run killed after writing one continues from it bit for bit.
//
// Layout (little-endian):
//   magic "TPNARCH\n" (8 bytes) · format version (u32) · kind (u32 length + bytes) ·
//   payload length (u64) · payload · FNV-1a 64 checksum of everything before it (u64)
// and each payload value is a tag byte, its key (u32 length + bytes) and its data: doubles as
// their IEEE-754 bytes (round trips are exact), integers as i64, arrays with their length first.
// Why keys and tags on every value: a checkpoint of another layout (an older tpn, another kind of
// run) is then refused with the key where it differs, instead of being read as garbage; they cost
// a few bytes against arrays of thousands of doubles.
//
// The reader takes the whole file, checks magic, version, kind, length and checksum before any
// value is read, and throws core::InputError naming the file, the key and what is wrong
// (truncated, another format version, another kind, a different value type or key). Files are
// written with io::WriteFileAtomically: a kill while writing leaves the previous archive.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace tpn::io {

// Raised when the meaning of the values changes; a reader refuses other versions.
inline constexpr std::uint32_t kArchiveFormatVersion = 1;

class ArchiveWriter {
 public:
  // `kind` says what the archive holds ("tpn coupled-run checkpoint"); the reader checks it.
  explicit ArchiveWriter(std::string kind);

  void PutDouble(std::string_view key, double value);
  void PutInt(std::string_view key, std::int64_t value);
  void PutBool(std::string_view key, bool value);
  void PutString(std::string_view key, std::string_view value);
  void PutDoubles(std::string_view key, std::span<const double> values);
  void PutInts(std::string_view key, std::span<const std::int64_t> values);
  void PutMatrix(std::string_view key, const Eigen::MatrixXd& value);  // rows, cols, column-major
  void PutVector(std::string_view key, const Eigen::VectorXd& value);
  void PutVector3(std::string_view key, const Eigen::Vector3d& value);
  void PutVectors3(std::string_view key, std::span<const Eigen::Vector3d> values);
  void PutMatrices3(std::string_view key, std::span<const Eigen::Matrix3d> values);

  // The whole archive: header, payload, checksum.
  [[nodiscard]] std::string Bytes() const;
  // Bytes() written atomically to `path` (its folder created if missing). Throws
  // core::InputError as io::WriteFileAtomically does.
  void WriteTo(const std::filesystem::path& path) const;

 private:
  void Tag(char tag, std::string_view key);
  std::string kind_;
  std::string payload_;
};

class ArchiveReader {
 public:
  // Reads and checks `path` (file comment); `kind` must be the writer's. Throws
  // core::InputError naming the file for a missing or unreadable file, a file that is not an
  // archive, another format version or kind, a truncated or corrupted one.
  ArchiveReader(const std::filesystem::path& path, std::string_view kind);
  // The same from bytes in memory (`name` stands for the file in messages).
  ArchiveReader(std::string bytes, std::string name, std::string_view kind);

  // The next value, which must have this key and type; core::InputError otherwise.
  [[nodiscard]] double GetDouble(std::string_view key);
  [[nodiscard]] std::int64_t GetInt(std::string_view key);
  [[nodiscard]] int GetInt32(std::string_view key);  // GetInt within the range of int
  [[nodiscard]] bool GetBool(std::string_view key);
  [[nodiscard]] std::string GetString(std::string_view key);
  [[nodiscard]] std::vector<double> GetDoubles(std::string_view key);
  [[nodiscard]] std::vector<std::int64_t> GetInts(std::string_view key);
  [[nodiscard]] Eigen::MatrixXd GetMatrix(std::string_view key);
  [[nodiscard]] Eigen::VectorXd GetVector(std::string_view key);
  [[nodiscard]] Eigen::Vector3d GetVector3(std::string_view key);
  [[nodiscard]] std::vector<Eigen::Vector3d> GetVectors3(std::string_view key);
  [[nodiscard]] std::vector<Eigen::Matrix3d> GetMatrices3(std::string_view key);
  // GetDoubles / GetVectors3 / … that must have `size` entries (e.g. one per node).
  [[nodiscard]] std::vector<double> GetDoubles(std::string_view key, std::size_t size);
  [[nodiscard]] std::vector<Eigen::Vector3d> GetVectors3(std::string_view key, std::size_t size);
  [[nodiscard]] Eigen::VectorXd GetVector(std::string_view key, Eigen::Index size);

  [[nodiscard]] bool AtEnd() const { return position_ == payload_end_; }
  [[nodiscard]] const std::string& Name() const { return name_; }
  // core::InputError{file = the archive, key, problem, accepted}: for the callers' own checks
  // of what they read ("saved for 480 nodes", "a model of 520").
  [[noreturn]] void Fail(std::string key, std::string problem, std::string accepted) const;

 private:
  void CheckHeader(std::string_view kind);
  void Expect(char tag, std::string_view key);
  [[nodiscard]] std::uint64_t Count(std::string_view key, std::size_t item_bytes);
  void Raw(void* out, std::size_t bytes, std::string_view key);
  std::string bytes_;
  std::string name_;
  std::size_t position_ = 0;
  std::size_t payload_end_ = 0;
};

// FNV-1a, 64 bits, of `bytes` (the archive's checksum; also a cheap fingerprint of input files).
std::uint64_t Fnv1a64(std::string_view bytes);

}  // namespace tpn::io
