#include "structure/linear_static.hpp"

#include <chrono>
#include <cmath>

#include <fmt/format.h>
#include <Eigen/SparseCholesky>

#include "core/error.hpp"
#include "core/timing.hpp"

namespace tpn::structure {
namespace {

using core::Clock;
using core::SecondsSince;

[[noreturn]] void ThrowInput(std::string key, std::string value, std::string problem,
                             std::string accepted) {
  throw core::InputError(
      core::ValueError(std::move(key), std::move(value), std::move(problem), std::move(accepted)));
}

void CheckElement(const ShellModel& model, int element, const char* what) {
  if (element < 0 || static_cast<std::size_t>(element) >= model.quads.size()) {
    ThrowInput(what, std::to_string(element), "element out of range",
               fmt::format("0 to {}", static_cast<std::int64_t>(model.quads.size()) - 1));
  }
}

}  // namespace

std::string LinearStaticSummary::BriefReport() const {
  return fmt::format(
      "linear static: {} DOFs ({} free, {} constrained), nnz(K) {}, nnz(L) {}, assembly {:.3f} s, "
      "analyze {:.3f} s, factor {:.3f} s, solve {:.3f} s, relative residual {:.2e}, negative "
      "pivots {}",
      dofs, free_dofs, constrained_dofs, stiffness_nonzeros, factor_nonzeros, assembly_s, analyze_s,
      factor_s, solve_s, relative_residual, negative_pivots);
}

Eigen::VectorXd AssembleLoadVector(const ShellModel& model, const LinearStaticProblem& problem) {
  Eigen::VectorXd f = Eigen::VectorXd::Zero(model.DofCount());
  const auto nn = static_cast<int>(model.nodes_m.size());
  for (const NodalLoad& l : problem.nodal_loads) {
    if (l.node < 0 || l.node >= nn) {
      ThrowInput("nodal_loads.node", std::to_string(l.node), "node out of range",
                 fmt::format("0 to {}", nn - 1));
    }
    f.segment<kDofsPerNode>(GlobalDof(l.node, 0)) += l.load;
  }
  auto add_uniform = [&](int element, const Eigen::Vector3d& force_per_area) {
    const ElementNodes x = model.ElementCoordinates(element);
    const std::array<double, 4> area = NodalAreas(x);
    const auto& quad = model.quads[static_cast<std::size_t>(element)];
    for (int i = 0; i < 4; ++i) f.segment<3>(GlobalDof(quad[i], 0)) += area[i] * force_per_area;
  };
  for (const PressureLoad& p : problem.pressures) {
    CheckElement(model, p.element, "pressures.element");
    const ElementFrame frame = ComputeElementFrame(model.ElementCoordinates(p.element));
    add_uniform(p.element, p.pressure_Pa * Eigen::Vector3d(frame.rotation.row(2).transpose()));
  }
  for (const SurfaceTraction& t : problem.tractions) {
    CheckElement(model, t.element, "tractions.element");
    add_uniform(t.element, t.traction_N_m2);
  }
  return f;
}

Eigen::VectorXd PrescribedValues(int dofs, const std::vector<DofConstraint>& constraints) {
  Eigen::VectorXd prescribed = Eigen::VectorXd::Constant(dofs, std::nan(""));
  for (const DofConstraint& c : constraints) {
    const int dof = GlobalDof(c.node, c.component);
    if (c.component < 0 || c.component >= kDofsPerNode || dof < 0 || dof >= dofs) {
      ThrowInput("constraints", fmt::format("node {} component {}", c.node, c.component),
                 "DOF out of range",
                 fmt::format("node 0 to {}, component 0 to 5", dofs / kDofsPerNode - 1));
    }
    if (!std::isfinite(c.value)) {
      ThrowInput("constraints", fmt::format("node {} component {}", c.node, c.component),
                 fmt::format("prescribed value {} is not finite", c.value), "a finite value");
    }
    if (!std::isnan(prescribed[dof]) && prescribed[dof] != c.value) {
      ThrowInput("constraints", fmt::format("node {} component {}", c.node, c.component),
                 fmt::format("constrained twice, to {} and {}", prescribed[dof], c.value),
                 "one value per DOF");
    }
    prescribed[dof] = c.value;
  }
  return prescribed;
}

Eigen::VectorXd SolveWithConstraints(const Eigen::SparseMatrix<double>& stiffness,
                                     const Eigen::VectorXd& load,
                                     const std::vector<DofConstraint>& constraints,
                                     LinearStaticSummary* summary) {
  const auto n = static_cast<int>(stiffness.rows());
  LinearStaticSummary s;
  if (summary != nullptr) s.assembly_s = summary->assembly_s;
  s.dofs = n;
  s.stiffness_nonzeros = stiffness.nonZeros();

  const Eigen::VectorXd prescribed = PrescribedValues(n, constraints);
  std::vector<int> free_index(static_cast<std::size_t>(n), -1);
  int nf = 0;
  for (int i = 0; i < n; ++i) {
    if (std::isnan(prescribed[i])) free_index[static_cast<std::size_t>(i)] = nf++;
  }
  s.free_dofs = nf;
  s.constrained_dofs = n - nf;

  // Free–free lower triangle and the reduced right-hand side f_f − K_fp u_p.
  Eigen::VectorXd rhs(nf);
  for (int i = 0; i < n; ++i) {
    const int fi = free_index[static_cast<std::size_t>(i)];
    if (fi >= 0) rhs[fi] = load[i];
  }
  std::vector<Eigen::Triplet<double>> triplets;
  triplets.reserve(static_cast<std::size_t>(stiffness.nonZeros() / 2 + n));
  for (int col = 0; col < stiffness.outerSize(); ++col) {
    const int fc = free_index[static_cast<std::size_t>(col)];
    for (Eigen::SparseMatrix<double>::InnerIterator it(stiffness, col); it; ++it) {
      const int fr = free_index[static_cast<std::size_t>(it.row())];
      if (fr < 0) continue;
      if (fc >= 0) {
        if (fr >= fc) triplets.emplace_back(fr, fc, it.value());
      } else if (prescribed[col] != 0.0) {
        rhs[fr] -= it.value() * prescribed[col];
      }
    }
  }
  Eigen::SparseMatrix<double> kff(nf, nf);
  kff.setFromTriplets(triplets.begin(), triplets.end());

  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>, Eigen::Lower, Eigen::AMDOrdering<int>> ldlt;
  auto t0 = Clock::now();
  ldlt.analyzePattern(kff);
  s.analyze_s = SecondsSince(t0);
  t0 = Clock::now();
  ldlt.factorize(kff);
  s.factor_s = SecondsSince(t0);
  if (ldlt.info() != Eigen::Success) {
    throw core::NumericalError(
        "linear static: the LDLT factorisation of the constrained stiffness failed (zero pivot): "
        "a rigid-body mode or a DOF that no element or constraint holds");
  }
  const Eigen::VectorXd d = ldlt.vectorD();
  s.factor_nonzeros = ldlt.matrixL().nestedExpression().nonZeros();
  s.negative_pivots = static_cast<int>((d.array() < 0).count());
  s.min_pivot_ratio = nf > 0 ? d.cwiseAbs().minCoeff() / d.cwiseAbs().maxCoeff() : 1.0;

  t0 = Clock::now();
  const Eigen::VectorXd uf = ldlt.solve(rhs);
  s.solve_s = SecondsSince(t0);
  const Eigen::VectorXd residual = kff.selfadjointView<Eigen::Lower>() * uf - rhs;
  const double rhs_norm = rhs.norm();
  s.relative_residual = rhs_norm > 0 ? residual.norm() / rhs_norm : residual.norm();

  Eigen::VectorXd u(n);
  for (int i = 0; i < n; ++i) {
    const int fi = free_index[static_cast<std::size_t>(i)];
    u[i] = fi >= 0 ? uf[fi] : prescribed[i];
  }
  if (summary != nullptr) *summary = s;
  return u;
}

Eigen::VectorXd SolveLinearStatic(const ShellModel& model, const LinearStaticProblem& problem,
                                  const LinearStaticOptions& options,
                                  LinearStaticSummary* summary) {
  const auto t0 = Clock::now();
  const Eigen::SparseMatrix<double> k = AssembleStiffness(model, options.assembly);
  const Eigen::VectorXd f = AssembleLoadVector(model, problem);
  LinearStaticSummary s;
  s.assembly_s = SecondsSince(t0);
  const Eigen::VectorXd u = SolveWithConstraints(k, f, problem.constraints, &s);
  if (summary != nullptr) *summary = s;
  return u;
}

FreeDofs FreeDofsAfter(int dofs, const std::vector<DofConstraint>& constraints) {
  FreeDofs free;
  free.index.assign(static_cast<std::size_t>(dofs), 0);
  for (const DofConstraint& c : constraints)
    free.index[static_cast<std::size_t>(GlobalDof(c.node, c.component))] = -1;
  for (int& i : free.index) i = i < 0 ? -1 : free.count++;
  return free;
}

Eigen::VectorXd RestrictToFree(const Eigen::VectorXd& all, const FreeDofs& free) {
  Eigen::VectorXd v(free.count);
  for (std::size_t d = 0; d < free.index.size(); ++d)
    if (free.index[d] >= 0) v(free.index[d]) = all(static_cast<Eigen::Index>(d));
  return v;
}

Eigen::VectorXd ExpandFromFree(const Eigen::VectorXd& free_values, const FreeDofs& free) {
  Eigen::VectorXd all = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(free.index.size()));
  for (std::size_t d = 0; d < free.index.size(); ++d)
    if (free.index[d] >= 0) all(static_cast<Eigen::Index>(d)) = free_values(free.index[d]);
  return all;
}

Eigen::SparseMatrix<double> RestrictToFree(const Eigen::SparseMatrix<double>& a,
                                           const FreeDofs& free) {
  std::vector<Eigen::Triplet<double>> triplets;
  triplets.reserve(static_cast<std::size_t>(a.nonZeros()));
  for (int col = 0; col < a.outerSize(); ++col) {
    const int fc = free.index[static_cast<std::size_t>(col)];
    if (fc < 0) continue;
    for (Eigen::SparseMatrix<double>::InnerIterator it(a, col); it; ++it) {
      const int fr = free.index[static_cast<std::size_t>(it.row())];
      if (fr >= 0) triplets.emplace_back(fr, fc, it.value());
    }
  }
  Eigen::SparseMatrix<double> r(free.count, free.count);
  r.setFromTriplets(triplets.begin(), triplets.end());
  return r;
}

}  // namespace tpn::structure
