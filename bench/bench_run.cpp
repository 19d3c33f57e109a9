// Whole-run timer of the coupled analysis (issue 6 budget: one standard analysis, one revolution
// at 70 km/h with the 80 × 51 tire and ≈ 200 000 air cells, output at 50 kHz, ≤ 15 min on 2
// cores; the quick preset ≤ 2 min). Runs `tpn run`'s engine (fsi::RunCoupled, one-way) for
// the case's run.structure_settle_revolutions of the structure alone (0.5 by default), then
// 0.5 revolution settled with the air and 0.5 recorded, at the given thread counts, and prints the
// wall time, its ratio to the budget and to the thesis's ≈ 150 hours on a 6-core Xeon (§1,
// DESIGN.md), and the speed-up from the first thread count to the others measured in the same
// process. It also prints the process's peak resident memory after each run against issue 9's
// budget of 4 GiB for the standard analysis (getrusage's ru_maxrss: the largest so far, so the
// figure after the first run is that run's).
//   bench_run [CASE] [THREADS …]   (default: data/cases/standard_70kmh.toml, threads 2 1)
#include <fmt/format.h>
#include <sys/resource.h>
#include <tbb/global_control.h>

#include <string>
#include <vector>

#include "core/case.hpp"
#include "core/timing.hpp"
#include "fsi/coupled_run.hpp"

int main(int argc, char** argv) {
  using namespace tpn;
  const std::string file =
      argc > 1 ? argv[1] : std::string(TPN_SOURCE_DIR) + "/data/cases/standard_70kmh.toml";
  std::vector<int> threads;
  for (int a = 2; a < argc; ++a) threads.push_back(std::stoi(argv[a]));
  if (threads.empty()) threads = {2, 1};
  const core::Case c = core::LoadCase(file);
  fsi::CoupledRunOptions o;
  o.settle_revolutions = 0.5;
  o.revolutions = 0.5;
  o.progress_interval_s = 1e9;
  constexpr double kBudget_s = 15 * 60.0, kThesis_s = 150 * 3600.0;
  constexpr double kMemoryBudget_GiB = 4.0;
  double first_s = 0.0;
  for (std::size_t n = 0; n < threads.size(); ++n) {
    const tbb::global_control limit(tbb::global_control::max_allowed_parallelism,
                                    static_cast<std::size_t>(threads[n]));
    const auto start = core::Clock::now();
    const fsi::CoupledRunResult r = fsi::RunCoupled(c, o);
    const double seconds = core::SecondsSince(start);
    if (n == 0) first_s = seconds;
    fmt::print(
        "{}: {} thread(s): {:.2f} revolution of the structure alone + one revolution (0.5 settled "
        "+ 0.5 recorded) in {:.1f} s (air {:.1f} s, {} air steps on {} cells) = {:.2f} × the "
        "15 min budget, 1/{:.0f} of the thesis's 150 h{}\n",
        file, threads[n], c.run.structure_settle_revolutions, seconds, r.air.air_s, r.air.steps,
        r.air.cells, seconds / kBudget_s, kThesis_s / seconds,
        n == 0
            ? std::string()
            : fmt::format("; {} → {} threads: {:.2f}×", threads[n], threads[0], seconds / first_s));
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    const double peak_GiB = static_cast<double>(usage.ru_maxrss) / (1024.0 * 1024.0);  // KiB
    fmt::print("peak resident memory so far: {:.2f} GiB = {:.2f} × the {:.0f} GiB budget\n",
               peak_GiB, peak_GiB / kMemoryBudget_GiB, kMemoryBudget_GiB);
  }
  return 0;
}
