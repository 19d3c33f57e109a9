// The partitioned coupler on linear interface problems with a known fixed point: the criteria of
// Eq 4.19–4.20, the accelerations, the reuse of secant pairs, the non-converged report.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <string>

#include "fsi/coupling.hpp"

namespace tpn::fsi {
namespace {

// "Air" τ = A d + b and "structure" d = B τ + e, with H(d) = B(A d + b) + e. B A has the
// eigenvalues −3, −2, −1, −0.5, −0.2: plain iteration diverges (as with a strong added mass).
struct LinearProblem {
  Eigen::MatrixXd A, B;
  Eigen::VectorXd b, e;
  int fluid_calls = 0;

  LinearProblem() {
    const int n = 5;
    Eigen::MatrixXd Q = Eigen::MatrixXd::Zero(n, n);
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) Q(i, j) = std::cos(1.0 + i * 0.7 + j * 1.3 + i * j * 0.2);
    const Eigen::HouseholderQR<Eigen::MatrixXd> qr(Q);
    const Eigen::MatrixXd U = qr.householderQ();
    Eigen::VectorXd eig(n);
    eig << -3.0, -2.0, -1.0, -0.5, -0.2;
    A = U * eig.asDiagonal() * U.transpose();  // B = I
    B = Eigen::MatrixXd::Identity(n, n);
    b = Eigen::VectorXd::LinSpaced(n, 1.0, 2.0);
    e = Eigen::VectorXd::LinSpaced(n, 0.5, -0.5);
  }
  [[nodiscard]] Eigen::VectorXd FixedPoint() const {
    const Eigen::MatrixXd M = Eigen::MatrixXd::Identity(b.size(), b.size()) - B * A;
    return M.partialPivLu().solve(B * b + e);
  }
  CouplingStepReport Step(InterfaceCoupling& coupling, Eigen::VectorXd& d) {
    Eigen::VectorXd tau;
    return coupling.Step(
        [&](const Eigen::VectorXd& x) -> Eigen::VectorXd {
          ++fluid_calls;
          return A * x + b;
        },
        [&](const Eigen::VectorXd& t) -> Eigen::VectorXd { return B * t + e; }, d, tau);
  }
};

CouplingOptions Tight(Acceleration a) {
  CouplingOptions o;
  o.acceleration = a;
  o.stress_tolerance = 1e-10;
  o.displacement_tolerance = 1e-10;
  o.max_iterations = 200;
  return o;
}

TEST(Coupling, PlainIterationDivergesWhereBothAccelerationsConverge) {
  for (Acceleration a : {Acceleration::kAitken, Acceleration::kIqnIls}) {
    LinearProblem p;
    InterfaceCoupling coupling(Tight(a));
    Eigen::VectorXd d = Eigen::VectorXd::Zero(5);
    const CouplingStepReport r = p.Step(coupling, d);
    EXPECT_TRUE(r.converged);
    EXPECT_LT((d - p.FixedPoint()).norm(), 1e-8 * p.FixedPoint().norm());
    // A linear problem of size 5: IQN-ILS has the exact inverse Jacobian after 5 secant pairs.
    if (a == Acceleration::kIqnIls) {
      EXPECT_LE(r.iterations, 8);
    }
  }
  LinearProblem p;
  CouplingOptions o = Tight(Acceleration::kNone);
  o.max_iterations = 30;
  InterfaceCoupling plain(o);
  Eigen::VectorXd d = Eigen::VectorXd::Zero(5);
  const CouplingStepReport r = p.Step(plain, d);
  EXPECT_FALSE(r.converged);
  EXPECT_GT(r.displacement_residual, 1.0);  // growing by ≈ 3 per iteration
  EXPECT_EQ(plain.statistics().not_converged, 1);
  EXPECT_EQ(r.iterations, 30);
}

TEST(Coupling, SecantPairsOfEarlierStepsSpeedUpTheNext) {
  // The same linear operators with a new right-hand side each step, as from step to step of a
  // run: with the pairs kept, IQN-ILS knows the Jacobian and needs about two iterations.
  LinearProblem p;
  CouplingOptions o = Tight(Acceleration::kIqnIls);
  o.reuse_steps = 4;
  InterfaceCoupling coupling(o);
  Eigen::VectorXd d = Eigen::VectorXd::Zero(5);
  const int first = p.Step(coupling, d).iterations;
  p.b *= 1.1;
  p.e = -p.e;
  const CouplingStepReport second = p.Step(coupling, d);
  EXPECT_TRUE(second.converged);
  EXPECT_LT((d - p.FixedPoint()).norm(), 1e-8 * p.FixedPoint().norm());
  EXPECT_LE(second.iterations, 3) << "first " << first;
  EXPECT_LT(second.iterations, first);
  EXPECT_EQ(coupling.statistics().steps, 2);
  EXPECT_EQ(coupling.statistics().iterations, first + second.iterations);
}

TEST(Coupling, CriteriaAreTheRelativeChangesOfEq419And420) {
  // A contraction H(d) = d/2 + 1 (fixed point 2) with the thesis's 0.1 % tolerances: plain
  // iteration from d = 0 stops once both relative changes are below 10⁻³.
  CouplingOptions o;
  o.acceleration = Acceleration::kNone;
  InterfaceCoupling coupling(o);
  Eigen::VectorXd d = Eigen::VectorXd::Zero(1), tau;
  const auto r = coupling.Step(
      [](const Eigen::VectorXd& x) -> Eigen::VectorXd { return 0.5 * x; },
      [](const Eigen::VectorXd& t) -> Eigen::VectorXd { return t + Eigen::VectorXd::Ones(1); }, d,
      tau);
  ASSERT_TRUE(r.converged);
  EXPECT_LE(r.stress_residual, 1e-3);
  EXPECT_LE(r.displacement_residual, 1e-3);
  // d_k = 2 − 2^(2−k), τ_k = 1 − 2^(1−k): the stress change 2^(1−k)/(1 − 2^(1−k)) is the
  // larger of the two and first ≤ 10⁻³ at k = 11.
  EXPECT_EQ(r.iterations, 11);
  EXPECT_NEAR(d[0], 2.0, 2e-3);
  EXPECT_NEAR(tau[0], 1.0, 1e-3);
}

TEST(Coupling, OptionsOutOfRangeAreNamed) {
  std::string why;
  CouplingOptions o;
  EXPECT_TRUE(o.IsValid(&why));
  o.max_iterations = 0;
  EXPECT_FALSE(o.IsValid(&why));
  EXPECT_NE(why.find("max_iterations = 0"), std::string::npos) << why;
  o = CouplingOptions{};
  o.stress_tolerance = 0;
  EXPECT_FALSE(o.IsValid(&why));
  EXPECT_NE(why.find("stress_tolerance"), std::string::npos) << why;
  o = CouplingOptions{};
  o.initial_relaxation = 1.5;
  EXPECT_FALSE(o.IsValid(&why));
  EXPECT_NE(why.find("initial_relaxation"), std::string::npos) << why;
}

}  // namespace
}  // namespace tpn::fsi
