// The refinement indicators of criterion.hpp: gradient magnitudes on the stretched grid.
#include <cmath>

#include <tbb/parallel_for.h>

#include "core/error.hpp"
#include "remesh/criterion.hpp"
#include "remesh/detail.hpp"

namespace tpn::remesh {
namespace {

// d/dx at cell i = w[0] q[i0] + w[1] q[i1] + w[2] q[i2].
struct Stencil {
  std::array<int, 3> index{};
  std::array<double, 3> weight{};
};

// Three-point derivative on non-uniform centres (exact for quadratics), two-point at the ends.
std::vector<Stencil> DerivativeStencils(std::span<const double> faces) {
  const std::vector<double> x = CellCentres(faces);
  const int n = static_cast<int>(x.size());
  std::vector<Stencil> st(n);
  if (n < 2) return st;  // one cell: no derivative along this axis
  for (int i = 0; i < n; ++i) {
    if (i == 0 || i == n - 1) {
      const int a = i == 0 ? 0 : n - 2;
      const double d = 1.0 / (x[a + 1] - x[a]);
      st[i] = {{a, a, a + 1}, {0.0, -d, d}};
      continue;
    }
    const double hm = x[i] - x[i - 1], hp = x[i + 1] - x[i];
    st[i] = {{i - 1, i, i + 1},
             {-hp / (hm * (hm + hp)), (hp - hm) / (hm * hp), hm / (hp * (hm + hp))}};
  }
  return st;
}

}  // namespace

std::vector<double> GradientMagnitude(const TensorGrid& grid, std::span<const double> field) {
  CheckGrid(grid, "grid");
  detail::CheckSize("field", field.size(), static_cast<std::size_t>(grid.CellCount()));
  const std::array<std::vector<Stencil>, 3> st{DerivativeStencils(grid.faces_m[0]),
                                               DerivativeStencils(grid.faces_m[1]),
                                               DerivativeStencils(grid.faces_m[2])};
  const int nx = grid.Cells(0), ny = grid.Cells(1), nz = grid.Cells(2);
  std::vector<double> out(field.size());
  tbb::parallel_for(0, ny * nz, [&](int line) {
    const int j = line % ny, k = line / ny;
    for (int i = 0; i < nx; ++i) {
      double g2 = 0;
      double d = 0;
      for (int m = 0; m < 3; ++m)
        d += st[0][i].weight[m] * field[FlatIndex(grid, st[0][i].index[m], j, k)];
      g2 += d * d;
      d = 0;
      for (int m = 0; m < 3; ++m)
        d += st[1][j].weight[m] * field[FlatIndex(grid, i, st[1][j].index[m], k)];
      g2 += d * d;
      d = 0;
      for (int m = 0; m < 3; ++m)
        d += st[2][k].weight[m] * field[FlatIndex(grid, i, j, st[2][k].index[m])];
      g2 += d * d;
      out[FlatIndex(grid, i, j, k)] = std::sqrt(g2);
    }
  });
  return out;
}

std::vector<double> ComputeIndicator(const TensorGrid& grid, Indicator indicator,
                                     const FlowFields& fields) {
  const auto cells = static_cast<std::size_t>(grid.CellCount());
  std::vector<double> pressure, velocity;
  if (indicator != Indicator::kVelocityGradient)
    pressure = GradientMagnitude(grid, fields.pressure_Pa);
  if (indicator != Indicator::kPressureGradient) {
    velocity.assign(cells, 0.0);
    for (int c = 0; c < 3; ++c) {
      const std::vector<double> g = GradientMagnitude(grid, fields.velocity_m_s[c]);
      for (std::size_t e = 0; e < cells; ++e) velocity[e] += g[e];
    }
  }
  if (indicator == Indicator::kPressureGradient) return pressure;
  if (indicator == Indicator::kVelocityGradient) return velocity;
  const double mp = detail::DeterministicSum(pressure) / static_cast<double>(cells);
  const double mv = detail::DeterministicSum(velocity) / static_cast<double>(cells);
  std::vector<double> both(cells, 0.0);
  tbb::parallel_for(std::size_t{0}, cells, [&](std::size_t e) {
    double f = 0;
    if (mp > 0) f += pressure[e] / mp;
    if (mv > 0) f += velocity[e] / mv;
    both[e] = f;
  });
  return both;
}

}  // namespace tpn::remesh
