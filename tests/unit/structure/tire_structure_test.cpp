// The tire as a structural model (engine/structure/tire_structure): counts, element orientation
// (material axis 1 circumferential, normals outward), sections from the laminate module, mass,
// the sign of the inflation hoop resultants, and the inflated modes on the quick mesh.
#include "structure/tire_structure.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <cmath>
#include <filesystem>
#include <string>

#include "core/case.hpp"
#include "core/error.hpp"
#include "structure/shell_element.hpp"
#include "structure/stress_resultants.hpp"
#include "tire/laminate.hpp"

namespace tpn::structure {
namespace {

core::Case QuickCase() {
  return core::LoadCase(std::filesystem::path(TPN_SOURCE_DIR) / "data/cases/quick_70kmh.toml");
}

const TireStructure& Quick() {
  static const TireStructure s = BuildTireStructure(QuickCase());
  return s;
}

const core::GroupMaterialSpec& Material(const core::TireSpec& tire, tire::ElementGroup g) {
  if (g == tire::ElementGroup::kTread) return tire.tread;
  if (g == tire::ElementGroup::kShoulder) return tire.shoulder;
  return tire.sidewall;
}

TEST(TireStructure, CountsFollowTheQuickMesh) {
  const TireStructure& s = Quick();
  // Quick preset: 24 stations × 21 meridional nodes (mesh.hpp).
  EXPECT_EQ(s.model.nodes_m.size(), 24U * 21U + 1U);  // and the hub
  EXPECT_EQ(s.model.quads.size(), 24U * 20U);
  EXPECT_EQ(s.model.DofCount(), 6 * (24 * 21 + 1));
  // Two bead nodes per station and the hub, all 6 DOFs held.
  EXPECT_EQ(s.rim_constraints.size(), 6U * (2U * 24U + 1U));
  EXPECT_EQ(s.hub_node, 24 * 21);
  EXPECT_EQ(s.rim_tie.reference_node, s.hub_node);
  EXPECT_EQ(s.rim_tie.tied_nodes.size(), 2U * 24U);
  ASSERT_EQ(s.inflation.size(), s.model.quads.size());
  for (const PressureLoad& p : s.inflation) EXPECT_DOUBLE_EQ(p.pressure_Pa, 190e3);
  std::string why;
  EXPECT_TRUE(s.model.IsValid(&why)) << why;
}

TEST(TireStructure, ModalAnalysisRefusesAGradedMesh) {
  core::Case c = QuickCase();
  c.mesh.patch_grading = 0.5;
  const TireStructure s = BuildTireStructure(c);
  ModalOptions options;
  options.modes = 4;
  // Mode classification assumes equal circumferential steps (tire/mode_classification.hpp).
  EXPECT_THROW((void)UninflatedModes(s, options), core::InputError);
}

TEST(TireStructure, BeadsTiedToAHeldHubEqualBeadsClamped) {
  // The rim as a 6-DOF hub with the beads tied to it and the hub held gives the same stiffness on
  // the free DOFs as the beads clamped (rim_constraints), to round-off.
  const TireStructure& s = Quick();
  const Eigen::SparseMatrix<double> k = AssembleStiffness(s.model, AssemblyOptions{});
  const FreeDofs clamped = FreeDofsAfter(s.model.DofCount(), s.rim_constraints);
  const Eigen::MatrixXd k_clamped = Eigen::MatrixXd(RestrictToFree(k, clamped));
  const TieTransformation tie =
      BuildTieTransformation(s.model.DofCount(), s.model.nodes_m, {s.rim_tie});
  std::vector<DofConstraint> hub_held;
  for (int c = 0; c < kDofsPerNode; ++c) hub_held.push_back({s.hub_node, c, 0.0});
  const FreeDofs tied = FreeDofsAfter(tie.reduced_dofs, ReduceConstraints(tie, hub_held));
  const Eigen::MatrixXd k_tied = Eigen::MatrixXd(RestrictToFree(ReduceMatrix(tie, k), tied));
  ASSERT_EQ(k_tied.rows(), k_clamped.rows());
  EXPECT_LT((k_tied - k_clamped).norm(), 1e-12 * k_clamped.norm());
}

TEST(TireStructure, MaterialAxisOneIsCircumferentialAndNormalsPointOut) {
  const TireStructure& s = Quick();
  for (int e = 0; e < static_cast<int>(s.model.quads.size()); ++e) {
    const ElementFrame frame = ComputeElementFrame(s.model.ElementCoordinates(e));
    const Eigen::Vector3d c = frame.centroid;
    // Circumferential direction at the centroid: the axle is y, so it is y × (radial).
    const Eigen::Vector3d radial = Eigen::Vector3d(c.x(), 0.0, c.z()).normalized();
    const Eigen::Vector3d hoop = Eigen::Vector3d::UnitY().cross(radial);
    const Eigen::Vector3d e1 = frame.rotation.row(0).transpose();
    const Eigen::Vector3d e3 = frame.rotation.row(2).transpose();
    EXPECT_GT(std::abs(e1.dot(hoop)), 0.999) << "element " << e;
    EXPECT_GT(e3.dot(tire::QuadNormal(s.mesh, e)), 0.999) << "element " << e;
  }
}

TEST(TireStructure, SectionsAreTheSingleLayerLaminateOfEachGroup) {
  const core::Case c = QuickCase();
  const TireStructure& s = Quick();
  for (std::size_t e = 0; e < s.model.quads.size(); ++e) {
    const ShellSection& section =
        s.model.sections[static_cast<std::size_t>(s.model.section_of_element[e])];
    const core::GroupMaterialSpec& m = Material(c.tire_spec, s.mesh.groups[e]);
    const double t = s.mesh.element_thickness_m[e];
    const tire::LaminateStiffness abd = tire::SingleLayerStiffness(m, t);
    EXPECT_LT((section.A - abd.A).norm(), 1e-12 * abd.A.norm()) << e;
    EXPECT_LT((section.D - abd.D).norm(), 1e-12 * abd.D.norm()) << e;
    EXPECT_EQ(section.B.norm(), 0.0) << e;
    EXPECT_NEAR(section.transverse_shear_N_m, 5.0 / 6.0 * m.G_Pa * t, 1e-9 * m.G_Pa * t) << e;
    EXPECT_NEAR(section.mass_per_area_kg_m2, m.density_kg_m3 * t, 1e-12) << e;
  }
}

TEST(TireStructure, TotalMassIsDensityTimesThicknessTimesArea) {
  const core::Case c = QuickCase();
  const TireStructure& s = Quick();
  double expected_kg = 0.0;
  for (int e = 0; e < static_cast<int>(s.model.quads.size()); ++e) {
    double area = 0.0;
    for (const double a : NodalAreas(s.model.ElementCoordinates(e))) area += a;
    const auto ue = static_cast<std::size_t>(e);
    expected_kg += Material(c.tire_spec, s.mesh.groups[ue]).density_kg_m3 *
                   s.mesh.element_thickness_m[ue] * area;
  }
  const Eigen::SparseMatrix<double> M = AssembleMass(s.model, s.options.assembly);
  for (int axis = 0; axis < 3; ++axis) {
    Eigen::VectorXd r = Eigen::VectorXd::Zero(s.model.DofCount());
    for (int n = 0; n < static_cast<int>(s.model.nodes_m.size()); ++n) r(GlobalDof(n, axis)) = 1.0;
    EXPECT_NEAR(r.dot(M * r), expected_kg, 1e-10 * expected_kg) << "axis " << axis;
  }
  // A PIARC-size carcass: a few kilograms of shell.
  EXPECT_GT(expected_kg, 2.0);
  EXPECT_LT(expected_kg, 12.0);
}

TEST(TireStructure, InflationPutsTheTreadInHoopAndMeridionalTension) {
  const TireStructure& s = Quick();
  LinearStaticProblem problem;
  problem.constraints = s.rim_constraints;
  problem.pressures = s.inflation;
  LinearStaticSummary summary;
  const Eigen::VectorXd u = SolveLinearStatic(s.model, problem, {}, &summary);
  EXPECT_EQ(summary.negative_pivots, 0);
  EXPECT_LT(summary.relative_residual, 1e-8);
  const std::vector<Eigen::Vector3d> n = ElementMembraneResultants(s.model, u);
  int tread = 0;
  for (std::size_t e = 0; e < n.size(); ++e) {
    if (s.mesh.groups[e] != tire::ElementGroup::kTread) continue;
    ++tread;
    EXPECT_GT(n[e](0), 0.0) << "hoop N11 on tread element " << e;
    EXPECT_GT(n[e](1), 0.0) << "meridional N22 on tread element " << e;
  }
  EXPECT_GT(tread, 0);
  // The crown moves outward: radial displacement of a crown node (station 0 points along −z).
  const int crown = s.mesh.NodeId(0, s.mesh.meridional_nodes / 2);
  EXPECT_LT(u(GlobalDof(crown, 2)), 0.0);
}

TEST(TireStructure, InflationPrestressRaisesTheLowTreadModes) {
  const TireStructure& s = Quick();
  ModalOptions options;
  options.modes = 12;
  const ModalAnalysis inflated = InflatedModes(s, options);
  const ModalAnalysis bare = UninflatedModes(s, options);
  ASSERT_EQ(inflated.frequencies_Hz.size(), 12U);
  ASSERT_EQ(inflated.classes.size(), 12U);
  EXPECT_TRUE(inflated.prestressed);
  EXPECT_FALSE(bare.prestressed);
  EXPECT_GT(inflated.tread_mean_hoop_N_m, 0.0);
  for (std::size_t k = 1; k < inflated.frequencies_Hz.size(); ++k)
    EXPECT_LE(inflated.frequencies_Hz[k - 1], inflated.frequencies_Hz[k]);
  EXPECT_GT(inflated.frequencies_Hz.front(), 0.0);
  // Shapes vanish on the fixed rim.
  for (const DofConstraint& c : s.rim_constraints)
    EXPECT_EQ(inflated.shapes.row(GlobalDof(c.node, c.component)).norm(), 0.0);
  EXPECT_GT(inflated.frequencies_Hz.front(), bare.frequencies_Hz.front());
}

TEST(TireStructure, InvalidOptionsAreInputErrors) {
  TireStructureOptions options;
  options.transverse_shear_ratio = 0.0;
  std::string why;
  EXPECT_FALSE(options.IsValid(&why));
  EXPECT_NE(why.find("transverse_shear_ratio"), std::string::npos) << why;
  EXPECT_THROW(BuildTireStructure(QuickCase(), options), core::InputError);
}

}  // namespace
}  // namespace tpn::structure
