// The rolling quick tire (contact/rolling.hpp): energy balance without friction and damping, free
// rolling (zero longitudinal force, the free-rolling radius), the sign of the longitudinal force
// under braking and driving slip and of the lateral force under a slip angle, Coulomb bounds.
// Quick preset (24 × 21): its faceted tread hits the road 24 times a revolution, so the forces
// fluctuate strongly; the checks use means over the recorded revolution.
#include <cmath>
#include <filesystem>
#include <numbers>

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <oneapi/tbb/global_control.h>

#include "contact/rolling.hpp"
#include "contact/verification.hpp"
#include "core/case.hpp"
#include "pavement/surface.hpp"
#include "structure/damping.hpp"
#include "structure/tire_structure.hpp"
#include "support/quick_tire.hpp"

namespace tpn::contact {
namespace {

using tpn::testing::QuickTire;

// contact::RollingVerificationOptions (verification.hpp), shared with `tpn verify contact`:
// frictionless runs are undamped too.
RollingOptions Options(double friction, double revolutions = 0.5, double settle = 0.5) {
  return RollingVerificationOptions(friction, revolutions, settle);
}

RollingResult RollQuick(const RollingSetup& setup, const RollingOptions& options) {
  const RollingResult r = Roll(QuickTire(), pavement::Surface::Smooth(), setup, options);
  fmt::print(
      "S = {:+.2f}, α = {:.1f}°: mean F = ({:.1f}, {:.1f}, {:.1f}) N, ω {:.3f} rad/s, "
      "F_z fluctuation {:.1f} % ({:.1f} % per passing period), energy balance {:.2e}, "
      "{:.1f} s\n",
      setup.slip_ratio, setup.slip_angle_rad * 180 / std::numbers::pi, r.mean_force_N.x(),
      r.mean_force_N.y(), r.mean_force_N.z(), r.mean_omega_rad_s, 100 * r.fz_relative_fluctuation,
      100 * r.fz_smoothed_fluctuation, r.dynamics.max_balance_error, r.total_s);
  return r;
}

TEST(Rolling, FrictionlessRevolutionConservesEnergy) {
  RollingSetup setup;  // 70 km/h, 3000 N, free hub
  const RollingResult r = RollQuick(setup, Options(0.0, 1.0, 0.0));
  // Reference: the integrator's energy balance E_kin + E_strain − W_pressure − W_contact − W_hub
  // (explicit_dynamics.hpp); issue 4 bound: drift < 1 % over one revolution.
  EXPECT_LT(r.dynamics.max_balance_error, 0.01);
  // Frictionless: no longitudinal or lateral force on average (only the tread's impacts).
  EXPECT_LT(std::abs(r.mean_force_N.x()), 0.02 * setup.load_N);
  EXPECT_LT(std::abs(r.mean_force_N.y()), 1e-6 * setup.load_N);
  // Load control: the mean vertical force is the wheel load.
  EXPECT_NEAR(r.mean_force_N.z(), setup.load_N, 0.03 * setup.load_N);
}

TEST(Rolling, FreeHubFindsFreeRollingWithZeroLongitudinalForce) {
  RollingSetup setup;
  const RollingResult r = RollQuick(setup, Options(0.7));
  // Free rolling (zero torque, no damping): Fx → 0 (Eq 5.6 S = 0); tolerance 2 % of Fz, the
  // quick tread's impact noise on the mean over half a revolution.
  EXPECT_LT(std::abs(r.mean_force_N.x()), 0.02 * setup.load_N);
  // A stationary patch: F_z averaged over each element-passing period is steady; 5 % on the
  // quick mesh (24 facets), 1 % is the standard mesh's figure in the issue-4 note.
  EXPECT_LT(r.fz_smoothed_fluctuation, 0.05);
  // The free-rolling radius lies between the loaded radius and the unloaded one: R − δ < r_e < R.
  const Footprint& fp = r.footprint.footprints.front();
  const double outer_m = -r.footprint.first_touch_height_m;
  EXPECT_GT(r.effective_radius_m, outer_m - fp.deflection_m);
  EXPECT_LT(r.effective_radius_m, outer_m);
  fmt::print(
      "free rolling: r_e = {:.4f} m (R = {:.4f} m, δ = {:.1f} mm; thesis 8.35 rad/s at "
      "10 km/h ⇒ 0.333 m)\n",
      r.effective_radius_m, outer_m, fp.deflection_m * 1e3);
}

TEST(Rolling, BrakingAndDrivingSlipReverseTheLongitudinalForce) {
  RollingSetup braking;
  braking.slip_ratio = 0.1;
  const RollingResult b = RollQuick(braking, Options(0.7));
  RollingSetup driving;
  driving.slip_ratio = -0.1;
  const RollingResult d = RollQuick(driving, Options(0.7));
  // Braking (S > 0): the road pushes the tire backwards, Fx < 0; driving (S < 0): Fx > 0
  // (thesis §5.3, Fig 5.6: sign change through free rolling). Both bounded by μFz (Coulomb).
  EXPECT_LT(b.mean_force_N.x(), -0.05 * braking.load_N);
  EXPECT_GT(d.mean_force_N.x(), 0.05 * driving.load_N);
  EXPECT_LT(std::abs(b.mean_force_N.x()), 0.7 * b.mean_force_N.z() * 1.05);
  EXPECT_LT(std::abs(d.mean_force_N.x()), 0.7 * d.mean_force_N.z() * 1.05);
}

TEST(Rolling, SlipAngleGivesALateralForceTowardsTheWheelHeading) {
  RollingSetup setup;
  setup.slip_angle_rad = 3.0 * std::numbers::pi / 180;
  const RollingResult r = RollQuick(setup, Options(0.7));
  // pavement/motion.hpp: α > 0 (wheel pointing right of its path) drags the tread to −y: Fy < 0,
  // a substantial share of μFz at 3° (Fig 6.7: near the peak above 3.5°), bounded by it.
  EXPECT_LT(r.mean_force_N.y(), -0.1 * setup.load_N);
  EXPECT_GT(r.mean_force_N.y(), -0.7 * r.mean_force_N.z() * 1.05);
}

TEST(Rolling, RayleighDampingShortensTheStableStepByItsStiffnessPart) {
  // RollingOptions::damping_high_frequency_Hz: C = αM + βK with ζ = 0.04 at 100 and 1000 Hz
  // (structure/damping.hpp). Reference: the central-difference bound with stiffness damping,
  // Δt_crit = (2/ω_max)(√(1 + ξ²) − ξ), ξ = βω_max/2 (Belytschko, Liu & Moran 2000, Eq 6.2.12).
  RollingSetup setup;
  RollingOptions mass_only = Options(0.7, 0.02, 0.0);
  mass_only.damping_ratio = 0.04;
  RollingOptions rayleigh = mass_only;
  rayleigh.damping_high_frequency_Hz = 1000.0;
  const RollingResult a = Roll(QuickTire(), pavement::Surface::Smooth(), setup, mass_only);
  const RollingResult b = Roll(QuickTire(), pavement::Surface::Smooth(), setup, rayleigh);
  const double beta = structure::FitRayleigh(0.04, 100.0, 1000.0).beta_s;
  const double xi = 0.5 * beta * a.stable_step.omega_max_rad_s;
  EXPECT_NEAR(b.stable_step.critical_s / a.stable_step.critical_s, std::sqrt(1 + xi * xi) - xi,
              1e-9);
  EXPECT_LT(b.stable_step.chosen_s, a.stable_step.chosen_s);
  // The damped run stays balanced (issue 4: energy drift < 1 %).
  EXPECT_LT(b.dynamics.max_balance_error, 0.01);
  RollingOptions bad = rayleigh;
  bad.damping_high_frequency_Hz = 50.0;  // below damping_frequency_Hz
  std::string why;
  EXPECT_FALSE(bad.IsValid(&why));
  EXPECT_NE(why.find("damping_high_frequency_Hz = 50"), std::string::npos) << why;
}

TEST(Rolling, SteadyStartAndContactDampingCalmTheFirstRevolution) {
  // RollingOptions::steady_start and contact_damping_ratio (contact.hpp, "Normal damping"):
  // started with the velocities of steady rolling, the footprint's deformation stands still in
  // space from the first step; damped critically, the tread does not bounce on the penalty
  // springs. Reference: the rigid spin start of an undamped penalty, recorded from t = 0.
  RollingSetup setup;
  RollingOptions old_start = Options(0.7, 0.25, 0.0);
  old_start.steady_start = false;
  old_start.contact_damping_ratio = 0.0;
  RollingOptions steady = old_start;
  steady.steady_start = true;
  RollingOptions damped = steady;
  damped.contact_damping_ratio = 1.0;
  const RollingResult a = RollQuick(setup, old_start);
  const RollingResult b = RollQuick(setup, steady);
  const RollingResult c = RollQuick(setup, damped);
  // F_z's swing over the first quarter revolution, (max − min)/mean: each change lowers it
  // (seen: 64.6 %, 53.0 %, 34.3 %; the steady start does less on this mesh's 24 stations, whose
  // central differences see the patch's edges coarsely, than on the standard 80: there the first
  // 0.05 revolution's F_z rms falls from 793 to 167 N, README).
  EXPECT_LT(b.fz_relative_fluctuation, 0.9 * a.fz_relative_fluctuation);
  EXPECT_LT(c.fz_relative_fluctuation, 0.8 * b.fz_relative_fluctuation);
  // The damping's work is the contact's: the balance still closes (issue 4: drift < 1 %).
  EXPECT_LT(c.dynamics.max_balance_error, 0.01);
}

TEST(Rolling, ASpinningFootprintTakesTheCentrifugalStepOutOfTheStart) {
  // RollingOptions::spinning_footprint: the tire that starts rolling from its footprint at rest
  // meets its centrifugal load (m ω² r⊥, ∝ V²) as a step at t = 0, pushes into the road and rings;
  // started from the footprint of the spinning tire it has grown already. 90 km/h, 1000 N, where
  // that load is largest against the wheel load; the first 0.1 revolution recorded from t = 0.
  // Reference: the load W that the load control holds on average.
  RollingSetup setup;
  setup.speed_m_s = 90.0 / 3.6;
  setup.load_N = 1000.0;
  RollingOptions at_rest = Options(0.7, 0.1, 0.0);
  at_rest.spinning_footprint = false;
  RollingOptions spinning = at_rest;
  spinning.spinning_footprint = true;
  const RollingResult a = RollQuick(setup, at_rest);
  const RollingResult b = RollQuick(setup, spinning);
  // The spinning tire touches lower: its outer radius has grown.
  EXPECT_GT(-b.footprint.first_touch_height_m, -a.footprint.first_touch_height_m + 1e-4);
  const double excess_at_rest = std::abs(a.mean_force_N.z() - setup.load_N);
  const double excess_spinning = std::abs(b.mean_force_N.z() - setup.load_N);
  // Seen: mean F_z 1334.7 N from rest, 985.3 N spinning (the F_z swing is the 24 stations'
  // element passing on this mesh, in both: 91 % and 104 %).
  EXPECT_GT(excess_at_rest, 0.1 * setup.load_N);
  EXPECT_LT(excess_spinning, 0.25 * excess_at_rest);
}

TEST(Rolling, FootprintAndRollingDoNotDependOnTheThreadCount) {
  // The project's rule: 1 vs 2 threads agree to round-off. Assembly sums in element order and
  // contact runs in node order, so here they agree exactly.
  auto run = [](int threads) {
    const oneapi::tbb::global_control limit(oneapi::tbb::global_control::max_allowed_parallelism,
                                            threads);
    RollingOptions o = Options(0.7, 0.05, 0.0);
    RollingSetup setup;
    setup.slip_angle_rad = 2.0 * std::numbers::pi / 180;
    return Roll(QuickTire(), pavement::Surface::Smooth(), setup, o);
  };
  const RollingResult one = run(1);
  const RollingResult two = run(2);
  const Footprint& f1 = one.footprint.footprints.front();
  const Footprint& f2 = two.footprint.footprints.front();
  EXPECT_EQ(f1.patch.area_m2, f2.patch.area_m2);
  EXPECT_EQ(f1.pavement_height_m, f2.pavement_height_m);
  ASSERT_EQ(one.samples.size(), two.samples.size());
  for (std::size_t k = 0; k < one.samples.size(); ++k) {
    EXPECT_NEAR(one.samples[k].contact.force_N.x(), two.samples[k].contact.force_N.x(),
                1e-9 * 3000);
    EXPECT_NEAR(one.samples[k].contact.force_N.y(), two.samples[k].contact.force_N.y(),
                1e-9 * 3000);
    EXPECT_NEAR(one.samples[k].contact.force_N.z(), two.samples[k].contact.force_N.z(),
                1e-9 * 3000);
  }
}

TEST(Rolling, RewindRepeatsAStepExactlyAndAnExternalLoadChangesIt) {
  // The two-way coupling repeats a step from its mark (RollingRun::Mark/Rewind): the repeat must
  // be the same step to the last bit, and a load added on the shell must change it.
  RollingSetup setup;
  const pavement::Surface road = pavement::Surface::Smooth();  // the run keeps it by reference
  RollingRun run(QuickTire(), road, setup, Options(0.7, 0.05, 0.0));
  for (int n = 0; n < 20; ++n) {
    run.Step();
    run.Accept();
  }
  run.Mark();
  run.Step();
  const structure::ShellState first = run.Integrator().State();
  const double fz_first = run.Frame().contact.resultants.force_N.z();
  run.Rewind();
  run.Step();
  for (std::size_t i = 0; i < first.displacement_m.size(); ++i)
    ASSERT_EQ(run.Integrator().State().displacement_m[i], first.displacement_m[i]) << i;
  EXPECT_EQ(run.Frame().contact.resultants.force_N.z(), fz_first);
  // Two steps from the mark without and with a load: the load enters the accelerations of the
  // first step and the positions of the second.
  run.Rewind();
  run.Step();
  run.Step();
  const structure::ShellState unloaded = run.Integrator().State();
  run.Rewind();
  const auto nodes = QuickTire().model.nodes_m.size();
  run.SetExternalForces(std::vector<Eigen::Vector3d>(nodes, Eigen::Vector3d(0.0, 0.0, 1.0)));
  run.Step();
  run.Step();
  double moved = 0.0;
  for (std::size_t i = 0; i < unloaded.displacement_m.size(); ++i)
    moved = std::max(
        moved, (run.Integrator().State().displacement_m[i] - unloaded.displacement_m[i]).norm());
  EXPECT_GT(moved, 0.0);
}

}  // namespace
}  // namespace tpn::contact
