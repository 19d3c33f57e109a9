#include "fluid/immersed.hpp"

#include <fmt/format.h>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include "core/error.hpp"
#include "core/timing.hpp"

namespace tpn::fluid {

namespace {

// Closest point of triangle (a, b, c) to p as barycentric weights (Voronoi regions of the
// vertices, edges and face; Ericson, Real-Time Collision Detection, §5.1.5).
std::array<double, 3> ClosestBarycentric(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                                         const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  const Eigen::Vector3d ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return {1, 0, 0};
  const Eigen::Vector3d bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return {0, 1, 0};
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) {
    const double v = d1 / (d1 - d3);
    return {1 - v, v, 0};
  }
  const Eigen::Vector3d cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return {0, 0, 1};
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) {
    const double w = d2 / (d2 - d6);
    return {1 - w, 0, w};
  }
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) {
    const double w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
    return {0, 1 - w, w};
  }
  const double denom = 1.0 / (va + vb + vc);
  const double v = vb * denom, w = vc * denom;
  return {1 - v - w, v, w};
}

// First cell whose centre is ≥ x and last cell whose centre is ≤ x, clamped to the interior.
int FirstCentreAtOrAbove(const Axis& a, double x) {
  const int n = a.Cells();
  int lo = 0, hi = n;  // binary search on the interior centres
  while (lo < hi) {
    const int mid = (lo + hi) / 2;
    if (a.Centre_m(mid) < x)
      lo = mid + 1;
    else
      hi = mid;
  }
  return lo;
}

// Every directed edge (a, b) must be matched by exactly one (b, a): closed and consistently
// oriented (the parity classification needs both).
void CheckClosed(const BodySurface& surface) {
  std::map<std::pair<int, int>, int> edges;
  for (const auto& t : surface.triangles)
    for (int e = 0; e < 3; ++e)
      ++edges[{t[static_cast<std::size_t>(e)], t[static_cast<std::size_t>((e + 1) % 3)]}];
  for (const auto& [edge, count] : edges) {
    const auto back = edges.find({edge.second, edge.first});
    if (count != 1 || back == edges.end() || back->second != 1)
      throw core::InputError(core::ValueError(
          "immersed body surface", fmt::format("edge ({}, {})", edge.first, edge.second),
          count != 1 ? "edge used twice in the same direction (inconsistent orientation)"
                     : "edge with one triangle only (the surface is not closed)",
          "a closed, consistently oriented triangulated surface"));
  }
}

}  // namespace

ImmersedBody::ImmersedBody(Solver& solver, BodySurface surface, ImmersedOptions options)
    : solver_(solver), surface_(std::move(surface)), options_(options) {
  domain_wall_distance_m_ = solver_.wall_distance();
  Update(surface_);
  solver_.SetGhostFill([this](Solver&, FlowState& q, double) { Fill(q); });
}

ImmersedBody::~ImmersedBody() {
  solver_.SetGhostFill({});
}

void ImmersedBody::Update(const BodySurface& surface) {
  const std::size_t nv = surface.vertices_m.size();
  const auto check_size = [&](const std::vector<Eigen::Vector3d>& v, const char* what) {
    if (!v.empty() && v.size() != nv)
      throw core::InputError(core::ValueError(fmt::format("immersed body {}", what),
                                              static_cast<double>(v.size()), "wrong size",
                                              fmt::format("one per vertex ({}) or none", nv)));
  };
  check_size(surface.velocities_m_s, "velocities");
  check_size(surface.accelerations_m_s2, "accelerations");
  const bool same_topology = built_vertices_m_.size() == nv &&
                             (&surface == &surface_ || surface.triangles == surface_.triangles);
  if (!same_topology) {  // checked once per topology, not on every step's update
    for (const auto& t : surface.triangles)
      for (int v : t)
        if (v < 0 || static_cast<std::size_t>(v) >= nv)
          throw core::InputError(core::ValueError("immersed body triangle vertex", v,
                                                  "vertex id out of range",
                                                  fmt::format("0 to {}", nv - 1)));
    CheckClosed(surface);
  }
  if (&surface != &surface_) surface_ = surface;
  double moved = std::numeric_limits<double>::infinity();
  if (same_topology && built_vertices_m_.size() == nv) {
    moved = 0.0;
    for (std::size_t v = 0; v < nv; ++v)
      moved = std::max(moved, (surface_.vertices_m[v] - built_vertices_m_[v]).norm());
  }
  if (moved > options_.rebuild_fraction * solver_.grid().MinSpacing_m())
    Build();
  else
    UpdateWallMotion();
}

void ImmersedBody::Build() {
  const auto start = core::Clock::now();
  const Grid& g = solver_.grid();
  const int nx = g.Cells(0), ny = g.Cells(1), nz = g.Cells(2);
  const auto& X = g.axes[0];
  const auto& Y = g.axes[1];
  const auto& Z = g.axes[2];
  const auto& V = surface_.vertices_m;

  // 1. Crossings of each interior column (x_i, y_j) with the surface. The column is moved by a
  // tiny irrational fraction of a cell so that it never passes exactly through an edge or vertex.
  std::vector<std::vector<double>> crossings(static_cast<std::size_t>(nx) *
                                             static_cast<std::size_t>(ny));
  const double hmin = g.MinSpacing_m();
  const double ex = 0.7236067977e-7 * hmin, ey = 0.4142135624e-7 * hmin;
  for (const auto& t : surface_.triangles) {
    const Eigen::Vector3d& a = V[static_cast<std::size_t>(t[0])];
    const Eigen::Vector3d& b = V[static_cast<std::size_t>(t[1])];
    const Eigen::Vector3d& c = V[static_cast<std::size_t>(t[2])];
    const double x0 = std::min({a.x(), b.x(), c.x()}), x1 = std::max({a.x(), b.x(), c.x()});
    const double y0 = std::min({a.y(), b.y(), c.y()}), y1 = std::max({a.y(), b.y(), c.y()});
    const double area2 = (b.x() - a.x()) * (c.y() - a.y()) - (c.x() - a.x()) * (b.y() - a.y());
    if (area2 == 0.0) continue;  // vertical in projection: no column crosses its interior
    for (int i = FirstCentreAtOrAbove(X, x0 - ex); i < nx && X.Centre_m(i) + ex <= x1; ++i)
      for (int j = FirstCentreAtOrAbove(Y, y0 - ey); j < ny && Y.Centre_m(j) + ey <= y1; ++j) {
        const double px = X.Centre_m(i) + ex, py = Y.Centre_m(j) + ey;
        const double w0 = ((b.x() - px) * (c.y() - py) - (c.x() - px) * (b.y() - py)) / area2;
        const double w1 = ((c.x() - px) * (a.y() - py) - (a.x() - px) * (c.y() - py)) / area2;
        const double w2 = 1.0 - w0 - w1;
        if (w0 < 0 || w1 < 0 || w2 < 0) continue;
        crossings[static_cast<std::size_t>(i) +
                  static_cast<std::size_t>(nx) * static_cast<std::size_t>(j)]
            .push_back(w0 * a.z() + w1 * b.z() + w2 * c.z());
      }
  }

  // 2. Solid cells by parity below each centre.
  auto& kind = solver_.cell_kinds();
  std::fill(kind.begin(), kind.end(), CellKind::kFluid);
  std::int64_t solid = 0;
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      auto& zs = crossings[static_cast<std::size_t>(i) +
                           static_cast<std::size_t>(nx) * static_cast<std::size_t>(j)];
      if (zs.empty()) continue;
      if (zs.size() % 2 != 0)
        throw core::InputError(core::ValueError(
            "immersed body surface",
            fmt::format("column x = {:.4f} m, y = {:.4f} m", X.Centre_m(i), Y.Centre_m(j)),
            fmt::format("the surface is not closed ({} crossings)", zs.size()),
            "a closed, consistently oriented triangulated surface"));
      std::sort(zs.begin(), zs.end());
      std::size_t below = 0;
      for (int k = 0; k < nz; ++k) {
        const double z = Z.Centre_m(k);
        while (below < zs.size() && zs[below] < z) ++below;
        if (below % 2 == 1) {
          kind[g.Index(i, j, k)] = CellKind::kSolid;
          ++solid;
        }
      }
    }

  // 3. Ghosts: solid cells within kGhost of a fluid cell along an axis, or within 2 in every
  // direction (the viscous stress of a neighbour reaches diagonally).
  const auto st = g.Strides();
  std::vector<std::size_t> ghost_cells;
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        const std::size_t p = g.Index(i, j, k);
        if (kind[p] != CellKind::kSolid) continue;
        bool near_fluid = false;
        for (int d = 0; d < 3 && !near_fluid; ++d)
          for (int o = -kGhost; o <= kGhost && !near_fluid; ++o)
            if (o != 0 && kind[static_cast<std::size_t>(static_cast<std::ptrdiff_t>(p) +
                                                        o * st[static_cast<std::size_t>(d)])] ==
                              CellKind::kFluid)
              near_fluid = true;
        for (int c = -2; c <= 2 && !near_fluid; ++c)
          for (int b = -2; b <= 2 && !near_fluid; ++b)
            for (int a = -2; a <= 2 && !near_fluid; ++a)
              if (kind[static_cast<std::size_t>(static_cast<std::ptrdiff_t>(p) + a + b * st[1] +
                                                c * st[2])] == CellKind::kFluid)
                near_fluid = true;
        if (near_fluid) ghost_cells.push_back(p);
      }
  for (std::size_t p : ghost_cells) kind[p] = CellKind::kGhost;
  solver_.CellKindsChanged();

  // 4. Distance to the surface in a band of kGhost + 1 cells around every triangle (closest
  // point, triangle and barycentric weights), by z-planes in parallel: each plane loops over the
  // triangles whose band reaches it, so there are no races, and ties go to the lower triangle id.
  const std::size_t n = g.PaddedSize();
  std::vector<double> best(n, std::numeric_limits<double>::infinity());
  std::vector<int> best_triangle(n, -1);
  std::vector<std::array<double, 3>> best_bary(n);
  struct Range {
    int i0, i1, j0, j1, k0, k1;
  };
  std::vector<Range> ranges(surface_.triangles.size());
  std::vector<std::vector<int>> by_plane(static_cast<std::size_t>(nz));
  for (std::size_t t = 0; t < surface_.triangles.size(); ++t) {
    const auto& tr = surface_.triangles[t];
    Eigen::Vector3d lo = V[static_cast<std::size_t>(tr[0])], hi = lo;
    for (int v : tr) {
      lo = lo.cwiseMin(V[static_cast<std::size_t>(v)]);
      hi = hi.cwiseMax(V[static_cast<std::size_t>(v)]);
    }
    constexpr int kReach = kGhost + 1;
    Range r{std::max(0, X.CellOf(lo.x()) - kReach), std::min(nx - 1, X.CellOf(hi.x()) + kReach),
            std::max(0, Y.CellOf(lo.y()) - kReach), std::min(ny - 1, Y.CellOf(hi.y()) + kReach),
            std::max(0, Z.CellOf(lo.z()) - kReach), std::min(nz - 1, Z.CellOf(hi.z()) + kReach)};
    if (hi.z() < Z.Lower_m()) continue;  // entirely below the domain (under the road)
    ranges[t] = r;
    for (int k = r.k0; k <= r.k1; ++k)
      by_plane[static_cast<std::size_t>(k)].push_back(static_cast<int>(t));
  }
  tbb::parallel_for(tbb::blocked_range<int>(0, nz), [&](const tbb::blocked_range<int>& rk) {
    for (int k = rk.begin(); k != rk.end(); ++k)
      for (int t : by_plane[static_cast<std::size_t>(k)]) {
        const auto& tr = surface_.triangles[static_cast<std::size_t>(t)];
        const Eigen::Vector3d& a = V[static_cast<std::size_t>(tr[0])];
        const Eigen::Vector3d& b = V[static_cast<std::size_t>(tr[1])];
        const Eigen::Vector3d& c = V[static_cast<std::size_t>(tr[2])];
        const Range& r = ranges[static_cast<std::size_t>(t)];
        for (int j = r.j0; j <= r.j1; ++j)
          for (int i = r.i0; i <= r.i1; ++i) {
            const Eigen::Vector3d x(X.Centre_m(i), Y.Centre_m(j), Z.Centre_m(k));
            const auto w = ClosestBarycentric(x, a, b, c);
            const double d = (w[0] * a + w[1] * b + w[2] * c - x).norm();
            const std::size_t p = g.Index(i, j, k);
            if (d < best[p]) {  // triangles come in increasing id: ties keep the lower one
              best[p] = d;
              best_triangle[p] = t;
              best_bary[p] = w;
            }
          }
      }
  });

  // 5. Wall distance for the Smagorinsky limit: the domain's walls and the body.
  std::vector<double> wall = domain_wall_distance_m_;
  for (std::size_t p = 0; p < n; ++p) wall[p] = std::min(wall[p], best[p]);
  solver_.SetWallDistance(std::move(wall));

  // 6. Ghost data: the closest point, the image point and its interpolation stencil.
  ghosts_.assign(ghost_cells.size(), Ghost{});
  std::int64_t isolated = 0;
  const auto& kind_c = solver_.cell_kinds();
  for (std::size_t gi = 0; gi < ghost_cells.size(); ++gi) {
    Ghost& gh = ghosts_[gi];
    const std::size_t p = ghost_cells[gi];
    gh.cell = p;
    // Cell indices of p.
    const int i = static_cast<int>(p % static_cast<std::size_t>(st[1])) - kGhost;
    const int j = static_cast<int>((p / static_cast<std::size_t>(st[1])) %
                                   static_cast<std::size_t>(g.Padded(1))) -
                  kGhost;
    const int k = static_cast<int>(p / static_cast<std::size_t>(st[2])) - kGhost;
    const Eigen::Vector3d x(X.Centre_m(i), Y.Centre_m(j), Z.Centre_m(k));
    gh.triangle = best_triangle[p];
    if (gh.triangle < 0) {  // outside every band: cannot happen for a ghost; stay at rest
      gh.corner_count = 0;
      ++isolated;
      continue;
    }
    gh.barycentric = best_bary[p];
    const auto& tr = surface_.triangles[static_cast<std::size_t>(gh.triangle)];
    const Eigen::Vector3d& a = V[static_cast<std::size_t>(tr[0])];
    const Eigen::Vector3d& b = V[static_cast<std::size_t>(tr[1])];
    const Eigen::Vector3d& c = V[static_cast<std::size_t>(tr[2])];
    const Eigen::Vector3d B = gh.barycentric[0] * a + gh.barycentric[1] * b + gh.barycentric[2] * c;
    gh.distance_m = (B - x).norm();
    const Eigen::Vector3d face = (b - a).cross(c - a).normalized();
    gh.normal = gh.distance_m > 1e-9 * hmin ? Eigen::Vector3d((B - x) / gh.distance_m) : face;
    const Eigen::Vector3d image = 2.0 * B - x;
    // Trilinear stencil at the image point over interior fluid cells only: a domain ghost
    // mirrors the cells next to the wall, which under the contact patch are this body's own
    // ghosts (a feedback that the road's mirror turns into an odd–even instability).
    const TrilinearStencil st = TrilinearAt(g, {image.x(), image.y(), image.z()});
    double total = 0.0;
    for (std::size_t m = 0; m < 8; ++m) {
      const auto [ii, jj, kk] = st.cell[m];
      if (ii < 0 || jj < 0 || kk < 0 || ii >= nx || jj >= ny || kk >= nz) continue;
      const std::size_t q = g.Index(ii, jj, kk);
      if (kind_c[q] != CellKind::kFluid || st.weight[m] <= 0) continue;
      gh.corners[static_cast<std::size_t>(gh.corner_count)] = q;
      gh.weights[static_cast<std::size_t>(gh.corner_count)] = st.weight[m];
      ++gh.corner_count;
      total += st.weight[m];
    }
    if (total < 1e-3) {  // no fluid around the image point (a closing wedge): nearest fluid cells
      gh.corner_count = 0;
      total = 0.0;
      std::vector<std::pair<double, std::size_t>> near;
      const int ci = X.CellOf(image.x()), cj = Y.CellOf(image.y()), ck = Z.CellOf(image.z());
      for (int dk = -2; dk <= 2; ++dk)
        for (int dj = -2; dj <= 2; ++dj)
          for (int di = -2; di <= 2; ++di) {
            const int ii = ci + di, jj = cj + dj, kk = ck + dk;
            if (ii < 0 || jj < 0 || kk < 0 || ii >= nx || jj >= ny || kk >= nz) continue;
            const std::size_t q = g.Index(ii, jj, kk);
            if (kind_c[q] != CellKind::kFluid) continue;
            const Eigen::Vector3d xq(X.Centre_m(ii), Y.Centre_m(jj), Z.Centre_m(kk));
            near.emplace_back((xq - image).norm(), q);
          }
      std::sort(near.begin(), near.end());
      for (std::size_t m = 0; m < near.size() && m < 8; ++m) {
        const double w = 1.0 / (near[m].first + 1e-3 * hmin);
        gh.corners[static_cast<std::size_t>(gh.corner_count)] = near[m].second;
        gh.weights[static_cast<std::size_t>(gh.corner_count)] = w;
        ++gh.corner_count;
        total += w;
      }
      ++isolated;
    }
    for (int m = 0; m < gh.corner_count; ++m) gh.weights[static_cast<std::size_t>(m)] /= total;
  }

  built_vertices_m_ = surface_.vertices_m;
  stats_.solid_cells = solid;
  stats_.ghost_cells = static_cast<std::int64_t>(ghosts_.size());
  stats_.isolated_ghosts = isolated;
  ++stats_.builds;
  UpdateWallMotion();
  stats_.last_build_s = core::SecondsSince(start);
  Fill(solver_.mutable_state());
}

void ImmersedBody::UpdateWallMotion() {
  const double rho0 = solver_.options().air.density_kg_m3;
  for (Ghost& gh : ghosts_) {
    gh.wall_velocity_m_s = VertexField(surface_.velocities_m_s, gh.triangle, gh.barycentric);
    gh.wall_pressure_jump_Pa =
        2.0 * gh.distance_m * rho0 *
        VertexField(surface_.accelerations_m_s2, gh.triangle, gh.barycentric).dot(gh.normal);
  }
}

Eigen::Vector3d ImmersedBody::VertexField(const std::vector<Eigen::Vector3d>& field, int triangle,
                                          const std::array<double, 3>& bary) const {
  if (field.empty() || triangle < 0) return Eigen::Vector3d::Zero();
  const auto& t = surface_.triangles[static_cast<std::size_t>(triangle)];
  return bary[0] * field[static_cast<std::size_t>(t[0])] +
         bary[1] * field[static_cast<std::size_t>(t[1])] +
         bary[2] * field[static_cast<std::size_t>(t[2])];
}

void ImmersedBody::Fill(FlowState& q) const {
  const AirModel& air = solver_.options().air;
  const double rho0 = air.density_kg_m3, kappa = air.bulk_modulus_Pa;
  tbb::parallel_for(
      tbb::blocked_range<std::size_t>(0, ghosts_.size(), 256),
      [&](const tbb::blocked_range<std::size_t>& r) {
        for (std::size_t gi = r.begin(); gi != r.end(); ++gi) {
          const Ghost& gh = ghosts_[gi];
          double p_image = 0.0;
          Eigen::Vector3d u_image = Eigen::Vector3d::Zero();
          for (int m = 0; m < gh.corner_count; ++m) {
            const std::size_t c = gh.corners[static_cast<std::size_t>(m)];
            const double w = gh.weights[static_cast<std::size_t>(m)];
            const double rho = q.density_kg_m3[c];
            p_image += w * kappa * (rho / rho0 - 1.0);
            for (int d = 0; d < 3; ++d)
              u_image[d] += w * q.momentum_kg_m2_s[static_cast<std::size_t>(d)][c] / rho;
          }
          const Eigen::Vector3d& u_wall = gh.wall_velocity_m_s;
          const Eigen::Vector3d u_ghost =
              gh.corner_count > 0 ? Eigen::Vector3d(2.0 * u_wall - u_image) : u_wall;
          const double p_ghost = p_image + gh.wall_pressure_jump_Pa;
          const double rho_ghost = rho0 * (1.0 + p_ghost / kappa);
          q.density_kg_m3[gh.cell] = rho_ghost;
          for (int d = 0; d < 3; ++d)
            q.momentum_kg_m2_s[static_cast<std::size_t>(d)][gh.cell] = rho_ghost * u_ghost[d];
        }
      });
}

std::vector<double> ImmersedBody::TriangleAreas_m2() const {
  std::vector<double> area;
  area.reserve(surface_.triangles.size());
  for (const auto& t : surface_.triangles) {
    const auto& V = surface_.vertices_m;
    area.push_back(0.5 *
                   (V[static_cast<std::size_t>(t[1])] - V[static_cast<std::size_t>(t[0])])
                       .cross(V[static_cast<std::size_t>(t[2])] - V[static_cast<std::size_t>(t[0])])
                       .norm());
  }
  return area;
}

std::vector<Eigen::Vector3d> ImmersedBody::Traction_Pa() const {
  const Grid& g = solver_.grid();
  const auto& V = surface_.vertices_m;
  const double rho0 = solver_.options().air.density_kg_m3;
  const double mu0 = rho0 * solver_.options().air.kinematic_viscosity_m2_s;
  const std::array<double, 3> third = {1.0 / 3, 1.0 / 3, 1.0 / 3};
  std::vector<Eigen::Vector3d> traction(surface_.triangles.size(), Eigen::Vector3d::Zero());
  for (std::size_t t = 0; t < surface_.triangles.size(); ++t) {
    const auto& tr = surface_.triangles[t];
    const Eigen::Vector3d& a = V[static_cast<std::size_t>(tr[0])];
    const Eigen::Vector3d& b = V[static_cast<std::size_t>(tr[1])];
    const Eigen::Vector3d& c = V[static_cast<std::size_t>(tr[2])];
    const Eigen::Vector3d centroid = (a + b + c) / 3.0;
    const Eigen::Vector3d n = (b - a).cross(c - a).normalized();
    if (centroid.z() < g.axes[2].Lower_m()) continue;  // under the road: no air
    const double h =
        std::cbrt(g.Volume_m3(g.axes[0].CellOf(centroid.x()), g.axes[1].CellOf(centroid.y()),
                              g.axes[2].CellOf(centroid.z())));
    const double delta = options_.traction_probe_cells * h;
    const Eigen::Vector3d probe = centroid + delta * n;
    const Eigen::Vector3d u_wall = VertexField(surface_.velocities_m_s, static_cast<int>(t), third);
    const double a_n = VertexField(surface_.accelerations_m_s2, static_cast<int>(t), third).dot(n);
    const double p_wall = solver_.InterpolatePressure_Pa(probe) + delta * rho0 * a_n;
    Eigen::Vector3d slip = solver_.InterpolateVelocity_m_s(probe) - u_wall;
    slip -= slip.dot(n) * n;
    traction[t] = -p_wall * n + mu0 * slip / delta;
  }
  return traction;
}

Eigen::Vector3d ImmersedBody::Force_N() const {
  const auto traction = Traction_Pa();
  const auto area = TriangleAreas_m2();
  Eigen::Vector3d f = Eigen::Vector3d::Zero();
  for (std::size_t t = 0; t < traction.size(); ++t) f += traction[t] * area[t];
  return f;
}

}  // namespace tpn::fluid
