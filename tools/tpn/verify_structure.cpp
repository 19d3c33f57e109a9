// `tpn verify structure`: the shell element against published benchmarks and closed forms
// (structure/verification.hpp, the functions tests/verification/structure calls). Each
// refinement study compares its finest mesh with the reference at the tests' tolerance (2 % for
// the MacNeal–Harder set and the cantilever, issue 3; 1 % for the pressurised cylinder and the
// frequencies, issue 3) and draws the whole sequence in the report. quick runs the tests' meshes,
// standard one refinement more.
//
// Not included: the ring on an elastic foundation (tests/verification/structure/
// ring_on_foundation_test.cpp), whose reference is tpn's own reduced ring model rather than a
// published value or closed form.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <functional>
#include <numbers>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "structure/verification.hpp"
#include "verify_checks.hpp"

namespace tpn::cli::verify {
namespace {

using structure::StaticBenchmarkValue;

constexpr double kPi = std::numbers::pi;

// The test's mesh sequence, with one level more for the standard preset.
std::vector<int> Meshes(Preset preset, std::vector<int> quick, int standard_extra) {
  if (preset == Preset::kStandard) quick.push_back(standard_extra);
  return quick;
}

// One convergence series: the value on each mesh, the reference, and the finest mesh's row.
struct Series {
  std::string case_name, quantity, resolution_label, source;
  double reference = 0, tolerance_percent = 0;
  std::vector<double> resolution, value;
  std::vector<std::string> mesh;

  Series(std::string case_name_, std::string quantity_, std::string resolution_label_,
         std::string source_, double reference_, double tolerance_percent_)
      : case_name(std::move(case_name_)),
        quantity(std::move(quantity_)),
        resolution_label(std::move(resolution_label_)),
        source(std::move(source_)),
        reference(reference_),
        tolerance_percent(tolerance_percent_) {}

  void Add(double r, std::string m, double v) {
    resolution.push_back(r);
    mesh.push_back(std::move(m));
    value.push_back(v);
  }
  void AppendTo(CaseResult* out) const {
    out->rows.push_back(Check(case_name, fmt::format("{}, {}", quantity, mesh.back()), value.back(),
                              reference, source, Percent(value.back(), reference), "%",
                              tolerance_percent));
    std::vector<double> error;
    for (double v : value) error.push_back(std::abs(v / reference - 1.0));
    Refinement r = MakeRefinement(case_name, quantity, resolution_label, "|value / reference - 1|",
                                  resolution, std::move(error));
    // The reference can differ from the element's converged limit by a fraction of the
    // tolerance (tests/verification/structure/shell_benchmark_meshes.hpp), which bends the error
    // curve; the order is the mesh sequence's own.
    r.observed_order = RichardsonOrder(resolution, value);
    r.order_method =
        "observed order from the three finest meshes' values (Richardson, Roache 1998)";
    out->refinements.push_back(std::move(r));
  }
};

CaseResult PatchRows() {
  // MacNeal & Harder's patch: the element must reproduce a constant state to round-off; the
  // tests accept 1e-8 of the largest DOF.
  using structure::PatchState;
  CaseResult out;
  for (const auto& [state, name] :
       {std::pair{PatchState::kMembrane, "constant membrane strain"},
        std::pair{PatchState::kBending, "constant curvature"},
        std::pair{PatchState::kMembraneAndBending, "strain + curvature, B != 0"}}) {
    for (const bool rotated : {false, true}) {
      const double e = structure::PatchTestError(state, rotated);
      out.rows.push_back(Check("patch test",
                               fmt::format("{}, {}: max DOF error / max DOF", name,
                                           rotated ? "rotated in space" : "xy plane"),
                               e, 0.0, "exact field, MacNeal & Harder 1985 Fig. 2", e, "", 1e-8,
                               Bound::kUpper));
    }
  }
  return out;
}

// A MacNeal–Harder displacement on a mesh sequence; a solve with a residual above 1e-8 or a
// negative pivot (an unsupported structure) fails the row through a NaN value.
template <typename Solve>
CaseResult StaticSeries(Series s, const std::vector<int>& meshes, Solve solve,
                        const std::function<std::string(int)>& mesh_name,
                        const std::function<double(int)>& resolution) {
  for (int n : meshes) {
    const StaticBenchmarkValue v = solve(n);
    const bool healthy = v.relative_residual < 1e-8 && v.negative_pivots == 0;
    s.Add(resolution(n), mesh_name(n), healthy ? v.value : std::nan(""));
  }
  CaseResult out;
  s.AppendTo(&out);
  return out;
}

std::string Square(int n) {
  return fmt::format("{}x{}", n, n);
}
double Itself(int n) {
  return n;
}

CaseResult ScordelisLoRows(Preset p) {
  return StaticSeries(
      {"Scordelis-Lo roof", "midside vertical displacement", "quads per side",
       "0.3024, MacNeal & Harder 1985 test 6", 0.3024, 2.0},
      Meshes(p, {4, 8, 16, 24}, 32),
      [](int n) { return structure::ScordelisLoMidsideDeflection(n); }, Square, Itself);
}

CaseResult PinchedCylinderRows(Preset p) {
  return StaticSeries(
      {"pinched cylinder", "radial displacement under the load", "quads per side",
       "1.8248e-5, Flugge's series via MacNeal & Harder 1985 test 8", 1.8248e-5, 2.0},
      Meshes(p, {4, 8, 16, 32}, 64), structure::PinchedCylinderDeflection, Square, Itself);
}

CaseResult PinchedHemisphereRows(Preset p) {
  return StaticSeries({"pinched hemisphere", "radial displacement at the load", "quads per side",
                       "0.094, MacNeal & Harder 1985 test 9", 0.094, 2.0},
                      Meshes(p, {8, 16, 24, 32}, 48), structure::PinchedHemisphereDeflection,
                      Square, Itself);
}

CaseResult TwistedBeamRows(Preset p) {
  CaseResult out;
  using structure::TwistedBeamLoad;
  for (const auto& [load, name, reference] :
       {std::tuple{TwistedBeamLoad::kInPlane, "in-plane tip load", 5.424e-3},
        std::tuple{TwistedBeamLoad::kOutOfPlane, "out-of-plane tip load", 1.754e-3}}) {
    const TwistedBeamLoad l = load;
    const CaseResult one = StaticSeries(
        {"twisted beam", fmt::format("{}: tip displacement", name), "quads across the width",
         "beam theory via MacNeal & Harder 1985 test 5", reference, 2.0},
        Meshes(p, {1, 2, 4}, 8), [l](int k) { return structure::TwistedBeamTipDisplacement(k, l); },
        [](int k) { return fmt::format("{}x{}", 2 * k, 12 * k); }, [](int k) { return 2.0 * k; });
    out.rows.insert(out.rows.end(), one.rows.begin(), one.rows.end());
    out.refinements.insert(out.refinements.end(), one.refinements.begin(), one.refinements.end());
  }
  return out;
}

CaseResult EndMomentRows(Preset p) {
  // Sze, Liu & Lo 2004, problem 1: M = λ·2πEI/L rolls the strip into an arc of angle θ = 2πλ, tip
  // at u = L(sin θ/θ − 1), w = L(1 − cos θ)/θ (2 % on the finest mesh). At λ = 0.5 the chord
  // polygon of the half circle ends at u = −L exactly on every mesh: compared to 1e-6 L, no study.
  const structure::EndMomentStrip strip;
  const double length = strip.length;
  const char* source = "arc of angle 2 pi lambda, Sze, Liu & Lo 2004 problem 1";
  CaseResult out;
  for (const double lambda : {0.25, 0.5}) {
    const double theta = 2 * kPi * lambda;
    Series u{"end-moment cantilever",
             fmt::format("tip u, lambda = {}", lambda),
             "elements along the strip",
             source,
             length * (std::sin(theta) / theta - 1),
             2.0};
    Series w{"end-moment cantilever",
             fmt::format("tip w, lambda = {}", lambda),
             "elements along the strip",
             source,
             length * (1 - std::cos(theta)) / theta,
             2.0};
    for (int elements : Meshes(p, {4, 8, 16}, 32)) {
      const structure::EndMomentTip tip = structure::CantileverEndMomentTip(
          strip, elements, lambda, static_cast<int>(std::ceil(16 * lambda)));
      u.Add(elements, fmt::format("{}x1", elements), tip.u);
      w.Add(elements, fmt::format("{}x1", elements), tip.w);
    }
    if (lambda == 0.5) {
      double worst = 0;
      for (double v : u.value) worst = std::max(worst, std::abs(v - u.reference) / length);
      out.rows.push_back(Check(u.case_name, "tip u, lambda = 0.5, every mesh: max |u + L| / L",
                               worst, 0.0, "u = -L, the half circle's chord polygon", worst, "",
                               1e-6, Bound::kUpper));
    } else {
      u.AppendTo(&out);
    }
    w.AppendTo(&out);
  }
  return out;
}

CaseResult PressurisedCylinderRows(Preset p) {
  // Membrane theory (Timoshenko & Woinowsky-Krieger 1959 ch. 15; Roark 7th ed. Table 13.1 case 1):
  // N_θθ = pR; Δr = pR²/(Et) open, × (1 − ν/2) closed; N_xx = 0 open, pR/2 closed (to 1 % of pR).
  const structure::PressurisedCylinder c;
  const double hoop = c.pressure_Pa * c.radius_m;
  CaseResult out;
  for (const bool closed : {false, true}) {
    const std::string ends = closed ? "closed ends" : "open ends";
    const double growth = c.pressure_Pa * c.radius_m * c.radius_m / (c.E_Pa * c.thickness_m) *
                          (closed ? 1 - 0.5 * c.nu : 1.0);
    const char* source = "membrane theory, Roark 7th ed. Table 13.1 case 1";
    Series h{"pressurised cylinder",
             fmt::format("{}: hoop N_tt (N/m)", ends),
             "quads per quarter circle",
             fmt::format("pR, {}", source),
             hoop,
             1.0};
    Series g{"pressurised cylinder",
             fmt::format("{}: radial growth (m)", ends),
             "quads per quarter circle",
             fmt::format("pR^2/(Et){}, {}", closed ? " (1 - nu/2)" : "", source),
             growth,
             1.0};
    double axial = 0;
    for (int n : Meshes(p, {4, 8, 16, 32}, 64)) {
      const structure::PressurisedCylinderResult r =
          structure::SolvePressurisedCylinder(c, n, closed);
      const bool healthy = r.relative_residual < 1e-8;
      h.Add(n, fmt::format("4x{}", n), healthy ? r.hoop_N_m : std::nan(""));
      g.Add(n, fmt::format("4x{}", n), healthy ? r.radial_growth_m : std::nan(""));
      axial = r.axial_N_m;
    }
    h.AppendTo(&out);
    g.AppendTo(&out);
    const double axial_reference = closed ? 0.5 * hoop : 0.0;
    out.rows.push_back(Check("pressurised cylinder",
                             fmt::format("{}: axial N_xx (N/m), {}", ends, h.mesh.back()), axial,
                             axial_reference, fmt::format("{}, {}", closed ? "pR/2" : "0", source),
                             100.0 * (axial - axial_reference) / hoop, "% of pR", 1.0));
  }
  return out;
}

// The four lowest modes of a square plate on a mesh sequence against Navier's ω_mn.
CaseResult PlateRows(const structure::SquarePlate& plate, const std::vector<int>& meshes,
                     const std::string& case_name, const std::string& prefix, const char* source) {
  const double h = plate.thickness_m, a = plate.side_m, rho_h = plate.density_kg_m3 * h;
  const double d = plate.E_Pa * h * h * h / (12 * (1 - plate.nu * plate.nu));
  const auto navier_Hz = [&](int m, int n) {
    const double k2 = std::pow(m * kPi / a, 2) + std::pow(n * kPi / a, 2);
    return std::sqrt((d * k2 * k2 + plate.tension_N_m * k2) / rho_h) / (2 * kPi);
  };
  const int modes[4][2] = {{1, 1}, {1, 2}, {2, 1}, {2, 2}};
  std::vector<Series> series;
  for (const auto& mn : modes) {
    series.push_back({case_name, fmt::format("{}mode ({},{}) (Hz)", prefix, mn[0], mn[1]),
                      "quads per side", source, navier_Hz(mn[0], mn[1]), 1.0});
  }
  for (int n : meshes) {
    const std::vector<double> f = structure::SquarePlateFrequencies(plate, n, 6);
    for (std::size_t k = 0; k < 4; ++k) series[k].Add(n, fmt::format("{}x{}", n, n), f[k]);
  }
  CaseResult out;
  for (const Series& s : series) s.AppendTo(&out);
  return out;
}

CaseResult PlateFrequencyRows(Preset p) {
  return PlateRows({}, Meshes(p, {6, 12, 24, 48}, 96), "simply supported plate", "",
                   "Navier, Leissa 1969 (NASA SP-160) ch. 4");
}

CaseResult TensionedPlateRows(Preset p) {
  // N0 = 1 kN/m on a 1 mm plate: the membrane term is 2.6× the bending term for (1,1) and 0.65×
  // for (2,2). Then the same plate 10× thinner, whose frequencies approach the membrane's
  // f = ½ √(N0/(ρh)) √((m/a)² + (n/a)²) (bending adds ≤ 0.08 %), on the finest mesh only.
  structure::SquarePlate plate;
  plate.thickness_m = 0.001;
  plate.tension_N_m = 1000.0;
  const std::vector<int> meshes = Meshes(p, {6, 12, 24, 48}, 96);
  CaseResult out = PlateRows(plate, meshes, "tensioned plate", "N0 = 1 kN/m, ",
                             "Navier with in-plane tension, Leissa 1969 ch. 10");
  plate.thickness_m = 1e-4;
  const std::vector<double> f = structure::SquarePlateFrequencies(plate, meshes.back(), 6);
  const int modes[4][2] = {{1, 1}, {1, 2}, {2, 1}, {2, 2}};
  for (std::size_t k = 0; k < 4; ++k) {
    const double reference = 0.5 * std::sqrt(plate.tension_N_m / (plate.density_kg_m3 * 1e-4)) *
                             std::hypot(modes[k][0] / plate.side_m, modes[k][1] / plate.side_m);
    out.rows.push_back(Check("tensioned membrane",
                             fmt::format("h = 0.1 mm, mode ({},{}) (Hz), {}x{}", modes[k][0],
                                         modes[k][1], meshes.back(), meshes.back()),
                             f[k], reference, "tensioned membrane, Leissa 1969 ch. 10",
                             Percent(f[k], reference), "%", 1.0));
  }
  return out;
}

CaseResult RingRows(Preset p) {
  // Inextensional thin ring (Hoppe 1871; Blevins, Formulas for Natural Frequency and Mode Shape,
  // ch. 9): ω_n² = EI n²(n² − 1)² / (ρA R⁴ (n² + 1)); the mean of each sin/cos pair, 1 %.
  const structure::FreeRing ring;
  const double ei = ring.E_Pa * ring.width_m * std::pow(ring.thickness_m, 3) / 12;
  const double rho_a = ring.density_kg_m3 * ring.width_m * ring.thickness_m;
  std::vector<Series> series;
  for (int n : {2, 3, 4}) {
    const double n2 = n * n;
    const double omega =
        std::sqrt(ei * n2 * (n2 - 1) * (n2 - 1) / (rho_a * std::pow(ring.radius_m, 4) * (n2 + 1)));
    series.push_back({"free ring", fmt::format("in-plane n = {} (Hz)", n), "quads around the ring",
                      "inextensional ring, Hoppe 1871 (Blevins ch. 9)", omega / (2 * kPi), 1.0});
  }
  for (int nc : Meshes(p, {24, 48, 96, 192}, 384)) {
    const structure::FreeRingModes m = structure::FreeRingInPlaneModes(ring, nc, 2);
    for (std::size_t k = 0; k < 3; ++k) {
      const int n = static_cast<int>(k) + 2;
      const auto found = m.in_plane_found_Hz.find(n);
      const bool pair = found != m.in_plane_found_Hz.end() && found->second.size() == 2;
      // A mode lost to the classification (no clean sin/cos pair) fails the row.
      series[k].Add(nc, fmt::format("{}x2", nc), pair ? m.in_plane_Hz.at(n) : std::nan(""));
    }
  }
  CaseResult out;
  for (const Series& s : series) s.AppendTo(&out);
  return out;
}

}  // namespace

std::vector<VerifyCase> StructureCases(Preset p) {
  const bool q = p == Preset::kQuick;
  return {
      {"patch", "MacNeal-Harder patch test: membrane, bending, coupled; plane and rotated",
       PatchRows},
      {"scordelis-lo", fmt::format("Scordelis-Lo roof, 4x4 to {0}x{0}", q ? 24 : 32),
       [p] { return ScordelisLoRows(p); }},
      {"pinched-cylinder", fmt::format("pinched cylinder, 4x4 to {0}x{0}", q ? 32 : 64),
       [p] { return PinchedCylinderRows(p); }},
      {"pinched-hemisphere", fmt::format("pinched hemisphere, 8x8 to {0}x{0}", q ? 32 : 48),
       [p] { return PinchedHemisphereRows(p); }},
      {"twisted-beam", fmt::format("twisted beam, 2x12 to {}x{}", q ? 8 : 16, q ? 48 : 96),
       [p] { return TwistedBeamRows(p); }},
      {"end-moment",
       fmt::format("cantilever rolled up by an end moment, 4 to {} elements", q ? 16 : 32),
       [p] { return EndMomentRows(p); }},
      {"pressurised-cylinder",
       fmt::format("pressurised cylinder, open and closed ends, 4x4 to 4x{}", q ? 32 : 64),
       [p] { return PressurisedCylinderRows(p); }},
      {"plate-frequencies",
       fmt::format("simply supported plate frequencies, 6x6 to {0}x{0}", q ? 48 : 96),
       [p] { return PlateFrequencyRows(p); }},
      {"tensioned-plate",
       fmt::format("tensioned plate and membrane frequencies, 6x6 to {0}x{0}", q ? 48 : 96),
       [p] { return TensionedPlateRows(p); }},
      {"ring-frequencies", fmt::format("free ring frequencies, 24x2 to {}x2", q ? 192 : 384),
       [p] { return RingRows(p); }},
  };
}

}  // namespace tpn::cli::verify
