// Whole-run timer of one static footprint of the standard tire (issue 4 budget: ≤ 10 s on 2 cores,
// inflation included), with the inflation alone as the baseline in the same process, on the
// uniform 80 × 51 mesh and on the same mesh graded to the patch (mesh.patch_grading = 0.6).
// Argument 1: the load in N (default 2920, Table 3.4's middle load).
#include <fmt/format.h>

#include <chrono>
#include <filesystem>
#include <string>

#include "contact/footprint.hpp"
#include "core/case.hpp"
#include "pavement/surface.hpp"
#include "structure/nonlinear_static.hpp"
#include "structure/tire_structure.hpp"

namespace {

using Clock = std::chrono::steady_clock;

double SecondsSince(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

}  // namespace

int main(int argc, char** argv) {
  using namespace tpn;
  const double load_N = argc > 1 ? std::stod(argv[1]) : 2920.0;
  core::Case c =
      core::LoadCase(std::filesystem::path(TPN_SOURCE_DIR) / "data/cases/standard_70kmh.toml");
  for (double grading : {0.0, 0.6}) {
    c.mesh.patch_grading = grading;
    const structure::TireStructure tire = structure::BuildTireStructure(c);
    structure::LinearStaticProblem inflate;
    inflate.constraints = tire.rim_constraints;
    inflate.pressures = tire.inflation;
    Clock::time_point t0 = Clock::now();
    (void)structure::SolveNonlinearStatic(tire.model, inflate, tire.options.inflation);
    const double inflation_s = SecondsSince(t0);
    t0 = Clock::now();
    const contact::FootprintRun run = contact::SolveFootprints(
        tire, pavement::Surface::Smooth(), {load_N}, contact::FootprintOptions{});
    const double footprint_s = SecondsSince(t0);
    const contact::Footprint& f = run.footprints.front();
    fmt::print("standard mesh 80 × 51{}: {} DOFs\n",
               grading > 0 ? fmt::format(", graded {:g}", grading) : "", tire.model.DofCount());
    fmt::print("  inflation alone          {:7.2f} s   (baseline)\n", inflation_s);
    fmt::print(
        "  footprint at {:.0f} N     {:7.2f} s   (budget 10 s; {:.2f} × the inflation; {} "
        "Newton iterations, {} factorisations after the inflation)\n",
        load_N, footprint_s, footprint_s / inflation_s, f.iterations, f.factorizations);
    fmt::print("  patch {:.1f} × {:.1f} mm, {:.0f} mm²\n", f.patch.length_m * 1e3,
               f.patch.width_m * 1e3, f.patch.area_m2 * 1e6);
  }
  return 0;
}
