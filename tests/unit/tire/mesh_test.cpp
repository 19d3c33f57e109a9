// Shell mesh (engine/tire/mesh) and outer surface (engine/tire/surface) of the PIARC tire: counts
// per preset, numbering and frame, element quality and orientation, and the revolved area against
// the Pappus–Guldinus integral of the exact profile.
#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numbers>

#include "core/case.hpp"
#include "core/tire_file.hpp"
#include "tire/mesh.hpp"
#include "tire/profile.hpp"
#include "tire/surface.hpp"

namespace tpn::tire {
namespace {

constexpr double kMm = 1e-3;

const core::TireGeometrySpec& Piarc() {
  static const core::TireSpec tire =
      core::LoadTireFile(std::filesystem::path(TPN_SOURCE_DIR) / "data/tires/piarc_smooth.toml");
  return tire.geometry;
}

core::MeshSpec Preset(core::MeshPreset preset) {
  core::MeshSpec spec;
  spec.preset = preset;
  return spec;
}

struct Built {
  Profile profile;
  ShellMesh mesh;
};

Built Build(core::MeshPreset preset, double width_m = 0.180) {
  const MeshSize size = MeshSizeFor(Preset(preset), Piarc(), width_m);
  Built b{BuildProfile(Piarc(), width_m, size.meridional_nodes), {}};
  b.mesh = RevolveProfile(b.profile, size.circumferential_divisions);
  return b;
}

TEST(ShellMesh, PresetsGiveTheDesignedCounts) {
  struct Row {
    core::MeshPreset preset;
    int divisions, nodes;
  };
  // DESIGN.md §7: quick ≈ 24 × 20 (21: odd, a node on the crown line), standard 80 × 51 (thesis
  // §3.4.2), fine 160 × 101.
  for (const Row& row :
       {Row{core::MeshPreset::kQuick, 24, 21}, Row{core::MeshPreset::kStandard, 80, 51},
        Row{core::MeshPreset::kFine, 160, 101}}) {
    const MeshSize size = MeshSizeFor(Preset(row.preset), Piarc(), 0.180);
    EXPECT_EQ(size.circumferential_divisions, row.divisions);
    EXPECT_EQ(size.meridional_nodes, row.nodes);
    const ShellMesh mesh = BuildShellMesh(Preset(row.preset), Piarc(), 0.180);
    EXPECT_EQ(mesh.nodes_m.size(), static_cast<std::size_t>(row.divisions * row.nodes));
    // Standard: 80 × 50 = 4000 quads (the thesis's "8320 elements" is 2 × 80 × 52; mesh.hpp).
    EXPECT_EQ(mesh.quads.size(), static_cast<std::size_t>(row.divisions * (row.nodes - 1)));
    EXPECT_EQ(mesh.groups.size(), mesh.quads.size());
    EXPECT_EQ(mesh.element_thickness_m.size(), mesh.quads.size());
    EXPECT_EQ(mesh.rim_nodes.size(), static_cast<std::size_t>(2 * row.divisions));
  }
  EXPECT_EQ(BuildShellMesh(Preset(core::MeshPreset::kStandard), Piarc(), 0.180).quads.size(),
            4000u);
  // Overrides are used as given, without the width rule.
  core::MeshSpec overridden;
  overridden.circumferential_divisions = 40;
  overridden.meridional_nodes = 31;
  const MeshSize size = MeshSizeFor(overridden, Piarc(), 0.200);
  EXPECT_EQ(size.circumferential_divisions, 40);
  EXPECT_EQ(size.meridional_nodes, 31);
}

TEST(ShellMesh, ARefinedMeridianKeepsItsLateralPitchWhenTheTireWidens) {
  // core::MeshSpec::meridional_refinement: the preset's segments times the factor (to an even
  // count), then the Ch 7 width rule on the refined count (tire/profile.hpp).
  struct Row {
    core::MeshPreset preset;
    double refinement, width_m;
    int nodes;
  };
  for (const Row& row : {Row{core::MeshPreset::kQuick, 2.0, 0.180, 41},      // 2 × 20 segments
                         Row{core::MeshPreset::kQuick, 2.0, 0.210, 45},      // + 2 per 12.5 mm
                         Row{core::MeshPreset::kQuick, 1.5, 0.180, 31},      // 30 segments
                         Row{core::MeshPreset::kQuick, 1.0, 0.210, 23},      // the preset's own
                         Row{core::MeshPreset::kStandard, 2.0, 0.180, 101},  // the fine count
                         Row{core::MeshPreset::kStandard, 2.0, 0.210, 113}}) {
    core::MeshSpec spec = Preset(row.preset);
    spec.meridional_refinement = row.refinement;
    const MeshSize size = MeshSizeFor(spec, Piarc(), row.width_m);
    EXPECT_EQ(size.meridional_nodes, row.nodes) << row.refinement << " at " << row.width_m;
  }
  // The same lateral pitch on the crown at both widths: the nodes' spacing where the patch lies.
  auto crown_pitch_m = [](double width_m) {
    core::MeshSpec spec = Preset(core::MeshPreset::kQuick);
    spec.meridional_refinement = 2.0;
    const Profile p =
        BuildProfile(Piarc(), width_m, MeshSizeFor(spec, Piarc(), width_m).meridional_nodes);
    const std::size_t c = p.nodes.size() / 2;
    return p.nodes[c + 1].s_m - p.nodes[c].s_m;
  };
  EXPECT_NEAR(crown_pitch_m(0.210), crown_pitch_m(0.180), 0.05 * crown_pitch_m(0.180));
}

TEST(ShellMesh, NumberingAndFramePutStationZeroAtTheBottom) {
  const Built b = Build(core::MeshPreset::kStandard);
  const ShellMesh& m = b.mesh;
  const int n = m.meridional_nodes, N = m.circumferential_divisions;
  // Node (j, i) = j·n + i; station 0 at −z (contact patch), station N/4 at +x (forward).
  const Eigen::Vector3d crown_bottom = m.nodes_m[m.NodeId(0, n / 2)];
  EXPECT_NEAR(crown_bottom.z(), -327.5 * kMm, 1e-12);  // mid-surface: 335 − 7.5 mm
  EXPECT_NEAR(crown_bottom.x(), 0.0, 1e-15);
  const Eigen::Vector3d crown_front = m.nodes_m[m.NodeId(N / 4, n / 2)];
  EXPECT_NEAR(crown_front.x(), 327.5 * kMm, 1e-12);
  EXPECT_NEAR(crown_front.z(), 0.0, 1e-12);
  EXPECT_LT(m.nodes_m[m.NodeId(3, 0)].y(), 0.0);  // meridional index 0: bead at y < 0
  // Rim nodes: both beads of every station, on the bead-seat circle r = 190.5 mm.
  EXPECT_TRUE(std::is_sorted(m.rim_nodes.begin(), m.rim_nodes.end()));
  for (const int id : m.rim_nodes) {
    const Eigen::Vector3d& x = m.nodes_m[id];
    EXPECT_NEAR(std::hypot(x.x(), x.z()), 190.5 * kMm, 1e-12);
    EXPECT_TRUE(id % n == 0 || id % n == n - 1);
  }
  // Groups per element follow the profile's split (per side 11 tread, 2 shoulder, 12 sidewall).
  const auto count = [&](ElementGroup g) {
    return std::count(m.groups.begin(), m.groups.end(), g);
  };
  EXPECT_EQ(count(ElementGroup::kTread), N * 22);
  EXPECT_EQ(count(ElementGroup::kShoulder), N * 4);
  EXPECT_EQ(count(ElementGroup::kSidewall), N * 24);
}

TEST(ShellMesh, QuadsArePlanarNonDegenerateAndFaceOutward) {
  for (const core::MeshPreset preset :
       {core::MeshPreset::kQuick, core::MeshPreset::kStandard, core::MeshPreset::kFine}) {
    const ShellMesh m = Build(preset).mesh;
    for (int q = 0; q < static_cast<int>(m.quads.size()); ++q) {
      const auto& quad = m.quads[q];
      double shortest = 1.0;
      for (int k = 0; k < 4; ++k)
        shortest = std::min(shortest, (m.nodes_m[quad[(k + 1) % 4]] - m.nodes_m[quad[k]]).norm());
      ASSERT_GT(shortest, 1.0 * kMm) << "quad " << q;  // the shortest edge is ≈ 1.5 mm (bead, fine)
      const Eigen::Vector3d normal = QuadNormal(m, q);
      // Planar: the fourth corner lies in the plane of the other three.
      const Eigen::Vector3d& a = m.nodes_m[quad[0]];
      EXPECT_NEAR(normal.dot(m.nodes_m[quad[3]] - a), 0.0, 1e-12) << "quad " << q;
      // Outward: along the exact mid-surface normals of its corners (never against them).
      Eigen::Vector3d exact = Eigen::Vector3d::Zero();
      for (const int id : quad) exact += m.node_normals[id];
      ASSERT_GT(normal.dot(exact.normalized()), 0.95) << "quad " << q;
    }
  }
  // At the bottom of the crown the outward normal is −z.
  const ShellMesh m = Build(core::MeshPreset::kStandard).mesh;
  const int crown_quad = m.meridional_nodes / 2;  // station 0, first tread quad past the centre
  EXPECT_LT(QuadNormal(m, crown_quad).z(), -0.99);
}

TEST(ShellMesh, RevolvedAreaMatchesPappusGuldinusAndConverges) {
  // Exact: A = 2π ∫ r ds over the five arcs (Pappus–Guldinus), 0.685 m² for the 180 mm tire.
  const Built quick = Build(core::MeshPreset::kQuick);
  const Built standard = Build(core::MeshPreset::kStandard);
  const Built fine = Build(core::MeshPreset::kFine);
  const double exact = standard.profile.RevolvedArea();
  EXPECT_NEAR(exact, 0.6852, 1e-3);
  EXPECT_NEAR(fine.profile.RevolvedArea(), exact, 1e-12 * exact);  // same curve, other nodes
  const double e_quick = std::abs(MeshArea(quick.mesh) / exact - 1);
  const double e_standard = std::abs(MeshArea(standard.mesh) / exact - 1);
  const double e_fine = std::abs(MeshArea(fine.mesh) / exact - 1);
  EXPECT_LT(e_standard, 0.005);  // within 0.5 % on the standard mesh (measured 0.12 %)
  EXPECT_LT(e_fine, e_standard);
  EXPECT_LT(e_standard, e_quick);
  // Inscribed facets lose area as h²: halving both spacings divides the error by ≈ 4.
  const double order = std::log(e_standard / e_fine) / std::log(2.0);
  EXPECT_GT(order + 0.2, 2.0);
}

TEST(OuterSurface, TrianglesFaceOutAndOffsetToTheTireFilesOuterDimensions) {
  const Built standard = Build(core::MeshPreset::kStandard);
  const ShellMesh& m = standard.mesh;
  const OuterSurface s = BuildOuterSurface(m);
  ASSERT_EQ(s.triangles.size(), 2 * m.quads.size());
  ASSERT_EQ(s.vertices_m.size(), m.nodes_m.size());
  double sum = 0.0;
  for (std::size_t t = 0; t < s.triangles.size(); ++t) {
    EXPECT_NEAR(s.normals[t].norm(), 1.0, 1e-12);
    EXPECT_GT(s.areas_m2[t], 0.0);
    Eigen::Vector3d exact = Eigen::Vector3d::Zero();
    for (const int id : s.triangles[t]) exact += m.node_normals[id];
    EXPECT_GT(s.normals[t].dot(exact.normalized()), 0.95) << "triangle " << t;
    EXPECT_EQ(s.groups[t], m.groups[t / 2]);
    sum += s.areas_m2[t];
  }
  EXPECT_NEAR(s.total_area_m2, sum, 1e-12);
  // The outer face is back at the tire file's dimensions: crown at R0 = 335 mm, widest point
  // within the 180 mm section width.
  EXPECT_NEAR(-s.vertices_m[m.NodeId(0, m.meridional_nodes / 2)].z(), 335.0 * kMm, 1e-12);
  double widest = 0.0;
  for (const Eigen::Vector3d& v : s.vertices_m) widest = std::max(widest, std::abs(v.y()));
  EXPECT_LE(2 * widest, 180.0 * kMm + 1e-12);
  EXPECT_GT(2 * widest, 179.5 * kMm);
  // Total area vs 2π ∫ r ds of the exact outer face (0.7387 m²): within 0.5 % (measured 0.15 %),
  // and closer on the fine mesh.
  const double exact = standard.profile.RevolvedOuterArea();
  EXPECT_NEAR(exact, 0.7387, 1e-3);
  const double e_standard = std::abs(s.total_area_m2 / exact - 1);
  EXPECT_LT(e_standard, 0.005);
  const OuterSurface fine = BuildOuterSurface(Build(core::MeshPreset::kFine).mesh);
  EXPECT_LT(std::abs(fine.total_area_m2 / exact - 1), 0.5 * e_standard);
  // Without the offset the triangles cover exactly the shell's planar quads.
  SurfaceOptions mid;
  mid.offset_to_outer_face = false;
  EXPECT_NEAR(BuildOuterSurface(m, mid).total_area_m2, MeshArea(m), 1e-12);
}

TEST(ShellMesh, PatchGradingConcentratesStationsAtTheBottomAndKeepsQuadsPlanar) {
  const MeshSize size = MeshSizeFor(Preset(core::MeshPreset::kStandard), Piarc(), 0.180);
  const Profile profile = BuildProfile(Piarc(), 0.180, size.meridional_nodes);
  const double c = 0.6;
  const ShellMesh graded = RevolveProfile(profile, 80, c);
  const ShellMesh uniform = RevolveProfile(profile, 80);
  EXPECT_EQ(graded.nodes_m.size(), uniform.nodes_m.size());
  EXPECT_EQ(graded.patch_grading, c);
  const int crown = size.meridional_nodes / 2;
  auto angle = [&](const ShellMesh& m, int j) {
    const Eigen::Vector3d& x = m.nodes_m[m.NodeId(j, crown)];
    return std::atan2(x.x(), -x.z());
  };
  // Reference: φ = u − c sin u (mesh.hpp), so dφ/du = 1 − c at the bottom and 1 + c at the top:
  // spacing ratio (1 − c)/(1 + c) = 0.25, i.e. 320 uniform divisions' spacing at the patch.
  const double du = 2 * std::numbers::pi / 80;
  auto phi = [&](int j) { return j * du - c * std::sin(j * du); };
  EXPECT_NEAR(angle(graded, 1) - angle(graded, 0), phi(1) - phi(0), 1e-12);
  EXPECT_NEAR(angle(graded, 39) - angle(graded, 38), phi(39) - phi(38), 1e-12);
  EXPECT_NEAR((phi(1) - phi(0)) / du, 1 - c, 2e-3);    // ≈ (1 − c) at the patch
  EXPECT_NEAR((phi(39) - phi(38)) / du, 1 + c, 5e-3);  // ≈ (1 + c) at the top
  EXPECT_NEAR(angle(uniform, 1), du, 1e-12);
  // Each quad still lies between two meridian planes: planar (distance of its 4th corner from
  // the plane of the other three at round-off).
  for (const auto& q : graded.quads) {
    const Eigen::Vector3d& a = graded.nodes_m[q[0]];
    const Eigen::Vector3d n =
        (graded.nodes_m[q[1]] - a).cross(graded.nodes_m[q[3]] - a).normalized();
    EXPECT_NEAR(n.dot(graded.nodes_m[q[2]] - a), 0.0, 1e-12);
  }
}

}  // namespace
}  // namespace tpn::tire
