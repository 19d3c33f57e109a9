#include "structure/benchmark_mesh.hpp"

#include <cstddef>
#include <vector>

namespace tpn::structure {

GridMesh MapGrid(int n1, int n2, const std::function<Eigen::Vector3d(double, double)>& surface,
                 const ShellSection& section) {
  GridMesh g;
  g.n1 = n1;
  g.n2 = n2;
  for (int j = 0; j <= n2; ++j) {
    for (int i = 0; i <= n1; ++i)
      g.model.nodes_m.push_back(surface(double(i) / n1, double(j) / n2));
  }
  for (int j = 0; j < n2; ++j) {
    for (int i = 0; i < n1; ++i) {
      g.model.quads.push_back(
          {g.Node(i, j), g.Node(i + 1, j), g.Node(i + 1, j + 1), g.Node(i, j + 1)});
      g.model.section_of_element.push_back(0);
    }
  }
  g.model.sections.push_back(section);
  return g;
}

void FixLineI(const GridMesh& g, int i, std::initializer_list<int> components,
              LinearStaticProblem* p) {
  for (int j = 0; j <= g.n2; ++j) {
    for (int c : components) p->constraints.push_back({g.Node(i, j), c, 0.0});
  }
}

void FixLineJ(const GridMesh& g, int j, std::initializer_list<int> components,
              LinearStaticProblem* p) {
  for (int i = 0; i <= g.n1; ++i) {
    for (int c : components) p->constraints.push_back({g.Node(i, j), c, 0.0});
  }
}

void Deduplicate(LinearStaticProblem* p) {
  std::vector<DofConstraint> out;
  std::vector<bool> seen;
  for (const DofConstraint& c : p->constraints) {
    const auto dof = static_cast<std::size_t>(GlobalDof(c.node, c.component));
    if (seen.size() <= dof) seen.resize(dof + 1, false);
    if (!seen[dof]) out.push_back(c);
    seen[dof] = true;
  }
  p->constraints = out;
}

}  // namespace tpn::structure
