// Whole-run timers of the inflated PIARC tire on the standard 80 × 51 mesh (issue 3 budgets on 2
// cores: assembly of K and M ≤ 0.5 s, inflation static solve ≤ 3 s, 30 lowest modes ≤ 5 s). Each
// stage is run `repeats` times (argument 1, default 3) and the median printed, with the linear
// inflation solve (one LDLᵀ of K, the previous model) in the same process as the baseline of the
// Newton inflation.
#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "core/case.hpp"
#include "structure/corotational.hpp"
#include "structure/nonlinear_static.hpp"
#include "structure/tire_structure.hpp"

namespace {

using Clock = std::chrono::steady_clock;

double Median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

double MedianSeconds(int repeats, const std::function<void()>& work) {
  std::vector<double> t;
  for (int k = 0; k < repeats; ++k) {
    const Clock::time_point start = Clock::now();
    work();
    t.push_back(std::chrono::duration<double>(Clock::now() - start).count());
  }
  return Median(t);
}

}  // namespace

int main(int argc, char** argv) {
  using namespace tpn::structure;
  const int repeats = argc > 1 ? std::max(1, std::stoi(argv[1])) : 3;
  const tpn::core::Case c =
      tpn::core::LoadCase(std::filesystem::path(TPN_SOURCE_DIR) / "data/cases/standard_70kmh.toml");
  const TireStructure s = BuildTireStructure(c);
  fmt::print("standard mesh: {} shells, {} DOFs; median of {} runs\n", s.model.quads.size(),
             s.model.DofCount(), repeats);
  LinearStaticProblem problem;
  problem.constraints = s.rim_constraints;
  problem.pressures = s.inflation;

  const double assembly_s = MedianSeconds(repeats, [&] {
    (void)AssembleStiffness(s.model, s.options.assembly);
    (void)AssembleMass(s.model, s.options.assembly);
  });
  const double linear_s = MedianSeconds(
      repeats, [&] { (void)SolveLinearStatic(s.model, problem, LinearStaticOptions{}, nullptr); });
  NonlinearStaticResult inflated;
  const double newton_s = MedianSeconds(
      repeats, [&] { inflated = SolveNonlinearStatic(s.model, problem, s.options.inflation); });
  const CorotationalModel cr = MakeCorotationalModel(s.model, s.options.assembly);
  const double consistent_s = MedianSeconds(
      repeats, [&] { (void)CorotationalInternalForces(cr, inflated.state, Tangent::kConsistent); });
  const double force_s = MedianSeconds(
      repeats, [&] { (void)CorotationalInternalForces(cr, inflated.state, Tangent::kNone); });
  const TireOperators operators = InflatedOperators(s);
  ModalOptions modal;
  modal.modes = 30;
  const double modes_s = MedianSeconds(repeats, [&] { (void)ModesOf(s, operators, modal); });

  fmt::print("  assembly K + M          {:7.3f} s   (budget 0.5 s)\n", assembly_s);
  fmt::print("  inflation, linear       {:7.3f} s   (baseline: one LDLT of K)\n", linear_s);
  fmt::print("  inflation, Newton       {:7.3f} s   (budget 3 s; {:.2f} × the linear solve; {})\n",
             newton_s, newton_s / linear_s, inflated.report.BriefReport());
  fmt::print("  consistent tangent      {:7.3f} s   (the modal stiffness at the inflated state)\n",
             consistent_s);
  fmt::print("  internal force alone     {:7.3f} s   (one explicit time step's element work)\n",
             force_s);
  fmt::print("  30 lowest modes         {:7.3f} s   (budget 5 s; factor + Lanczos + classify)\n",
             modes_s);
  return 0;
}
