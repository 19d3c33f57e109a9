// Co-rotational shell (engine/structure/corotational): rigid motions of any size cost no energy
// and give no force; small motions reproduce the linear element; the force is the exact gradient
// of the energy; forces rotate with the body; the tangent at a rotated unstressed state is the
// rotated linear stiffness and close to the finite-difference tangent at a stressed one; threads;
// the adjoint force of the kNone path equals the Jacobian one (Jᵀ K0 d) to round-off.
#include "structure/corotational.hpp"

#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <cmath>
#include <filesystem>
#include <numbers>
#include <random>

#include <Eigen/Geometry>

#include "core/case.hpp"
#include "core/error.hpp"
#include "structure/geometric_stiffness.hpp"
#include "structure/nonlinear_static.hpp"
#include "structure/tire_structure.hpp"

namespace tpn::structure {
namespace {

// nx × ny jittered quads on [0, 0.5] × [0, 0.4], tilted in space, steel-like plate 4 mm.
ShellModel Plate(int nx, int ny) {
  ShellModel m;
  const double a = 0.5, b = 0.4;
  for (int j = 0; j <= ny; ++j) {
    for (int i = 0; i <= nx; ++i) {
      double x = a * i / nx, y = b * j / ny;
      if (i > 0 && i < nx && j > 0 && j < ny) {
        x += 0.2 * a / nx * std::sin(1.7 * i + 2.3 * j);
        y += 0.2 * b / ny * std::cos(2.9 * i - 1.1 * j);
      }
      m.nodes_m.emplace_back(x, y, 0.02 * x * y);  // gently curved: planar quads not assumed
    }
  }
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i < nx; ++i) {
      const int n0 = j * (nx + 1) + i;
      m.quads.push_back({n0, n0 + 1, n0 + nx + 2, n0 + nx + 1});
      m.section_of_element.push_back(0);
    }
  }
  m.sections.push_back(IsotropicSection(2e9, 0.3, 0.004, 1100));
  return m;
}

const Eigen::Matrix3d kBigRotation =
    (Eigen::AngleAxisd(2.5, Eigen::Vector3d(0.3, -0.8, 0.5).normalized())).toRotationMatrix();

// A smooth deformation of amplitude `scale` (m, rad) on top of a rigid motion (S, shift).
ShellState Deformed(const ShellModel& m, double scale, const Eigen::Matrix3d& s,
                    const Eigen::Vector3d& shift) {
  ShellState st = ShellState::AtRest(static_cast<int>(m.nodes_m.size()));
  for (std::size_t i = 0; i < m.nodes_m.size(); ++i) {
    const Eigen::Vector3d& x = m.nodes_m[i];
    const double k = static_cast<double>(i);
    const Eigen::Vector3d u(std::sin(3 * x.x() + k), std::cos(2 * x.y() - k), std::sin(k));
    const Eigen::Vector3d th(std::cos(1.3 * k), std::sin(0.7 * k + x.x()), std::cos(k + x.y()));
    const Eigen::Vector3d deformed = x + scale * 0.1 * u;
    st.displacement_m[i] = s * deformed + shift - x;
    st.rotation[i] = s * RotationMatrix(scale * th);
  }
  return st;
}

double EnergyOf(const CorotationalModel& cr, const ShellState& s) {
  return CorotationalInternalForces(cr, s, Tangent::kNone).strain_energy_J;
}

TEST(Corotational, RotationVectorRoundTrip) {
  const Eigen::Vector3d th(0.4, -1.2, 2.0);
  EXPECT_LT((RotationVector(RotationMatrix(th)) - th).norm(), 1e-14);
  EXPECT_TRUE(RotationMatrix(Eigen::Vector3d::Zero()).isIdentity(0));
}

TEST(Corotational, LargeRigidMotionGivesNoEnergyAndNoForce) {
  const ShellModel m = Plate(4, 3);
  const CorotationalModel cr = MakeCorotationalModel(m, AssemblyOptions{});
  const ShellState st = Deformed(m, 0.0, kBigRotation, Eigen::Vector3d(0.3, -1.0, 2.0));
  const InternalForces f = CorotationalInternalForces(cr, st, Tangent::kNone);
  // Scale: the force a 1 mm deformation would give, ~ ‖K‖·1e-3.
  const double k_scale = AssembleStiffness(m, AssemblyOptions{}).norm();
  EXPECT_LT(f.force.norm(), 1e-12 * k_scale) << "rigid rotation of 143° must be force-free";
  EXPECT_LT(std::abs(f.strain_energy_J), 1e-18 * k_scale);
  for (const Eigen::Vector3d& n : f.resultants) EXPECT_LT(n.norm(), 1e-6);  // N/m
}

TEST(Corotational, SmallMotionReproducesTheLinearElementToSecondOrder) {
  const ShellModel m = Plate(4, 3);
  const CorotationalModel cr = MakeCorotationalModel(m, AssemblyOptions{});
  const Eigen::SparseMatrix<double> k = AssembleStiffness(m, AssemblyOptions{});
  double previous_error = 0;
  for (double scale : {1e-4, 5e-5}) {
    const ShellState st = Deformed(m, scale, Eigen::Matrix3d::Identity(), Eigen::Vector3d::Zero());
    const Eigen::VectorXd linear = k * st.AsVector();
    const double error =
        (CorotationalInternalForces(cr, st, Tangent::kNone).force - linear).norm() / linear.norm();
    EXPECT_LT(error, 1e-3) << "scale " << scale;
    // The difference is the geometric nonlinearity: halving the motion halves it (order 2 − 1).
    if (previous_error > 0) {
      EXPECT_NEAR(error / previous_error, 0.5, 0.05);
    }
    previous_error = error;
  }
}

TEST(Corotational, ForceIsTheGradientOfTheEnergy) {
  const ShellModel m = Plate(3, 2);
  const CorotationalModel cr = MakeCorotationalModel(m, AssemblyOptions{});
  const ShellState st = Deformed(m, 0.02, kBigRotation, Eigen::Vector3d(0.1, 0.2, 0.3));
  const Eigen::VectorXd f = CorotationalInternalForces(cr, st, Tangent::kNone).force;
  const double h = 1e-7;
  double worst = 0;
  for (int d = 0; d < m.DofCount(); ++d) {
    Eigen::VectorXd e = Eigen::VectorXd::Zero(m.DofCount());
    e(d) = h;
    ShellState plus = st, minus = st;
    plus.Apply(e);
    minus.Apply(-e);
    const double fd = (EnergyOf(cr, plus) - EnergyOf(cr, minus)) / (2 * h);
    worst = std::max(worst, std::abs(fd - f(d)));
  }
  // Central differences of the energy: truncation ~h², round-off ~ε·E/h.
  EXPECT_LT(worst, 1e-5 * f.lpNorm<Eigen::Infinity>());
}

TEST(Corotational, ForcesRotateWithTheBody) {
  const ShellModel m = Plate(3, 3);
  const CorotationalModel cr = MakeCorotationalModel(m, AssemblyOptions{});
  const ShellState a = Deformed(m, 0.01, Eigen::Matrix3d::Identity(), Eigen::Vector3d::Zero());
  const ShellState b = Deformed(m, 0.01, kBigRotation, Eigen::Vector3d(1, 2, 3));
  const InternalForces fa = CorotationalInternalForces(cr, a, Tangent::kNone);
  const InternalForces fb = CorotationalInternalForces(cr, b, Tangent::kNone);
  for (int n = 0; n < static_cast<int>(m.nodes_m.size()); ++n) {
    for (int part : {0, 3}) {
      const Eigen::Vector3d rotated = kBigRotation * fa.force.segment<3>(GlobalDof(n, part));
      EXPECT_LT((fb.force.segment<3>(GlobalDof(n, part)) - rotated).norm(), 1e-9 * fa.force.norm());
    }
  }
  EXPECT_NEAR(fb.strain_energy_J, fa.strain_energy_J, 1e-12 * fa.strain_energy_J);
}

TEST(Corotational, TangentOfARotatedUnstressedPlateIsTheRotatedLinearStiffness) {
  const ShellModel m = Plate(3, 2);
  const CorotationalModel cr = MakeCorotationalModel(m, AssemblyOptions{});
  const ShellState st = Deformed(m, 0.0, kBigRotation, Eigen::Vector3d(0.5, 0, 0));
  const Eigen::MatrixXd kt =
      Eigen::MatrixXd(CorotationalInternalForces(cr, st, Tangent::kInitialStress).tangent);
  const Eigen::MatrixXd k = Eigen::MatrixXd(AssembleStiffness(m, AssemblyOptions{}));
  Eigen::MatrixXd t = Eigen::MatrixXd::Zero(k.rows(), k.cols());
  for (int b = 0; b < k.rows() / 3; ++b) t.block<3, 3>(3 * b, 3 * b) = kBigRotation;
  EXPECT_LT((kt - t * k * t.transpose()).norm(), 1e-10 * k.norm());
}

// K_σ of the resultants of a force evaluation, globally assembled (to split K_t into its parts).
Eigen::SparseMatrix<double> AssembleGeometricStiffnessOf(const ShellModel& m,
                                                         const InternalForces& f) {
  ShellModel current = m;  // K_σ on the rest geometry is close enough for a scale
  return AssembleGeometricStiffness(current, f.resultants, AssemblyOptions{});
}

TEST(Corotational, ConsistentTangentIsTheDerivativeOfTheForce) {
  const ShellModel m = Plate(3, 2);
  const CorotationalModel cr = MakeCorotationalModel(m, AssemblyOptions{});
  const ShellState st = Deformed(m, 0.005, kBigRotation, Eigen::Vector3d::Zero());
  const InternalForces f0 = CorotationalInternalForces(cr, st, Tangent::kInitialStress);
  const Eigen::MatrixXd kt = Eigen::MatrixXd(f0.tangent);
  Eigen::MatrixXd fd(kt.rows(), kt.cols());
  const double h = 1e-7;
  for (int d = 0; d < m.DofCount(); ++d) {
    Eigen::VectorXd e = Eigen::VectorXd::Zero(m.DofCount());
    e(d) = h;
    ShellState plus = st, minus = st;
    plus.Apply(e);
    minus.Apply(-e);
    fd.col(d) = (CorotationalInternalForces(cr, plus, Tangent::kNone).force -
                 CorotationalInternalForces(cr, minus, Tangent::kNone).force) /
                (2 * h);
  }
  // The consistent tangent is the derivative of the force: it must match the finite-difference
  // tangent to the difference error (~1e-7 of the geometric part, central differences here ~h²),
  // measured against the geometric part itself, which is ~1e-3 of ‖K‖ at these strains.
  const Eigen::MatrixXd consistent =
      Eigen::MatrixXd(CorotationalInternalForces(cr, st, Tangent::kConsistent).tangent);
  const Eigen::MatrixXd fd_sym = 0.5 * (fd + fd.transpose());
  const Eigen::MatrixXd material = kt - Eigen::MatrixXd(AssembleGeometricStiffnessOf(m, f0));
  const double geometric_scale = (fd_sym - material).norm();
  const double consistent_error = (consistent - fd_sym).norm() / geometric_scale;
  // The initial-stress tangent is another approximation of the same geometric part.
  const double initial_stress_error = (kt - fd_sym).norm() / geometric_scale;
  std::printf("  geometric part: consistent %.2e, initial-stress %.2e (relative to it)\n",
              consistent_error, initial_stress_error);
  EXPECT_LT(consistent_error, 1e-4);
  EXPECT_LT(initial_stress_error, 2.0);
}

TEST(Corotational, OneAndTwoThreadsAreBitIdentical) {
  const ShellModel m = Plate(8, 6);
  const CorotationalModel cr = MakeCorotationalModel(m, AssemblyOptions{});
  const ShellState st = Deformed(m, 0.01, kBigRotation, Eigen::Vector3d::Zero());
  InternalForces one, two, one_force, two_force;
  {
    tbb::global_control c(tbb::global_control::max_allowed_parallelism, 1);
    one = CorotationalInternalForces(cr, st, Tangent::kInitialStress);
    one_force = CorotationalInternalForces(cr, st, Tangent::kNone);
  }
  {
    tbb::global_control c(tbb::global_control::max_allowed_parallelism, 2);
    two = CorotationalInternalForces(cr, st, Tangent::kInitialStress);
    two_force = CorotationalInternalForces(cr, st, Tangent::kNone);
  }
  EXPECT_EQ((one.force - two.force).norm(), 0.0);
  EXPECT_EQ((one_force.force - two_force.force).norm(), 0.0);
  EXPECT_EQ(one_force.strain_energy_J, two_force.strain_energy_J);
  EXPECT_EQ((Eigen::MatrixXd(one.tangent) - Eigen::MatrixXd(two.tangent)).norm(), 0.0);
}

// One element (a 5 cm quad, warped by ±`warp_m` out of its plane) moved by a random rigid
// rotation of up to π and a shift of up to 1 m, plus a random deformation of amplitude `scale`
// (m per 5 cm, rad), compared with the forward-AD Jacobian J of CorotationalDeformation.
struct AdjointCheck {
  double against_ad = 0;      // ‖f − Jᵀ K0 d_AD‖∞ / ‖Jᵀ K0 d_AD‖∞
  double against_same_d = 0;  // ‖f − Jᵀ K0 d‖∞ / ‖Jᵀ K0 d‖∞, d the adjoint pass's own
  double d_difference = 0;    // ‖d − d_AD‖∞, m and rad
};
AdjointCheck AdjointAgainstJacobian(unsigned seed, double warp_m, double scale) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  auto random_vector = [&] { return Eigen::Vector3d(u(rng), u(rng), u(rng)); };
  const double a = 0.05;
  ElementNodes rest = {Eigen::Vector3d(0, 0, warp_m), Eigen::Vector3d(a, 0.1 * a, -warp_m),
                       Eigen::Vector3d(1.1 * a, 0.9 * a, warp_m),
                       Eigen::Vector3d(-0.1 * a, 1.05 * a, -warp_m)};
  for (Eigen::Vector3d& x : rest) x += 0.05 * a * random_vector();
  const ShellSection section = IsotropicSection(2e9, 0.3, 0.004, 1100);
  const ElementMatrix k0 = ShellStiffness(rest, section, ShellElementOptions{});
  const Eigen::Vector3d axis = random_vector().normalized();
  const Eigen::Matrix3d s = RotationMatrix(std::numbers::pi * std::abs(u(rng)) * axis);
  const Eigen::Vector3d shift = random_vector();
  ElementNodes current;
  std::array<Eigen::Matrix3d, 4> rotations;
  for (int i = 0; i < 4; ++i) {
    current[i] = s * (rest[i] + scale * a * random_vector()) + shift;
    rotations[i] = s * RotationMatrix(scale * random_vector());
  }
  const ElementDeformation def = CorotationalDeformation(rest, current, rotations);
  const ElementForce adjoint = CorotationalElementForce(rest, current, rotations, k0);
  EXPECT_NEAR(adjoint.energy_J, 0.5 * adjoint.d.dot(k0 * adjoint.d), 1e-14 * adjoint.energy_J);
  const ElementVector reference = def.jacobian.transpose() * (k0 * def.d);
  const ElementVector same_d = def.jacobian.transpose() * (k0 * adjoint.d);
  return {(adjoint.force - reference).lpNorm<Eigen::Infinity>() /
              reference.lpNorm<Eigen::Infinity>(),
          (adjoint.force - same_d).lpNorm<Eigen::Infinity>() / same_d.lpNorm<Eigen::Infinity>(),
          (adjoint.d - def.d).lpNorm<Eigen::Infinity>()};
}

TEST(Corotational, AdjointForceEqualsTheJacobianForceUnderLargeRigidRotation) {
  AdjointCheck worst;
  for (unsigned seed = 1; seed <= 8; ++seed) {
    for (double scale : {1e-2, 1e-3, 1e-6}) {
      const AdjointCheck c = AdjointAgainstJacobian(seed, 0.0, scale);
      worst.against_same_d = std::max(worst.against_same_d, c.against_same_d);
      if (scale >= 1e-3) worst.against_ad = std::max(worst.against_ad, c.against_ad);
      // Both passes compute d by the same formula, but of a rigidly moved element (1 m shift):
      // its round-off, ~1e-16 m absolute, is ~1e-10 of d at scale 1e-6 (the series branch of
      // the rotation log), where only the pass through the same d can be held to 1e-12.
      EXPECT_LT(c.d_difference, 1e-15) << "seed " << seed << ", scale " << scale;
      EXPECT_LT(c.against_same_d, 1e-12) << "seed " << seed << ", scale " << scale;
      if (scale >= 1e-3) {
        EXPECT_LT(c.against_ad, 1e-12) << "seed " << seed << ", scale " << scale;
      }
    }
  }
  std::printf("  adjoint vs AD force: %.1e (same d %.1e), relative\n", worst.against_ad,
              worst.against_same_d);
}

TEST(Corotational, AdjointForceEqualsTheJacobianForceOnAWarpedElement) {
  for (unsigned seed = 11; seed <= 14; ++seed) {
    const AdjointCheck c = AdjointAgainstJacobian(seed, 0.004, 1e-2);
    EXPECT_LT(c.against_ad, 1e-12) << "seed " << seed;
    EXPECT_LT(c.against_same_d, 1e-12) << "seed " << seed;
  }
}

TEST(Corotational, AdjointForceEqualsTheJacobianForceOnTheInflatedQuickTire) {
  const TireStructure s = BuildTireStructure(
      core::LoadCase(std::filesystem::path(TPN_SOURCE_DIR) / "data/cases/quick_70kmh.toml"));
  LinearStaticProblem problem;
  problem.constraints = s.rim_constraints;
  problem.pressures = s.inflation;
  const CorotationalModel cr = MakeCorotationalModel(s.model, s.options.assembly);
  const NonlinearStaticResult inflated = SolveNonlinearStatic(cr, problem, s.options.inflation);
  const InternalForces adjoint = CorotationalInternalForces(cr, inflated.state, Tangent::kNone);
  // kInitialStress forms J by forward AD and returns f = Jᵀ K0 d with its tangent.
  const InternalForces jacobian =
      CorotationalInternalForces(cr, inflated.state, Tangent::kInitialStress);
  const double scale = jacobian.force.lpNorm<Eigen::Infinity>();
  const double difference = (adjoint.force - jacobian.force).lpNorm<Eigen::Infinity>();
  std::printf("  quick tire: adjoint vs AD force %.1e of max |f|\n", difference / scale);
  EXPECT_LT(difference, 1e-12 * scale);
  EXPECT_NEAR(adjoint.strain_energy_J, jacobian.strain_energy_J,
              1e-12 * jacobian.strain_energy_J);
  double worst_n = 0, largest_n = 0;
  for (std::size_t e = 0; e < adjoint.resultants.size(); ++e) {
    worst_n = std::max(worst_n, (adjoint.resultants[e] - jacobian.resultants[e]).norm());
    largest_n = std::max(largest_n, jacobian.resultants[e].norm());
  }
  EXPECT_LT(worst_n, 1e-12 * largest_n);
}

TEST(Corotational, StateOfTheWrongSizeIsRejected) {
  const ShellModel m = Plate(2, 2);
  const CorotationalModel cr = MakeCorotationalModel(m, AssemblyOptions{});
  try {
    (void)CorotationalInternalForces(cr, ShellState::AtRest(3), Tangent::kNone);
    FAIL() << "expected InputError";
  } catch (const core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("one per node"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace tpn::structure
