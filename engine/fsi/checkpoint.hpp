// The coupled run's checkpoint (coupled_run.hpp): one file, DIR/checkpoint.tpnck, replaced
// atomically (io/atomic_file.hpp) every CoupledRunOptions::checkpoint_every_steps structure
// steps, and, two-way, with the last converged step when a step does not converge and the run
// stops. A run killed at any moment leaves the previous checkpoint whole. Contents, in order
// (an io/archive.hpp archive of kind kCheckpointKind):
//   header   what the run is: the case file (absolute path and its bytes), a fingerprint of the
//            tire and texture files it names, the run options as text, the caller's labels
//            (the CLI's own options), the step k of N and the simulated time;
//   run      what RunCoupled carries between steps: the axle height and time origin of the
//            first step, the most air sub-steps per step, and the tire surface the air sees
//            with the time of its last sample (its shape is the state after the first step, so
//            it is saved, not rebuilt);
//   rolling  contact::RollingRun::Save (stage 1, the static footprint, is recomputed and
//            checked against the saved pavement height and step);
//   air      AirModel::Save;
//   coupler  two-way: InterfaceCoupling::Save. A checkpoint written after a failed step holds
//            the coupler without its memory (InterfaceCoupling::Forget): the resumed run's first
//            iterations then start without the earlier steps' secant pairs.
// Resuming gives the bits of the uninterrupted run: every value a step reads is restored
// exactly, and nothing is re-derived that the run had not derived the same way.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "core/case.hpp"

namespace tpn::io {
class ArchiveWriter;
class ArchiveReader;
}  // namespace tpn::io

namespace tpn::fsi {

inline constexpr std::string_view kCheckpointFileName = "checkpoint.tpnck";
inline constexpr std::string_view kCheckpointKind = "tpn coupled-run checkpoint";

struct CheckpointHeader {
  std::filesystem::path case_file;       // absolute
  std::string case_text;                 // the case file's bytes when the run started
  std::uint64_t inputs_fingerprint = 0;  // FNV-1a of the tire file's and texture's bytes
  std::string run_options;               // "key = value; …", written by RunCoupled
  std::vector<std::pair<std::string, std::string>> labels;  // the caller's, verbatim
  int step = 0;                                             // structure steps done
  int total_steps = 0;                                      // of the whole run
  double time_s = 0.0;                                      // simulated, of the structure
  bool after_failure = false;  // written at the last converged step before a failure
  [[nodiscard]] std::string Label(std::string_view key) const;  // "" if absent
};

// The header of `c` (its file read again now) with these options and labels.
CheckpointHeader MakeCheckpointHeader(const core::Case& c, std::string run_options,
                                      std::vector<std::pair<std::string, std::string>> labels);
void PutCheckpointHeader(io::ArchiveWriter& out, const CheckpointHeader& header);
CheckpointHeader GetCheckpointHeader(io::ArchiveReader& in);

// Opens `file` and reads its header. Throws core::InputError naming the file: missing, not a
// checkpoint, another format version, truncated or corrupted.
CheckpointHeader ReadCheckpointHeader(const std::filesystem::path& file);

// Refuses, by core::InputError naming the checkpoint, the key and what would be accepted, a
// checkpoint of another case file, of a case (or tire or texture file) changed since it was
// written, or of other run options. `now` is MakeCheckpointHeader of the run asked for.
void CheckCheckpointMatches(const CheckpointHeader& saved, const CheckpointHeader& now,
                            const io::ArchiveReader& in);

}  // namespace tpn::fsi
