#include "fsi/checkpoint.hpp"

#include <fmt/format.h>

#include <fstream>
#include <sstream>

#include "core/error.hpp"
#include "io/archive.hpp"

namespace tpn::fsi {

namespace {

// The bytes of an input file now; empty if it cannot be read (then it differs from the saved).
std::string FileText(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// "key = value" pairs of a run options text, split at "; ".
std::vector<std::string> Items(const std::string& text) {
  std::vector<std::string> items;
  std::size_t from = 0;
  while (from <= text.size()) {
    const std::size_t end = std::min(text.find("; ", from), text.size());
    items.push_back(text.substr(from, end - from));
    from = end + 2;
  }
  return items;
}

}  // namespace

std::string CheckpointHeader::Label(std::string_view key) const {
  for (const auto& [k, v] : labels)
    if (k == key) return v;
  return {};
}

CheckpointHeader MakeCheckpointHeader(const core::Case& c, std::string run_options,
                                      std::vector<std::pair<std::string, std::string>> labels) {
  CheckpointHeader h;
  h.case_file = std::filesystem::absolute(c.source_file).lexically_normal();
  h.case_text = FileText(c.source_file);
  std::string inputs = FileText(c.tire.file);
  if (!c.pavement.texture_file.empty()) {
    std::filesystem::path texture = c.pavement.texture_file;
    if (texture.is_relative()) texture = c.source_file.parent_path() / texture;
    inputs += FileText(texture);
  }
  h.inputs_fingerprint = io::Fnv1a64(inputs);
  h.run_options = std::move(run_options);
  h.labels = std::move(labels);
  return h;
}

void PutCheckpointHeader(io::ArchiveWriter& out, const CheckpointHeader& h) {
  out.PutString("header.case_file", h.case_file.string());
  out.PutString("header.case_text", h.case_text);
  out.PutInt("header.inputs_fingerprint", static_cast<std::int64_t>(h.inputs_fingerprint));
  out.PutString("header.run_options", h.run_options);
  out.PutInt("header.labels", static_cast<std::int64_t>(h.labels.size()));
  for (const auto& [key, value] : h.labels) {
    out.PutString("header.label.key", key);
    out.PutString("header.label.value", value);
  }
  out.PutInts("header.steps", std::vector<std::int64_t>{h.step, h.total_steps});
  out.PutDouble("header.time_s", h.time_s);
  out.PutBool("header.after_failure", h.after_failure);
}

CheckpointHeader GetCheckpointHeader(io::ArchiveReader& in) {
  CheckpointHeader h;
  h.case_file = in.GetString("header.case_file");
  h.case_text = in.GetString("header.case_text");
  h.inputs_fingerprint = static_cast<std::uint64_t>(in.GetInt("header.inputs_fingerprint"));
  h.run_options = in.GetString("header.run_options");
  const std::int64_t labels = in.GetInt("header.labels");
  if (labels < 0 || labels > 1000) in.Fail("header.labels", fmt::format("{}", labels), "0 to 1000");
  for (std::int64_t k = 0; k < labels; ++k) {
    std::string key = in.GetString("header.label.key");
    h.labels.emplace_back(std::move(key), in.GetString("header.label.value"));
  }
  const std::vector<std::int64_t> steps = in.GetInts("header.steps");
  if (steps.size() != 2 || steps[0] < 1 || steps[0] > steps[1])
    in.Fail("header.steps", "not a step k of N", "1 ≤ k ≤ N");
  h.step = static_cast<int>(steps[0]);
  h.total_steps = static_cast<int>(steps[1]);
  h.time_s = in.GetDouble("header.time_s");
  h.after_failure = in.GetBool("header.after_failure");
  return h;
}

CheckpointHeader ReadCheckpointHeader(const std::filesystem::path& file) {
  io::ArchiveReader in(file, kCheckpointKind);
  return GetCheckpointHeader(in);
}

void CheckCheckpointMatches(const CheckpointHeader& saved, const CheckpointHeader& now,
                            const io::ArchiveReader& in) {
  if (saved.case_file != now.case_file)
    in.Fail("header.case_file", "written for " + saved.case_file.string(),
            "a run of that case (this one is " + now.case_file.string() + ")");
  if (saved.case_text != now.case_text)
    in.Fail("header.case_text",
            fmt::format("the case file {} has changed since the checkpoint was written",
                        now.case_file.string()),
            "the case as it was (restore it, or start the run again without --resume)");
  if (saved.inputs_fingerprint != now.inputs_fingerprint)
    in.Fail("header.inputs_fingerprint",
            "the tire file or texture the case names has changed since the checkpoint was written",
            "the inputs as they were (restore them, or start the run again)");
  if (saved.run_options == now.run_options) return;
  const std::vector<std::string> a = Items(saved.run_options), b = Items(now.run_options);
  for (std::size_t k = 0; k < std::max(a.size(), b.size()); ++k) {
    const std::string was = k < a.size() ? a[k] : "";
    const std::string is = k < b.size() ? b[k] : "";
    if (was != is)
      in.Fail("header.run_options", fmt::format("saved with {}, asked for {}", was, is),
              "the run options of the checkpoint: " + saved.run_options);
  }
}

}  // namespace tpn::fsi
