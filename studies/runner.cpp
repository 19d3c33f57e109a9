#include "studies/runner.hpp"

#include <fmt/format.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <fstream>
#include <map>
#include <mutex>
#include <nlohmann/json.hpp>
#include <thread>

#include "io/atomic_file.hpp"
#include "io/csv_table.hpp"

namespace tpn::studies {
namespace {

using Clock = std::chrono::steady_clock;

double Seconds(Clock::time_point since) {
  return std::chrono::duration<double>(Clock::now() - since).count();
}

std::filesystem::path CaseFolder(const std::filesystem::path& out, const PlannedCase& c) {
  return out / "cases" / c.id;
}

// The case's status.json, or a null json when it has none (or an unreadable one: a status is
// written atomically, so that would be someone else's file, and the case runs again).
nlohmann::json ReadStatus(const std::filesystem::path& folder) {
  std::ifstream in(folder / kStatusFileName);
  if (!in) return nullptr;
  nlohmann::json j = nlohmann::json::parse(in, nullptr, /*allow_exceptions=*/false);
  if (j.is_discarded() || !j.is_object() || !j.contains("input_hash") || !j.contains("ok"))
    return nullptr;
  return j;
}

std::string Duration(double s) {
  if (s < 90) return fmt::format("{:.0f} s", s);
  if (s < 5400) return fmt::format("{:.1f} min", s / 60);
  return fmt::format("{:.1f} h", s / 3600);
}

// Every numeric leaf of a JSON document under its dotted path (arrays by index).
void Flatten(const nlohmann::json& j, const std::string& path, std::map<std::string, double>& out) {
  if (j.is_number()) {
    out[path] = j.get<double>();
  } else if (j.is_boolean()) {
    out[path] = j.get<bool>() ? 1.0 : 0.0;
  } else if (j.is_object()) {
    for (const auto& [k, v] : j.items()) Flatten(v, path.empty() ? k : path + "." + k, out);
  } else if (j.is_array()) {
    for (std::size_t k = 0; k < j.size(); ++k)
      Flatten(j[k], path.empty() ? std::to_string(k) : path + "." + std::to_string(k), out);
  }
}

// The last non-blank line of a case's log (its own progress line), trimmed; empty if none.
std::string LastLogLine(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) return "";
  in.seekg(0, std::ios::end);
  const std::streamoff size = in.tellg();
  const std::streamoff tail = std::min<std::streamoff>(size, 4096);
  std::string text(static_cast<std::size_t>(tail), '\0');
  in.seekg(size - tail);
  in.read(text.data(), tail);
  const auto end = text.find_last_not_of(" \t\r\n");
  if (end == std::string::npos) return "";
  const auto start = text.find_last_of('\n', end);
  const auto first = text.find_first_not_of(" \t", start == std::string::npos ? 0 : start + 1);
  std::string line = text.substr(first, end + 1 - first);
  if (line.size() > 160) {  // cut at a character boundary: the logs hold UTF-8 (μ, ×, …)
    std::size_t cut = 157;
    while (cut > 0 && (static_cast<unsigned char>(line[cut]) & 0xC0U) == 0x80U) --cut;
    line = line.substr(0, cut) + "...";
  }
  return line;
}

std::vector<SpectrumBand> ReadSpectrum(const std::filesystem::path& file,
                                       const std::string& microphone) {
  std::vector<SpectrumBand> bands;
  if (!std::filesystem::is_regular_file(file)) return bands;
  const io::CsvTable t = io::ReadCsvTable(file, "spectra.csv as `tpn run` writes it");
  const std::size_t mic = t.Column("microphone");
  const std::size_t band = t.Column("band_Hz");
  const std::size_t level = t.HasColumn("level_dBA_without_tones")
                                ? t.Column("level_dBA_without_tones")
                                : t.Column("level_dBA");
  for (std::size_t r = 0; r < t.rows.size(); ++r)
    if (t.rows[r][mic] == microphone) bands.push_back({t.Number(r, band), t.Number(r, level)});
  return bands;
}

}  // namespace

bool RunnerOptions::IsValid(std::string* why) const {
  auto fail = [&](std::string text) {
    if (why) *why = std::move(text);
    return false;
  };
  if (jobs < 1 || jobs > 1024)
    return fail(fmt::format("jobs = {}: out of range; accepted: 1 to 1024", jobs));
  if (ranks < 1 || rank < 0 || rank >= ranks)
    return fail(fmt::format("rank = {} of ranks = {}: accepted 0 ≤ rank < ranks", rank, ranks));
  if (!(progress_interval_s > 0))
    return fail(fmt::format("progress_interval_s = {}: accepted > 0", progress_interval_s));
  return true;
}

double RunSummary::OverheadPerCase_s(int jobs) const {
  return ran > 0 ? std::max(0.0, wall_s * jobs - cases_s) / ran : 0.0;
}

RunSummary RunCases(const StudyPlan& plan, const std::filesystem::path& out,
                    const CaseRunner& runner, const RunnerOptions& options,
                    const std::function<void(const std::string&)>& say) {
  const auto t0 = Clock::now();
  RunSummary summary;
  summary.total = static_cast<int>(plan.cases.size());
  std::vector<const PlannedCase*> to_run;
  std::mutex lock;  // guards summary, `running`, and calls of `say`
  std::map<std::string, Clock::time_point> running;
  for (std::size_t k = 0; k < plan.cases.size(); ++k) {
    if (static_cast<int>(k % static_cast<std::size_t>(options.ranks)) != options.rank) continue;
    ++summary.mine;
    const PlannedCase& c = plan.cases[k];
    const nlohmann::json status = ReadStatus(CaseFolder(out, c));
    if (!status.is_null() && status["input_hash"] == c.input_hash &&
        (status["ok"] == true || !options.retry_failed)) {
      ++summary.reused;
      if (status["ok"] != true) ++summary.failed;
      continue;
    }
    to_run.push_back(&c);
  }
  io::CreateOutputDirectory(out / "cases");
  say(fmt::format(
      "{} cases{}: {} done before, {} to run, {} at a time", summary.mine,
      options.ranks > 1 ? fmt::format(" (rank {} of {})", options.rank, options.ranks) : "",
      summary.reused, to_run.size(), options.jobs));

  // A heartbeat naming the cases that run, so that a long case shows it is alive.
  std::condition_variable wake;
  bool finished = false;
  std::thread heartbeat([&] {
    std::unique_lock<std::mutex> l(lock);
    while (!wake.wait_for(l, std::chrono::duration<double>(options.progress_interval_s),
                          [&] { return finished; })) {
      // One line per running case: its time so far and the last line of its log.
      for (const auto& [id, since] : running) {
        const std::string last = LastLogLine(out / "cases" / id / "log.txt");
        say(fmt::format("  running: {} ({}){}{}", id, Duration(Seconds(since)),
                        last.empty() ? "" : ": ", last));
      }
    }
  });

  int done_now = 0;
  tbb::task_arena arena(options.jobs);
  arena.execute([&] {
    tbb::parallel_for(
        tbb::blocked_range<std::size_t>(0, to_run.size(), 1),
        [&](const tbb::blocked_range<std::size_t>& range) {
          for (std::size_t k = range.begin(); k != range.end(); ++k) {
            const PlannedCase& c = *to_run[k];
            const std::filesystem::path folder = CaseFolder(out, c);
            // The folder is the study's own: what an earlier attempt or other inputs left there
            // (a status, a spectra.csv another analysis wrote) must not be read as this case's.
            std::error_code ignored;
            std::filesystem::remove_all(folder, ignored);
            io::CreateOutputDirectory(folder);
            io::WriteFileAtomically(folder / "case.toml", c.case_toml);
            {
              std::lock_guard<std::mutex> l(lock);
              running[c.id] = Clock::now();
            }
            const auto start = Clock::now();
            std::string message;
            try {
              runner(c, folder);
            } catch (const std::exception& e) {
              message = e.what();
              if (message.empty()) message = "failed (no message)";
            }
            const double seconds = Seconds(start);
            nlohmann::ordered_json status;
            status["id"] = c.id;
            status["input_hash"] = c.input_hash;
            status["ok"] = message.empty();
            status["message"] = message;
            status["seconds"] = seconds;
            io::WriteFileAtomically(folder / kStatusFileName, status.dump(2) + "\n");

            std::lock_guard<std::mutex> l(lock);
            running.erase(c.id);
            ++summary.ran;
            ++done_now;
            summary.cases_s += seconds;
            if (!message.empty()) ++summary.failed;
            const int done = summary.reused + done_now;
            const double mean_s = Seconds(t0) / done_now;  // wall per case at this concurrency
            say(fmt::format("[{}/{}] {} {}: {} in {} | {} failed, ETA {}", done, summary.mine, c.id,
                            c.label, message.empty() ? "done" : "FAILED: " + message,
                            Duration(seconds), summary.failed,
                            Duration(mean_s * static_cast<double>(to_run.size() - done_now))));
          }
        },
        tbb::simple_partitioner());
  });
  {
    std::lock_guard<std::mutex> l(lock);
    finished = true;
  }
  wake.notify_all();
  heartbeat.join();
  summary.wall_s = Seconds(t0);
  return summary;
}

std::vector<CaseResult> CollectResults(const StudyPlan& plan, const std::filesystem::path& out) {
  std::vector<CaseResult> results;
  for (const PlannedCase& c : plan.cases) {
    CaseResult r;
    r.id = c.id;
    for (const auto& [key, value] : c.factors) {
      FactorValue v{value.Label(), std::nullopt};
      if (value.kind == CaseValue::Kind::kInteger || value.kind == CaseValue::Kind::kReal)
        v.number = value.number;
      r.factors.emplace_back(key, v);
    }
    const std::filesystem::path folder = CaseFolder(out, c);
    const nlohmann::json status = ReadStatus(folder);
    if (status.is_null() || status["input_hash"] != c.input_hash) {
      r.message = "not run";
    } else if (status["ok"] != true) {
      r.message = status.value("message", std::string("failed"));
    } else {
      std::ifstream in(folder / "summary.json");
      const nlohmann::json summary = nlohmann::json::parse(in, nullptr, false);
      if (summary.is_discarded()) {
        r.message = "summary.json missing or unreadable";
      } else {
        r.ok = true;
        Flatten(summary, "", r.metrics);
        r.spectrum = ReadSpectrum(folder / "spectra.csv", plan.spec.microphone);
      }
    }
    results.push_back(std::move(r));
  }
  return results;
}

}  // namespace tpn::studies
