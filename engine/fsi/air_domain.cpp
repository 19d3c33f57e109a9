#include "fsi/air_domain.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "core/error.hpp"
#include "core/timing.hpp"
#include "remesh/transfer.hpp"

namespace tpn::fsi {

std::int64_t FluidCellTarget(const core::MeshSpec& mesh) {
  if (mesh.fluid_cells) return *mesh.fluid_cells;
  switch (mesh.preset) {
    case core::MeshPreset::kQuick:
      return 30000;
    case core::MeshPreset::kFine:
      return 1600000;
    case core::MeshPreset::kStandard:
      break;
  }
  return 200000;
}

AirDomain AirDomainFor(const core::Case& c, const acoustics::TireEnvelope& tire,
                       const std::vector<acoustics::Probe>& probes) {
  AirDomain d;
  const double m = c.air.margin_m;
  const double R = tire.outer_radius_m, w = tire.section_width_m, h = tire.axle_height_m;
  d.axle_height_m = h;
  d.fmax_Hz = c.run.fmax_Hz;
  const double sound = std::sqrt(c.air.bulk_modulus_Pa / c.air.density_kg_m3);
  d.wave_spacing_m = sound / (10.0 * c.run.fmax_Hz);
  d.wave_lo_m = Eigen::Vector3d(-R, tire.centre_y_m - 0.5 * w, 0.0);
  d.wave_hi_m = Eigen::Vector3d(R, tire.centre_y_m + 0.5 * w, h);
  for (const auto& p : probes) {
    d.wave_lo_m = d.wave_lo_m.cwiseMin(p.position_m);
    d.wave_hi_m = d.wave_hi_m.cwiseMax(p.position_m);
  }
  d.wave_lo_m -= Eigen::Vector3d(m, m, 0.0);
  d.wave_hi_m += Eigen::Vector3d(m, m, m);
  d.tire_lo_m = d.wave_lo_m;
  d.tire_hi_m =
      d.wave_hi_m.cwiseMax(Eigen::Vector3d(R + m, tire.centre_y_m + 0.5 * w + m, h + R + m));
  const double s = c.air.sponge_thickness_m;
  d.sponge_thickness_m = s;
  d.lo_m = d.tire_lo_m - Eigen::Vector3d(s, s, 0.0);
  d.hi_m = d.tire_hi_m + Eigen::Vector3d(s, s, s);
  d.h_min_m = c.mesh.air_h_min_m > 0 ? c.mesh.air_h_min_m : 0.25 * d.wave_spacing_m;
  d.tire_box_h_max_m = 3.0 * d.wave_spacing_m;
  d.sponge_h_max_m = 3.0 * d.wave_spacing_m;
  d.max_growth_ratio = c.air.sponge_growth;
  d.target_cells = FluidCellTarget(c.mesh);
  return d;
}

remesh::AxisRefinementOptions RefinementOptions(const AirDomain& d) {
  remesh::AxisRefinementOptions o;
  o.h_min_m = std::min(d.h_min_m, d.wave_spacing_m);
  o.h_max_m = d.sponge_h_max_m;
  o.max_growth_ratio = std::max(1.01, d.max_growth_ratio);
  for (int a = 0; a < 3; ++a) {
    o.caps.push_back({a, d.tire_lo_m[a], d.tire_hi_m[a], d.tire_box_h_max_m});
    o.caps.push_back({a, d.wave_lo_m[a], d.wave_hi_m[a], d.wave_spacing_m});
  }
  return o;
}

remesh::TensorGrid ToTensorGrid(const fluid::Grid& grid) {
  remesh::TensorGrid t;
  for (int a = 0; a < 3; ++a)
    t.faces_m[static_cast<std::size_t>(a)] = grid.axes[static_cast<std::size_t>(a)].faces_m;
  return t;
}

fluid::Grid ToFluidGrid(const remesh::TensorGrid& grid) {
  return fluid::MakeGrid(fluid::MakeAxis(grid.faces_m[0]), fluid::MakeAxis(grid.faces_m[1]),
                         fluid::MakeAxis(grid.faces_m[2]));
}

namespace {

// The caps-only grid for a given λ/10 spacing (a coarse uniform old grid with h_max everywhere).
remesh::TensorGrid CapsGrid(AirDomain d) {
  std::array<double, 3> lo{}, hi{};
  std::array<int, 3> n{};
  for (int a = 0; a < 3; ++a) {
    lo[static_cast<std::size_t>(a)] = d.lo_m[a];
    hi[static_cast<std::size_t>(a)] = d.hi_m[a];
    n[static_cast<std::size_t>(a)] =
        std::max(4, static_cast<int>(std::ceil((d.hi_m[a] - d.lo_m[a]) / d.sponge_h_max_m)));
  }
  const remesh::TensorGrid coarse = remesh::UniformGrid(lo, hi, n);
  const std::vector<double> preferred(static_cast<std::size_t>(coarse.CellCount()),
                                      d.sponge_h_max_m);
  return remesh::AdaptAxes(coarse, preferred, RefinementOptions(d));
}

}  // namespace

fluid::Grid InitialAirGrid(const AirDomain& d, const std::string& case_file) {
  const remesh::TensorGrid grid = CapsGrid(d);
  const std::int64_t n = grid.CellCount();
  if (static_cast<double>(n) > kInitialCellSlack * static_cast<double>(d.target_cells)) {
    // The band the target can carry: bisect the spacing for the caps-only count.
    double lo = d.wave_spacing_m, hi = 20.0 * d.wave_spacing_m;
    for (int it = 0; it < 40; ++it) {
      AirDomain t = d;
      const double hmid = std::sqrt(lo * hi);
      t.wave_spacing_m = hmid;
      t.tire_box_h_max_m = 3.0 * hmid;
      t.sponge_h_max_m = 3.0 * hmid;
      if (static_cast<double>(CapsGrid(t).CellCount()) > static_cast<double>(d.target_cells))
        lo = hmid;
      else
        hi = hmid;
    }
    const double fit_Hz = d.fmax_Hz * d.wave_spacing_m / hi;
    core::InputErrorInfo info;
    info.file = case_file;
    info.key = "run.fmax_Hz";
    info.value = fmt::format("{:g}", d.fmax_Hz);
    info.problem = fmt::format(
        "the air mesh cannot carry this band: 10 cells per wavelength need cells of {:.1f} mm "
        "around the tire and the microphones, {} cells in all, and mesh.fluid_cells (the preset's "
        "target) is {}",
        1e3 * d.wave_spacing_m, n, d.target_cells);
    info.accepted =
        fmt::format("run.fmax_Hz ≤ {:.0f} Hz with this target, or mesh.fluid_cells ≥ {}",
                    std::floor(fit_Hz), n);
    throw core::InputError(info);
  }
  return ToFluidGrid(grid);
}

fluid::SolverOptions AirSolverOptions(const core::Case& c, const AirDomain& d,
                                      const pavement::PavementMotion& motion) {
  fluid::SolverOptions o;
  o.air.density_kg_m3 = c.air.density_kg_m3;
  o.air.bulk_modulus_Pa = c.air.bulk_modulus_Pa;
  o.air.kinematic_viscosity_m2_s = c.air.kinematic_viscosity_m2_s;
  o.air.smagorinsky_constant = c.air.smagorinsky_constant;
  // Courant number 1.5: one revolution in 2/3 of the steps of 1.0. The RK's own time error stays
  // negligible (per period of a wave at 10 cells per wavelength: amplitude 4·10⁻⁵, phase
  // 2·10⁻⁴ rad); what limits the step is the immersed body's extrapolated ghosts in the contact
  // wedge, which went unstable at 1.25 with the uniform filter on the quick grid. With the
  // stronger filter at the cells next to the body (SolverOptions::body_filter_strength = 0.2) the
  // quick grid ran 3.25 revolutions at 1.5 and at 2.0.
  o.courant = 1.5;
  if (c.air.ambient == core::AirAmbient::kWind)
    o.ambient_velocity_m_s = pavement::VelocityAt(motion, Eigen::Vector3d::Zero(), 0.0);
  for (int f = 0; f < 6; ++f) {
    auto& face = o.faces[static_cast<std::size_t>(f)];
    face.kind = fluid::BoundaryKind::kOpen;
    face.sponge_thickness_m = d.sponge_thickness_m;
  }
  auto& road = o.faces[4];
  road.kind = fluid::BoundaryKind::kWall;
  road.sponge_thickness_m = 0.0;
  const double h = d.axle_height_m;
  road.wall_velocity = [motion, h](const Eigen::Vector3d& x) {
    return pavement::VelocityAt(motion, Eigen::Vector3d(x.x(), x.y(), x.z() - h), 0.0);
  };
  return o;
}

namespace {

std::vector<double> Interior(const fluid::Grid& g, const std::vector<double>& padded) {
  const int nx = g.Cells(0), ny = g.Cells(1), nz = g.Cells(2);
  std::vector<double> out(static_cast<std::size_t>(g.CellCount()));
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i)
        out[static_cast<std::size_t>(i + nx * (j + ny * k))] = padded[g.Index(i, j, k)];
  return out;
}

}  // namespace

fluid::Grid AdaptAirGrid(const fluid::Solver& solver, const AirDomain& d,
                         core::AirIndicator indicator, RegridReport* report) {
  const auto start = core::Clock::now();
  const fluid::Grid& g = solver.grid();
  const int nx = g.Cells(0), ny = g.Cells(1), nz = g.Cells(2);
  const std::size_t n = static_cast<std::size_t>(g.CellCount());
  std::vector<double> p(n), u(n), v(n), w(n);
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        const std::size_t idx = g.Index(i, j, k);
        const auto f = static_cast<std::size_t>(i + nx * (j + ny * k));
        p[f] = solver.Pressure_Pa(idx);
        const Eigen::Vector3d vel = solver.Velocity_m_s(idx);
        u[f] = vel.x();
        v[f] = vel.y();
        w[f] = vel.z();
      }
  const remesh::TensorGrid old_grid = ToTensorGrid(g);
  remesh::Indicator which = remesh::Indicator::kBoth;
  if (indicator == core::AirIndicator::kPressureGradient)
    which = remesh::Indicator::kPressureGradient;
  if (indicator == core::AirIndicator::kVelocityGradient)
    which = remesh::Indicator::kVelocityGradient;
  std::vector<double> F = remesh::ComputeIndicator(old_grid, which, {p, {u, v, w}});
  // No refinement in the body (its cells carry boundary values) or in the sponge.
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        const auto f = static_cast<std::size_t>(i + nx * (j + ny * k));
        const Eigen::Vector3d x(g.axes[0].Centre_m(i), g.axes[1].Centre_m(j),
                                g.axes[2].Centre_m(k));
        const bool in_tire_box =
            (x.array() >= d.tire_lo_m.array()).all() && (x.array() <= d.tire_hi_m.array()).all();
        if (solver.cell_kinds()[g.Index(i, j, k)] != fluid::CellKind::kFluid || !in_tire_box)
          F[f] = 0.0;
      }
  remesh::CellCountSearchOptions search;
  search.target_cells = d.target_cells;
  const remesh::CellCountSearchResult r =
      remesh::SearchCellCount(old_grid, F, search, RefinementOptions(d));
  if (report) {
    report->time_s = solver.Time_s();
    report->cells_before = g.CellCount();
    report->cells_after = r.grid.CellCount();
    report->iterations = r.iterations;
    report->h_ep_m = r.h_ep_m;
    report->converged = r.converged;
    report->message = r.message;
    report->seconds = core::SecondsSince(start);
  }
  return ToFluidGrid(r.grid);
}

void TransferAirState(const fluid::Solver& from, fluid::Solver& to) {
  const fluid::Grid& a = from.grid();
  const fluid::Grid& b = to.grid();
  const auto& q = from.state();
  // The fluid's share χ of every old cell (1 for fluid, 0 for the body's solid and ghost cells)
  // goes along with ρχ and ρUχ: a new cell across the old surface takes the average of its fluid
  // part only. Averaging in the body's cells, which hold boundary values (a ghost's mirrored
  // velocity, the initial state inside), put a velocity jump of up to the tread speed into the
  // first fluid cells at every regrid, heard at the microphones as a click.
  std::vector<double> chi(static_cast<std::size_t>(a.CellCount()));
  const auto& kinds = from.cell_kinds();
  const int ax = a.Cells(0), ay = a.Cells(1), az = a.Cells(2);
  for (int k = 0; k < az; ++k)
    for (int j = 0; j < ay; ++j)
      for (int i = 0; i < ax; ++i)
        chi[static_cast<std::size_t>(i + ax * (j + ay * k))] =
            kinds[a.Index(i, j, k)] == fluid::CellKind::kFluid ? 1.0 : 0.0;
  std::vector<std::vector<double>> fields = {
      Interior(a, q.density_kg_m3), Interior(a, q.momentum_kg_m2_s[0]),
      Interior(a, q.momentum_kg_m2_s[1]), Interior(a, q.momentum_kg_m2_s[2])};
  const std::size_t n_old = chi.size();
  for (std::size_t f = 0; f < 4; ++f) {
    std::vector<double> weighted(n_old);
    for (std::size_t c = 0; c < n_old; ++c) weighted[c] = chi[c] * fields[f][c];
    fields.push_back(std::move(weighted));
  }
  fields.push_back(chi);
  std::vector<std::span<const double>> spans(fields.begin(), fields.end());
  const auto out = remesh::TransferFields(ToTensorGrid(a), spans, ToTensorGrid(b));
  // The fluid part again with piecewise-constant cells: every weight is then ≥ 0, so a new
  // cell's ρχ/χ is an average of old fluid cells' ρ, positive and within their range. The
  // central slopes of the pass above overshoot at the body's edge (χ jumps 0 → 1), and their
  // ratio in a cell with a small fluid part can take any value: one regrid on the quick case at
  // 50 km/h put ρ < 0 next to the wheel three steps later.
  const std::vector<std::span<const double>> weighted(spans.begin() + 4, spans.end());
  remesh::TransferOptions constant;
  constant.slope = remesh::Slope::kNone;
  const auto bounded = remesh::TransferFields(ToTensorGrid(a), weighted, ToTensorGrid(b), constant);
  auto& s = to.mutable_state();
  std::array<std::vector<double>*, 4> dst = {&s.density_kg_m3, &s.momentum_kg_m2_s[0],
                                             &s.momentum_kg_m2_s[1], &s.momentum_kg_m2_s[2]};
  const int nx = b.Cells(0), ny = b.Cells(1), nz = b.Cells(2);
  const std::vector<double>& chi_central = out[8];
  const std::vector<double>& chi_fluid = bounded[4];
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        const auto c = static_cast<std::size_t>(i + nx * (j + ny * k));
        const auto target = b.Index(i, j, k);
        if (chi_fluid[c] <= 1e-9) {
          // Wholly inside the old body: its state as it was (the new body's ghost fill follows).
          for (std::size_t f = 0; f < 4; ++f) (*dst[f])[target] = out[f][c];
        } else if (chi_fluid[c] >= 1.0 - 1e-12 && std::abs(chi_central[c] - 1.0) <= 1e-12) {
          // In the fluid, its slopes too: the second-order transfer.
          for (std::size_t f = 0; f < 4; ++f) (*dst[f])[target] = out[f + 4][c] / chi_central[c];
        } else {
          // Across the old body's surface: the mean of its fluid part.
          for (std::size_t f = 0; f < 4; ++f) (*dst[f])[target] = bounded[f][c] / chi_fluid[c];
        }
      }
  to.SetTime(from.Time_s());
  to.FillGhosts(to.mutable_state(), to.Time_s());
}

}  // namespace tpn::fsi
