// `tpn verify contact`: the contact module against answers known without it
// (contact/verification.hpp, the functions tests/unit/contact and
// tests/verification/rolling_test.cpp call): the penalty and Coulomb laws on one node, the patch
// tracer on exact gap fields, and the rolling tire's conservation laws and Coulomb bounds.
//
// The rolling and footprint cases use the tire of --tire-case (the quick case of the source tree
// by default: 24 stations, so each run takes a few seconds) whatever the preset — their
// tolerances are the quick mesh's (tests/verification/rolling_test.cpp). The preset does not
// change this suite.
#include <fmt/format.h>

#include <cmath>
#include <filesystem>
#include <memory>
#include <numbers>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "contact/footprint.hpp"
#include "contact/rolling.hpp"
#include "contact/verification.hpp"
#include "core/case.hpp"
#include "pavement/surface.hpp"
#include "structure/tire_structure.hpp"
#include "verify_checks.hpp"

namespace tpn::cli::verify {
namespace {

constexpr const char* kCoulomb = "Coulomb: |t| <= mu p (Eq 3.29, 5.2)";

// The tire of the case file: the file read by Load (a case's `prepare`, before anything runs),
// the tire built on first use (the first case that needs it is timed with it).
class TireSource {
 public:
  explicit TireSource(std::filesystem::path file) : file_(std::move(file)) {}
  void Load() {
    if (!case_) case_ = core::LoadCase(file_);
  }
  const structure::TireStructure& Get() {
    Load();
    if (!tire_) tire_ = structure::BuildTireStructure(*case_);
    return *tire_;
  }

 private:
  std::filesystem::path file_;
  std::optional<core::Case> case_;
  std::optional<structure::TireStructure> tire_;
};

CaseResult SlidingNodeRows() {
  // One node pressed 1 mm into the road and slid along it (contact.hpp: penalty λ = ε_N·max(−g, 0);
  // elastic-stick return map, Wriggers, Computational Contact Mechanics, 2006, §5.2 and §10.3).
  // The references follow from the problem's figures alone; the tests accept round-off (1e-9 N,
  // 1e-15 m).
  const contact::SlidingNode p;
  const contact::SlidingNodeRun r = contact::SlideOneNode(p);
  const double lambda_Pa = p.normal_stiffness_Pa_m * p.penetration_m;
  const double capacity_N = p.friction * lambda_Pa * p.area_m2;  // μλA
  const double anchor_m = p.slip_slide_m - p.friction * lambda_Pa / p.tangential_stiffness_Pa_m;
  const char* penalty = "lambda A = eps_N delta A (contact.hpp)";
  const char* stick = "-eps_T A xi, elastic stick (Wriggers 2006 5.2)";
  const auto row = [](std::string quantity, double computed, double reference, const char* source,
                      const char* unit, double tolerance) {
    return Check("sliding node", std::move(quantity), computed, reference, source,
                 computed - reference, unit, tolerance);
  };
  return {
      {row("landed: normal force (N)", r.landed.force(2), lambda_Pa * p.area_m2, penalty, "N",
           1e-9),
       row(fmt::format("slid {:g} mm: F_x, sticks (N)", 1e3 * p.stick_slide_m), r.stick.force(0),
           -p.tangential_stiffness_Pa_m * p.area_m2 * p.stick_slide_m, stick, "N", 1e-9),
       row(fmt::format("slid {:g} mm: F_x, slips (N)", 1e3 * p.slip_slide_m), r.slip.force(0),
           -capacity_N, "-mu lambda A, Coulomb slip (Eq 5.2)", "N", 1e-9),
       row("slip path after the slip (m)", r.slip.history[0].slip_m, anchor_m,
           "slide - mu lambda / eps_T (return map)", "m", 1e-15),
       row(fmt::format("back to {:g} mm: F_x, sticks again (N)", 1e3 * p.return_slide_m),
           r.back.force(0),
           -p.tangential_stiffness_Pa_m * p.area_m2 * (p.return_slide_m - anchor_m), stick, "N",
           1e-9),
       row("mu = 0: F_x (N)", r.frictionless.force(0), 0.0, "no friction, no tangential force", "N",
           1e-12)},
      {}};
}

CaseResult PatchOutlineRows() {
  // patch.hpp's edge rules are exact for their surfaces: the extents of the tangentially left
  // ellipse on its axes (√g rule) and the rigid cylinder's cut (quadratic through three nodes),
  // to round-off (1e-12 m, the tests'); the ellipse's area is a chord polygon, within 3 % of πab
  // on the default grid (5 nodes along the short semi-axis). (No refinement study: off the axes
  // the gap is not quadratic along the grid lines, and the area error falls unevenly as the grid
  // lines move across the edge — 0.23, 0.23, 0.04, 0.03 % at 1, 1/2, 1/4, 1/8 of the spacing.)
  const contact::EllipticPatch e;
  const contact::PatchOutline p = contact::TracePatch(contact::EllipticPatchGrid(e));
  const double a = e.semi_length_m, b = e.semi_width_m, area = std::numbers::pi * a * b;
  const contact::CylinderCut cut;
  const contact::PatchOutline c = contact::TracePatch(contact::CylinderCutGrid(cut));
  const double half = std::sqrt(2 * cut.radius_m * cut.depth_m);
  CaseResult out;
  out.rows = {
      Check("patch outline", "ellipse: length (m)", p.length_m, 2 * a,
            "2a, exact for a tangential departure", p.length_m - 2 * a, "m", 1e-12),
      Check("patch outline", "ellipse: width (m)", p.width_m, 2 * b,
            "2b, exact for a tangential departure", p.width_m - 2 * b, "m", 1e-12),
      Check("patch outline", "ellipse: area (m2), 25 x 9 mm grid", p.area_m2, area, "pi a b",
            Percent(p.area_m2, area), "%", 3.0),
      Check("patch outline", "rigid cylinder cut: length (m)", c.length_m, 2 * half,
            "2 sqrt(2 R delta), exact for a quadratic gap", c.length_m - 2 * half, "m", 1e-12)};
  return out;
}

CaseResult FootprintRows(const std::shared_ptr<TireSource>& tire) {
  // The static footprint at 3000 N, μ = 0.7 on the smooth road: load control to the 0.5 %;
  // no traction above μ times the pressure (Coulomb), so none above μ·peak; a membrane tire's
  // patch carries about its inflation pressure on average, between p and 2p
  // (tests/validation/footprint_test.cpp, on the standard mesh there).
  const structure::TireStructure& t = tire->Get();
  contact::FootprintOptions options;
  const double load_N = 3000.0, mu = options.contact.friction;
  const contact::FootprintRun run =
      contact::SolveFootprints(t, pavement::Surface::Smooth(), {load_N}, options);
  const contact::Footprint& f = run.footprints.front();
  const double mean_ratio = f.mean_pressure_Pa / t.inflation_Pa;
  return {{Check("static footprint", "F_z at W = 3000 N (N)", f.load_N, load_N,
                 "load control (contact/footprint.hpp)", Percent(f.load_N, load_N), "%", 0.5),
           Check("static footprint", "peak |t_x| / (mu peak p)",
                 f.peak_longitudinal_Pa / (mu * f.peak_pressure_Pa), 1.0, kCoulomb,
                 f.peak_longitudinal_Pa / (mu * f.peak_pressure_Pa) - 1.0, "", 1e-9, Bound::kUpper),
           Check("static footprint", "peak |t_y| / (mu peak p)",
                 f.peak_lateral_Pa / (mu * f.peak_pressure_Pa), 1.0, kCoulomb,
                 f.peak_lateral_Pa / (mu * f.peak_pressure_Pa) - 1.0, "", 1e-9, Bound::kUpper),
           Check("static footprint", "mean patch pressure / inflation", mean_ratio, 1.5,
                 "between p and 2p for a membrane tire", mean_ratio - 1.5, "", 0.5)},
          {}};
}

contact::RollingResult RollOnSmoothRoad(const std::shared_ptr<TireSource>& tire,
                                        const contact::RollingSetup& setup, double friction,
                                        double revolutions, double settle) {
  return contact::Roll(tire->Get(), pavement::Surface::Smooth(), setup,
                       contact::RollingVerificationOptions(friction, revolutions, settle));
}

CaseResult FrictionlessRows(const std::shared_ptr<TireSource>& tire) {
  // 70 km/h, 3000 N, free hub, μ = 0, undamped, one revolution from the footprint: nothing
  // dissipates, so the integrator's energy balance must close (issue 4: drift < 1 %); without
  // friction no mean tangential force (2 % of W for F_x, the quick tread's impacts; F_y ≈ 0 by
  // symmetry, 1e-6 W); load control keeps the mean F_z at W within 3 %.
  const contact::RollingSetup setup;
  const contact::RollingResult r = RollOnSmoothRoad(tire, setup, 0.0, 1.0, 0.0);
  const double w = setup.load_N;
  const Eigen::Vector3d& f = r.mean_force_N;
  return {{Check("frictionless rolling", "max energy balance error / energy",
                 r.dynamics.max_balance_error, 0.0,
                 "energy conservation: E_kin + E_strain - W_ext (explicit_dynamics.hpp)",
                 100.0 * r.dynamics.max_balance_error, "%", 1.0, Bound::kUpper),
           Check("frictionless rolling", "|mean F_x| / W", std::abs(f.x()) / w, 0.0,
                 "no friction, no mean tangential force", 100.0 * std::abs(f.x()) / w, "%", 2.0,
                 Bound::kUpper),
           Check("frictionless rolling", "|mean F_y| / W", std::abs(f.y()) / w, 0.0,
                 "no friction, symmetric tire: no lateral force", 100.0 * std::abs(f.y()) / w, "%",
                 1e-4, Bound::kUpper),
           Check("frictionless rolling", "mean F_z (N)", f.z(), w,
                 "load control: mean F_z = W (contact/rolling.hpp)", Percent(f.z(), w), "%", 3.0)},
          {}};
}

CaseResult FreeRollingRows(const std::shared_ptr<TireSource>& tire) {
  // μ = 0.7, free hub under zero torque, 0.5 revolution settled and 0.5 recorded: free rolling
  // has no longitudinal force (Eq 5.6, S = 0; 2 % of W, the quick tread's impacts), a stationary
  // patch (F_z averaged per element-passing period steady within 5 % on the quick mesh), and an
  // effective radius between the loaded and the unloaded one, R − δ < r_e < R (Pacejka, Tire and
  // Vehicle Dynamics, 2012, §7.2) — the row compares r_e with the middle, ± δ/2.
  const contact::RollingSetup setup;
  const contact::RollingResult r = RollOnSmoothRoad(tire, setup, 0.7, 0.5, 0.5);
  const double w = setup.load_N;
  const double outer_m = -r.footprint.first_touch_height_m;
  const double delta_m = r.footprint.footprints.front().deflection_m;
  const double middle_m = outer_m - 0.5 * delta_m;
  return {{Check("free rolling", "|mean F_x| / W", std::abs(r.mean_force_N.x()) / w, 0.0,
                 "zero hub torque: no longitudinal force (Eq 5.6, S = 0)",
                 100.0 * std::abs(r.mean_force_N.x()) / w, "%", 2.0, Bound::kUpper),
           Check("free rolling", "F_z swing per element-passing period / F_z",
                 r.fz_smoothed_fluctuation, 0.0, "steady rolling: a stationary patch",
                 100.0 * r.fz_smoothed_fluctuation, "%", 5.0, Bound::kUpper),
           Check("free rolling", "effective radius r_e (m)", r.effective_radius_m, middle_m,
                 fmt::format("R - delta < r_e < R: R = {:.4f} m, delta = {:.1f} mm (Pacejka 2012)",
                             outer_m, 1e3 * delta_m),
                 1e3 * (r.effective_radius_m - middle_m), "mm", 0.5e3 * delta_m)},
          {}};
}

CaseResult SlipRows(const std::shared_ptr<TireSource>& tire) {
  // Braking (S = 0.1) pushes the tire back, driving (S = −0.1) forward (thesis §5.3, Fig 5.6: the
  // sign changes through free rolling), by at least 5 % of W; neither above μ F_z (Coulomb; 5 %
  // slack for the mean over a fluctuating F_z).
  CaseResult out;
  for (const double slip : {0.1, -0.1}) {
    contact::RollingSetup setup;
    setup.slip_ratio = slip;
    const contact::RollingResult r = RollOnSmoothRoad(tire, setup, 0.7, 0.5, 0.5);
    const double fx = r.mean_force_N.x(), w = setup.load_N;
    // The force along its expected direction: backwards when braking, forwards when driving.
    const double along = slip > 0 ? -fx / w : fx / w;
    const std::string name =
        slip > 0 ? "braking, S = 0.1: -mean F_x / W" : "driving, S = -0.1: mean F_x / W";
    out.rows.push_back(Check("slip", name, along, 0.0,
                             slip > 0 ? "S > 0 pushes the tire back (thesis 5.3, Fig 5.6)"
                                      : "S < 0 pushes the tire forward (thesis 5.3, Fig 5.6)",
                             100.0 * along, "%", 5.0, Bound::kAtLeast));
    const double coulomb = std::abs(fx) / (0.7 * r.mean_force_N.z());
    out.rows.push_back(
        Check("slip", fmt::format("{}: |mean F_x| / (mu mean F_z)", name.substr(0, name.find(':'))),
              coulomb, 1.0, kCoulomb, coulomb - 1.0, "", 0.05, Bound::kUpper));
  }
  return out;
}

CaseResult SlipAngleRows(const std::shared_ptr<TireSource>& tire) {
  // α = 3°: the road drags the tread to −y (pavement/motion.hpp), a substantial share of μ F_z
  // (Fig 6.7: near the peak above 3.5°; at least 10 % of W), bounded by Coulomb (5 % slack).
  contact::RollingSetup setup;
  setup.slip_angle_rad = 3.0 * std::numbers::pi / 180;
  const contact::RollingResult r = RollOnSmoothRoad(tire, setup, 0.7, 0.5, 0.5);
  const double fy = r.mean_force_N.y(), w = setup.load_N;
  const double coulomb = std::abs(fy) / (0.7 * r.mean_force_N.z());
  return {{Check("slip angle", "alpha = 3 deg: -mean F_y / W", -fy / w, 0.0,
                 "alpha > 0 drags the tread to -y (thesis Fig 6.7)", -100.0 * fy / w, "%", 10.0,
                 Bound::kAtLeast),
           Check("slip angle", "alpha = 3 deg: |mean F_y| / (mu mean F_z)", coulomb, 1.0, kCoulomb,
                 coulomb - 1.0, "", 0.05, Bound::kUpper)},
          {}};
}

}  // namespace

// The preset does not change this suite (file comment).
std::vector<VerifyCase> ContactCases(Preset /*preset*/, const std::filesystem::path& tire_case) {
  const auto tire = std::make_shared<TireSource>(tire_case);
  const std::string name = tire_case.filename().string();
  const auto load = [tire] { tire->Load(); };  // a missing or bad case file stops the command
  return {
      {"sliding-node", "one node pressed into the road and slid: penalty and Coulomb laws",
       SlidingNodeRows},
      {"patch-outline", "patch tracer on an ellipse and a rigid cylinder's cut", PatchOutlineRows},
      {"footprint", fmt::format("static footprint at 3000 N, the tire of {}", name),
       [tire] { return FootprintRows(tire); }, load},
      {"frictionless-rolling", "one revolution without friction or damping, 70 km/h, 3000 N",
       [tire] { return FrictionlessRows(tire); }, load},
      {"free-rolling", "free rolling, mu = 0.7, 0.5 + 0.5 revolution",
       [tire] { return FreeRollingRows(tire); }, load},
      {"slip", "braking and driving slip S = +-0.1, 0.5 + 0.5 revolution each",
       [tire] { return SlipRows(tire); }, load},
      {"slip-angle", "slip angle 3 deg, 0.5 + 0.5 revolution",
       [tire] { return SlipAngleRows(tire); }, load},
  };
}

}  // namespace tpn::cli::verify
