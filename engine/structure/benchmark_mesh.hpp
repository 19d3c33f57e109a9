// Structured meshes of mapped surfaces and constraints on their grid lines: what the shell
// benchmarks (verification.hpp, tests/verification/structure) are built from. A surface is given
// as a map (s, t) ∈ [0, 1]² → R³; its (n1 + 1) × (n2 + 1) nodes sit at s = i/n1, t = j/n2.
#pragma once

#include <functional>
#include <initializer_list>

#include <Eigen/Core>

#include "structure/linear_static.hpp"
#include "structure/shell_model.hpp"

namespace tpn::structure {

// n1 × n2 quads of one section; node (i, j) is j·(n1 + 1) + i, quads ordered i fastest, each
// numbered counter-clockwise in (s, t) — its normal is ∂x/∂s × ∂x/∂t.
struct GridMesh {
  ShellModel model;
  int n1 = 0, n2 = 0;
  [[nodiscard]] int Node(int i, int j) const { return j * (n1 + 1) + i; }
};

GridMesh MapGrid(int n1, int n2, const std::function<Eigen::Vector3d(double, double)>& surface,
                 const ShellSection& section);

// Fixes `components` (0–5: ux uy uz θx θy θz, global) to zero on every node of grid line i
// (FixLineI) or j (FixLineJ), appending to p->constraints; corner nodes may then appear twice
// (Deduplicate).
void FixLineI(const GridMesh& g, int i, std::initializer_list<int> components,
              LinearStaticProblem* p);
void FixLineJ(const GridMesh& g, int j, std::initializer_list<int> components,
              LinearStaticProblem* p);

// Removes repeated constraints of one DOF, keeping the first (the solver needs each DOF once).
void Deduplicate(LinearStaticProblem* p);

}  // namespace tpn::structure
