// The air domain of a case: the λ/10 rule and its refusal message, the caps, the transfer of the
// state between grids.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "core/error.hpp"
#include "fluid/immersed.hpp"
#include "fluid/verification.hpp"
#include "fsi/air_domain.hpp"

namespace tpn::fsi {
namespace {

acoustics::TireEnvelope Envelope() {
  acoustics::TireEnvelope e;
  e.outer_radius_m = 0.31;
  e.section_width_m = 0.19;
  e.axle_height_m = 0.30;
  e.patch_half_length_m = 0.06;
  return e;
}

core::Case CaseWith(double fmax_Hz, core::MeshPreset preset) {
  core::Case c = core::LoadCase(std::string(TPN_SOURCE_DIR) + "/data/cases/quick_70kmh.toml");
  c.run.fmax_Hz = fmax_Hz;
  c.mesh.preset = preset;
  c.mesh.fluid_cells.reset();
  return c;
}

std::vector<acoustics::Probe> Cpx() {
  return {{"cpx_rear", Eigen::Vector3d(-0.2, 0.295, 0.1)},
          {"cpx_front", Eigen::Vector3d(0.2, 0.295, 0.1)}};
}

// The grid g with every x cell split in two.
fluid::Grid SplitX(const fluid::Grid& g) {
  std::vector<double> faces_x;
  for (int i = 0; i < g.Cells(0); ++i) {
    faces_x.push_back(g.axes[0].faces_m[static_cast<std::size_t>(i)]);
    faces_x.push_back(g.axes[0].Centre_m(i));
  }
  faces_x.push_back(g.axes[0].Upper_m());
  return fluid::MakeGrid(fluid::MakeAxis(faces_x), g.axes[1], g.axes[2]);
}

TEST(AirDomain, PresetTargets) {
  core::MeshSpec m;
  m.preset = core::MeshPreset::kQuick;
  EXPECT_EQ(FluidCellTarget(m), 30000);  // DESIGN.md §7
  m.preset = core::MeshPreset::kStandard;
  EXPECT_EQ(FluidCellTarget(m), 200000);
  m.fluid_cells = 12345;
  EXPECT_EQ(FluidCellTarget(m), 12345);
}

TEST(AirDomain, InitialGridKeepsTenCellsPerWavelengthAroundTheTireAndMicrophones) {
  const core::Case c = CaseWith(1000.0, core::MeshPreset::kQuick);
  const AirDomain d = AirDomainFor(c, Envelope(), Cpx());
  EXPECT_NEAR(d.wave_spacing_m, 343.3 / 10000.0, 1e-3);  // λ/10 at 1 kHz, c = √(κ/ρ0)
  const fluid::Grid g = InitialAirGrid(d, "case.toml");
  EXPECT_LE(static_cast<double>(g.CellCount()), 1.1 * 30000);
  for (int a = 0; a < 3; ++a)
    for (int i = 0; i < g.Cells(a); ++i) {
      const auto& ax = g.axes[static_cast<std::size_t>(a)];
      const double lo = ax.faces_m[static_cast<std::size_t>(i)],
                   hi = ax.faces_m[static_cast<std::size_t>(i) + 1];
      if (hi > d.wave_lo_m[a] && lo < d.wave_hi_m[a]) {
        EXPECT_LE(ax.Width_m(i), d.wave_spacing_m * (1 + 1e-9));
      }
    }
  // The microphones are inside Ω_i.
  for (const auto& p : Cpx())
    EXPECT_TRUE((p.position_m.array() >= d.wave_lo_m.array()).all() &&
                (p.position_m.array() <= d.wave_hi_m.array()).all());
}

TEST(AirDomain, BandTheCellTargetCannotCarryIsRefusedNamingWhatToChange) {
  const core::Case c = CaseWith(2500.0, core::MeshPreset::kQuick);
  const AirDomain d = AirDomainFor(c, Envelope(), Cpx());
  try {
    (void)InitialAirGrid(d, "case.toml");
    FAIL() << "expected an InputError";
  } catch (const core::InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("run.fmax_Hz"), std::string::npos) << m;
    EXPECT_NE(m.find("13.7 mm"), std::string::npos) << m;  // λ/10 at 2500 Hz
    EXPECT_NE(m.find("mesh.fluid_cells"), std::string::npos) << m;
  }
}

TEST(AirDomain, AGridUpToAQuarterOverTheTargetRunsAndBeyondIsRefused) {
  // kInitialCellSlack (air_domain.hpp): the band's caps alone may exceed the cell target by up to
  // 25 % (the standard preset's 90 km/h, 3000 N case needs +10.9 %); beyond, the band is refused.
  const core::Case c = CaseWith(1000.0, core::MeshPreset::kQuick);
  AirDomain d = AirDomainFor(c, Envelope(), Cpx());
  const auto cells = static_cast<double>(InitialAirGrid(d, "case.toml").CellCount());
  d.target_cells = static_cast<std::int64_t>(cells / 1.2);
  EXPECT_EQ(static_cast<double>(InitialAirGrid(d, "case.toml").CellCount()), cells);
  d.target_cells = static_cast<std::int64_t>(cells / 1.3);
  EXPECT_THROW((void)InitialAirGrid(d, "case.toml"), core::InputError);
}

TEST(AirDomain, TransferBetweenGridsConservesMassAndMomentumToRoundOff) {
  // The regrid of a run: ρ and ρU moved by the conservative transfer keep Σ q V over the box.
  const core::Case c = CaseWith(1000.0, core::MeshPreset::kQuick);
  const AirDomain d = AirDomainFor(c, Envelope(), Cpx());
  fluid::SolverOptions o;
  fluid::Solver a(InitialAirGrid(d, "case.toml"), o);
  a.SetState([](const Eigen::Vector3d& x, double* p, Eigen::Vector3d* u) {
    *p = 200.0 * std::sin(9 * x.x()) * std::cos(7 * x.y()) + 50.0 * x.z();
    *u = Eigen::Vector3d(10 * std::cos(5 * x.z()), 3 * x.x(), -2.0);
  });
  const fluid::Grid& ga = a.grid();
  fluid::Solver b(SplitX(ga), o);  // a different grid of the same box
  TransferAirState(a, b);
  auto totals = [](const fluid::Solver& s) {
    std::array<double, 4> t{};
    const fluid::Grid& g = s.grid();
    for (int k = 0; k < g.Cells(2); ++k)
      for (int j = 0; j < g.Cells(1); ++j)
        for (int i = 0; i < g.Cells(0); ++i) {
          const double V = g.Volume_m3(i, j, k);
          const std::size_t p = g.Index(i, j, k);
          t[0] += s.state().density_kg_m3[p] * V;
          for (int c2 = 0; c2 < 3; ++c2)
            t[static_cast<std::size_t>(c2) + 1] +=
                s.state().momentum_kg_m2_s[static_cast<std::size_t>(c2)][p] * V;
        }
    return t;
  };
  const auto ta = totals(a), tb = totals(b);
  EXPECT_NEAR(tb[0], ta[0], 1e-13 * ta[0]);  // mass to round-off
  for (int c2 = 1; c2 < 4; ++c2)
    EXPECT_NEAR(tb[static_cast<std::size_t>(c2)], ta[static_cast<std::size_t>(c2)], 1e-12 * ta[0]);
}

// The quick case's first air grid (band to 1000 Hz), and the centre of its middle cell.
fluid::Grid QuickAirGrid() {
  const core::Case c = CaseWith(1000.0, core::MeshPreset::kQuick);
  return InitialAirGrid(AirDomainFor(c, Envelope(), Cpx()), "case.toml");
}

Eigen::Vector3d CentreCell_m(const fluid::Grid& g) {
  return {g.axes[0].Centre_m(g.Cells(0) / 2), g.axes[1].Centre_m(g.Cells(1) / 2),
          g.axes[2].Centre_m(g.Cells(2) / 2)};
}

}  // namespace
TEST(AirDomain, TransferTakesTheFluidPartOfCellsAcrossTheBody) {
  // A uniform stream past a sphere at rest: the body's ghosts hold the mirrored velocity −U, its
  // interior the initial state. Onto a grid with every x cell split in two, each new cell over
  // an old fluid cell must carry U exactly (the body's values would blend in next to the
  // surface and jump the first fluid cells' velocity at every regrid).
  const fluid::SolverOptions o;
  fluid::Solver a(QuickAirGrid(), o);
  const fluid::Grid& ga = a.grid();
  const Eigen::Vector3d centre = CentreCell_m(ga);
  const fluid::ImmersedBody body(a, fluid::Icosphere(centre, 0.12, 3));
  const Eigen::Vector3d U(10.0, 0.0, 0.0);
  a.SetUniform(0.0, U);
  a.FillGhosts(a.mutable_state(), 0.0);
  fluid::Solver b(SplitX(ga), o);
  TransferAirState(a, b);
  int checked_next_to_body = 0;
  for (int k = 0; k < ga.Cells(2); ++k)
    for (int j = 0; j < ga.Cells(1); ++j)
      for (int i = 0; i < b.grid().Cells(0); ++i) {
        const auto parent = a.cell_kinds()[ga.Index(i / 2, j, k)];
        if (parent != fluid::CellKind::kFluid) continue;
        const bool next_to_body =
            a.cell_kinds()[ga.Index(std::max(i / 2 - 1, 0), j, k)] != fluid::CellKind::kFluid ||
            a.cell_kinds()[ga.Index(std::min(i / 2 + 1, ga.Cells(0) - 1), j, k)] !=
                fluid::CellKind::kFluid;
        checked_next_to_body += next_to_body ? 1 : 0;
        const Eigen::Vector3d u = b.Velocity_m_s(b.grid().Index(i, j, k));
        ASSERT_NEAR((u - U).norm(), 0.0, 1e-9) << "cell " << i << ", " << j << ", " << k;
      }
  EXPECT_GT(checked_next_to_body, 10);
}

TEST(AirDomain, TransferAcrossTheBodyKeepsTheDensityWithinTheFluidsRange) {
  // A density that varies in the air around a sphere whose cells hold 10× and −1× of it (what
  // the body's ghosts and interior may hold), onto a grid whose x faces are shifted by 0.37 of a
  // cell and whose y cells are split. Every new cell centred outside the sphere and within three
  // cells of it must take a density within the old fluid cells' range, widened by 5 % of it for
  // the second-order transfer's overshoot at the field's own extrema: central slopes across the
  // body's edge made the ratio ρχ/χ of a cell with a small fluid part unbounded (ρ < 0 after a
  // regrid at 50 km/h).
  const fluid::SolverOptions o;
  fluid::Solver a(QuickAirGrid(), o);
  const fluid::Grid& ga = a.grid();
  const Eigen::Vector3d centre = CentreCell_m(ga);
  const double radius_m = 0.12;
  const fluid::ImmersedBody body(a, fluid::Icosphere(centre, radius_m, 3));
  a.SetUniform(0.0, Eigen::Vector3d(5.0, 0.0, 0.0));
  double lo = 1e300, hi = -1e300;
  for (int k = 0; k < ga.Cells(2); ++k)
    for (int j = 0; j < ga.Cells(1); ++j)
      for (int i = 0; i < ga.Cells(0); ++i) {
        const auto n = ga.Index(i, j, k);
        const double x = ga.axes[0].Centre_m(i), y = ga.axes[1].Centre_m(j);
        const double rho = 1.2 * (1.0 + 0.3 * std::sin(40.0 * x) * std::cos(30.0 * y));
        const auto kind = a.cell_kinds()[n];
        a.mutable_state().density_kg_m3[n] = kind == fluid::CellKind::kFluid   ? rho
                                             : kind == fluid::CellKind::kGhost ? 10.0 * rho
                                                                               : -rho;
        if (kind == fluid::CellKind::kFluid) {
          lo = std::min(lo, rho);
          hi = std::max(hi, rho);
        }
      }
  std::vector<double> faces_x, faces_y;
  const auto& ax = ga.axes[0].faces_m;
  faces_x.push_back(ax.front());
  for (std::size_t i = 1; i + 1 < ax.size(); ++i)
    faces_x.push_back(ax[i] + 0.37 * (ax[i + 1] - ax[i]));
  faces_x.push_back(ax.back());
  for (int j = 0; j < ga.Cells(1); ++j) {
    faces_y.push_back(ga.axes[1].faces_m[static_cast<std::size_t>(j)]);
    faces_y.push_back(ga.axes[1].Centre_m(j));
  }
  faces_y.push_back(ga.axes[1].Upper_m());
  fluid::Solver b(fluid::MakeGrid(fluid::MakeAxis(faces_x), fluid::MakeAxis(faces_y), ga.axes[2]),
                  o);
  TransferAirState(a, b);
  const fluid::Grid& gb = b.grid();
  const double h_m = ga.axes[0].Width_m(ga.Cells(0) / 2), margin = 0.05 * (hi - lo);
  int checked = 0;
  for (int k = 0; k < gb.Cells(2); ++k)
    for (int j = 0; j < gb.Cells(1); ++j)
      for (int i = 0; i < gb.Cells(0); ++i) {
        const Eigen::Vector3d x(gb.axes[0].Centre_m(i), gb.axes[1].Centre_m(j),
                                gb.axes[2].Centre_m(k));
        const double r = (x - centre).norm();
        if (r <= radius_m || r > radius_m + 3 * h_m) continue;
        const double rho = b.state().density_kg_m3[gb.Index(i, j, k)];
        ASSERT_GE(rho, lo - margin) << "cell " << i << ", " << j << ", " << k;
        ASSERT_LE(rho, hi + margin) << "cell " << i << ", " << j << ", " << k;
        ++checked;
      }
  EXPECT_GT(checked, 100);
}

}  // namespace tpn::fsi
