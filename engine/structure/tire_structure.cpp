#include "structure/tire_structure.hpp"

#include <chrono>
#include <cmath>

#include <fmt/format.h>

#include "core/error.hpp"
#include "core/timing.hpp"
#include "structure/follower_pressure.hpp"
#include "tire/laminate.hpp"
#include "tire/material.hpp"

namespace tpn::structure {
namespace {

using core::Clock;
using core::SecondsSince;
using SparseMatrix = Eigen::SparseMatrix<double>;

[[noreturn]] void ThrowInvalid(const std::string& why) {
  core::InputErrorInfo info;
  info.problem = "tire structure options: " + why;
  throw core::InputError(info);
}

const core::GroupMaterialSpec& MaterialOf(const core::TireSpec& tire, tire::ElementGroup group) {
  switch (group) {
    case tire::ElementGroup::kTread:
      return tire.tread;
    case tire::ElementGroup::kShoulder:
      return tire.shoulder;
    case tire::ElementGroup::kSidewall:
      break;
  }
  return tire.sidewall;
}

ShellSection TireSection(const core::GroupMaterialSpec& material, double thickness_m,
                         double shear_ratio) {
  const tire::LaminateStiffness abd = material.plies.empty()
                                          ? tire::SingleLayerStiffness(material, thickness_m)
                                          : tire::ComputeLaminateStiffness(material.plies);
  const double t = abd.thickness_m;
  ShellSection s;
  s.A = abd.A;
  s.B = abd.B;
  s.D = abd.D;
  s.transverse_shear_N_m = shear_ratio * material.G_Pa * t;  // G13 := G (file comment)
  s.mass_per_area_kg_m2 = material.density_kg_m3 * t;
  s.rotary_inertia_kg = material.density_kg_m3 * t * t * t / 12.0;
  return s;
}

// Mean radial displacement of the crown ring (the meridional middle node on every meridian).
double MeanCrownRadialGrowth(const TireStructure& s, const ShellState& state) {
  const tire::ShellMesh& mesh = s.mesh;
  const int crown = mesh.meridional_nodes / 2;
  double sum = 0.0;
  for (int j = 0; j < mesh.circumferential_divisions; ++j) {
    const auto node = static_cast<std::size_t>(j * mesh.meridional_nodes + crown);
    const Eigen::Vector3d& x = mesh.nodes_m[node];
    const Eigen::Vector3d radial = Eigen::Vector3d(x.x(), 0.0, x.z()).normalized();
    sum += state.displacement_m[node].dot(radial);
  }
  return sum / mesh.circumferential_divisions;
}

void Say(const ProgressFn& progress, const std::string& line) {
  if (progress) progress(line);
}

TireOperators BuildOperators(const TireStructure& s, bool prestress, const ProgressFn& progress) {
  const Clock::time_point start = Clock::now();
  const AssemblyOptions& assembly = s.options.assembly;
  TireOperators result;
  result.prestressed = prestress;
  result.inflation_Pa = prestress ? s.inflation_Pa : 0.0;

  // Uninflated: K. Inflated: the rest stiffness of every element (the co-rotational model) is
  // all Newton and the tangent need, so the linear K is not assembled.
  Clock::time_point t0 = Clock::now();
  SparseMatrix K;
  CorotationalModel cr;
  if (prestress) {
    cr = MakeCorotationalModel(s.model, assembly);
  } else {
    K = AssembleStiffness(s.model, assembly);
  }
  const SparseMatrix M = AssembleMass(s.model, assembly);
  result.assembly_s = SecondsSince(t0);
  Say(progress,
      fmt::format("assembly: {} and M, {} DOFs: {:.3f} s", prestress ? "element stiffnesses" : "K",
                  s.model.DofCount(), result.assembly_s));

  if (prestress) {
    LinearStaticProblem problem;
    problem.constraints = s.rim_constraints;
    problem.pressures = s.inflation;
    NewtonOptions newton = s.options.inflation;
    newton.assembly = assembly;
    const NonlinearStaticResult inflated =
        SolveNonlinearStatic(cr, problem, newton, [&](const NewtonIteration& row) {
          Say(progress,
              fmt::format("inflation Newton step {} iteration {}: |r|/ref {:.2e}, "
                          "|dq|/|q| {:.2e}",
                          row.step, row.iteration, row.relative_residual, row.relative_increment));
        });
    result.inflation = inflated.report;
    Say(progress,
        fmt::format("inflation ({:.0f} kPa, {} pressure, rim fixed): {}", s.inflation_Pa * 1e-3,
                    newton.follower_pressure ? "follower" : "dead", inflated.report.BriefReport()));
    t0 = Clock::now();
    const std::vector<Eigen::Vector3d>& resultants = inflated.internal.resultants;
    int tread = 0;
    for (std::size_t e = 0; e < resultants.size(); ++e) {
      if (s.mesh.groups[e] != tire::ElementGroup::kTread) continue;
      result.tread_mean_hoop_N_m += resultants[e](0);
      result.tread_mean_meridional_N_m += resultants[e](1);
      ++tread;
    }
    if (tread > 0) {
      result.tread_mean_hoop_N_m /= tread;
      result.tread_mean_meridional_N_m /= tread;
    }
    // The tangent at the inflated equilibrium: K_t (consistent by default, corotational.hpp)
    // minus the follower pressure's load stiffness. Its symmetric part is the whole of it here:
    // the loaded inner surface ends at the beads, which the rim holds (follower_pressure.hpp).
    K = s.options.modal_tangent == newton.tangent
            ? inflated.internal.tangent
            : CorotationalInternalForces(cr, inflated.state, s.options.modal_tangent).tangent;
    if (newton.follower_pressure) {
      K -= AssemblePressureLoadStiffness(s.model, inflated.state.Positions(s.model), s.inflation);
    }
    result.radial_growth_m = MeanCrownRadialGrowth(s, inflated.state);
    result.prestress_s = SecondsSince(t0);
    Say(progress,
        fmt::format("pre-stress: tangent and load stiffness {:.3f} s (tread mean N_hoop {:.0f} "
                    "N/m, N_meridional {:.0f} N/m, crown radial growth {:.2f} mm)",
                    result.prestress_s, result.tread_mean_hoop_N_m,
                    result.tread_mean_meridional_N_m, 1e3 * result.radial_growth_m));
  }

  // Rim DOFs removed: the pencil of the free DOFs only.
  t0 = Clock::now();
  result.dofs = s.model.DofCount();
  result.free = FreeDofsAfter(result.dofs, s.rim_constraints);
  result.stiffness = RestrictToFree(K, result.free);
  result.mass = RestrictToFree(M, result.free);
  result.reduction_s = SecondsSince(t0);
  result.total_s = SecondsSince(start);
  return result;
}

}  // namespace

NewtonOptions InflationNewtonOptions() {
  NewtonOptions o;
  o.residual_tolerance = 1e-6;
  o.increment_tolerance = 1e-6;
  return o;
}

bool TireStructureOptions::IsValid(std::string* why) const {
  if (!(transverse_shear_ratio > 0.0 && transverse_shear_ratio <= 1.0)) {
    if (why != nullptr) {
      *why = fmt::format("transverse_shear_ratio = {}: must be in (0, 1]", transverse_shear_ratio);
    }
    return false;
  }
  if (!assembly.IsValid(why)) return false;
  if (!inflation.IsValid(why)) return false;
  return profile.IsValid(why);
}

TireStructure BuildTireStructure(const core::Case& c, const TireStructureOptions& options) {
  std::string why;
  if (!options.IsValid(&why)) ThrowInvalid(why);
  tire::RequireAdmissibleMaterials(c.tire_spec);
  TireStructure s;
  s.options = options;
  s.inflation_Pa = c.tire.inflation_Pa;
  s.mesh = tire::BuildShellMesh(c.mesh, c.tire_spec.geometry, c.tire.width_m, options.profile);
  const tire::ShellMesh& mesh = s.mesh;

  s.model.nodes_m = mesh.nodes_m;
  // One section per meridional segment: quad q = j·(n − 1) + i has segment i (mesh.hpp), and
  // group and thickness depend on i only.
  const int segments = mesh.meridional_nodes - 1;
  for (int i = 0; i < segments; ++i) {
    const auto q = static_cast<std::size_t>(i);
    s.model.sections.push_back(TireSection(MaterialOf(c.tire_spec, mesh.groups[q]),
                                           mesh.element_thickness_m[q],
                                           options.transverse_shear_ratio));
  }
  s.model.quads.reserve(mesh.quads.size());
  for (std::size_t q = 0; q < mesh.quads.size(); ++q) {
    const auto& [a, b, cc, d] = mesh.quads[q];
    s.model.quads.push_back({d, a, b, cc});  // 1→2 circumferential, still counter-clockwise
    s.model.section_of_element.push_back(static_cast<int>(q) % segments);
    s.inflation.push_back({static_cast<int>(q), c.tire.inflation_Pa});
  }
  s.hub_node = static_cast<int>(s.model.nodes_m.size());
  s.model.nodes_m.emplace_back(Eigen::Vector3d::Zero());  // the axle centre
  s.rim_tie = {s.hub_node, mesh.rim_nodes};
  for (const int node : mesh.rim_nodes)
    for (int k = 0; k < kDofsPerNode; ++k) s.rim_constraints.push_back({node, k, 0.0});
  for (int k = 0; k < kDofsPerNode; ++k) s.rim_constraints.push_back({s.hub_node, k, 0.0});
  return s;
}

int ModalAnalysis::Find(int n, int m, std::string_view kind) const {
  for (std::size_t k = 0; k < classes.size(); ++k)
    if (classes[k].n == n && classes[k].m == m && classes[k].kind == kind)
      return static_cast<int>(k);
  return -1;
}

TireOperators InflatedOperators(const TireStructure& structure, const ProgressFn& progress) {
  return BuildOperators(structure, true, progress);
}

TireOperators UninflatedOperators(const TireStructure& structure, const ProgressFn& progress) {
  return BuildOperators(structure, false, progress);
}

ModalAnalysis ModesOf(const TireStructure& structure, const TireOperators& operators,
                      const ModalOptions& options, const ProgressFn& progress) {
  if (structure.mesh.patch_grading != 0.0) {
    throw core::InputError(core::ValueError("mesh.patch_grading", structure.mesh.patch_grading,
                                            "modes are classified on equal circumferential steps",
                                            "0 for a modal analysis"));
  }
  std::string why;
  if (!options.IsValid(&why)) {
    core::InputErrorInfo info;
    info.problem = "modal options: " + why;
    throw core::InputError(info);
  }
  const Clock::time_point start = Clock::now();
  ModalAnalysis result;
  result.prestressed = operators.prestressed;
  result.inflation_Pa = operators.inflation_Pa;
  result.inflation = operators.inflation;
  result.radial_growth_m = operators.radial_growth_m;
  result.tread_mean_hoop_N_m = operators.tread_mean_hoop_N_m;
  result.tread_mean_meridional_N_m = operators.tread_mean_meridional_N_m;
  result.assembly_s = operators.assembly_s;
  result.prestress_s = operators.prestress_s;
  result.reduction_s = operators.reduction_s;

  const ModalResult modes = LowestModes(operators.stiffness, operators.mass, options);
  result.modal = modes.summary;
  Say(progress,
      fmt::format("factor K − σM: {:.3f} s; Lanczos: {} modes, {} restarts, {} solves, {:.3f} s",
                  modes.summary.factor_s, modes.summary.converged, modes.summary.iterations,
                  modes.summary.operations, modes.summary.solve_s));

  Clock::time_point t0 = Clock::now();
  const auto count = static_cast<int>(modes.frequencies_Hz.size());
  result.shapes.resize(operators.dofs, count);
  for (int k = 0; k < count; ++k)
    result.shapes.col(k) = ExpandFromFree(modes.shapes.col(k), operators.free);
  result.reduction_s += SecondsSince(t0);
  result.frequencies_Hz = modes.frequencies_Hz;
  t0 = Clock::now();
  for (int k = 0; k < count; ++k)
    result.classes.push_back(tire::ClassifyMode(
        structure.mesh,
        result.shapes.col(k).head(6 * static_cast<Eigen::Index>(structure.mesh.nodes_m.size()))));
  result.classify_s = SecondsSince(t0);
  result.total_s = operators.total_s + SecondsSince(start);
  return result;
}

ModalAnalysis InflatedModes(const TireStructure& structure, const ModalOptions& options,
                            const ProgressFn& progress) {
  return ModesOf(structure, InflatedOperators(structure, progress), options, progress);
}

ModalAnalysis UninflatedModes(const TireStructure& structure, const ModalOptions& options,
                              const ProgressFn& progress) {
  return ModesOf(structure, UninflatedOperators(structure, progress), options, progress);
}

}  // namespace tpn::structure
