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

// Fourth-order first derivative in index space at p along stride s.
inline double D4(const double* f, std::size_t p, std::ptrdiff_t s) {
  return (8.0 * (f[p + s] - f[p - s]) - (f[p + 2 * s] - f[p - 2 * s])) * (1.0 / 12.0);
}

// Eighth-order first derivative in index space of the values f(o) at offsets o = −4 … 4:
// ⅘(f₁ − f₋₁) − ⅕(f₂ − f₋₂) + 4/105(f₃ − f₋₃) − 1/280(f₄ − f₋₄). Phase error of the modified
// wavenumber: 2·10⁻⁵ at 10 cells per wavelength, 0.6 % at 5 (sixth order: 3·10⁻⁴ and 2 %); the
// Gaussian pulse carries a third of its amplitude spectrum beyond 5 cells per wavelength when
// its peak is at 10, so this is what keeps its amplitude within 2 % (issue 5).
template <class F>
inline double D8(F&& f) {
  return 0.8 * (f(1) - f(-1)) - 0.2 * (f(2) - f(-2)) + (4.0 / 105.0) * (f(3) - f(-3)) -
         (1.0 / 280.0) * (f(4) - f(-4));
}

template <class F>
void ParallelPlanes(int k_begin, int k_end, F&& body) {
  tbb::parallel_for(tbb::blocked_range<int>(k_begin, k_end), [&](const tbb::blocked_range<int>& r) {
    for (int k = r.begin(); k != r.end(); ++k) body(k);
  });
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
  rhs_.Resize(n);
  scratch_.Resize(n);
  for (auto& v : velocity_) v.assign(n, 0.0);
  pressure_.assign(n, 0.0);
  for (auto& s : stress_) s.assign(n, 0.0);
  kind_.assign(n, CellKind::kFluid);

  const double c = options_.air.SoundSpeed_m_s();
  sponge_rate_1_s_.assign(n, 0.0);
  wall_distance_m_.assign(n, std::numeric_limits<double>::infinity());
  for (int k = -kGhost; k < grid_.Cells(2) + kGhost; ++k)
    for (int j = -kGhost; j < grid_.Cells(1) + kGhost; ++j)
      for (int i = -kGhost; i < grid_.Cells(0) + kGhost; ++i) {
        const std::array<double, 3> x = {grid_.axes[0].Centre_m(i), grid_.axes[1].Centre_m(j),
                                         grid_.axes[2].Centre_m(k)};
        const std::size_t p = grid_.Index(i, j, k);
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
          }
        }
      }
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

namespace {

struct Trilinear {
  std::array<std::size_t, 8> index;
  std::array<double, 8> weight;
};

Trilinear TrilinearAt(const Grid& g, const Eigen::Vector3d& x) {
  std::array<int, 3> lo{};
  std::array<double, 3> t{};
  for (int a = 0; a < 3; ++a) {
    const auto& ax = g.axes[static_cast<std::size_t>(a)];
    lo[static_cast<std::size_t>(a)] = ax.CentreBelow(x[a]);
    const double x0 = ax.Centre_m(lo[static_cast<std::size_t>(a)]);
    const double x1 = ax.Centre_m(lo[static_cast<std::size_t>(a)] + 1);
    t[static_cast<std::size_t>(a)] = std::clamp((x[a] - x0) / (x1 - x0), 0.0, 1.0);
  }
  Trilinear r{};
  int n = 0;
  for (int c = 0; c < 2; ++c)
    for (int b = 0; b < 2; ++b)
      for (int a = 0; a < 2; ++a) {
        r.index[static_cast<std::size_t>(n)] = g.Index(lo[0] + a, lo[1] + b, lo[2] + c);
        r.weight[static_cast<std::size_t>(n)] =
            (a ? t[0] : 1 - t[0]) * (b ? t[1] : 1 - t[1]) * (c ? t[2] : 1 - t[2]);
        ++n;
      }
  return r;
}

}  // namespace

double Solver::InterpolatePressure_Pa(const Eigen::Vector3d& x_m) const {
  const Trilinear t = TrilinearAt(grid_, x_m);
  double p = 0.0;
  for (int n = 0; n < 8; ++n)
    p += t.weight[static_cast<std::size_t>(n)] * Pressure_Pa(t.index[static_cast<std::size_t>(n)]);
  return p;
}

Eigen::Vector3d Solver::InterpolateVelocity_m_s(const Eigen::Vector3d& x_m) const {
  const Trilinear t = TrilinearAt(grid_, x_m);
  Eigen::Vector3d u = Eigen::Vector3d::Zero();
  for (int n = 0; n < 8; ++n)
    u += t.weight[static_cast<std::size_t>(n)] * Velocity_m_s(t.index[static_cast<std::size_t>(n)]);
  return u;
}

void Solver::FillFace(FlowState& q, int face) const {
  const int a = face / 2;
  const bool upper = face % 2 == 1;
  const int b1 = (a + 1) % 3;
  const int b2 = (a + 2) % 3;
  const int n = grid_.Cells(a);
  const auto stride = grid_.Strides();
  const auto& bc = options_.faces[static_cast<std::size_t>(face)];
  const auto& wall = wall_velocity_[static_cast<std::size_t>(face)];
  for (int v = -kGhost; v < grid_.Cells(b2) + kGhost; ++v)
    for (int u = -kGhost; u < grid_.Cells(b1) + kGhost; ++u) {
      std::array<int, 3> ijk{};
      ijk[static_cast<std::size_t>(b1)] = u;
      ijk[static_cast<std::size_t>(b2)] = v;
      ijk[static_cast<std::size_t>(a)] = 0;
      const std::size_t base = grid_.Index(ijk[0], ijk[1], ijk[2]);
      const auto at = [&](int m) {
        return static_cast<std::size_t>(static_cast<std::ptrdiff_t>(base) +
                                        stride[static_cast<std::size_t>(a)] * m);
      };
      for (int m = 0; m < kGhost; ++m) {
        const int g = upper ? n + m : -1 - m;
        int s = 0;  // the source cell
        switch (bc.kind) {
          case BoundaryKind::kPeriodic:
            s = upper ? m : n - 1 - m;
            break;
          case BoundaryKind::kOpen:
            s = upper ? n - 1 : 0;
            break;
          default:
            s = upper ? n - 1 - m : m;
            break;  // mirror
        }
        const std::size_t pg = at(g);
        const std::size_t ps = at(s);
        q.density_kg_m3[pg] = q.density_kg_m3[ps];
        for (int d = 0; d < 3; ++d) {
          const auto& src = q.momentum_kg_m2_s[static_cast<std::size_t>(d)];
          auto& dst = q.momentum_kg_m2_s[static_cast<std::size_t>(d)];
          if (bc.kind == BoundaryKind::kSlip && d == a) {
            dst[pg] = -src[ps];
          } else if (bc.kind == BoundaryKind::kWall) {
            // No slip: u_g = 2 u_wall − u_s, so the wall value is the average of the two.
            const double uw = wall[static_cast<std::size_t>(u + kGhost) +
                                   static_cast<std::size_t>(grid_.Padded(b1)) *
                                       static_cast<std::size_t>(v + kGhost)][d];
            dst[pg] = q.density_kg_m3[pg] * (2.0 * uw - src[ps] / q.density_kg_m3[ps]);
          } else {
            dst[pg] = src[ps];
          }
        }
      }
    }
}

void Solver::FillGhosts(FlowState& q, double time_s) {
  for (int face = 0; face < 6; ++face) FillFace(q, face);
  if (ghost_fill_) ghost_fill_(*this, q, time_s);
}

void Solver::ComputeRhs(FlowState& q, double time_s, FlowState& rhs) {
  FillGhosts(q, time_s);
  const auto& air = options_.air;
  const double rho0 = air.density_kg_m3;
  const double kappa_over_rho0 = air.bulk_modulus_Pa / rho0;
  const double mu0 = rho0 * air.kinematic_viscosity_m2_s;
  const auto st = grid_.Strides();
  const int nx = grid_.Cells(0), ny = grid_.Cells(1), nz = grid_.Cells(2);
  const double* rho = q.density_kg_m3.data();
  const std::array<const double*, 3> m = {
      q.momentum_kg_m2_s[0].data(), q.momentum_kg_m2_s[1].data(), q.momentum_kg_m2_s[2].data()};
  const std::array<double*, 3> vel = {velocity_[0].data(), velocity_[1].data(),
                                      velocity_[2].data()};
  double* pres = pressure_.data();

  // Primitive variables everywhere (ghosts included).
  const std::size_t plane = static_cast<std::size_t>(st[2]);
  ParallelPlanes(0, grid_.Padded(2), [&](int kp) {
    const std::size_t begin = plane * static_cast<std::size_t>(kp);
    for (std::size_t p = begin; p < begin + plane; ++p) {
      const double inv = 1.0 / rho[p];
      vel[0][p] = m[0][p] * inv;
      vel[1][p] = m[1][p] * inv;
      vel[2][p] = m[2][p] * inv;
      pres[p] = (rho[p] - rho0) * kappa_over_rho0;
    }
  });

  const auto& ax = grid_.axes[0];
  const auto& ay = grid_.axes[1];
  const auto& az = grid_.axes[2];
  const auto G = static_cast<std::size_t>(kGhost);

  // Viscous stress at the interior cells and one layer of ghosts around them.
  if (options_.viscous) {
    const double C = air.smagorinsky_constant;
    ParallelPlanes(-1, nz + 1, [&](int k) {
      const double mz = az.inverse_metric[static_cast<std::size_t>(k) + G];
      for (int j = -1; j <= ny; ++j) {
        const double my = ay.inverse_metric[static_cast<std::size_t>(j) + G];
        const std::size_t row = grid_.Index(0, j, k);
        for (int i = -1; i <= nx; ++i) {
          const std::size_t p = row + static_cast<std::size_t>(static_cast<std::ptrdiff_t>(i));
          const double mx = ax.inverse_metric[static_cast<std::size_t>(i) + G];
          Eigen::Matrix3d g;  // g(i, j) = ∂u_i/∂x_j
          for (int c = 0; c < 3; ++c) {
            g(c, 0) = mx * D4(vel[static_cast<std::size_t>(c)], p, st[0]);
            g(c, 1) = my * D4(vel[static_cast<std::size_t>(c)], p, st[1]);
            g(c, 2) = mz * D4(vel[static_cast<std::size_t>(c)], p, st[2]);
          }
          double mu = mu0;
          if (C > 0) {
            const double sxx = g(0, 0), syy = g(1, 1), szz = g(2, 2);
            const double sxy = 0.5 * (g(0, 1) + g(1, 0));
            const double sxz = 0.5 * (g(0, 2) + g(2, 0));
            const double syz = 0.5 * (g(1, 2) + g(2, 1));
            const double ee =
                sxx * sxx + syy * syy + szz * szz + 2.0 * (sxy * sxy + sxz * sxz + syz * syz);
            mu += std::sqrt(2.0) * rho[p] * mixing_length2_m2_[p] * std::sqrt(ee);  // Eq 4.13
          }
          const double div = g(0, 0) + g(1, 1) + g(2, 2);
          const double lam = -2.0 / 3.0 * mu * div;
          stress_[0][p] = 2.0 * mu * g(0, 0) + lam;
          stress_[1][p] = 2.0 * mu * g(1, 1) + lam;
          stress_[2][p] = 2.0 * mu * g(2, 2) + lam;
          stress_[3][p] = mu * (g(0, 1) + g(1, 0));
          stress_[4][p] = mu * (g(0, 2) + g(2, 0));
          stress_[5][p] = mu * (g(1, 2) + g(2, 1));
        }
      }
    });
  }

  // Inviscid fluxes (fourth order), viscous divergence (second order), sponge, sources.
  const Eigen::Vector3d amb = options_.ambient_velocity_m_s;
  const bool viscous = options_.viscous;
  std::array<const double*, 6> tau{};
  for (int c = 0; c < 6; ++c)
    tau[static_cast<std::size_t>(c)] = stress_[static_cast<std::size_t>(c)].data();
  // τ row d: (τ_d0, τ_d1, τ_d2) as indices into the six components.
  constexpr int kTau[3][3] = {{0, 3, 4}, {3, 1, 5}, {4, 5, 2}};
  ParallelPlanes(0, nz, [&](int k) {
    const double mz = az.inverse_metric[static_cast<std::size_t>(k) + G];
    const double wz = az.inverse_central_width[static_cast<std::size_t>(k) + G];
    for (int j = 0; j < ny; ++j) {
      const double my = ay.inverse_metric[static_cast<std::size_t>(j) + G];
      const double wy = ay.inverse_central_width[static_cast<std::size_t>(j) + G];
      const std::size_t row = grid_.Index(0, j, k);
      for (int i = 0; i < nx; ++i) {
        const std::size_t p = row + static_cast<std::size_t>(i);
        if (kind_[p] != CellKind::kFluid) {
          rhs.density_kg_m3[p] = 0.0;
          for (int d = 0; d < 3; ++d) rhs.momentum_kg_m2_s[static_cast<std::size_t>(d)][p] = 0.0;
          continue;
        }
        const double mx = ax.inverse_metric[static_cast<std::size_t>(i) + G];
        const double wx = ax.inverse_central_width[static_cast<std::size_t>(i) + G];
        const std::array<double, 3> metric = {mx, my, mz};
        const std::array<double, 3> width = {wx, wy, wz};
        double drho = 0.0;
        for (int d = 0; d < 3; ++d) {
          const double* md = m[static_cast<std::size_t>(d)];
          const std::ptrdiff_t s = st[static_cast<std::size_t>(d)];
          drho -= metric[static_cast<std::size_t>(d)] * D8([&](std::ptrdiff_t o) {
                    return md[static_cast<std::size_t>(static_cast<std::ptrdiff_t>(p) + o * s)];
                  });
        }
        const double sigma = sponge_rate_1_s_[p];
        drho -= sigma * (rho[p] - rho0);
        rhs.density_kg_m3[p] = drho;
        for (int c = 0; c < 3; ++c) {
          const double* mc = m[static_cast<std::size_t>(c)];
          double dm = 0.0;
          for (int d = 0; d < 3; ++d) {
            const std::ptrdiff_t s = st[static_cast<std::size_t>(d)];
            const double* ud = vel[static_cast<std::size_t>(d)];
            // Flux F_d of momentum c at p + o·s: m_c u_d + p δ_cd.
            const auto flux = [&](std::ptrdiff_t o) {
              const std::size_t q2 =
                  static_cast<std::size_t>(static_cast<std::ptrdiff_t>(p) + o * s);
              return mc[q2] * ud[q2] + (c == d ? pres[q2] : 0.0);
            };
            const double dflux = D8([&](std::ptrdiff_t o) { return flux(o); });
            dm -= metric[static_cast<std::size_t>(d)] * dflux;
            if (viscous) {
              const double* t = tau[static_cast<std::size_t>(kTau[c][d])];
              dm += width[static_cast<std::size_t>(d)] *
                    (t[static_cast<std::size_t>(static_cast<std::ptrdiff_t>(p) + s)] -
                     t[static_cast<std::size_t>(static_cast<std::ptrdiff_t>(p) - s)]);
            }
          }
          dm -= sigma * (mc[p] - rho0 * amb[c]);
          rhs.momentum_kg_m2_s[static_cast<std::size_t>(c)][p] = dm;
        }
      }
    }
  });

  for (std::size_t s = 0; s < sources_.size(); ++s) {
    const double Q = sources_[s].flow_m3_s ? sources_[s].flow_m3_s(time_s) : 0.0;
    for (const auto& [idx, g] : source_weights_[s])
      if (kind_[idx] == CellKind::kFluid) rhs.density_kg_m3[idx] += rho0 * Q * g;
  }
}

void Solver::ApplyFilter(FlowState& q) {
  const double sigma = options_.filter_strength;
  if (sigma <= 0) return;
  FillGhosts(q, time_s_);
  const auto st = grid_.Strides();
  const int nx = grid_.Cells(0), ny = grid_.Cells(1), nz = grid_.Cells(2);
  // f̃ = f − (σ/256) Σ_d δ⁸_d f: the symbol 1 − σ Σ_d sin⁸(k_d h/2) damps the odd–even mode by
  // 1 − σ per direction and a wave at 10 cells per wavelength by σ·8.3·10⁻⁵.
  const double w = -sigma / 256.0;
  std::array<std::vector<double>*, 4> fields = {&q.density_kg_m3, &q.momentum_kg_m2_s[0],
                                                &q.momentum_kg_m2_s[1], &q.momentum_kg_m2_s[2]};
  std::array<std::vector<double>*, 4> out = {&scratch_.density_kg_m3, &scratch_.momentum_kg_m2_s[0],
                                             &scratch_.momentum_kg_m2_s[1],
                                             &scratch_.momentum_kg_m2_s[2]};
  for (int v = 0; v < 4; ++v) {
    const double* f = fields[static_cast<std::size_t>(v)]->data();
    double* o = out[static_cast<std::size_t>(v)]->data();
    ParallelPlanes(0, nz, [&](int k) {
      for (int j = 0; j < ny; ++j) {
        const std::size_t row = grid_.Index(0, j, k);
        for (int i = 0; i < nx; ++i) {
          const std::size_t p = row + static_cast<std::size_t>(i);
          double d8 = 0.0;
          for (int d = 0; d < 3; ++d) {
            const std::ptrdiff_t s = st[static_cast<std::size_t>(d)];
            const auto at = [&](std::ptrdiff_t o2) {
              return f[static_cast<std::size_t>(static_cast<std::ptrdiff_t>(p) + o2 * s)];
            };
            d8 += (at(-4) + at(4)) - 8.0 * (at(-3) + at(3)) + 28.0 * (at(-2) + at(2)) -
                  56.0 * (at(-1) + at(1)) + 70.0 * f[p];
          }
          o[p] = kind_[p] == CellKind::kFluid ? f[p] + w * d8 : f[p];
        }
      }
    });
  }
  for (int v = 0; v < 4; ++v) {
    double* f = fields[static_cast<std::size_t>(v)]->data();
    const double* o = out[static_cast<std::size_t>(v)]->data();
    ParallelPlanes(0, nz, [&](int k) {
      for (int j = 0; j < ny; ++j) {
        const std::size_t row = grid_.Index(0, j, k);
        for (int i = 0; i < nx; ++i)
          f[row + static_cast<std::size_t>(i)] = o[row + static_cast<std::size_t>(i)];
      }
    });
  }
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
  last_good_ = q_;  // kept if this step fails
  for (int s = 0; s < 5; ++s) {
    ComputeRhs(q_, time_s_ + kRkC[static_cast<std::size_t>(s)] * dt, rhs_);
    const double a = kRkA[static_cast<std::size_t>(s)];
    const double b = kRkB[static_cast<std::size_t>(s)];
    std::array<std::vector<double>*, 4> qv = {&q_.density_kg_m3, &q_.momentum_kg_m2_s[0],
                                              &q_.momentum_kg_m2_s[1], &q_.momentum_kg_m2_s[2]};
    std::array<std::vector<double>*, 4> dv = {&dq_.density_kg_m3, &dq_.momentum_kg_m2_s[0],
                                              &dq_.momentum_kg_m2_s[1], &dq_.momentum_kg_m2_s[2]};
    std::array<std::vector<double>*, 4> rv = {&rhs_.density_kg_m3, &rhs_.momentum_kg_m2_s[0],
                                              &rhs_.momentum_kg_m2_s[1], &rhs_.momentum_kg_m2_s[2]};
    const std::size_t plane = static_cast<std::size_t>(grid_.Strides()[2]);
    ParallelPlanes(kGhost, grid_.Cells(2) + kGhost, [&](int kp) {
      const std::size_t begin = plane * static_cast<std::size_t>(kp);
      for (int v = 0; v < 4; ++v) {
        double* qq = qv[static_cast<std::size_t>(v)]->data();
        double* dd = dv[static_cast<std::size_t>(v)]->data();
        const double* rr = rv[static_cast<std::size_t>(v)]->data();
        if (s == 0) {  // A_0 = 0: du = dt·R (never 0·du, which would keep a NaN of a failed step)
          for (std::size_t p = begin; p < begin + plane; ++p) dd[p] = dt * rr[p];
        } else {
          for (std::size_t p = begin; p < begin + plane; ++p) dd[p] = a * dd[p] + dt * rr[p];
        }
        for (std::size_t p = begin; p < begin + plane; ++p) qq[p] += b * dd[p];
      }
    });
  }
  ApplyFilter(q_);
  // Non-finite values anywhere in the fluid: restore the last good state and stop.
  const double* rho = q_.density_kg_m3.data();
  for (int k = 0; k < grid_.Cells(2); ++k)
    for (int j = 0; j < grid_.Cells(1); ++j)
      for (int i = 0; i < grid_.Cells(0); ++i) {
        const std::size_t p = grid_.Index(i, j, k);
        if (std::isfinite(rho[p]) && rho[p] > 0) continue;
        q_ = last_good_;
        const Eigen::Vector3d x(grid_.axes[0].Centre_m(i), grid_.axes[1].Centre_m(j),
                                grid_.axes[2].Centre_m(k));
        throw core::NumericalError(fmt::format(
            "air step at t = {:.6g} s (dt = {:.3g} s): density {} at cell ({}, {}, {}) = "
            "({:.4f}, {:.4f}, {:.4f}) m; likely cause: a time step above the Courant bound "
            "(stable step {:.3g} s) or an under-resolved shear layer; the last good state is kept",
            time_s_, dt, rho[p], i, j, k, x[0], x[1], x[2], StableStep()));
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
