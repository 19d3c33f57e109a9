// The rolling tire against the thesis's Ch 5–6 findings (issue 4, "Rolling" checks), on the quick
// preset (24 × 21; ≈ 3 s a run): free-rolling ω at 10 km/h (§5.3: 8.35 rad/s), Fx against ω at
// 2000 and 4000 N (Figs 5.6–5.7), traction vs vertical stress under slip (Figs 5.8–5.12),
// cornering force against slip angle (Fig 6.7), forces against turning radius (Fig 6.9), and the
// patch shape under cornering (Fig 6.11). Each assertion names its reference and tolerance; the
// standard-mesh figures are in the issue-4 note. Where tpn's Coulomb-friction tire differs from the
// thesis's curves, the assertion states what tpn computes and the comment says by how much it
// misses.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numbers>
#include <vector>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "contact/rolling.hpp"
#include "core/case.hpp"
#include "pavement/surface.hpp"
#include "structure/tire_structure.hpp"
#include "support/quick_tire.hpp"
#include "support/sanitizers.hpp"

namespace tpn::contact {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

using tpn::testing::QuickTire;

RollingResult RollQuick(RollingSetup setup, double friction = 0.7, double mass_scaling = 1.0) {
  RollingOptions o;
  o.footprint.contact.friction = friction;
  o.revolutions = 0.5;
  o.settle_revolutions = 0.5;
  o.mass_scaling = mass_scaling;
  return Roll(QuickTire(), pavement::Surface::Smooth(), setup, o);
}

// 10 km/h is quasi-static: masses × 16 (Δt × 4) change the inertia forces, which are ∝ V², by
// nothing that matters there (rolling.hpp).
constexpr double kSlowScaling = 4.0;

TEST(RollingValidation, FreeRollingAt10kmhAndLongitudinalForceAgainstOmega) {
  if (tpn::testing::kSanitizedBuild) {
    GTEST_SKIP() << "17 s in Release; Rolling.* (verification) run the same rolling contact under "
                    "the sanitizers";
  }
  RollingSetup free;
  free.speed_m_s = 10.0 / 3.6;
  free.load_N = 2000.0;
  const RollingResult f = RollQuick(free, 0.7, kSlowScaling);
  fmt::print("free rolling at 10 km/h, 2000 N: ω = {:.3f} rad/s (thesis 8.35), Fx {:.1f} N\n",
             f.mean_omega_rad_s, f.mean_force_N.x());
  // Reference: 8.35 rad/s, thesis §5.3 (Fig 5.6, its model). Tolerance 3 %.
  EXPECT_NEAR(f.mean_omega_rad_s, 8.35, 0.03 * 8.35);

  // Figs 5.6–5.7: Fx against a prescribed ω at 2000 and 4000 N. The thesis's curves rise
  // gradually to their peaks at 10 (2000 N) and 12 rad/s (4000 N); tpn's rise far more steeply,
  // within ±0.4 rad/s of free rolling (|S| ≈ 5 %) to 0.9 μFz, i.e. a longitudinal slip stiffness
  // of ≈ 3·10⁴ N per unit slip at 2000 N (within the range of passenger tires, Pacejka 2012
  // §1.2), then creep up to μFz: the shape differs, the signs, the ordering by load and the bound
  // are asserted.
  const std::vector<double> omegas{7.0, 8.0, 9.0, 10.0, 12.0};
  std::vector<double> fx2000, fx4000;
  for (double load : {2000.0, 4000.0}) {
    for (double w : omegas) {
      RollingSetup s = free;
      s.load_N = load;
      s.free_hub = false;
      s.free_rolling_omega_rad_s = w;  // prescribes ω = w (slip ratio 0 relative to it)
      const RollingResult r = RollQuick(s, 0.7, kSlowScaling);
      (load == 2000.0 ? fx2000 : fx4000).push_back(r.mean_force_N.x());
      fmt::print("  {:.0f} N, ω = {:5.2f} rad/s: Fx = {:8.1f} N ({:+.2f} μFz)\n", load, w,
                 r.mean_force_N.x(), r.mean_force_N.x() / (0.7 * r.mean_force_N.z()));
    }
  }
  for (const auto* fx : {&fx2000, &fx4000}) {
    const double load = fx == &fx2000 ? 2000.0 : 4000.0;
    // Sign change through free rolling (≈ 8.4 rad/s): braking below, driving above.
    EXPECT_LT((*fx)[0], 0.0) << load;
    EXPECT_LT((*fx)[1], 0.0) << load;
    EXPECT_GT((*fx)[2], 0.0) << load;
    // Rising with ω.
    for (std::size_t k = 1; k < fx->size(); ++k) EXPECT_GT((*fx)[k], (*fx)[k - 1]) << load;
    // Saturating near μFz at S ≈ −0.43 (12 rad/s): above 0.8 μFz, never above it (Coulomb).
    EXPECT_GT(fx->back(), 0.8 * 0.7 * load) << load;
    EXPECT_LT(fx->back(), 1.02 * 0.7 * load) << load;
  }
  // Fig 5.7: the larger load carries the larger force away from free rolling.
  EXPECT_GT(fx4000.back(), fx2000.back());
  EXPECT_LT(fx4000.front(), fx2000.front());
}

TEST(RollingValidation, SlipChangesTheTractionStronglyAndTheVerticalStressBarely) {
  if (tpn::testing::kSanitizedBuild) {
    GTEST_SKIP() << "6 s in Release; Rolling.* (verification) run the same rolling contact under "
                    "the sanitizers";
  }
  // Figs 5.8–5.12 (Table 5.1 point: 40 km/h, 4980 N; μ = 0.7 here so that S = ±0.4 is not all
  // sliding at μ = 0.2): the vertical stress along the patch hardly changes with the slip ratio,
  // the longitudinal traction changes strongly.
  // Means over the nodes in contact at the end of the run (the quick mesh's instantaneous peak
  // depends on where its 24 facets stand; the standard mesh's peaks are in the note).
  struct Stresses {
    double mean_vertical_kPa, mean_longitudinal_kPa;
  };
  auto stresses = [](const RollingResult& r) {
    Stresses s{0, 0};
    int n = 0;
    for (const NodeContact& c : r.last_contact.nodes) {
      if (c.state == NodeState::kOpen) continue;
      s.mean_vertical_kPa += c.pressure_Pa * 1e-3;
      s.mean_longitudinal_kPa += c.traction_Pa.x() * 1e-3;
      ++n;
    }
    s.mean_longitudinal_kPa /= std::max(n, 1);
    s.mean_vertical_kPa /= std::max(n, 1);
    return s;
  };
  std::vector<Stresses> by_slip;
  for (double slip : {-0.4, 0.0, 0.4}) {
    RollingSetup s;
    s.speed_m_s = 40.0 / 3.6;
    s.load_N = 4980.0;
    s.slip_ratio = slip;
    s.free_hub = slip == 0.0;
    by_slip.push_back(stresses(RollQuick(s)));
    fmt::print("S = {:+.1f}: mean vertical {:.0f} kPa, mean longitudinal traction {:+.1f} kPa\n",
               slip, by_slip.back().mean_vertical_kPa, by_slip.back().mean_longitudinal_kPa);
  }
  // Traction: driving (S < 0) forward, braking backward, each far from the free-rolling mean
  // (more than half of μ × the mean vertical stress).
  const double scale = 0.7 * by_slip[1].mean_vertical_kPa / 2.0;
  EXPECT_GT(by_slip[0].mean_longitudinal_kPa - by_slip[1].mean_longitudinal_kPa, scale);
  // Vertical: changes by less than half as much as the traction. The thesis: "almost do not
  // change"; on the quick mesh the mean vertical stress over the nodes in contact at the last
  // instant rises by a third at S = ±0.4 (fewer nodes carry the load while the tread slides),
  // against a traction change of ±220 kPa — the standard mesh's figures are in the note.
  for (int k : {0, 2}) {
    EXPECT_LT(std::abs(by_slip[k].mean_vertical_kPa - by_slip[1].mean_vertical_kPa),
              0.5 * std::abs(by_slip[k].mean_longitudinal_kPa - by_slip[1].mean_longitudinal_kPa));
  }
  EXPECT_LT(by_slip[2].mean_longitudinal_kPa - by_slip[1].mean_longitudinal_kPa, -scale);
}

TEST(RollingValidation, CorneringForceAgainstSlipAngle) {
  if (tpn::testing::kSanitizedBuild) {
    GTEST_SKIP() << "6 s in Release; Rolling.SlipAngleGivesALateralForce* runs the same cornering "
                    "contact under the sanitizers";
  }
  // Fig 6.7: the cornering force rises non-linearly with the slip angle. The thesis's model peaks
  // near 6° and is within 95 % of its peak above 3.5°; tpn's constant-μ Coulomb tread saturates
  // more slowly (a brush-model curve towards μFz, 64 % of its 10° value at 3.5° on this mesh):
  // asserted here is what tpn computes — rising, concave, bounded by μFz — the peak location is
  // the miss reported in the note.
  const std::vector<double> angles_deg{1, 2, 3.5, 6, 10};
  std::vector<double> fy;
  double fz = 0.0;
  for (double a : angles_deg) {
    RollingSetup s;
    s.slip_angle_rad = a * kDeg;
    const RollingResult r = RollQuick(s);
    fy.push_back(-r.mean_force_N.y());  // α > 0 ⇒ Fy < 0 (pavement/motion.hpp)
    fz = r.mean_force_N.z();
    fmt::print("  α = {:4.1f}°: cornering force {:7.1f} N ({:.2f} μFz), Mz {:+.2f} N·m\n", a,
               fy.back(), fy.back() / (0.7 * fz), r.mean_moment_z_Nm);
  }
  // Non-linear from 2° on: each later slope below the one before it and below the secant to 2°.
  // Below 2° the curve is linear within its noise: with the face contact (contact.hpp) the 1°
  // point sits 5 % under the line through 0 and 2° (436 vs 462 N/°), which the note reports.
  const double secant = fy[1] / angles_deg[1];
  double previous = secant;
  for (std::size_t k = 1; k < fy.size(); ++k) {
    EXPECT_GT(fy[k], fy[k - 1]);  // rising
    if (k < 2) continue;
    const double slope = (fy[k] - fy[k - 1]) / (angles_deg[k] - angles_deg[k - 1]);
    EXPECT_LT(slope, previous);
    previous = slope;
  }
  // Reference: the brush model's linear range at small α (Pacejka, "Tire and Vehicle Dynamics",
  // 2012, §3.2: F_y = C_α α); tolerance 15 % of the secant to 2° (the 1° point is 5 % under it).
  EXPECT_NEAR(fy[0] / angles_deg[0], secant, 0.15 * secant);
  EXPECT_LT(fy.back(), 1.02 * 0.7 * fz);  // Coulomb
  EXPECT_GT(fy.back(), 0.8 * 0.7 * fz);   // near saturation at 10°
}

TEST(RollingValidation, TurningRadiusAndPatchShapeUnderCornering) {
  if (tpn::testing::kSanitizedBuild) {
    GTEST_SKIP() << "6 s in Release; Rolling.SlipAngleGivesALateralForce* runs the same cornering "
                    "contact under the sanitizers";
  }
  // Fig 6.9: at α = 3.5° the lateral force falls and the longitudinal one rises with the turning
  // radius. tpn (left turn, α = +3.5° in pavement/motion.hpp's convention) shows the lateral
  // trend, but small: the turn slip over the patch scales with a/r′ ≈ 10⁻³ (Fy −1565.1 / −1561.2 /
  // −1560.0 N at 65 / 100 / 120 m, 0.3 %, against tens of per cent in the thesis). The
  // longitudinal one is below what the model resolves: Fx −38.21 / −38.23 / −38.21 N since the
  // rolling start spins (rolling.hpp, spinning_footprint; it rose by < 0.4 % before), so it is
  // printed, not asserted. With α = −3.5° (force towards the centre) the lateral trend reverses;
  // the thesis does not state its sign convention.
  std::vector<Eigen::Vector3d> force;
  for (double radius : {65.0, 100.0, 120.0}) {
    RollingSetup s;
    s.slip_angle_rad = 3.5 * kDeg;
    s.turning = pavement::MotionKind::kLeftTurn;
    s.turning_radius_m = radius;
    force.push_back(RollQuick(s).mean_force_N);
    fmt::print("  r′ = {:5.0f} m: Fx {:.2f} N, Fy {:.2f} N\n", radius, force.back().x(),
               force.back().y());
  }
  for (std::size_t k = 1; k < force.size(); ++k)
    EXPECT_LT(std::abs(force[k].y()), std::abs(force[k - 1].y()));  // lateral falls

  // Fig 6.11: under cornering the patch turns from an ellipse into a trapezoid — one shoulder
  // longer than the other. Measured on the interpolated outline: the patch's length on each side
  // of its own centre line (the middle of its lateral extent: under a slip angle the patch moves
  // sideways, at 6° by more than a quarter of its width).
  auto side_lengths = [](const PatchOutline& p) {
    double y_min = 1e9, y_max = -1e9;
    for (const auto& loop : p.loops_m) {
      for (const Eigen::Vector2d& q : loop) {
        y_min = std::min(y_min, q.y());
        y_max = std::max(y_max, q.y());
      }
    }
    const double centre = 0.5 * (y_min + y_max);
    double lo[2] = {1e9, 1e9}, hi[2] = {-1e9, -1e9};
    for (const auto& loop : p.loops_m) {
      for (const Eigen::Vector2d& q : loop) {
        const int side = q.y() > centre ? 0 : 1;
        if (std::abs(q.y() - centre) < 0.25 * p.width_m) continue;  // the shoulders only
        lo[side] = std::min(lo[side], q.x());
        hi[side] = std::max(hi[side], q.x());
      }
    }
    return std::array<double, 2>{hi[0] - lo[0], hi[1] - lo[1]};
  };
  RollingSetup straight;
  const auto l0 = side_lengths(RollQuick(straight).last_patch);
  RollingSetup cornering;
  cornering.slip_angle_rad = 6.0 * kDeg;
  const auto l6 = side_lengths(RollQuick(cornering).last_patch);
  fmt::print("shoulder lengths (mm): straight {:.1f} / {:.1f}, α = 6°: {:.1f} / {:.1f}\n",
             l0[0] * 1e3, l0[1] * 1e3, l6[0] * 1e3, l6[1] * 1e3);
  // Straight: symmetric within 5 % (the mesh is symmetric about y = 0). Cornering: the two
  // shoulders differ by more than 10 % (a trapezoid).
  EXPECT_NEAR(l0[0], l0[1], 0.05 * std::max(l0[0], l0[1]));
  EXPECT_GT(std::abs(l6[0] - l6[1]), 0.10 * std::max(l6[0], l6[1]));
}

}  // namespace
}  // namespace tpn::contact
