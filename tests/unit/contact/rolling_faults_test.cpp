// Issue 9: the rolling run's contact fault (contact.hpp, DeepestPenetration). A tread node pushed
// through the road ends the run with a message naming the stage, the step, the node, its depth
// and the bound, and the likely cause, with the last good step kept; at the default penalty the
// deepest node stays far inside the bound.
#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <Eigen/Core>

#include "contact/rolling.hpp"
#include "core/case.hpp"
#include "core/error.hpp"
#include "pavement/surface.hpp"
#include "structure/tire_structure.hpp"
#include "support/quick_tire.hpp"

namespace tpn::contact {
namespace {

using tpn::testing::QuickTire;

RollingOptions ShortRoll() {
  RollingOptions o;
  o.settle_revolutions = 0.0;
  o.revolutions = 0.02;
  return o;
}

TEST(RollingFaults, TheDefaultPenaltyPenetratesFarLessThanTheBound) {
  const RollingResult r =
      Roll(QuickTire(), pavement::Surface::Smooth(), RollingSetup{}, ShortRoll());
  const DeepestPenetration deep = DeepestPenetrationOf(r.footprint.contact, r.last_contact);
  ASSERT_GE(deep.node, 0) << "nothing in contact";
  // 3000 N on the quick mesh: 1.16 mm, under a fifth of the bound (half the 15 mm tread).
  EXPECT_NEAR(deep.bound_m, 7.5e-3, 1e-12);
  EXPECT_LT(deep.depth_m, 0.2 * deep.bound_m) << deep.depth_m << " m";
  EXPECT_FALSE(deep.Exceeded());
}

TEST(RollingFaults, ANodePushedThroughTheRoadEndsTheRunNamingStepNodeDepthAndCause) {
  // 5 kN pressing the lowest tread node down (as a wrong air traction would): its penalty spring
  // (ε_N A ≈ 0.67 MN/m) lets it 7.5 mm into the road within a few steps.
  const structure::TireStructure& tire = QuickTire();
  const pavement::Surface road = pavement::Surface::Smooth();  // RollingRun keeps a reference
  RollingRun run(tire, road, RollingSetup{}, ShortRoll());
  std::size_t lowest = 0;
  for (std::size_t i = 0; i < tire.mesh.nodes_m.size(); ++i)
    if (tire.mesh.nodes_m[i].z() < tire.mesh.nodes_m[lowest].z()) lowest = i;
  std::vector<Eigen::Vector3d> forces(
      static_cast<std::size_t>(run.Integrator().State().NodeCount()), Eigen::Vector3d::Zero());
  forces[lowest] = Eigen::Vector3d(0.0, 0.0, -5000.0);
  run.SetExternalForces(forces);
  try {
    while (run.StepsDone() < run.TotalSteps()) {
      run.Step();
      run.Accept();
    }
    FAIL() << "expected core::NumericalError";
  } catch (const core::NumericalError& e) {
    const std::string what = e.what();
    const std::string step = std::to_string(run.StepsDone());
    for (const std::string& part : std::vector<std::string>{
             "rolling contact at step " + std::to_string(run.StepsDone() + 1) + " ",
             "node " + std::to_string(lowest) + " is ",
             "mm into the road, beyond the bound of 7.50 mm",
             "the last good state (step " + step + ") is kept", "Likely causes",
             "penetration_ratio 0.01"})
      EXPECT_NE(what.find(part), std::string::npos) << part << " in: " << what;
    // The integrator holds the last accepted step, not the penetrating trial.
    EXPECT_EQ(run.Integrator().StepCount(), run.StepsDone());
    EXPECT_GT(run.StepsDone(), 0);
  }
}

}  // namespace
}  // namespace tpn::contact
