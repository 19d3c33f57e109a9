// Contact integrated over the tread's faces (contact/contact.hpp, ContactOptions::face_points):
// the points and their weights, forces shared by the shape functions, the tangent against finite
// differences, and why it exists — a polygonal ring rolled over the road loads it far more evenly
// than the node-to-surface contact does.
#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>

#include "contact/contact.hpp"
#include "pavement/motion.hpp"
#include "pavement/surface.hpp"
#include "structure/shell_model.hpp"
#include "tire/mesh.hpp"

namespace tpn::contact {
namespace {

// A mesh of `stations` × `meridional` nodes laid out by `place(j, i)` with outward normals
// `normal(j, i)`, quads as tire/mesh.hpp numbers them (wrapping round if `closed`).
template <typename Place, typename Normal>
tire::ShellMesh GridMesh(int stations, int meridional, bool closed, Place place, Normal normal) {
  tire::ShellMesh m;
  m.circumferential_divisions = stations;
  m.meridional_nodes = meridional;
  for (int j = 0; j < stations; ++j)
    for (int i = 0; i < meridional; ++i) {
      m.nodes_m.push_back(place(j, i));
      m.node_normals.push_back(normal(j, i));
      m.node_thickness_m.push_back(0.0);
    }
  const int rows = closed ? stations : stations - 1;
  for (int j = 0; j < rows; ++j)
    for (int i = 0; i + 1 < meridional; ++i) {
      const int jn = (j + 1) % stations;
      m.quads.push_back({m.NodeId(j, i), m.NodeId(j, i + 1), m.NodeId(jn, i + 1), m.NodeId(jn, i)});
    }
  return m;
}

// A flat plate at height z facing down, `size_m` square, n × n nodes.
tire::ShellMesh Plate(int n, double size_m, double z) {
  const double step = size_m / (n - 1);
  return GridMesh(
      n, n, false, [&](int j, int i) { return Eigen::Vector3d(j * step, i * step, z); },
      [](int, int) { return Eigen::Vector3d(0, 0, -1); });
}

struct Evaluated {
  ContactSurface surface;
  ContactEvaluation ev;
};

Evaluated Press(const tire::ShellMesh& mesh, int face_points, double pavement_height_m,
                const structure::ShellState* state = nullptr) {
  ContactOptions options;
  options.face_points = face_points;
  Evaluated out;
  out.surface = BuildContactSurface(mesh, 2e5, options);
  structure::ShellModel model;
  model.nodes_m = mesh.nodes_m;
  const structure::ShellState rest =
      structure::ShellState::AtRest(static_cast<int>(mesh.nodes_m.size()));
  pavement::PavementMotion still;
  still.height_m = pavement_height_m;
  out.ev = EvaluateContact(out.surface, model, state != nullptr ? *state : rest,
                           pavement::Surface::Smooth(), pavement::PoseAt(still, 0.0), {}, true);
  return out;
}

TEST(FaceContact, PointsCoverEveryFaceWithItsArea) {
  const tire::ShellMesh plate = Plate(3, 0.02, -0.3);
  ContactOptions options;
  options.face_points = 3;
  const ContactSurface s = BuildContactSurface(plate, 2e5, options);
  ASSERT_EQ(s.faces.size(), 4u);
  ASSERT_EQ(s.point_shape.size(), 9u);
  EXPECT_EQ(s.HistorySize(), 36u);
  double area = 0.0;
  for (const auto& f : s.faces)
    for (double a : f.point_area_m2) area += a;
  // Reference: the plate's area 0.02² m² (midpoint weights |J|(2/n)² are exact on planar quads).
  EXPECT_NEAR(area, 4e-4, 1e-15);
  for (const auto& n : s.point_shape) {
    // Reference: bilinear shape functions sum to one at every point.
    EXPECT_NEAR(n[0] + n[1] + n[2] + n[3], 1.0, 1e-15);
  }
  options.face_points = 0;
  EXPECT_TRUE(BuildContactSurface(plate, 2e5, options).faces.empty());
  options.face_points = 9;
  std::string why;
  EXPECT_FALSE(options.IsValid(&why));
  EXPECT_NE(why.find("face_points = 9"), std::string::npos) << why;
}

TEST(FaceContact, UniformPenetrationGivesThePenaltyPressureOverTheArea) {
  // Plate 20 mm square at z = −0.3, road 0.1 mm above it: λ = ε_N · 0.1 mm everywhere.
  const tire::ShellMesh plate = Plate(3, 0.02, -0.3);
  for (int n : {0, 1, 4}) {
    const Evaluated e = Press(plate, n, -0.3 + 1e-4);
    const double pressure = e.surface.normal_stiffness_Pa_m * 1e-4;
    // Reference: F_z = λ A, A = 4e-4 m², for nodes and faces alike (round-off).
    EXPECT_NEAR(e.ev.resultants.force_N.z(), pressure * 4e-4, 1e-9 * pressure * 4e-4) << n;
    double lumped = 0.0;
    for (std::size_t k = 0; k < e.surface.nodes.size(); ++k)
      lumped += e.ev.nodes[k].pressure_Pa * e.surface.area_m2[k];
    // Reference: the nodal stresses carry the resultant exactly (contact.hpp, "Stresses").
    EXPECT_NEAR(lumped, e.ev.resultants.force_N.z(), 1e-9 * lumped) << n;
    // The centre node (id 4) carries a quarter of each of its four faces: λ itself.
    EXPECT_NEAR(e.ev.nodes[4].pressure_Pa, pressure, 1e-9 * pressure) << n;
    EXPECT_EQ(e.ev.resultants.nodes_in_contact, 9) << n;
  }
}

TEST(FaceContact, PartlyPenetratingFaceConvergesToTheExactIntegral) {
  // One face 20 mm long tilted along x: gap g(x) = −δ + s x crosses zero at x0 = δ/s = 5 mm.
  // Reference: F = ε_N w ∫₀^x0 (δ − s x) dx = ε_N w δ²/(2 s), w = 20 mm.
  const double slope = 0.02, depth = 1e-4, width = 0.02;
  const tire::ShellMesh face = GridMesh(
      2, 2, false,
      [&](int j, int i) { return Eigen::Vector3d(j * width, i * width, -0.3 + slope * j * width); },
      [](int, int) { return Eigen::Vector3d(0, 0, -1); });
  std::vector<double> error;
  for (int n : {2, 4, 8}) {
    const Evaluated e = Press(face, n, -0.3 + depth);
    const double exact = e.surface.normal_stiffness_Pa_m * width * depth * depth / (2 * slope);
    error.push_back(std::abs(e.ev.resultants.force_N.z() / exact - 1.0));
  }
  // The midpoint rule on a kinked integrand: error O(1/n²) or better once the kink is resolved.
  EXPECT_LT(error[2], 0.05);
  EXPECT_LT(error[2], error[0]);
}

TEST(FaceContact, TangentMatchesFiniteDifferences) {
  // One face with tilted directors and a 5 mm offset: translations and rotations couple.
  const tire::ShellMesh base = GridMesh(
      2, 2, false,
      [](int j, int i) { return Eigen::Vector3d(0.02 * j, 0.015 * i, -0.3 + 0.001 * i); },
      [](int j, int i) { return Eigen::Vector3d(0.1 * j, -0.1 * i, -1.0).normalized(); });
  tire::ShellMesh face = base;
  for (double& t : face.node_thickness_m) t = 0.01;
  ContactOptions options;
  options.face_points = 3;
  const ContactSurface s = BuildContactSurface(face, 2e5, options);
  structure::ShellModel model;
  model.nodes_m = face.nodes_m;
  structure::ShellState state = structure::ShellState::AtRest(4);
  pavement::PavementMotion still;
  still.height_m = -0.3045;  // all four outer points (≈ −0.305 … −0.304) penetrate a little
  const auto evaluate = [&](const structure::ShellState& q, const ContactHistory& h, bool t) {
    return EvaluateContact(s, model, q, pavement::Surface::Smooth(), pavement::PoseAt(still, 0.0),
                           h, t);
  };
  const ContactEvaluation landed = evaluate(state, {}, false);
  state.displacement_m[0] << 2e-5, -1e-5, 0;  // small slide: every point sticks
  const ContactEvaluation ev = evaluate(state, landed.history, true);
  ASSERT_GT(ev.resultants.nodes_in_contact, 0);
  ASSERT_EQ(ev.resultants.nodes_slipping, 0);
  Eigen::SparseMatrix<double> k(24, 24);
  k.setFromTriplets(ev.stiffness.begin(), ev.stiffness.end());
  const Eigen::MatrixXd kd(k);
  const double h = 1e-9;
  Eigen::MatrixXd fd(24, 12);  // the 4 nodes' translations
  for (int node = 0; node < 4; ++node)
    for (int c = 0; c < 3; ++c) {
      structure::ShellState plus = state, minus = state;
      plus.displacement_m[node](c) += h;
      minus.displacement_m[node](c) -= h;
      fd.col(3 * node + c) = -(evaluate(plus, landed.history, false).force -
                               evaluate(minus, landed.history, false).force) /
                             (2 * h);
    }
  Eigen::MatrixXd kt(24, 12);
  for (int node = 0; node < 4; ++node) kt.middleCols(3 * node, 3) = kd.middleCols(6 * node, 3);
  // Reference: central differences; in stick with the directors fixed (translations only) the
  // tangent is exact: agreement to the difference's round-off, 1e-5 relative.
  EXPECT_LT((kt - fd).norm(), 1e-5 * fd.norm());
  // ∂force/∂height against a central difference in the pavement's height.
  const auto at = [&](double height) {
    pavement::PavementMotion p;
    p.height_m = height;
    return EvaluateContact(s, model, state, pavement::Surface::Smooth(), pavement::PoseAt(p, 0.0),
                           landed.history, false)
        .force;
  };
  const Eigen::VectorXd dh = (at(still.height_m + h) - at(still.height_m - h)) / (2 * h);
  EXPECT_LT((ev.force_per_height - dh).norm(), 1e-5 * dh.norm());
}

// F_z of a rigid polygonal ring (radius 0.3 m, 80 stations, 0.1 m wide) pressed 10 mm into the
// road, turned by a fraction `turn` of a station.
double RingForce_N(int face_points, double turn) {
  const int stations = 80;
  const double radius = 0.3;
  const tire::ShellMesh ring = GridMesh(
      stations, 2, true,
      [&](int j, int i) {
        const double phi = 2 * std::numbers::pi * (j + turn) / stations;
        return Eigen::Vector3d(radius * std::sin(phi), 0.1 * i - 0.05, -radius * std::cos(phi));
      },
      [&](int j, int) {
        const double phi = 2 * std::numbers::pi * (j + turn) / stations;
        return Eigen::Vector3d(std::sin(phi), 0.0, -std::cos(phi));
      });
  return Press(ring, face_points, -radius + 0.01).ev.resultants.force_N.z();
}

TEST(FaceContact, RollingRingLoadsTheRoadEvenlyUnlikeNodes) {
  // The element-passing artefact's cause (DESIGN.md §5 (e)): node contact gains or loses a row
  // of springs at once as the ring turns; faces gain it a point at a time.
  const auto swing = [](int face_points) {
    double lo = 1e300, hi = 0.0, sum = 0.0;
    const int samples = 16;
    for (int s = 0; s < samples; ++s) {
      const double f = RingForce_N(face_points, static_cast<double>(s) / samples);
      lo = std::min(lo, f);
      hi = std::max(hi, f);
      sum += f;
    }
    return (hi - lo) / (sum / samples);
  };
  const double nodes = swing(0);
  const double faces = swing(4);
  std::printf("ring F_z swing over a station: nodes %.2f %%, 4 × 4 face points %.2f %%\n",
              100 * nodes, 100 * faces);
  // Reference: the header's claim, the step 1/n as large: n = 4 → at most a third of the nodes'.
  EXPECT_GT(nodes, 0.01);
  EXPECT_LT(faces, nodes / 3.0);
  // Both carry about the same load (the same penalty over the same area): within 3 %. The node
  // rule is the trapezoid rule of the same integral, which misses at the patch's kinked ends
  // (−2.2 % here).
  EXPECT_NEAR(RingForce_N(4, 0.5) / RingForce_N(0, 0.5), 1.0, 0.03);
}

}  // namespace
}  // namespace tpn::contact
