// Whole-run timer of the air step (issue 5 budget: air only, ~200 000 cells, one tire revolution
// at 70 km/h = 0.1076 s of simulated time in ≤ 5 min on 2 cores). Measures in the same process
// the STREAM-triad bandwidth a[i] = b[i] + s·c[i] (3 × 80 MB, best of 8, 24 bytes per element) at
// 1 and 2 threads, then the fluid step on a uniform box (default 60 × 56 × 60 = 201 600 cells,
// 7 mm cells): viscous with Smagorinsky, the pavement at z = 0 as a wall moving at −19.4 m/s, the
// other faces open with sponges on ±x, +y and +z. Prints cell-steps per second per core, the
// fraction of the roofline (the minimum bytes a step must move over the STREAM bandwidth) and the
// projected wall time of one revolution against the budget; the rate per CPU-second (process
// CPU time) is printed too, as it is less disturbed by other jobs on a shared machine. No
// assertions.
//
//   bench_fluid [--cells N] [--threads T] [--steps S]
//     --cells N    about N cells (a box of aspect 60:56:60; default 201 600)
//     --threads T  measure only at T threads (default: 1 and 2)
//     --steps S    timed steps per repetition (default 20; best of 3 repetitions)
#include <fmt/format.h>
#include <tbb/blocked_range.h>
#include <tbb/global_control.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <ctime>
#include <limits>
#include <string>
#include <vector>

#include "fluid/solver.hpp"

namespace {

using Clock = std::chrono::steady_clock;

double SecondsSince(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

constexpr double kRevolution_s = 0.1076;  // 2π·0.333 m at 70 km/h
constexpr double kBudget_s = 300.0;
constexpr double kPavement_m_s = -19.44;  // 70 km/h

// STREAM triad at the current thread count: best GB/s of `reps` passes (24 bytes per element).
double StreamTriad_GB_s(int reps) {
  const std::size_t n = 10'000'000;  // 80 MB per array
  std::vector<double> a(n), b(n), c(n);
  const double s = 3.0;
  const auto pass = [&](auto&& body) {
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, 1 << 16),
                      [&](const tbb::blocked_range<std::size_t>& r) {
                        double* __restrict pa = a.data();
                        const double* __restrict pb = b.data();
                        const double* __restrict pc = c.data();
                        body(pa, pb, pc, r.begin(), r.end());
                      });
  };
  // First touch in parallel, like the triad itself.
  pass([](double* pa, const double*, const double*, std::size_t i0, std::size_t i1) {
    for (std::size_t i = i0; i < i1; ++i) pa[i] = 0.0;
  });
  std::fill(b.begin(), b.end(), 1.0);
  std::fill(c.begin(), c.end(), 2.0);
  double best = std::numeric_limits<double>::infinity();
  for (int r = 0; r < reps; ++r) {
    const Clock::time_point t0 = Clock::now();
    pass([s](double* pa, const double* pb, const double* pc, std::size_t i0, std::size_t i1) {
      for (std::size_t i = i0; i < i1; ++i) pa[i] = pb[i] + s * pc[i];
    });
    best = std::min(best, SecondsSince(t0));
  }
  if (a[n / 2] != 7.0) fmt::print("stream check failed: {}\n", a[n / 2]);
  return 24.0 * static_cast<double>(n) / best / 1e9;
}

tpn::fluid::Solver MakeBox(int nx, int ny, int nz) {
  using namespace tpn::fluid;
  const double h = 0.007;
  SolverOptions o;
  o.viscous = true;
  o.air.smagorinsky_constant = 0.10;
  o.faces[4].kind = BoundaryKind::kWall;
  o.faces[4].wall_velocity = [](const Eigen::Vector3d&) {
    return Eigen::Vector3d(kPavement_m_s, 0, 0);
  };
  for (int f : {0, 1, 3, 5}) o.faces[static_cast<std::size_t>(f)].sponge_thickness_m = 8 * h;
  Solver s(
      MakeGrid(UniformAxis(0, nx * h, nx), UniformAxis(0, ny * h, ny), UniformAxis(0, nz * h, nz)),
      o);
  // A pulse and a shear layer, so the Smagorinsky term and the wall are active.
  const double xc = 0.5 * nx * h, yc = 0.5 * ny * h, zc = 0.5 * nz * h;
  s.SetState([&](const Eigen::Vector3d& x, double* p, Eigen::Vector3d* u) {
    const double r2 = (x - Eigen::Vector3d(xc, yc, zc)).squaredNorm();
    *p = 100.0 * std::exp(-r2 / (2 * 0.02 * 0.02));
    *u = Eigen::Vector3d(kPavement_m_s * std::exp(-x[2] / 0.01), 0.0, 0.0);
  });
  return s;
}

// The bytes one step must move at least, per cell, for this scheme's arrays (8 B per value):
// each of the 5 Runge–Kutta stages reads the state q (ρ, ρU: 4 values) and the low-storage
// register dq (4), writes both back (4 + 4), and reads the per-cell coefficients of the
// right-hand side (sponge rate; viscous: the squared mixing length); the filter reads q and
// writes it (4 + 4). Everything else the kernel touches (velocities, fluxes, stresses, ghosts,
// the cell kinds) could in principle stay in cache, so the figure is a floor, not a count of the
// present traffic.
double MinimumBytesPerCellStep(bool viscous) {
  const double stage = 8.0 * (4 /*read q*/ + 4 /*read dq*/ + 4 /*write dq*/ + 4 /*write q*/ +
                              1 /*sponge*/ + (viscous ? 1 : 0) /*mixing length²*/);
  const double filter = 8.0 * (4 + 4);
  return 5.0 * stage + filter;
}

struct Throughput {
  double seconds_per_step;      // wall time, best repetition
  double cpu_seconds_per_step;  // process CPU time (all threads), best repetition
  double dt;
};

Throughput TimeSteps(int nx, int ny, int nz, int steps) {
  tpn::fluid::Solver s = MakeBox(nx, ny, nz);
  const double dt = s.StableStep();
  s.Step(dt);  // warm-up (pages, TBB arena)
  double best = std::numeric_limits<double>::infinity();
  double best_cpu = best;
  for (int rep = 0; rep < 3; ++rep) {
    const Clock::time_point t0 = Clock::now();
    const std::clock_t c0 = std::clock();
    for (int n = 0; n < steps; ++n) s.Step(dt);
    best_cpu = std::min(best_cpu, static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC / steps);
    best = std::min(best, SecondsSince(t0) / steps);
  }
  return {best, best_cpu, dt};
}

}  // namespace

int main(int argc, char** argv) {
  long cells = 60L * 56 * 60;
  int only_threads = 0;
  int steps = 20;
  for (int a = 1; a < argc; ++a) {
    const std::string arg = argv[a];
    if ((arg == "--cells" || arg == "--threads" || arg == "--steps") && a + 1 < argc) {
      const long v = std::strtol(argv[++a], nullptr, 10);
      if (v <= 0) {
        fmt::print(stderr, "{} {}: must be a positive integer\n", arg, argv[a]);
        return 2;
      }
      if (arg == "--cells") cells = v;
      if (arg == "--threads") only_threads = static_cast<int>(v);
      if (arg == "--steps") steps = static_cast<int>(v);
    } else {
      fmt::print(stderr, "usage: bench_fluid [--cells N] [--threads T] [--steps S]\n");
      return 2;
    }
  }
  // Box of aspect 60:56:60.
  const double scale = std::cbrt(static_cast<double>(cells) / (60.0 * 56.0 * 60.0));
  const int nx = std::max(8, static_cast<int>(std::lround(60 * scale)));
  const int ny = std::max(8, static_cast<int>(std::lround(56 * scale)));
  const int nz = std::max(8, static_cast<int>(std::lround(60 * scale)));
  const double n_cells = static_cast<double>(nx) * ny * nz;
  std::vector<int> thread_counts = {1, 2};
  if (only_threads > 0) thread_counts = {only_threads};

  const double bytes = MinimumBytesPerCellStep(true);
  fmt::print(
      "air box {} × {} × {} = {:.0f} cells, viscous + Smagorinsky, wall at z = 0 moving at "
      "{} m/s, sponges on 4 faces; {} steps × best of 3\n",
      nx, ny, nz, n_cells, kPavement_m_s, steps);
  fmt::print("minimum traffic per cell-step: {:.0f} bytes\n", bytes);
  for (int t : thread_counts) {
    tbb::global_control gc(tbb::global_control::max_allowed_parallelism,
                           static_cast<std::size_t>(t));
    const double bw = StreamTriad_GB_s(8);
    const Throughput r = TimeSteps(nx, ny, nz, steps);
    const double rate = n_cells / r.seconds_per_step;  // cell-steps per second, all cores
    const double roofline = bytes * rate / 1e9 / bw;
    const double revolution_steps = std::ceil(kRevolution_s / r.dt);
    const double revolution_s = revolution_steps * r.seconds_per_step;
    fmt::print(
        "threads {}: STREAM triad {:.2f} GB/s; step {:.2f} ms (dt {:.3g} s), {:.3g} cell-steps/s "
        "per core ({:.3g} total; {:.3g} per CPU-second); roofline {:.1f} %; one revolution {:.0f} "
        "steps → {:.0f} s = {:.2f} × budget\n",
        t, bw, 1e3 * r.seconds_per_step, r.dt, rate / t, rate, n_cells / r.cpu_seconds_per_step,
        100.0 * roofline, revolution_steps, revolution_s, revolution_s / kBudget_s);
  }
  return 0;
}
