// Whole-run timer of the air alone around the rigid rolling tire (issue 5 budget: one revolution
// at 70 km/h on the standard preset, ≈ 200 000 cells, ≤ 5 min on 2 cores). Runs `tpn air`'s
// engine (fsi::RunAir) for a settling interval that includes the first regrid and a short
// recording, and projects the air's wall time to one revolution from the steps taken; the
// baseline in the same process is one bare fluid step on the same grid without the tire, probes
// or regrids, so the ratio shows what the body, the microphones and the adaptation cost.
//   bench_air [CASE] [recorded revolutions]   (default: data/cases/standard_70kmh.toml, 0.03;
//   0.75 makes it one whole revolution)
#include <fmt/format.h>

#include <string>

#include "core/case.hpp"
#include "core/timing.hpp"
#include "fluid/solver.hpp"
#include "fsi/air_domain.hpp"
#include "fsi/air_run.hpp"
#include "pavement/motion.hpp"

int main(int argc, char** argv) {
  using namespace tpn;
  const std::string file =
      argc > 1 ? argv[1] : std::string(TPN_SOURCE_DIR) + "/data/cases/standard_70kmh.toml";
  const double recorded = argc > 2 ? std::stod(argv[2]) : 0.03;
  const core::Case c = core::LoadCase(file);
  fsi::AirRunOptions o;
  o.settle_revolutions = 0.25;  // the first regrid at 1/8 revolution, 0.1 before recording
  o.revolutions = recorded;
  o.progress_interval_s = 1e9;
  const fsi::AirRunResult r = fsi::RunAir(c, o);
  const double simulated_s = (o.settle_revolutions + recorded) * r.revolution_s;
  const double per_step_s = r.air_s / r.steps;
  const double steps_per_revolution = r.revolution_s / r.mean_step_s;
  const double revolution_s = per_step_s * steps_per_revolution;

  // Baseline: the first grid, bare (no body, no probes), with the run's own solver options.
  const fluid::SolverOptions so =
      fsi::AirSolverOptions(c, r.domain, pavement::MotionFromCase(c.operating));
  const fluid::Grid grid = fsi::InitialAirGrid(r.domain, file);
  fluid::Solver bare(grid, so);
  bare.SetUniform(0.0, Eigen::Vector3d::Zero());
  const double dt = bare.StableStep();
  bare.Step(dt);
  const auto t0 = core::Clock::now();
  constexpr int kBareSteps = 20;
  for (int s = 0; s < kBareSteps; ++s) bare.Step(dt);
  const double bare_step_s = core::SecondsSince(t0) / kBareSteps;

  fmt::print(
      "{}: {} cells (target {}), {} ghost cells, Ω_i spacing {:.1f} mm, smallest {:.1f} mm\n", file,
      r.cells, r.domain.target_cells, r.ghost_cells, 1e3 * r.domain.wave_spacing_m,
      1e3 * r.min_spacing_m);
  fmt::print(
      "shape (footprint) {:.1f} s; air {:.1f} s for {:.4f} s simulated in {} steps (mean dt "
      "{:.3g} s), {} regrids\n",
      r.shape_s, r.air_s, simulated_s, r.steps, r.mean_step_s, r.regrids.size());
  fmt::print(
      "step {:.1f} ms ({:.2e} cell-steps/s) vs bare fluid step {:.1f} ms on {} cells: "
      "ratio {:.2f}\n",
      1e3 * per_step_s, r.cells / per_step_s, 1e3 * bare_step_s, grid.CellCount(),
      per_step_s / bare_step_s);
  fmt::print("one revolution at {:.0f} km/h: {:.0f} steps → {:.0f} s = {:.2f} × the 300 s budget\n",
             c.operating.speed_m_s * 3.6, steps_per_revolution, revolution_s, revolution_s / 300.0);
  return 0;
}
