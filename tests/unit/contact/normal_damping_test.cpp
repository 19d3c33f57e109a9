// The contact's normal damping (contact/contact.hpp, "Normal damping"): a point landing on the
// penalty spring rebounds as off a spring–dashpot that may not pull (restitution 1 undamped,
// e⁻² = 0.14 critically damped: 98 % of the landing's energy gone); the static law has none.
#include <algorithm>
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "contact/contact.hpp"
#include "pavement/motion.hpp"
#include "pavement/surface.hpp"
#include "structure/shell_model.hpp"
#include "tire/mesh.hpp"

namespace tpn::contact {
namespace {

// One flat face 20 mm square facing down at z = 0 (2 × 2 nodes, no thickness).
tire::ShellMesh Face() {
  tire::ShellMesh m;
  m.circumferential_divisions = 2;
  m.meridional_nodes = 2;
  for (int j = 0; j < 2; ++j)
    for (int i = 0; i < 2; ++i) {
      m.nodes_m.emplace_back(0.02 * j, 0.02 * i, 0.0);
      m.node_normals.emplace_back(0, 0, -1);
      m.node_thickness_m.push_back(0.0);
    }
  m.quads.push_back({m.NodeId(0, 0), m.NodeId(0, 1), m.NodeId(1, 1), m.NodeId(1, 0)});
  return m;
}

// The restitution of a linear spring–dashpot contact whose force may not pull (λ ≥ 0: it lets go
// when k g + c ġ = 0, before g = 0), e = exp(−ζ ω0 t_s) with t_s that instant (Schwager & Pöschel,
// "Coefficient of restitution and linear–dashpot model revisited", Granular Matter 9, 2007).
double Restitution(double zeta) {
  if (zeta == 0.0) return 1.0;
  if (zeta == 1.0) return std::exp(-2.0);  // t_s = 2/ω0
  if (zeta > 1.0) {
    const double r = std::sqrt(zeta * zeta - 1.0);
    return std::exp(-zeta / r * std::log((zeta + r) / (zeta - r)));
  }
  const double w = std::sqrt(1.0 - zeta * zeta);  // ω̃/ω0
  const double phase = zeta * zeta < 0.5 ? M_PI - std::atan(2 * zeta * w / (w * w - zeta * zeta))
                                         : std::atan(2 * zeta * w / (zeta * zeta - w * w));
  return std::exp(-zeta * phase / w);
}

// The face, 1 g a node (μ = 10 kg/m²: a tread's mass per area), dropped at v0 = 0.5 m/s onto a
// smooth road at z = 0 with ζ_N = ratio, integrated by central differences at 1/400 of the
// contact period; no gravity. Returns the upward velocity over v0 when it leaves the road.
double DroppedFaceRestitution(double ratio, int face_points) {
  const tire::ShellMesh mesh = Face();
  ContactOptions options;
  options.face_points = face_points;
  options.friction = 0.0;
  ContactSurface s = BuildContactSurface(mesh, 2e5, options);
  const double node_mass_kg = 1e-3;
  SetNormalDamping(s, std::vector<double>(4, node_mass_kg), ratio);
  structure::ShellModel model;
  model.nodes_m = mesh.nodes_m;
  structure::ShellState state = structure::ShellState::AtRest(4);
  const double omega = std::sqrt(s.normal_stiffness_Pa_m * 4e-4 / (4 * node_mass_kg));
  const double dt = 2.0 * M_PI / omega / 400.0;
  const double v0 = 0.5;
  double z = 1e-7, v = -v0;
  pavement::PavementMotion still;
  ContactHistory history;
  bool touched = false;
  for (int step = 0; step < 4000; ++step) {
    z += dt * v;
    for (auto& u : state.displacement_m) u.z() = z;
    const ContactEvaluation ev = EvaluateContact(s, model, state, pavement::Surface::Smooth(),
                                                 pavement::PoseAt(still, 0.0), history, false, dt);
    history = ev.history;
    const double fz = ev.resultants.force_N.z();
    touched = touched || fz > 0.0;
    if (touched && fz == 0.0) return v / v0;  // let go
    v += dt * fz / (4 * node_mass_kg);
  }
  return 0.0;  // still on the road
}

TEST(NormalDamping, RestitutionOfTheDampedPenaltyIsTheSpringDashpots) {
  for (int n : {0, 2}) {
    for (double ratio : {0.0, 0.2, 1.0, 1.5}) {
      // Reference: Restitution(ζ) above (1, 0.572, e⁻² = 0.135, 0.076); tolerance 0.01, the
      // step's O(Δt) in the instant of letting go.
      EXPECT_NEAR(DroppedFaceRestitution(ratio, n), Restitution(ratio), 0.01)
          << "face points " << n << ", zeta " << ratio;
    }
  }
}

TEST(NormalDamping, StaticLawAndRecedingPointsAreUndamped) {
  const tire::ShellMesh mesh = Face();
  ContactOptions options;
  options.face_points = 2;
  ContactSurface s = BuildContactSurface(mesh, 2e5, options);
  SetNormalDamping(s, std::vector<double>(4, 1e-3), 1.0);
  // Reference: c_N = 2 ζ √(ε_N m/A), A = a quarter of the face for each corner.
  EXPECT_NEAR(s.normal_damping_Pa_s_m[0], 2.0 * std::sqrt(s.normal_stiffness_Pa_m * 1e-3 / 1e-4),
              1e-9 * s.normal_damping_Pa_s_m[0]);
  structure::ShellModel model;
  model.nodes_m = mesh.nodes_m;
  structure::ShellState state = structure::ShellState::AtRest(4);
  pavement::PavementMotion still;
  still.height_m = 1e-4;  // the road 0.1 mm into the face
  const auto press = [&](const ContactHistory& h, double step_s) {
    return EvaluateContact(s, model, state, pavement::Surface::Smooth(),
                           pavement::PoseAt(still, 0.0), h, false, step_s)
        .resultants.force_N.z();
  };
  const double spring_N = s.normal_stiffness_Pa_m * 1e-4 * 4e-4;  // Reference: λ A
  // From a history 0.1 mm further in (the face receding at 0.1 mm per step):
  ContactHistory deeper(s.HistorySize());
  for (NodeHistory& h : deeper) {
    h.placed = true;
    h.touching = true;
    h.gap_m = -2e-4;
  }
  EXPECT_NEAR(press(deeper, 0.0), spring_N, 1e-9 * spring_N);  // static: the spring alone
  const double dt = 1e-5;
  const double rate = 1e-4 / dt;  // ġ = +10 m/s, receding
  const double damped = spring_N - s.normal_damping_Pa_s_m[0] * 4e-4 * rate;
  EXPECT_NEAR(press(deeper, dt), std::max(0.0, damped), 1e-9 * spring_N);
  EXPECT_LT(damped, 0.0);  // so it is clamped: never pulls
  EXPECT_EQ(press(deeper, dt), 0.0);
  // From a history 1 µm less deep (pressing in at 0.1 m/s): the dashpot adds.
  for (NodeHistory& h : deeper) h.gap_m = -0.99e-4;
  const double pressing = spring_N + s.normal_damping_Pa_s_m[0] * 4e-4 * (1e-6 / dt);
  EXPECT_NEAR(press(deeper, dt), pressing, 1e-9 * pressing);
  EXPECT_THROW(SetNormalDamping(s, std::vector<double>(4, 1e-3), 2.5), std::invalid_argument);
}

}  // namespace
}  // namespace tpn::contact
