// EvaluateContact (contact/contact.hpp): penalty normal law, thickness offset, elastic-stick
// Coulomb friction and its history, tangent vs finite differences, resultants; the penalty scale
// of BuildContactSurface on the quick tire.
#include "contact/contact.hpp"

#include <cmath>
#include <filesystem>
#include <numbers>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "contact/footprint.hpp"
#include "contact/verification.hpp"
#include "core/case.hpp"
#include "core/error.hpp"
#include "pavement/motion.hpp"
#include "pavement/surface.hpp"
#include "pavement/texture.hpp"
#include "structure/tire_structure.hpp"

namespace tpn::contact {
namespace {

// One free node per test point, all in a model without elements (contact needs only positions).
struct Fixture {
  structure::ShellModel model;
  ContactSurface contact;
  structure::ShellState state;
  pavement::Surface surface = pavement::Surface::Smooth();

  explicit Fixture(std::vector<Eigen::Vector3d> nodes, double offset_m = 0.0) {
    model.nodes_m = std::move(nodes);
    const int n = static_cast<int>(model.nodes_m.size());
    for (int i = 0; i < n; ++i) {
      contact.nodes.push_back(i);
      contact.offset_m.push_back(offset_m);
      contact.normal.emplace_back(0, 0, -1);  // the tread's outward normal at the bottom
      contact.area_m2.push_back(2e-4);
    }
    contact.mesh_nodes = n;
    contact.node_spacing_m = 0.014;
    contact.reference_pressure_Pa = 2e5;
    contact.normal_stiffness_Pa_m = 1e9;
    contact.tangential_stiffness_Pa_m = 1e9;
    contact.friction = 0.5;
    state = structure::ShellState::AtRest(n);
  }
  [[nodiscard]] ContactEvaluation Evaluate(double height_m, const ContactHistory& history = {},
                                           bool tangent = true) const {
    pavement::PavementMotion still;
    still.height_m = height_m;
    return EvaluateContact(contact, model, state, surface, pavement::PoseAt(still, 0.0), history,
                           tangent);
  }
};

TEST(EvaluateContact, PenaltyForceIsStiffnessTimesPenetrationOfTheOuterSurface) {
  // Mid-surface at z = −0.300, outer surface 7.5 mm lower (offset along the downward normal).
  Fixture f({{0, 0, -0.300}, {0.1, 0, -0.300}}, 0.0075);
  f.model.nodes_m[1].z() = -0.290;  // 2.5 mm above the pavement at −0.3: open
  const ContactEvaluation ev = f.Evaluate(-0.3);
  // Reference: g = (−0.3075) − (−0.3) = −7.5 mm; λ = ε_N·7.5e-3 = 7.5 MPa; F = λ·A = 1500 N.
  EXPECT_NEAR(ev.nodes[0].gap_m, -0.0075, 1e-15);
  EXPECT_NEAR(ev.nodes[0].pressure_Pa, 7.5e6, 1e-6);
  EXPECT_NEAR(ev.force(2), 1500.0, 1e-9);
  EXPECT_NEAR(ev.force.segment<3>(3).norm(), 0.0, 1e-12);  // d ∥ F: no moment
  EXPECT_EQ(ev.nodes[0].state, NodeState::kStick);
  EXPECT_NEAR(ev.nodes[1].gap_m, 0.0025, 1e-15);
  EXPECT_EQ(ev.nodes[1].state, NodeState::kOpen);
  EXPECT_EQ(ev.force.segment<6>(6).norm(), 0.0);
  EXPECT_NEAR(ev.resultants.force_N.z(), 1500.0, 1e-9);
  EXPECT_EQ(ev.resultants.nodes_in_contact, 1);
}

TEST(EvaluateContact, StickThenSlipFollowsCoulombWithHistory) {
  // contact::SlideOneNode (verification.hpp), shared with `tpn verify contact`: one node lands at
  // 1 mm penetration: λA = 1e9·1e-3·2e-4 = 200 N, capacity μλA = 100 N (μ = 0.5).
  const SlidingNodeRun run = SlideOneNode(SlidingNode{});
  ASSERT_EQ(run.landed.nodes[0].state, NodeState::kStick);
  EXPECT_NEAR(run.landed.force(2), 200.0, 1e-9);
  EXPECT_NEAR(run.landed.force.head<2>().norm(), 0.0, 1e-12);  // sticks where it lands
  // Moved 0.2 mm along x: trial t = −ε_T A ξ = −40 N < 100 N: stick.
  EXPECT_EQ(run.stick.nodes[0].state, NodeState::kStick);
  EXPECT_NEAR(run.stick.force(0), -40.0, 1e-9);
  // Moved 1 mm: trial 200 N > 100 N: slips with |t| = μλA = 100 N, stick point moved so that the
  // spring holds ξ = μλ/ε_T = 0.5 mm, slip path 0.5 mm.
  EXPECT_EQ(run.slip.nodes[0].state, NodeState::kSlip);
  EXPECT_NEAR(run.slip.force(0), -100.0, 1e-9);
  EXPECT_NEAR(run.slip.history[0].anchor_m.x(), 0.5e-3, 1e-15);
  EXPECT_NEAR(run.slip.history[0].slip_m, 0.5e-3, 1e-15);
  // From the slipped history, moving back by 0.3 mm unloads elastically: t = −ε_T A·0.2 mm.
  EXPECT_EQ(run.back.nodes[0].state, NodeState::kStick);
  EXPECT_NEAR(run.back.force(0), -40.0, 1e-9);
  // Frictionless: no tangential force at all.
  EXPECT_NEAR(run.frictionless.force(0), 0.0, 1e-12);
}

TEST(EvaluateContact, MovingPavementDragsAStuckNode) {
  // The stick point lives in the pavement frame: the road moving −V Δt under a fixed node pulls
  // it along −x (what rolls the tire in the Lagrangian frame).
  Fixture f({{0, 0, -0.299}});
  pavement::PavementMotion road;
  road.speed_m_s = 10.0;
  road.height_m = -0.298;
  const ContactEvaluation landed = EvaluateContact(f.contact, f.model, f.state, f.surface,
                                                   pavement::PoseAt(road, 0.0), {}, false);
  const ContactEvaluation later = EvaluateContact(
      f.contact, f.model, f.state, f.surface, pavement::PoseAt(road, 2e-5), landed.history, false);
  // Reference: ξ = +V Δt = 0.2 mm relative to the road, t = −ε_T A ξ = −40 N (along the road's
  // motion).
  EXPECT_NEAR(later.force(0), -40.0, 1e-6);
  EXPECT_EQ(later.nodes[0].state, NodeState::kStick);
}

// −∂f/∂u by central differences (history fixed), for the translational columns.
Eigen::Matrix<double, 6, 3> FiniteDifferenceStiffness(Fixture& f, double height,
                                                      const ContactHistory& history) {
  Eigen::Matrix<double, 6, 3> k;
  const double h = 1e-8;
  for (int c = 0; c < 3; ++c) {
    Fixture plus = f, minus = f;
    plus.state.displacement_m[0](c) += h;
    minus.state.displacement_m[0](c) -= h;
    k.col(c) = -(plus.Evaluate(height, history, false).force -
                 minus.Evaluate(height, history, false).force)
                    .head<6>() /
               (2 * h);
  }
  return k;
}

Eigen::MatrixXd AssembledStiffness(const ContactEvaluation& ev, int dofs) {
  Eigen::SparseMatrix<double> k(dofs, dofs);
  k.setFromTriplets(ev.stiffness.begin(), ev.stiffness.end());
  return Eigen::MatrixXd(k);
}

TEST(EvaluateContact, TangentMatchesFiniteDifferencesInStickAndSlip) {
  Fixture f({{0, 0, -0.299}}, 0.005);
  f.contact.normal[0] = Eigen::Vector3d(0.1, 0.2, -1.0).normalized();  // tilted: offset couples
  const ContactEvaluation landed = f.Evaluate(-0.2975);
  f.state.displacement_m[0] << 1e-4, -0.5e-4, 0;  // stick (|ξ| ≈ 0.11 mm)
  const ContactEvaluation stick = f.Evaluate(-0.2975, landed.history);
  ASSERT_EQ(stick.nodes[0].state, NodeState::kStick)
      << "trial " << stick.nodes[0].traction_Pa.transpose() << " pressure "
      << stick.nodes[0].pressure_Pa << " gap " << stick.nodes[0].gap_m;
  const Eigen::MatrixXd k = AssembledStiffness(stick, 6);
  const Eigen::Matrix<double, 6, 3> fd = FiniteDifferenceStiffness(f, -0.2975, landed.history);
  // Reference: central differences; in stick the tangent is exact up to the director change
  // (none for translations): agreement to the difference's truncation, 1e-6 relative.
  EXPECT_LT((k.leftCols(3) - fd).norm(), 1e-6 * fd.norm());

  f.state.displacement_m[0] << 5e-3, -2.5e-3, 0;  // slip: |t_tr| ≈ 1120 N > μλA ≈ 640 N
  const ContactEvaluation slip = f.Evaluate(-0.2975, landed.history);
  ASSERT_EQ(slip.nodes[0].state, NodeState::kSlip);
  const Eigen::MatrixXd ks = AssembledStiffness(slip, 6);
  const Eigen::Matrix<double, 6, 3> fds = FiniteDifferenceStiffness(f, -0.2975, landed.history);
  // In slip only the tangential columns (x, y) are exact: the z column omits the friction force's
  // dependence on λ (contact.hpp), by μ ε_N A = 1e5 N/m at most.
  EXPECT_LT((ks.block<3, 2>(0, 0) - fds.block<3, 2>(0, 0)).norm(), 1e-6 * fds.norm());
  EXPECT_LT((ks.col(2).head<3>() - fds.col(2).head<3>()).norm(),
            1.01 * f.contact.friction * f.contact.normal_stiffness_Pa_m * 2e-4);
}

TEST(EvaluateContact, HeightDerivativeMatchesFiniteDifferences) {
  Fixture f({{0, 0, -0.299}, {0.02, 0.01, -0.2995}}, 0.002);
  const ContactEvaluation ev = f.Evaluate(-0.2985);
  const double h = 1e-9;
  const Eigen::VectorXd fd =
      (f.Evaluate(-0.2985 + h, {}, false).force - f.Evaluate(-0.2985 - h, {}, false).force) /
      (2 * h);
  // Reference: central difference of the whole force vector (linear in the height: exact).
  EXPECT_LT((ev.force_per_height - fd).norm(), 1e-6 * fd.norm());
  EXPECT_NEAR(ev.force_z_per_height, fd(2) + fd(8), 1e-6 * std::abs(fd(2) + fd(8)));
}

TEST(EvaluateContact, AligningMomentIsTheMomentOfTheTractionsAboutTheAxleVertical) {
  Fixture f({{0.05, 0.03, -0.299}});
  const ContactEvaluation landed = f.Evaluate(-0.298);
  f.state.displacement_m[0].y() = 1e-4;  // lateral stick traction −20 N at x = 0.05
  const ContactEvaluation ev = f.Evaluate(-0.298, landed.history);
  // Reference: Mz = x Fy − y Fx = 0.05·(−20) − 0.03·0 = −1 N·m.
  EXPECT_NEAR(ev.resultants.moment_z_Nm, -1.0, 1e-9);
}

TEST(BuildContactSurface, PenaltyGivesTheStatedPenetrationAtTheReferencePressure) {
  const core::Case c =
      core::LoadCase(std::filesystem::path(TPN_SOURCE_DIR) / "data/cases/quick_70kmh.toml");
  const structure::TireStructure tire = structure::BuildTireStructure(c);
  ContactOptions options;
  const ContactSurface s = BuildContactSurface(tire.mesh, 190e3, options);
  EXPECT_EQ(s.nodes.size(), tire.mesh.nodes_m.size() - tire.mesh.rim_nodes.size());
  // Reference: the definition ε_N = p_ref/(ratio·h): at p_ref the penetration is ratio·h.
  EXPECT_NEAR(190e3 / s.normal_stiffness_Pa_m, options.penetration_ratio * s.node_spacing_m, 1e-15);
  // h is the crown's node spacing: between the meridional and the circumferential spacing.
  const double circumferential = 2 * std::numbers::pi * 0.3 / tire.mesh.circumferential_divisions;
  EXPECT_GT(s.node_spacing_m, 0.005);
  EXPECT_LT(s.node_spacing_m, circumferential);
  double area = 0;
  for (double a : s.area_m2) area += a;
  EXPECT_LT(area, tire::MeshArea(tire.mesh));  // beads' shares excluded
  ContactOptions bad;
  bad.friction = -1;
  EXPECT_THROW((void)BuildContactSurface(tire.mesh, 190e3, bad), core::InputError);
  EXPECT_THROW((void)BuildContactSurface(tire.mesh, 0.0, options), core::InputError);
}

TEST(SolveFootprints, ConvergesOnATexturedSurface) {
  // A sloped texture tilts the normals: stick points must sit on the surface (contact.hpp) and
  // stick–slip cycling is broken by backtracking (footprint.hpp); this once diverged.
  const core::Case c =
      core::LoadCase(std::filesystem::path(TPN_SOURCE_DIR) / "data/cases/quick_70kmh.toml");
  const structure::TireStructure tire = structure::BuildTireStructure(c);
  const pavement::Surface texture = pavement::ReadTextureFile(
      std::filesystem::path(TPN_SOURCE_DIR) / "data/textures/example_profile.csv");
  const FootprintRun run = SolveFootprints(tire, texture, {3000.0}, FootprintOptions{});
  const Footprint& f = run.footprints.front();
  EXPECT_NEAR(f.load_N, 3000.0, 0.005 * 3000.0);  // load control, the 0.5 %
  EXPECT_GT(f.patch.area_m2, 0.0);
}

TEST(SolveFootprints, AnIncrementThatFailsIsCutInHalvesAndAnImpossibleLoadStillFails) {
  // Issue 9's stress study: the quick tire at 2400 N and 250 kPa does not converge in one load
  // increment (60 Newton iterations, residual 2.2e-2) and does in two halves
  // (FootprintOptions::max_increment_cuts); 20 000 N at 100 kPa fails however it is cut.
  core::Case c =
      core::LoadCase(std::filesystem::path(TPN_SOURCE_DIR) / "data/cases/quick_70kmh.toml");
  c.tire.inflation_Pa = 250e3;
  const structure::TireStructure tire = structure::BuildTireStructure(c);
  FootprintOptions one;
  one.max_increment_cuts = 0;
  EXPECT_THROW((void)SolveFootprints(tire, pavement::Surface::Smooth(), {2400.0}, one),
               core::NumericalError);
  const FootprintRun cut =
      SolveFootprints(tire, pavement::Surface::Smooth(), {2400.0}, FootprintOptions{});
  const Footprint& f = cut.footprints.front();
  EXPECT_EQ(f.increments, 2);
  EXPECT_NEAR(f.load_N, 2400.0, 0.005 * 2400.0);
  // The same as two increments asked for (the same path: 0 → 1200 → 2400 N).
  FootprintOptions two = one;
  two.load_steps = 2;
  const Footprint g =
      SolveFootprints(tire, pavement::Surface::Smooth(), {2400.0}, two).footprints.front();
  EXPECT_NEAR(f.patch.area_m2, g.patch.area_m2, 1e-6 * g.patch.area_m2);

  c.tire.inflation_Pa = 100e3;
  const structure::TireStructure soft = structure::BuildTireStructure(c);
  try {
    (void)SolveFootprints(soft, pavement::Surface::Smooth(), {20000.0}, FootprintOptions{});
    FAIL() << "expected core::NumericalError";
  } catch (const core::NumericalError& e) {
    EXPECT_NE(std::string(e.what()).find("(the increment cut in halves 3 times)"),
              std::string::npos)
        << e.what();
  }
}

TEST(SolveFootprints, ASpinningTireGrowsWithTheSquareOfItsSpin) {
  // FootprintOptions::spin_rad_s: the centrifugal load m ω² r⊥ is linear in ω², and the tire's
  // growth under it small (≈ 1 mm at 90 km/h), so the inflated tire's outer radius grows as ω²:
  // twice the spin, four times the growth (reference: linear response; tolerance 3 % for the
  // geometric stiffening and the spin softening, which act in opposite directions). The load is
  // still met (load control, the 0.5 %).
  const core::Case c =
      core::LoadCase(std::filesystem::path(TPN_SOURCE_DIR) / "data/cases/quick_70kmh.toml");
  const structure::TireStructure tire = structure::BuildTireStructure(c);
  auto outer_radius_m = [&](double spin_rad_s, double* load_N) {
    FootprintOptions o;
    o.spin_rad_s = spin_rad_s;
    const FootprintRun run = SolveFootprints(tire, pavement::Surface::Smooth(), {1000.0}, o);
    *load_N = run.footprints.front().load_N;
    return -run.first_touch_height_m;
  };
  double load_N = 0.0;
  const double at_rest = outer_radius_m(0.0, &load_N);
  const double at_90kmh = outer_radius_m(75.0, &load_N);  // ≈ 25 m/s on r_e ≈ 0.33 m
  EXPECT_NEAR(load_N, 1000.0, 5.0);
  const double at_180kmh = outer_radius_m(150.0, &load_N);
  EXPECT_NEAR(load_N, 1000.0, 5.0);
  const double growth_m = at_90kmh - at_rest;
  fmt::print(
      "outer radius at rest {:.3f} mm; growth at 75 rad/s {:.3f} mm, at 150 rad/s {:.3f} mm\n",
      at_rest * 1e3, growth_m * 1e3, (at_180kmh - at_rest) * 1e3);
  EXPECT_GT(growth_m, 0.0);
  EXPECT_NEAR((at_180kmh - at_rest) / growth_m, 4.0, 0.12);
  FootprintOptions bad;
  bad.spin_rad_s = -1.0;
  std::string why;
  EXPECT_FALSE(bad.IsValid(&why));
  EXPECT_NE(why.find("spin_rad_s = -1"), std::string::npos) << why;
}

}  // namespace
}  // namespace tpn::contact
