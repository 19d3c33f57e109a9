// The air solver (solver.hpp). Longer than the usual 400 lines because the step's kernels live
// here next to the passes that call them: row kernels (plain vectorisable loops), then the
// right-hand side fused with the Runge–Kutta update (RkStage), the filter and the step.
#include "fluid/solver.hpp"

#include <fmt/format.h>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/error.hpp"
#include "fluid/les.hpp"

namespace tpn::fluid {

namespace {

// Carpenter & Kennedy (1994), "Fourth-order 2N-storage Runge–Kutta schemes", solution 3:
// du ← A_s du + dt·R(u, t + C_s dt); u ← u + B_s du.
constexpr std::array<double, 5> kRkA = {
    0.0, -567301805773.0 / 1357537059087.0, -2404267990393.0 / 2016746695238.0,
    -3550918686646.0 / 2091501179385.0, -1275806237668.0 / 842570457699.0};
constexpr std::array<double, 5> kRkB = {
    1432997174477.0 / 9575080441755.0, 5161836677717.0 / 13612068292357.0,
    1720146321549.0 / 2090206949498.0, 3134564353537.0 / 4481467310338.0,
    2277821191437.0 / 14882151754819.0};
constexpr std::array<double, 5> kRkC = {
    0.0, 1432997174477.0 / 9575080441755.0, 2526269341429.0 / 6820363183481.0,
    2006345519317.0 / 3224310063776.0, 2802321613138.0 / 2924317926251.0};

// Peak modified wavenumber of the five-point fourth-order derivative used twice in the viscous
// term (the diffusive bound).
constexpr double kPeakWavenumber = 1.3722;

bool Fail(std::string* why, std::string message) {
  if (why) *why = std::move(message);
  return false;
}

template <class F>
void ParallelPlanes(int k_begin, int k_end, F&& body) {
  tbb::parallel_for(tbb::blocked_range<int>(k_begin, k_end), [&](const tbb::blocked_range<int>& r) {
    for (int k = r.begin(); k != r.end(); ++k) body(k);
  });
}

// Rows (j, k) of a stencil pass, plane by plane in blocks of at most kPlaneBlock planes per task
// (small enough to share the work evenly, large enough that the z-stencil planes are reused
// within a task; the order j outer, k inner within a block measured the same). `body(scratch,
// j, k)` gets per-task scratch of scratch_size doubles.
constexpr int kPlaneBlock = 8;

template <class F>
void ParallelRows(int k_begin, int k_end, int j_begin, int j_end, std::size_t scratch_size,
                  F&& body) {
  tbb::parallel_for(
      tbb::blocked_range<int>(k_begin, k_end, kPlaneBlock),
      [&](const tbb::blocked_range<int>& r) {
        std::vector<double> scratch(scratch_size);
        for (int k = r.begin(); k != r.end(); ++k)
          for (int j = j_begin; j < j_end; ++j) body(scratch.data(), j, k);
      },
      tbb::simple_partitioner());
}

}  // namespace

double AirModel::SoundSpeed_m_s() const {
  return std::sqrt(bulk_modulus_Pa / density_kg_m3);
}

bool SolverOptions::IsValid(std::string* why) const {
  if (!(air.density_kg_m3 > 0 && std::isfinite(air.density_kg_m3)))
    return Fail(why, fmt::format("air.density_kg_m3 = {}: must be positive", air.density_kg_m3));
  if (!(air.bulk_modulus_Pa > 0 && std::isfinite(air.bulk_modulus_Pa)))
    return Fail(why,
                fmt::format("air.bulk_modulus_Pa = {}: must be positive", air.bulk_modulus_Pa));
  if (!(air.kinematic_viscosity_m2_s >= 0 && std::isfinite(air.kinematic_viscosity_m2_s)))
    return Fail(why, fmt::format("air.kinematic_viscosity_m2_s = {}: must be ≥ 0",
                                 air.kinematic_viscosity_m2_s));
  if (!(air.smagorinsky_constant >= 0 && air.smagorinsky_constant <= 0.5))
    return Fail(why, fmt::format("air.smagorinsky_constant = {}: accepted 0 to 0.5",
                                 air.smagorinsky_constant));
  if (!(courant > 0 && courant <= 2.0))
    return Fail(why, fmt::format("courant = {}: accepted 0 < Co ≤ 2.0 (stability)", courant));
  if (!(filter_strength >= 0 && filter_strength <= 0.5))
    return Fail(why, fmt::format("filter_strength = {}: accepted 0 to 0.5", filter_strength));
  for (int f = 0; f < 6; ++f) {
    const auto& b = faces[static_cast<std::size_t>(f)];
    if (!(b.sponge_thickness_m >= 0 && std::isfinite(b.sponge_thickness_m)) ||
        !(b.sponge_rate_1_s >= 0 && std::isfinite(b.sponge_rate_1_s)))
      return Fail(why, fmt::format("face {}: sponge thickness and rate must be ≥ 0", f));
  }
  return true;
}

void FlowState::Resize(std::size_t n) {
  density_kg_m3.assign(n, 0.0);
  for (auto& m : momentum_kg_m2_s) m.assign(n, 0.0);
}

Solver::Solver(Grid grid, SolverOptions options)
    : grid_(std::move(grid)), options_(std::move(options)) {
  std::string why;
  if (!options_.IsValid(&why)) throw core::InputError(core::ValueError("air solver", "", why, ""));
  for (int a = 0; a < 3; ++a) {
    const bool lo = options_.faces[static_cast<std::size_t>(2 * a)].kind == BoundaryKind::kPeriodic;
    const bool hi =
        options_.faces[static_cast<std::size_t>(2 * a + 1)].kind == BoundaryKind::kPeriodic;
    if (lo != hi || lo != grid_.axes[static_cast<std::size_t>(a)].periodic)
      throw core::InputError(core::ValueError(
          fmt::format("air solver boundary of axis {}", "xyz"[a]), "", "periodic mismatch",
          "kPeriodic on both faces of a periodic axis, or on neither"));
  }
  const std::size_t n = grid_.PaddedSize();
  q_.Resize(n);
  dq_.Resize(n);
  next_.Resize(n);
  scratch_.Resize(n);
  last_good_.Resize(n);
  for (auto& v : velocity_) v.assign(n, 0.0);
  pressure_.assign(n, 0.0);
  for (auto& s : stress_) s.assign(n, 0.0);
  for (auto& f : flux_) f.assign(n, 0.0);
  kind_.assign(n, CellKind::kFluid);

  const double c = options_.air.SoundSpeed_m_s();
  sponge_rate_1_s_.assign(n, 0.0);
  filter_ratio_.assign(n, 1.0);
  wall_distance_m_.assign(n, std::numeric_limits<double>::infinity());
  for (int k = -kGhost; k < grid_.Cells(2) + kGhost; ++k)
    for (int j = -kGhost; j < grid_.Cells(1) + kGhost; ++j)
      for (int i = -kGhost; i < grid_.Cells(0) + kGhost; ++i) {
        const std::array<double, 3> x = {grid_.axes[0].Centre_m(i), grid_.axes[1].Centre_m(j),
                                         grid_.axes[2].Centre_m(k)};
        const std::size_t p = grid_.Index(i, j, k);
        double extra = 0.0;
        for (int f = 0; f < 6; ++f) {
          const auto& b = options_.faces[static_cast<std::size_t>(f)];
          const auto& ax = grid_.axes[static_cast<std::size_t>(f / 2)];
          const double d = (f % 2 == 0) ? x[static_cast<std::size_t>(f / 2)] - ax.Lower_m()
                                        : ax.Upper_m() - x[static_cast<std::size_t>(f / 2)];
          if (b.kind == BoundaryKind::kWall)
            wall_distance_m_[p] = std::min(wall_distance_m_[p], std::abs(d));
          const double L = b.sponge_thickness_m;
          if (L > 0 && d < L) {
            const double rate = b.sponge_rate_1_s > 0 ? b.sponge_rate_1_s : 5.0 * c / L;
            const double s = std::min(1.0, (L - d) / L);
            sponge_rate_1_s_[p] += rate * s * s;
            extra = std::max(extra, options_.sponge_filter_strength * s * s);
          }
        }
        const double sigma = options_.filter_strength;
        if (sigma > 0) filter_ratio_[p] = std::min(sigma + extra, 0.5) / sigma;
      }
  sponge_filter_ratio_ = filter_ratio_;
  UpdateMixingLength();

  // Wall velocities at the face points of kWall faces.
  for (int f = 0; f < 6; ++f) {
    const auto& b = options_.faces[static_cast<std::size_t>(f)];
    if (b.kind != BoundaryKind::kWall) continue;
    const int a = f / 2;
    const int b1 = (a + 1) % 3;
    const int b2 = (a + 2) % 3;
    auto& w = wall_velocity_[static_cast<std::size_t>(f)];
    w.assign(
        static_cast<std::size_t>(grid_.Padded(b1)) * static_cast<std::size_t>(grid_.Padded(b2)),
        Eigen::Vector3d::Zero());
    if (!b.wall_velocity) continue;
    const auto& ax = grid_.axes[static_cast<std::size_t>(a)];
    for (int v = -kGhost; v < grid_.Cells(b2) + kGhost; ++v)
      for (int u = -kGhost; u < grid_.Cells(b1) + kGhost; ++u) {
        Eigen::Vector3d x;
        x[a] = (f % 2 == 0) ? ax.Lower_m() : ax.Upper_m();
        x[b1] = grid_.axes[static_cast<std::size_t>(b1)].Centre_m(u);
        x[b2] = grid_.axes[static_cast<std::size_t>(b2)].Centre_m(v);
        Eigen::Vector3d vel = b.wall_velocity(x);
        vel[a] = 0.0;  // walls move tangentially
        w[static_cast<std::size_t>(u + kGhost) +
          static_cast<std::size_t>(grid_.Padded(b1)) * static_cast<std::size_t>(v + kGhost)] = vel;
      }
  }
  SetUniform(0.0, options_.ambient_velocity_m_s);
}

void Solver::CellKindsChanged() {
  filter_ratio_ = sponge_filter_ratio_;
  const double sigma = options_.filter_strength;
  if (!(sigma > 0) || !(options_.body_filter_strength > sigma)) return;
  const double body = std::min(options_.body_filter_strength, 0.5) / sigma;
  const auto st = grid_.Strides();
  const int nx = grid_.Cells(0), ny = grid_.Cells(1), nz = grid_.Cells(2);
  ParallelPlanes(0, nz, [&](int k) {
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        const std::size_t p = grid_.Index(i, j, k);
        if (kind_[p] != CellKind::kFluid) continue;
        bool near = false;
        for (std::size_t d = 0; d < 3 && !near; ++d) {
          const int c = d == 0 ? i : (d == 1 ? j : k), n = grid_.Cells(static_cast<int>(d));
          for (int o = -kGhost; o <= kGhost && !near; ++o) {
            if (o == 0 || c + o < 0 || c + o >= n) continue;
            near = kind_[static_cast<std::size_t>(static_cast<std::ptrdiff_t>(p) + o * st[d])] !=
                   CellKind::kFluid;
          }
        }
        if (near) filter_ratio_[p] = std::max(filter_ratio_[p], body);
      }
  });
}

void Solver::UpdateMixingLength() {
  const std::size_t n = grid_.PaddedSize();
  mixing_length2_m2_.assign(n, 0.0);
  for (int k = -kGhost; k < grid_.Cells(2) + kGhost; ++k)
    for (int j = -kGhost; j < grid_.Cells(1) + kGhost; ++j)
      for (int i = -kGhost; i < grid_.Cells(0) + kGhost; ++i) {
        const std::size_t p = grid_.Index(i, j, k);
        const double delta = std::cbrt(grid_.Volume_m3(i, j, k));
        mixing_length2_m2_[p] =
            MixingLengthSquared(options_.air.smagorinsky_constant, delta, wall_distance_m_[p]);
      }
}

void Solver::SetWallDistance(std::vector<double> distance_m) {
  if (distance_m.size() != grid_.PaddedSize())
    throw core::InputError(core::ValueError("wall distance", static_cast<double>(distance_m.size()),
                                            "wrong size", "one value per padded cell"));
  wall_distance_m_ = std::move(distance_m);
  UpdateMixingLength();
}

void Solver::SetState(
    const std::function<void(const Eigen::Vector3d&, double*, Eigen::Vector3d*)>& init) {
  const double rho0 = options_.air.density_kg_m3;
  const double kappa = options_.air.bulk_modulus_Pa;
  for (int k = -kGhost; k < grid_.Cells(2) + kGhost; ++k)
    for (int j = -kGhost; j < grid_.Cells(1) + kGhost; ++j)
      for (int i = -kGhost; i < grid_.Cells(0) + kGhost; ++i) {
        const Eigen::Vector3d x(grid_.axes[0].Centre_m(i), grid_.axes[1].Centre_m(j),
                                grid_.axes[2].Centre_m(k));
        double p = 0.0;
        Eigen::Vector3d u = options_.ambient_velocity_m_s;
        init(x, &p, &u);
        const std::size_t idx = grid_.Index(i, j, k);
        const double rho = rho0 * (1.0 + p / kappa);
        q_.density_kg_m3[idx] = rho;
        for (int d = 0; d < 3; ++d)
          q_.momentum_kg_m2_s[static_cast<std::size_t>(d)][idx] = rho * u[d];
      }
  FillGhosts(q_, time_s_);
}

void Solver::SetUniform(double pressure_Pa, const Eigen::Vector3d& velocity_m_s) {
  SetState([&](const Eigen::Vector3d&, double* p, Eigen::Vector3d* u) {
    *p = pressure_Pa;
    *u = velocity_m_s;
  });
}

void Solver::AddSource(VolumeSource source) {
  std::vector<std::pair<std::size_t, double>> weights;
  double total = 0.0;
  const double w = source.width_m;
  for (int k = 0; k < grid_.Cells(2); ++k)
    for (int j = 0; j < grid_.Cells(1); ++j)
      for (int i = 0; i < grid_.Cells(0); ++i) {
        const Eigen::Vector3d x(grid_.axes[0].Centre_m(i), grid_.axes[1].Centre_m(j),
                                grid_.axes[2].Centre_m(k));
        const double r2 = (x - source.centre_m).squaredNorm();
        if (r2 > 25.0 * w * w) continue;
        const double g = std::exp(-0.5 * r2 / (w * w));
        weights.emplace_back(grid_.Index(i, j, k), g);
        total += g * grid_.Volume_m3(i, j, k);
      }
  if (!(total > 0))
    throw core::InputError(core::ValueError("volume source", "", "outside the grid",
                                            "a centre inside the air domain"));
  for (auto& [idx, g] : weights) g /= total;  // Σ G V = 1
  sources_.push_back(std::move(source));
  source_weights_.push_back(std::move(weights));
}

double Solver::Pressure_Pa(std::size_t index) const {
  return options_.air.bulk_modulus_Pa *
         (q_.density_kg_m3[index] / options_.air.density_kg_m3 - 1.0);
}

Eigen::Vector3d Solver::Velocity_m_s(std::size_t index) const {
  const double rho = q_.density_kg_m3[index];
  return {q_.momentum_kg_m2_s[0][index] / rho, q_.momentum_kg_m2_s[1][index] / rho,
          q_.momentum_kg_m2_s[2][index] / rho};
}

double Solver::InterpolatePressure_Pa(const Eigen::Vector3d& x_m) const {
  // Tricubic Lagrange on the four centres around x per axis (non-uniform): trilinear
  // interpolation loses (kh)²/8 of a wave's amplitude between centres, 5 % at 10 cells per
  // wavelength; the cubic's error is O((kh)⁴), below 0.2 % there.
  std::array<int, 3> lo{};
  std::array<std::array<double, 4>, 3> w{};
  for (int a = 0; a < 3; ++a) {
    const auto& ax = grid_.axes[static_cast<std::size_t>(a)];
    const int i = std::clamp(ax.CentreBelow(x_m[a]), -kGhost + 1, ax.Cells() + kGhost - 3);
    lo[static_cast<std::size_t>(a)] = i - 1;
    std::array<double, 4> xs{};
    for (int m = 0; m < 4; ++m) xs[static_cast<std::size_t>(m)] = ax.Centre_m(i - 1 + m);
    const double x = std::clamp(x_m[a], xs[1], xs[2]);
    for (int m = 0; m < 4; ++m) {
      double l = 1.0;
      for (int q = 0; q < 4; ++q)
        if (q != m)
          l *= (x - xs[static_cast<std::size_t>(q)]) /
               (xs[static_cast<std::size_t>(m)] - xs[static_cast<std::size_t>(q)]);
      w[static_cast<std::size_t>(a)][static_cast<std::size_t>(m)] = l;
    }
  }
  double p = 0.0;
  for (int c = 0; c < 4; ++c)
    for (int b = 0; b < 4; ++b) {
      const double wbc = w[1][static_cast<std::size_t>(b)] * w[2][static_cast<std::size_t>(c)];
      for (int a = 0; a < 4; ++a)
        p += w[0][static_cast<std::size_t>(a)] * wbc *
             Pressure_Pa(grid_.Index(lo[0] + a, lo[1] + b, lo[2] + c));
    }
  return p;
}

Eigen::Vector3d Solver::InterpolateVelocity_m_s(const Eigen::Vector3d& x_m) const {
  const TrilinearStencil t = TrilinearAt(grid_, {x_m.x(), x_m.y(), x_m.z()});
  Eigen::Vector3d u = Eigen::Vector3d::Zero();
  for (std::size_t n = 0; n < 8; ++n)
    u += t.weight[n] * Velocity_m_s(grid_.Index(t.cell[n][0], t.cell[n][1], t.cell[n][2]));
  return u;
}

void Solver::FillFace(FlowState& q, int face) const {
  const int a = face / 2;
  const bool upper = face % 2 == 1;
  const int b1 = (a + 1) % 3;
  const int n = grid_.Cells(a);
  const auto& bc = options_.faces[static_cast<std::size_t>(face)];
  const auto& wall = wall_velocity_[static_cast<std::size_t>(face)];
  const int n1 = grid_.Padded(b1);
  // Ghost layer m (0 … kGhost − 1 outwards) and its source cell, in cells along the axis.
  std::array<std::ptrdiff_t, kGhost> ghost{}, source{};
  for (int m = 0; m < kGhost; ++m) {
    ghost[static_cast<std::size_t>(m)] = upper ? n + m : -1 - m;
    switch (bc.kind) {
      case BoundaryKind::kPeriodic:
        source[static_cast<std::size_t>(m)] = upper ? m : n - 1 - m;
        break;
      case BoundaryKind::kOpen:
        source[static_cast<std::size_t>(m)] = upper ? n - 1 : 0;
        break;
      default:
        source[static_cast<std::size_t>(m)] = upper ? n - 1 - m : m;
        break;  // mirror
    }
  }
  double* rho = q.density_kg_m3.data();
  const std::array<double*, 3> mom = {q.momentum_kg_m2_s[0].data(), q.momentum_kg_m2_s[1].data(),
                                      q.momentum_kg_m2_s[2].data()};
  // A modelled wall fills its ghosts as a slip plane (its shear acts in RkStage).
  const bool wall_kind = bc.kind == BoundaryKind::kWall && !bc.wall_model;
  const bool slip_kind =
      bc.kind == BoundaryKind::kSlip || (bc.kind == BoundaryKind::kWall && bc.wall_model);
  const int flip = slip_kind ? a : -1;  // the component that changes sign
  // A run of `count` ghost points from their sources, both `step` apart (1 along a row, the
  // x stride across rows): copy, flip the normal component, or no slip against the wall
  // velocities from `uw` on, `uw_step` apart (uw null: not a no-slip wall). A ghost is never
  // a source of the same face, so filling field by field gives what point by point gives.
  const auto fill = [&](std::size_t pg, std::size_t ps, std::size_t count, std::size_t step,
                        const Eigen::Vector3d* uw, std::size_t uw_step) {
    for (std::size_t n = 0; n < count * step; n += step) rho[pg + n] = rho[ps + n];
    for (int d = 0; d < 3; ++d) {
      double* md = mom[static_cast<std::size_t>(d)];
      if (uw) {
        // No slip: u_g = 2 u_wall − u_s, so the wall value is the average of the two.
        for (std::size_t n = 0, w = 0; n < count * step; n += step, w += uw_step)
          md[pg + n] = rho[pg + n] * (2.0 * uw[w][d] - md[ps + n] / rho[ps + n]);
      } else if (d == flip) {
        for (std::size_t n = 0; n < count * step; n += step) md[pg + n] = -md[ps + n];
      } else {
        for (std::size_t n = 0; n < count * step; n += step) md[pg + n] = md[ps + n];
      }
    }
  };
  // Padded index of (i, j, k), each from −kGhost; and of the wall velocity at face point (u, v).
  const int px = grid_.Padded(0), py = grid_.Padded(1), pz = grid_.Padded(2);
  const auto at = [&](int i, int j, int k) {
    return grid_.Index(i - kGhost, j - kGhost, k - kGhost);
  };
  const auto wall_at = [&](int u, int v) {
    return wall_kind ? &wall[static_cast<std::size_t>(u) +
                             static_cast<std::size_t>(n1) * static_cast<std::size_t>(v)]
                     : nullptr;
  };
  const auto g = [&](std::size_t m) { return static_cast<int>(ghost[m]) + kGhost; };
  const auto src = [&](std::size_t m) { return static_cast<int>(source[m]) + kGhost; };
  const auto row = static_cast<std::size_t>(px);
  const auto sx = static_cast<std::size_t>(grid_.Strides()[1]);
  // Rows run x innermost (contiguous); the outer lines write disjoint ghosts, in parallel.
  if (a == 2) {  // z faces: whole rows (j, k_g) from (j, k_s); wall points (u = i, v = j)
    ParallelPlanes(0, py, [&](int jj) {
      for (std::size_t m = 0; m < static_cast<std::size_t>(kGhost); ++m)
        fill(at(0, jj, g(m)), at(0, jj, src(m)), row, 1, wall_at(0, jj), 1);
    });
  } else if (a == 1) {  // y faces: rows (j_g, k) from (j_s, k); wall points (u = k, v = i)
    ParallelPlanes(0, pz, [&](int kk) {
      for (std::size_t m = 0; m < static_cast<std::size_t>(kGhost); ++m)
        fill(at(0, g(m), kk), at(0, src(m), kk), row, 1, wall_at(kk, 0), n1);
    });
  } else {  // x faces: column i_g of rows (j, k) from column i_s; wall points (u = j, v = k)
    ParallelPlanes(0, pz, [&](int kk) {
      for (std::size_t m = 0; m < static_cast<std::size_t>(kGhost); ++m)
        fill(at(g(m), 0, kk), at(src(m), 0, kk), static_cast<std::size_t>(py), sx, wall_at(0, kk),
             1);
    });
  }
}

void Solver::FillGhosts(FlowState& q, double time_s) {
  for (int face = 0; face < 6; ++face) FillFace(q, face);
  if (ghost_fill_) ghost_fill_(*this, q, time_s);
}

namespace {

// Row kernels of the right-hand side and the filter. Each is a plain loop over the cells of one
// grid row on restrict-qualified pointers (already offset to the row), without branches, so the
// compiler vectorises it at the baseline instruction set; stencil neighbours along y and z are at
// the strides sy and sz. The arithmetic is written in the same order as the formulas of the file
// header, so the result does not depend on how the rows are shared among threads.

// The row kernels are compiled twice on x86-64 with GCC, for the baseline (SSE2) and for
// AVX2, and the loader picks the one the CPU runs (function multiversioning; CI machines are
// unknown, so no -march). AVX2 without FMA performs the same IEEE operations on twice the lanes,
// so both give bit-identical results. Clang 14 (`make fuzz`) cannot clone a noinline function:
// there they are compiled once, for the baseline. So are they under ThreadSanitizer (`make
// test-tsan`): the loader runs the clones' resolvers before the TSan runtime is set up, and every
// program linking them crashed at start.
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__) && defined(__ELF__) && \
    !defined(__SANITIZE_THREAD__)
#define TPN_ROW_KERNEL __attribute__((target_clones("avx2", "default")))
#else
#define TPN_ROW_KERNEL
#endif

// Eighth-order first derivative in index space at *f along stride s, from the values f(o) at
// offsets o = −4 … 4: ⅘(f₁ − f₋₁) − ⅕(f₂ − f₋₂) + 4/105(f₃ − f₋₃) − 1/280(f₄ − f₋₄).
// Phase error of the modified wavenumber: 2·10⁻⁵ at 10 cells per wavelength, 0.6 % at 5
// (sixth order: 3·10⁻⁴ and 2 %); the Gaussian pulse carries a third of its amplitude spectrum
// beyond 5 cells per wavelength when its peak is at 10, so this is what keeps its amplitude
// within 2 % (issue 5).
inline double D8At(const double* f, std::ptrdiff_t s) {
  return 0.8 * (f[s] - f[-s]) - 0.2 * (f[2 * s] - f[-2 * s]) +
         (4.0 / 105.0) * (f[3 * s] - f[-3 * s]) - (1.0 / 280.0) * (f[4 * s] - f[-4 * s]);
}

// Fourth-order first derivative in index space at *f along stride s.
inline double D4At(const double* f, std::ptrdiff_t s) {
  return (8.0 * (f[s] - f[-s]) - (f[2 * s] - f[-2 * s])) * (1.0 / 12.0);
}

// δ⁸ f at *f along stride s: the filter's eighth difference.
inline double Delta8At(const double* f, std::ptrdiff_t s) {
  return (f[-4 * s] + f[4 * s]) - 8.0 * (f[-3 * s] + f[3 * s]) + 28.0 * (f[-2 * s] + f[2 * s]) -
         56.0 * (f[-s] + f[s]) + 70.0 * f[0];
}

// Velocity u = m/ρ and the momentum fluxes along z, F_cz = m_c u_z + p δ_cz, of n points.
[[gnu::noinline]] TPN_ROW_KERNEL void PrimitiveRow(
    std::size_t n, double rho0, double kappa_over_rho0, const double* __restrict rho,
    const double* __restrict m0, const double* __restrict m1, const double* __restrict m2,
    double* __restrict u0, double* __restrict u1, double* __restrict u2, double* __restrict fz0,
    double* __restrict fz1, double* __restrict fz2) {
  for (std::size_t p = 0; p < n; ++p) {
    const double inv = 1.0 / rho[p];
    const double a = m0[p] * inv, b = m1[p] * inv, c = m2[p] * inv;
    const double pr = (rho[p] - rho0) * kappa_over_rho0;
    u0[p] = a;
    u1[p] = b;
    u2[p] = c;
    fz0[p] = m0[p] * c;
    fz1[p] = m1[p] * c;
    fz2[p] = m2[p] * c + pr;
  }
}

// The momentum fluxes along x of n points (the row with its ghosts), into line buffers.
[[gnu::noinline]] TPN_ROW_KERNEL void FluxXRow(std::size_t n, double rho0, double kappa_over_rho0,
                                               const double* __restrict rho,
                                               const double* __restrict m0,
                                               const double* __restrict m1,
                                               const double* __restrict m2,
                                               const double* __restrict u0, double* __restrict f0,
                                               double* __restrict f1, double* __restrict f2) {
  for (std::size_t p = 0; p < n; ++p) {
    f0[p] = m0[p] * u0[p] + (rho[p] - rho0) * kappa_over_rho0;
    f1[p] = m1[p] * u0[p];
    f2[p] = m2[p] * u0[p];
  }
}

// Fourth-order velocity gradients g_cd = ∂u_c/∂x_d of n cells and the strain invariant e:e
// (e = ½(g + gᵀ), Eq 4.11) that the sub-grid model takes the square root of.
[[gnu::noinline]] TPN_ROW_KERNEL void GradientRow(
    std::size_t n, std::ptrdiff_t sy, std::ptrdiff_t sz, double my, double mz,
    const double* __restrict mx, const double* __restrict u0, const double* __restrict u1,
    const double* __restrict u2, double* __restrict g00, double* __restrict g01,
    double* __restrict g02, double* __restrict g10, double* __restrict g11, double* __restrict g12,
    double* __restrict g20, double* __restrict g21, double* __restrict g22, double* __restrict ee) {
  for (std::size_t p = 0; p < n; ++p) {
    const double a00 = mx[p] * D4At(u0 + p, 1), a01 = my * D4At(u0 + p, sy),
                 a02 = mz * D4At(u0 + p, sz);
    const double a10 = mx[p] * D4At(u1 + p, 1), a11 = my * D4At(u1 + p, sy),
                 a12 = mz * D4At(u1 + p, sz);
    const double a20 = mx[p] * D4At(u2 + p, 1), a21 = my * D4At(u2 + p, sy),
                 a22 = mz * D4At(u2 + p, sz);
    const double sxy = 0.5 * (a01 + a10);
    const double sxz = 0.5 * (a02 + a20);
    const double syz = 0.5 * (a12 + a21);
    ee[p] = a00 * a00 + a11 * a11 + a22 * a22 + 2.0 * (sxy * sxy + sxz * sxz + syz * syz);
    g00[p] = a00;
    g01[p] = a01;
    g02[p] = a02;
    g10[p] = a10;
    g11[p] = a11;
    g12[p] = a12;
    g20[p] = a20;
    g21[p] = a21;
    g22[p] = a22;
  }
}

// Viscous stress (xx, yy, zz, xy, xz, yz) of n cells from the gradients, μ = μ0 + √2 ρ l² √(e:e)
// (Eq 4.13) when the sub-grid model is on (root_ee holds √(e:e): the square root is taken in a
// scalar loop of its own, since with errno semantics it keeps the compiler from vectorising).
template <bool kSmagorinsky>
[[gnu::noinline]] TPN_ROW_KERNEL void StressRow(
    std::size_t n, double mu0, const double* __restrict g00, const double* __restrict g01,
    const double* __restrict g02, const double* __restrict g10, const double* __restrict g11,
    const double* __restrict g12, const double* __restrict g20, const double* __restrict g21,
    const double* __restrict g22, const double* __restrict rho, const double* __restrict l2,
    const double* __restrict root_ee, double* __restrict t0, double* __restrict t1,
    double* __restrict t2, double* __restrict t3, double* __restrict t4, double* __restrict t5) {
  for (std::size_t p = 0; p < n; ++p) {
    double mu = mu0;
    if constexpr (kSmagorinsky) mu += std::sqrt(2.0) * rho[p] * l2[p] * root_ee[p];  // Eq 4.13
    const double div = g00[p] + g11[p] + g22[p];
    const double lam = -2.0 / 3.0 * mu * div;
    t0[p] = 2.0 * mu * g00[p] + lam;
    t1[p] = 2.0 * mu * g11[p] + lam;
    t2[p] = 2.0 * mu * g22[p] + lam;
    t3[p] = mu * (g01[p] + g10[p]);
    t4[p] = mu * (g02[p] + g20[p]);
    t5[p] = mu * (g12[p] + g21[p]);
  }
}

// ∂ρ/∂t of n cells: −Σ_d (dξ/dx)_d D8_d(m_d) − σ_s (ρ − ρ0).
[[gnu::noinline]] TPN_ROW_KERNEL void DensityRow(
    std::size_t n, std::ptrdiff_t sy, std::ptrdiff_t sz, double rho0, double my, double mz,
    const double* __restrict mx, const double* __restrict m0, const double* __restrict m1,
    const double* __restrict m2, const double* __restrict rho, const double* __restrict sigma,
    double* __restrict out) {
  for (std::size_t p = 0; p < n; ++p) {
    double drho = 0.0;
    drho -= mx[p] * D8At(m0 + p, 1);
    drho -= my * D8At(m1 + p, sy);
    drho -= mz * D8At(m2 + p, sz);
    drho -= sigma[p] * (rho[p] - rho0);
    out[p] = drho;
  }
}

// ∂m_c/∂t of n cells: −Σ_d (dξ/dx)_d D8_d(F_cd) + Σ_d (τ_cd(+1) − τ_cd(−1))/(x₊ − x₋)
// − σ_s (m_c − ρ0 U∞_c); fx is the line buffer of F_cx, fz the stored F_cz; F_cy = m_c u_y +
// p δ_cy is formed at the stencil points (its rows are in cache, and storing it would cost
// memory traffic).
template <bool kViscous, int kC>
[[gnu::noinline]] TPN_ROW_KERNEL void MomentumRow(
    std::size_t n, std::ptrdiff_t sy, std::ptrdiff_t sz, double rho0, double kappa_over_rho0,
    double target, double my, double mz, double wy, double wz, const double* __restrict mx,
    const double* __restrict wx, const double* __restrict fx, const double* __restrict u1,
    const double* __restrict rho, const double* __restrict fz, const double* __restrict tx,
    const double* __restrict ty, const double* __restrict tz, const double* __restrict mc,
    const double* __restrict sigma, double* __restrict out) {
  const auto fy = [&](std::size_t p, std::ptrdiff_t o) {
    if constexpr (kC == 1) return mc[p + o] * u1[p + o] + (rho[p + o] - rho0) * kappa_over_rho0;
    return mc[p + o] * u1[p + o];
  };
  for (std::size_t p = 0; p < n; ++p) {
    double dm = 0.0;
    dm -= mx[p] * D8At(fx + p, 1);
    if constexpr (kViscous) dm += wx[p] * (tx[p + 1] - tx[p - 1]);
    dm -= my * (0.8 * (fy(p, sy) - fy(p, -sy)) - 0.2 * (fy(p, 2 * sy) - fy(p, -2 * sy)) +
                (4.0 / 105.0) * (fy(p, 3 * sy) - fy(p, -3 * sy)) -
                (1.0 / 280.0) * (fy(p, 4 * sy) - fy(p, -4 * sy)));
    if constexpr (kViscous) dm += wy * (ty[p + sy] - ty[p - sy]);
    dm -= mz * D8At(fz + p, sz);
    if constexpr (kViscous) dm += wz * (tz[p + sz] - tz[p - sz]);
    dm -= sigma[p] * (mc[p] - target);
    out[p] = dm;
  }
}

// f̃ = f − (σ/256) Σ_d δ⁸_d f of n cells.
[[gnu::noinline]] TPN_ROW_KERNEL void FilterRow(std::size_t n, std::ptrdiff_t sy, std::ptrdiff_t sz,
                                                double w, const double* __restrict f,
                                                double* __restrict out) {
  for (std::size_t p = 0; p < n; ++p) {
    double d8 = 0.0;
    d8 += Delta8At(f + p, 1);
    d8 += Delta8At(f + p, sy);
    d8 += Delta8At(f + p, sz);
    out[p] = f[p] + w * d8;
  }
}

// du ← a du + dt R; u_next = u + b du over n points (a = 0 on the first stage: du = dt R, never
// 0·du, which would keep a NaN of a failed step).
[[gnu::noinline]] TPN_ROW_KERNEL void RkRow(std::size_t n, bool first, double a, double b,
                                            double dt, const double* __restrict r,
                                            double* __restrict du, const double* __restrict u,
                                            double* __restrict u_next) {
  if (first) {
    for (std::size_t p = 0; p < n; ++p) {
      du[p] = dt * r[p];
      u_next[p] = u[p] + b * du[p];
    }
  } else {
    for (std::size_t p = 0; p < n; ++p) {
      du[p] = a * du[p] + dt * r[p];
      u_next[p] = u[p] + b * du[p];
    }
  }
}

}  // namespace

void Solver::RkStage(int stage, double dt) {
  FlowState& q = q_;
  const double time_s = time_s_ + kRkC[static_cast<std::size_t>(stage)] * dt;
  FillGhosts(q, time_s);
  const auto& air = options_.air;
  const double rho0 = air.density_kg_m3;
  const double kappa_over_rho0 = air.bulk_modulus_Pa / rho0;
  const double mu0 = rho0 * air.kinematic_viscosity_m2_s;
  const auto st = grid_.Strides();
  const std::ptrdiff_t sy = st[1], sz = st[2];
  const int nx = grid_.Cells(0), ny = grid_.Cells(1), nz = grid_.Cells(2);
  const auto unx = static_cast<std::size_t>(nx);
  const double* rho = q.density_kg_m3.data();
  const std::array<const double*, 3> m = {
      q.momentum_kg_m2_s[0].data(), q.momentum_kg_m2_s[1].data(), q.momentum_kg_m2_s[2].data()};
  const std::array<double*, 3> vel = {velocity_[0].data(), velocity_[1].data(),
                                      velocity_[2].data()};
  std::array<double*, 3> flux{};  // F_0z, F_1z, F_2z
  for (std::size_t c = 0; c < 3; ++c) flux[c] = flux_[c].data();
  std::array<double*, 6> tau{};
  for (std::size_t c = 0; c < 6; ++c) tau[c] = stress_[c].data();

  // Velocity and the z fluxes everywhere (ghosts included), one padded plane per task.
  const auto plane = static_cast<std::size_t>(sz);
  ParallelPlanes(0, grid_.Padded(2), [&](int kp) {
    const std::size_t b = plane * static_cast<std::size_t>(kp);
    PrimitiveRow(plane, rho0, kappa_over_rho0, rho + b, m[0] + b, m[1] + b, m[2] + b, vel[0] + b,
                 vel[1] + b, vel[2] + b, flux[0] + b, flux[1] + b, flux[2] + b);
  });

  const auto& ax = grid_.axes[0];
  const auto& ay = grid_.axes[1];
  const auto& az = grid_.axes[2];
  const auto G = static_cast<std::size_t>(kGhost);

  // Viscous stress at the interior cells and one layer of ghosts around them.
  if (options_.viscous) {
    const bool smagorinsky = air.smagorinsky_constant > 0;
    const double* l2 = mixing_length2_m2_.data();
    const double* mx = ax.inverse_metric.data() + G - 1;  // from i = −1
    const std::size_t n = unx + 2;                        // i = −1 … nx
    ParallelRows(-1, nz + 1, -1, ny + 1, 10 * n, [&](double* buffer, int j, int k) {
      std::array<double*, 10> g{};  // the nine gradients and e:e along the row
      for (std::size_t c = 0; c < 10; ++c) g[c] = buffer + c * n;
      const double mz = az.inverse_metric[static_cast<std::size_t>(k) + G];
      const double my = ay.inverse_metric[static_cast<std::size_t>(j) + G];
      const std::size_t p = grid_.Index(-1, j, k);
      GradientRow(n, sy, sz, my, mz, mx, vel[0] + p, vel[1] + p, vel[2] + p, g[0], g[1], g[2], g[3],
                  g[4], g[5], g[6], g[7], g[8], g[9]);
      const auto row = [&](auto kernel) {
        kernel(n, mu0, g[0], g[1], g[2], g[3], g[4], g[5], g[6], g[7], g[8], rho + p, l2 + p, g[9],
               tau[0] + p, tau[1] + p, tau[2] + p, tau[3] + p, tau[4] + p, tau[5] + p);
      };
      if (smagorinsky) {
        for (std::size_t i = 0; i < n; ++i) g[9][i] = std::sqrt(g[9][i]);
        row(StressRow<true>);
      } else {
        row(StressRow<false>);
      }
    });
  }

  // Per row: the right-hand side R of the inviscid fluxes (eighth order), viscous divergence
  // (second order) and sponge into row buffers, zero at the cells that are not fluid, plus the
  // sources; then the Runge–Kutta update of the row, written to next_ because the rows around it
  // still read q. R never goes to memory.
  const Eigen::Vector3d amb = options_.ambient_velocity_m_s;
  const bool viscous = options_.viscous;
  // τ row c: (τ_c0, τ_c1, τ_c2) as indices into the six components.
  constexpr std::size_t kTau[3][3] = {{0, 3, 4}, {3, 1, 5}, {4, 5, 2}};
  const double* sigma = sponge_rate_1_s_.data();
  const double* mx = ax.inverse_metric.data() + G;
  const double* wx = ax.inverse_central_width.data() + G;
  const CellKind* kind = kind_.data();
  const double a = kRkA[static_cast<std::size_t>(stage)];
  const double b = kRkB[static_cast<std::size_t>(stage)];
  const std::array<const double*, 4> qv = {rho, m[0], m[1], m[2]};
  const std::array<double*, 4> dqv = {dq_.density_kg_m3.data(), dq_.momentum_kg_m2_s[0].data(),
                                      dq_.momentum_kg_m2_s[1].data(),
                                      dq_.momentum_kg_m2_s[2].data()};
  const std::array<double*, 4> nextv = {
      next_.density_kg_m3.data(), next_.momentum_kg_m2_s[0].data(),
      next_.momentum_kg_m2_s[1].data(), next_.momentum_kg_m2_s[2].data()};
  // Source strengths ρ0 Q(t) at this stage's time, evaluated once.
  std::vector<double> source_rate(sources_.size(), 0.0);
  for (std::size_t s = 0; s < sources_.size(); ++s)
    source_rate[s] = rho0 * (sources_[s].flow_m3_s ? sources_[s].flow_m3_s(time_s) : 0.0);
  const std::size_t line = unx + 2 * G;
  ParallelRows(0, nz, 0, ny, 3 * line + 4 * unx, [&](double* scratch, int j, int k) {
    double* fx = scratch;  // F_cx along the row, ghosts included
    const std::array<double*, 4> r = {scratch + 3 * line, scratch + 3 * line + unx,
                                      scratch + 3 * line + 2 * unx, scratch + 3 * line + 3 * unx};
    const double mz = az.inverse_metric[static_cast<std::size_t>(k) + G];
    const double wz = az.inverse_central_width[static_cast<std::size_t>(k) + G];
    const double my = ay.inverse_metric[static_cast<std::size_t>(j) + G];
    const double wy = ay.inverse_central_width[static_cast<std::size_t>(j) + G];
    const std::size_t p = grid_.Index(0, j, k);
    const std::size_t pg = p - G;  // the row's first ghost
    FluxXRow(line, rho0, kappa_over_rho0, rho + pg, m[0] + pg, m[1] + pg, m[2] + pg, vel[0] + pg,
             fx, fx + line, fx + 2 * line);
    DensityRow(unx, sy, sz, rho0, my, mz, mx, m[0] + p, m[1] + p, m[2] + p, rho + p, sigma + p,
               r[0]);
    const auto row = [&](std::size_t c, auto kernel) {
      kernel(unx, sy, sz, rho0, kappa_over_rho0, rho0 * amb[static_cast<Eigen::Index>(c)], my, mz,
             wy, wz, mx, wx, fx + c * line + G, vel[1] + p, rho + p, flux[c] + p,
             tau[kTau[c][0]] + p, tau[kTau[c][1]] + p, tau[kTau[c][2]] + p, m[c] + p, sigma + p,
             r[c + 1]);
    };
    if (viscous) {
      row(0, MomentumRow<true, 0>);
      row(1, MomentumRow<true, 1>);
      row(2, MomentumRow<true, 2>);
    } else {
      row(0, MomentumRow<false, 0>);
      row(1, MomentumRow<false, 1>);
      row(2, MomentumRow<false, 2>);
    }
    for (std::size_t i = 0; i < unx; ++i)
      if (kind[p + i] != CellKind::kFluid)
        for (double* o : r) o[i] = 0.0;
    // The sources' cells in this row (their weights are sorted by cell index), source by source.
    for (std::size_t s = 0; s < sources_.size(); ++s) {
      const auto& w = source_weights_[s];
      auto it = std::lower_bound(w.begin(), w.end(), p,
                                 [](const auto& e, std::size_t idx) { return e.first < idx; });
      for (; it != w.end() && it->first < p + unx; ++it)
        if (kind[it->first] == CellKind::kFluid) r[0][it->first - p] += source_rate[s] * it->second;
    }
    if (viscous) AddWallShear(j, k, vel, r);
    for (std::size_t v = 0; v < 4; ++v)
      RkRow(unx, stage == 0, a, b, dt, r[v], dqv[v] + p, qv[v] + p, nextv[v] + p);
  });
  // The stage's result becomes the state; its ghosts are filled before they are next read.
  std::swap(q_.density_kg_m3, next_.density_kg_m3);
  for (std::size_t c = 0; c < 3; ++c) std::swap(q_.momentum_kg_m2_s[c], next_.momentum_kg_m2_s[c]);
}

namespace {

// u_τ² of the law of the wall for the speed u relative to the wall at distance y: laminar
// (u_τ² = ν u/y) while y⁺ = y u_τ/ν < 11.2, else the log law u/u_τ = ln(E y⁺)/κ by Newton.
double FrictionVelocitySquared(double u, double y, double nu) {
  if (u <= 0) return 0.0;
  constexpr double kappa = 0.41, E = 9.8, y_plus_laminar = 11.2;
  const double laminar = nu * u / y;
  if (y * std::sqrt(laminar) / nu < y_plus_laminar) return laminar;
  double ut = std::sqrt(laminar);  // start above the root; Newton on f = κu/u_τ − ln(E y u_τ/ν)
  for (int it = 0; it < 30; ++it) {
    const double f = kappa * u / ut - std::log(E * y * ut / nu);
    const double df = -kappa * u / (ut * ut) - 1.0 / ut;
    const double next = std::max(0.5 * ut, ut - f / df);
    if (std::abs(next - ut) < 1e-12 * ut) {
      ut = next;
      break;
    }
    ut = next;
  }
  return ut * ut;
}

}  // namespace

void Solver::AddWallShear(int j, int k, const std::array<double*, 3>& vel,
                          const std::array<double*, 4>& r) const {
  const int n[3] = {grid_.Cells(0), grid_.Cells(1), grid_.Cells(2)};
  const double nu = options_.air.kinematic_viscosity_m2_s;
  const double* rho = q_.density_kg_m3.data();
  for (int face = 0; face < 6; ++face) {
    const auto& bc = options_.faces[static_cast<std::size_t>(face)];
    if (bc.kind != BoundaryKind::kWall || !bc.wall_model) continue;
    const int a = face / 2;
    const int layer = face % 2 == 0 ? 0 : n[a] - 1;
    if ((a == 1 && j != layer) || (a == 2 && k != layer)) continue;
    const int b1 = (a + 1) % 3;
    const auto& wall = wall_velocity_[static_cast<std::size_t>(face)];
    const std::size_t n1 = static_cast<std::size_t>(grid_.Padded(b1));
    const int i_begin = a == 0 ? layer : 0, i_end = a == 0 ? layer + 1 : n[0];
    for (int i = i_begin; i < i_end; ++i) {
      const std::size_t p = grid_.Index(i, j, k);
      if (kind_[p] != CellKind::kFluid) continue;
      const int idx[3] = {i, j, k};
      const std::size_t w = static_cast<std::size_t>(idx[b1] + kGhost) +
                            n1 * static_cast<std::size_t>(idx[(a + 2) % 3] + kGhost);
      const double h = grid_.axes[static_cast<std::size_t>(a)].Width_m(idx[a]);
      Eigen::Vector3d rel(vel[0][p], vel[1][p], vel[2][p]);
      rel -= wall[w];
      rel[a] = 0.0;
      const double speed = rel.norm();
      if (speed <= 0) continue;
      const double shear = rho[p] * FrictionVelocitySquared(speed, 0.5 * h, nu) / (speed * h);
      for (int c = 0; c < 3; ++c)
        if (c != a)
          r[static_cast<std::size_t>(c) + 1][static_cast<std::size_t>(i)] -= shear * rel[c];
    }
  }
}

void Solver::ApplyFilter(FlowState& q) {
  const double sigma = options_.filter_strength;
  if (sigma <= 0) return;
  FillGhosts(q, time_s_);
  const auto st = grid_.Strides();
  const int ny = grid_.Cells(1), nz = grid_.Cells(2);
  const auto nx = static_cast<std::size_t>(grid_.Cells(0));
  // f̃ = f − (σ/256) Σ_d δ⁸_d f: the symbol 1 − σ Σ_d sin⁸(k_d h/2) damps the odd–even mode by
  // 1 − σ per direction and a wave at 10 cells per wavelength by σ·8.3·10⁻⁵.
  const double w = -sigma / 256.0;
  const std::array<double*, 4> fields = {q.density_kg_m3.data(), q.momentum_kg_m2_s[0].data(),
                                         q.momentum_kg_m2_s[1].data(),
                                         q.momentum_kg_m2_s[2].data()};
  const std::array<double*, 4> out = {
      scratch_.density_kg_m3.data(), scratch_.momentum_kg_m2_s[0].data(),
      scratch_.momentum_kg_m2_s[1].data(), scratch_.momentum_kg_m2_s[2].data()};
  const CellKind* kind = kind_.data();
  // All four fields row by row; the cells that are not fluid keep their values.
  ParallelRows(0, nz, 0, ny, 0, [&](double*, int j, int k) {
    const std::size_t p = grid_.Index(0, j, k);
    for (std::size_t v = 0; v < 4; ++v) FilterRow(nx, st[1], st[2], w, fields[v] + p, out[v] + p);
    // The sponge's stronger filter: the same correction scaled by the local strength ratio.
    const double* ratio = filter_ratio_.data() + p;
    if (std::any_of(ratio, ratio + nx, [](double r) { return r != 1.0; }))
      for (std::size_t v = 0; v < 4; ++v)
        for (std::size_t i = 0; i < nx; ++i)
          out[v][p + i] = fields[v][p + i] + ratio[i] * (out[v][p + i] - fields[v][p + i]);
    for (std::size_t i = 0; i < nx; ++i)
      if (kind[p + i] != CellKind::kFluid)
        for (std::size_t v = 0; v < 4; ++v) out[v][p + i] = fields[v][p + i];
  });
  ParallelPlanes(0, nz, [&](int k) {
    for (int j = 0; j < ny; ++j) {
      const std::size_t p = grid_.Index(0, j, k);
      for (std::size_t v = 0; v < 4; ++v) std::copy(out[v] + p, out[v] + p + nx, fields[v] + p);
    }
  });
}

double Solver::StableStep() const {
  const double c = options_.air.SoundSpeed_m_s();
  double rate = 0.0;
  double diffusion = 0.0;
  const double nu0 = options_.air.kinematic_viscosity_m2_s;
  for (int k = 0; k < grid_.Cells(2); ++k)
    for (int j = 0; j < grid_.Cells(1); ++j)
      for (int i = 0; i < grid_.Cells(0); ++i) {
        const std::size_t p = grid_.Index(i, j, k);
        if (kind_[p] != CellKind::kFluid) continue;
        const Eigen::Vector3d u = Velocity_m_s(p);
        const double hx = grid_.axes[0].Width_m(i), hy = grid_.axes[1].Width_m(j),
                     hz = grid_.axes[2].Width_m(k);
        rate = std::max(rate, (std::abs(u[0]) + c) / hx + (std::abs(u[1]) + c) / hy +
                                  (std::abs(u[2]) + c) / hz);
        diffusion = std::max(diffusion, 1.0 / (hx * hx) + 1.0 / (hy * hy) + 1.0 / (hz * hz));
      }
  double dt = rate > 0 ? options_.courant / rate : std::numeric_limits<double>::infinity();
  // Viscous bound with the molecular viscosity; the eddy viscosity is checked by the filter of
  // the run (it stays below the molecular one's bound by orders of magnitude at audio cells).
  if (options_.viscous && nu0 > 0 && diffusion > 0)
    dt = std::min(dt, 2.0 / (kPeakWavenumber * nu0 * diffusion));
  return dt;
}

void Solver::Step(double dt) {
  if (!(dt > 0 && std::isfinite(dt)))
    throw core::NumericalError(
        fmt::format("air step at t = {:.6g} s: time step {} s is not positive", time_s_, dt));
  // The CFL bound, checked when the good state is copied (below): a step beyond the scheme's limit
  // would blow up within a few steps, far from its cause. StableStep() is one pass over the cells,
  // a small part of a step's work once in ten steps.
  const bool copying = last_good_.density_kg_m3.size() != q_.density_kg_m3.size() ||
                       steps_since_backup_ >= kBackupInterval;
  if (copying) {
    const double stable_s = StableStep();
    const double courant = options_.courant * dt / stable_s;
    if (courant > kCourantLimit)
      throw core::NumericalError(fmt::format(
          "air step at t = {:.6g} s: CFL bound exceeded: dt = {:.3g} s is a Courant number of "
          "{:.2f}, above the scheme's stability limit {:.1f} (stable step {:.3g} s at Courant "
          "number {:g}); likely cause: the flow sped up faster than the step was renewed, or a "
          "step imposed from outside the solver; the state (t = {:.6g} s) is kept",
          time_s_, dt, courant, kCourantLimit, stable_s, options_.courant, time_s_));
  }
  // Keep a state in case a step fails: a parallel copy of whole padded planes every
  // kBackupInterval steps (a tenth of a step's memory traffic each time), so the state kept is at
  // most that many steps old.
  if (last_good_.density_kg_m3.size() != q_.density_kg_m3.size()) {
    last_good_ = q_;
    last_good_time_s_ = time_s_;
    steps_since_backup_ = 0;
  } else if (steps_since_backup_ >= kBackupInterval) {
    last_good_time_s_ = time_s_;
    steps_since_backup_ = 0;
    const std::size_t plane = static_cast<std::size_t>(grid_.Strides()[2]);
    ParallelPlanes(0, grid_.Padded(2), [&](int kp) {
      const std::size_t b = plane * static_cast<std::size_t>(kp);
      std::copy_n(q_.density_kg_m3.data() + b, plane, last_good_.density_kg_m3.data() + b);
      for (std::size_t c = 0; c < 3; ++c)
        std::copy_n(q_.momentum_kg_m2_s[c].data() + b, plane,
                    last_good_.momentum_kg_m2_s[c].data() + b);
    });
  }
  ++steps_since_backup_;
  for (int s = 0; s < 5; ++s) RkStage(s, dt);
  if (options_.filter_strength > 0)
    ApplyFilter(q_);  // fills the ghosts of the new state first
  else
    FillGhosts(q_, time_s_ + dt);  // the ghosts of the last stage's output are stale
  // Non-finite values anywhere in the fluid: restore the last good state and stop. Each plane
  // finds its first bad cell in parallel; the first plane with one names the cell.
  const double* rho = q_.density_kg_m3.data();
  const int nx = grid_.Cells(0), ny = grid_.Cells(1), nz = grid_.Cells(2);
  std::vector<int> first_bad(static_cast<std::size_t>(nz), -1);  // j·nx + i, or −1
  ParallelPlanes(0, nz, [&](int k) {
    for (int j = 0; j < ny; ++j) {
      const double* r = rho + grid_.Index(0, j, k);
      bool good = true;
      for (int i = 0; i < nx; ++i) good &= std::isfinite(r[i]) && r[i] > 0;
      if (good) continue;
      for (int i = 0; i < nx; ++i)
        if (!(std::isfinite(r[i]) && r[i] > 0)) {
          first_bad[static_cast<std::size_t>(k)] = j * nx + i;
          return;
        }
    }
  });
  for (int k = 0; k < nz; ++k) {
    const int bad = first_bad[static_cast<std::size_t>(k)];
    if (bad < 0) continue;
    const int i = bad % nx, j = bad / nx;
    const double value = rho[grid_.Index(i, j, k)];
    const double failed_at_s = time_s_;
    q_ = last_good_;
    time_s_ = last_good_time_s_;
    FillGhosts(q_, time_s_);
    const Eigen::Vector3d x(grid_.axes[0].Centre_m(i), grid_.axes[1].Centre_m(j),
                            grid_.axes[2].Centre_m(k));
    throw core::NumericalError(
        fmt::format("air step at t = {:.6g} s (dt = {:.3g} s): density {} at cell ({}, {}, {}) = "
                    "({:.4f}, {:.4f}, {:.4f}) m; likely cause: a time step above the Courant bound "
                    "(stable step {:.3g} s) or an under-resolved shear layer; the last good state "
                    "(t = {:.6g} s) is kept",
                    failed_at_s, dt, value, i, j, k, x[0], x[1], x[2], StableStep(), time_s_));
  }
  time_s_ += dt;
}

FlowDiagnostics Solver::Diagnostics() const {
  FlowDiagnostics d;
  for (int k = 0; k < grid_.Cells(2); ++k)
    for (int j = 0; j < grid_.Cells(1); ++j)
      for (int i = 0; i < grid_.Cells(0); ++i) {
        const std::size_t p = grid_.Index(i, j, k);
        if (kind_[p] != CellKind::kFluid) continue;
        const double V = grid_.Volume_m3(i, j, k);
        const double rho = q_.density_kg_m3[p];
        d.mass_kg += rho * V;
        double m2 = 0.0;
        for (int c = 0; c < 3; ++c) {
          const double mc = q_.momentum_kg_m2_s[static_cast<std::size_t>(c)][p];
          d.momentum_kg_m_s[static_cast<std::size_t>(c)] += mc * V;
          m2 += mc * mc;
        }
        d.kinetic_energy_J += 0.5 * m2 / rho * V;
        d.max_speed_m_s = std::max(d.max_speed_m_s, std::sqrt(m2) / rho);
        d.max_abs_pressure_Pa = std::max(d.max_abs_pressure_Pa, std::abs(Pressure_Pa(p)));
        if (!std::isfinite(rho) || !std::isfinite(m2)) d.finite = false;
      }
  return d;
}

}  // namespace tpn::fluid
