// Pieces of the air solver: steady states it must keep exactly, the boundary ghosts,
// conservation in a closed box, the sponge, fault handling.
#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <cmath>
#include <cstring>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "fluid/solver.hpp"

namespace tpn::fluid {
namespace {

Grid Box(int n, bool periodic = false) {
  return MakeGrid(UniformAxis(0, 0.1, n, periodic), UniformAxis(0, 0.1, n, periodic),
                  UniformAxis(0, 0.1, n, periodic));
}

TEST(Solver, UniformFlowStaysUniform) {
  // A uniform flow is an exact solution of the discrete equations (all differences vanish).
  SolverOptions o;
  for (auto& f : o.faces) f.kind = BoundaryKind::kPeriodic;
  o.ambient_velocity_m_s = Eigen::Vector3d(20.0, -3.0, 1.0);
  Solver s(Box(8, true), o);
  for (int n = 0; n < 5; ++n) s.Step(0.5 * s.StableStep());
  const auto d = s.Diagnostics();
  EXPECT_NEAR(d.max_speed_m_s, std::sqrt(410.0), 1e-9);
  EXPECT_LT(d.max_abs_pressure_Pa, 1e-8);
}

TEST(Solver, PeriodicBoxConservesMassAndMomentumToRoundOff) {
  // Conservative central differences telescope on a periodic grid; the filter of a conservative
  // variable also sums to zero. A random-ish smooth disturbance must keep Σρ V and Σρu V.
  SolverOptions o;
  for (auto& f : o.faces) f.kind = BoundaryKind::kPeriodic;
  Solver s(Box(12, true), o);
  s.SetState([](const Eigen::Vector3d& x, double* p, Eigen::Vector3d* u) {
    *p = 50.0 * std::sin(60 * x[0]) * std::cos(60 * x[1] + 1);
    *u = Eigen::Vector3d(std::sin(60 * x[2]), 0.5 * std::cos(60 * x[0]), 0.0);
  });
  const auto d0 = s.Diagnostics();
  for (int n = 0; n < 20; ++n) s.Step(s.StableStep());
  const auto d1 = s.Diagnostics();
  EXPECT_NEAR(d1.mass_kg, d0.mass_kg, 1e-13 * d0.mass_kg);
  for (int c = 0; c < 3; ++c)
    EXPECT_NEAR(d1.momentum_kg_m_s[static_cast<std::size_t>(c)],
                d0.momentum_kg_m_s[static_cast<std::size_t>(c)], 1e-14 * d0.mass_kg);
}

TEST(Solver, MovingWallGhostsAverageToTheWallVelocity) {
  // No slip: the ghost and its mirror average to the wall velocity; density mirrors.
  SolverOptions o;
  o.faces[4].kind = BoundaryKind::kWall;
  o.faces[4].wall_model = false;  // resolved wall: mirrored no-slip ghosts
  o.faces[4].wall_velocity = [](const Eigen::Vector3d&) { return Eigen::Vector3d(-19.4, 0, 5); };
  Solver s(Box(6), o);
  s.SetUniform(10.0, Eigen::Vector3d(1.0, 2.0, 0.0));
  const Grid& g = s.grid();
  for (int m = 0; m < kGhost; ++m) {
    const auto ghost = g.Index(2, 3, -1 - m);
    const auto mirror = g.Index(2, 3, m);
    const Eigen::Vector3d avg = 0.5 * (s.Velocity_m_s(ghost) + s.Velocity_m_s(mirror));
    EXPECT_NEAR(avg[0], -19.4, 1e-12);
    EXPECT_NEAR(avg[1], 0.0, 1e-12);
    EXPECT_NEAR(avg[2], 0.0, 1e-12);  // the wall's normal velocity is dropped
    EXPECT_DOUBLE_EQ(s.Pressure_Pa(ghost), s.Pressure_Pa(mirror));
  }
}

TEST(Solver, ModelledWallIsRigidAndDragsTheFirstCellByTheLawOfTheWall) {
  // Uniform flow U = 20 m/s over a modelled wall at rest: the ghosts mirror the tangential
  // velocity (no spurious shear layer), and the first cells lose momentum at ρ u_τ²/h with u_τ
  // from u/u_τ = ln(E y u_τ/ν)/κ at y = h/2 (κ = 0.41, E = 9.8), solved here by bisection.
  SolverOptions o;
  for (int f = 0; f < 4; ++f) o.faces[static_cast<std::size_t>(f)].kind = BoundaryKind::kPeriodic;
  o.faces[4].kind = BoundaryKind::kWall;
  o.filter_strength = 0.0;
  const Grid g =
      MakeGrid(UniformAxis(0, 0.1, 8, true), UniformAxis(0, 0.1, 8, true), UniformAxis(0, 0.1, 8));
  Solver s(g, o);
  s.SetUniform(0.0, Eigen::Vector3d(20.0, 0.0, 0.0));
  const auto ghost = g.Index(3, 3, -1), first = g.Index(3, 3, 0);
  EXPECT_DOUBLE_EQ(s.Velocity_m_s(ghost).x(), 20.0);  // slip ghost: tangential mirrored even
  const double h = 0.1 / 8, y = h / 2, nu = o.air.kinematic_viscosity_m2_s, U = 20.0;
  double lo = 1e-4, hi = 5.0;
  for (int it = 0; it < 200; ++it) {
    const double ut = 0.5 * (lo + hi);
    (U / ut > std::log(9.8 * y * ut / nu) / 0.41 ? lo : hi) = ut;
  }
  const double ut = 0.5 * (lo + hi);
  const double m0 = s.state().momentum_kg_m2_s[0][first];
  const double dt = 1e-6;
  s.Step(dt);
  const double rate = (s.state().momentum_kg_m2_s[0][first] - m0) / dt;
  EXPECT_NEAR(rate, -o.air.density_kg_m3 * ut * ut / h, 1e-3 * o.air.density_kg_m3 * ut * ut / h);
  // The cells above the first are not dragged within one step.
  EXPECT_NEAR(s.Velocity_m_s(g.Index(3, 3, 3)).x(), 20.0, 1e-9);
}

TEST(Solver, SpongeRelaxesTowardsAmbient) {
  // Inside a sponge the disturbance decays; outside it is untouched by the sponge term.
  SolverOptions o;
  o.faces[1].sponge_thickness_m = 0.05;
  Solver s(Box(10), o);
  s.SetUniform(5.0, Eigen::Vector3d::Zero());
  for (int n = 0; n < 10; ++n) s.Step(s.StableStep());
  const Grid& g = s.grid();
  EXPECT_LT(std::abs(s.Pressure_Pa(g.Index(9, 5, 5))), 5.0);
}

TEST(Solver, BodyFilterActsWithinAStencilOfTheBody) {
  // An odd–even pressure mode along x has no central derivative, so a step leaves it to the
  // filter alone, which reduces it by 1 − σ per step: σ = body_filter_strength at the fluid cells
  // within kGhost = 4 cells of a non-fluid cell along an axis, filter_strength elsewhere.
  SolverOptions o;
  for (auto& f : o.faces) f.kind = BoundaryKind::kPeriodic;
  o.filter_strength = 0.05;
  o.body_filter_strength = 0.2;
  Solver s(Box(16, true), o);
  const double amplitude_Pa = 10.0;
  s.SetState([&](const Eigen::Vector3d& x, double* p, Eigen::Vector3d* u) {
    const int i = static_cast<int>(std::floor(x[0] / (0.1 / 16)));
    *p = i % 2 == 0 ? amplitude_Pa : -amplitude_Pa;
    *u = Eigen::Vector3d::Zero();
  });
  const Grid& g = s.grid();
  for (int k = 0; k < 16; ++k)
    for (int i = 0; i < 16; ++i)
      for (int j = 0; j < 2; ++j) s.cell_kinds()[g.Index(i, j, k)] = CellKind::kSolid;
  s.CellKindsChanged();
  s.Step(1e-9);
  // Rows j = 2 … 5 are within 4 cells of the solid rows j = 0, 1; rows 6 … 15 are not (the body
  // filter does not wrap across the periodic faces). Reference: 1 − σ, to round-off.
  for (int j : {2, 5}) EXPECT_NEAR(s.Pressure_Pa(g.Index(7, j, 8)), -0.8 * amplitude_Pa, 1e-6);
  for (int j : {6, 12}) EXPECT_NEAR(s.Pressure_Pa(g.Index(7, j, 8)), -0.95 * amplitude_Pa, 1e-6);
  EXPECT_NEAR(s.Pressure_Pa(g.Index(7, 0, 8)), -amplitude_Pa, 1e-9);  // solid: untouched
}

TEST(Solver, NonFiniteStateIsReportedAndTheLastGoodStateKept) {
  SolverOptions o;
  Solver s(Box(6), o);
  s.SetUniform(0.0, Eigen::Vector3d::Zero());
  s.mutable_state().density_kg_m3[s.grid().Index(3, 3, 3)] = std::nan("");
  const double t0 = s.Time_s();
  EXPECT_THROW(s.Step(1e-6), core::NumericalError);
  EXPECT_EQ(s.Time_s(), t0);
  EXPECT_TRUE(std::isnan(s.state().density_kg_m3[s.grid().Index(3, 3, 3)]));  // restored as it was
  EXPECT_THROW(s.Step(-1.0), core::NumericalError);
}

TEST(Solver, OneAndTwoThreadsGiveBitIdenticalStates) {
  // Every cell's update is computed from the same operands in the same order whatever the split
  // into tasks, so the state does not depend on the thread count (no reductions across tasks).
  const auto run = [](std::size_t threads) {
    tbb::global_control gc(tbb::global_control::max_allowed_parallelism, threads);
    SolverOptions o;
    o.faces[4].kind = BoundaryKind::kWall;
    o.faces[4].wall_velocity = [](const Eigen::Vector3d&) { return Eigen::Vector3d(-19.4, 0, 0); };
    o.faces[1].sponge_thickness_m = 0.03;
    o.faces[5].sponge_thickness_m = 0.03;
    Solver s(MakeGrid(UniformAxis(0, 0.1, 14), UniformAxis(0, 0.08, 12), UniformAxis(0, 0.1, 20)),
             o);
    s.SetState([](const Eigen::Vector3d& x, double* p, Eigen::Vector3d* u) {
      *p = 200.0 * std::exp(-(x - Eigen::Vector3d(0.05, 0.04, 0.05)).squaredNorm() / 2e-4);
      *u = Eigen::Vector3d(-19.4 * std::exp(-x[2] / 0.01), 2.0 * std::sin(60 * x[0]), 0.0);
    });
    const double dt = s.StableStep();
    for (int n = 0; n < 10; ++n) s.Step(dt);
    return s.state();
  };
  const FlowState a = run(1);
  const FlowState b = run(2);
  const auto same_bits = [](const std::vector<double>& x, const std::vector<double>& y) {
    return x.size() == y.size() && std::memcmp(x.data(), y.data(), x.size() * sizeof(double)) == 0;
  };
  EXPECT_TRUE(same_bits(a.density_kg_m3, b.density_kg_m3));
  for (std::size_t c = 0; c < 3; ++c)
    EXPECT_TRUE(same_bits(a.momentum_kg_m2_s[c], b.momentum_kg_m2_s[c]));
}

TEST(Solver, AStepBeyondTheCflBoundIsRefusedNamingItsCourantNumberAndTheStateIsKept) {
  // Issue 9: the scheme is stable up to a Courant number of 2 (Solver::kCourantLimit); three
  // stable steps (the default Courant number 1) are refused before anything moves.
  SolverOptions o;
  Solver s(Box(6), o);
  s.SetUniform(0.0, Eigen::Vector3d(20.0, 0.0, 0.0));
  const double stable_s = s.StableStep();
  const std::vector<double> before = s.state().density_kg_m3;
  try {
    s.Step(3.0 * stable_s);
    FAIL() << "expected core::NumericalError";
  } catch (const core::NumericalError& e) {
    const std::string what = e.what();
    for (const char* part : {"air step at t = 0 s: CFL bound exceeded", "Courant number of 3.00",
                             "above the scheme's stability limit 2.0", "likely cause"})
      EXPECT_NE(what.find(part), std::string::npos) << part << " in: " << what;
  }
  EXPECT_EQ(s.Time_s(), 0.0);
  EXPECT_EQ(s.state().density_kg_m3, before);
  // Up to the limit the step is taken.
  EXPECT_NO_THROW(s.Step(1.9 * stable_s));
  EXPECT_GT(s.Time_s(), 0.0);
}

TEST(Solver, FailureAfterGoodStepsReturnsToTheLastBackup) {
  // The state is copied every 10 steps: a failure at step 4 returns to the state and time of
  // step 0 (the copy), and stepping on from there works.
  SolverOptions o;
  Solver s(Box(6), o);
  s.SetUniform(0.0, Eigen::Vector3d::Zero());
  const double dt = 1e-6;
  for (int n = 0; n < 3; ++n) s.Step(dt);
  EXPECT_NEAR(s.Time_s(), 3 * dt, 1e-18);
  s.mutable_state().density_kg_m3[s.grid().Index(2, 2, 2)] = -1.0;
  EXPECT_THROW(s.Step(dt), core::NumericalError);
  EXPECT_EQ(s.Time_s(), 0.0);
  EXPECT_EQ(s.state().density_kg_m3[s.grid().Index(2, 2, 2)], o.air.density_kg_m3);
  EXPECT_NO_THROW(s.Step(dt));
}

TEST(Solver, RejectsPeriodicMismatch) {
  SolverOptions o;
  o.faces[0].kind = BoundaryKind::kPeriodic;
  EXPECT_THROW(Solver(Box(6), o), core::InputError);
}

}  // namespace
}  // namespace tpn::fluid
