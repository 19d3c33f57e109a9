// The air solver's radiation to its exterior: the sponge's echo of Tam's pulse, and a monopole
// above the rigid pavement against the direct + image-source solution (DESIGN.md §6).
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "fluid/verification_radiation.hpp"

namespace tpn::fluid {
namespace {

void PrintSponge(const SpongeCase& c, const SpongeResult& r) {
  fmt::print(
      "{:8.3f} {:9.0f} {:6.2f} {:6.1f} | {:9.3e} {:9.3e} {:9.3e} {:8.4f} {:7.1f} | {:8.4f} "
      "{:7.1f} | {:7} {:5} {:6.2f}\n",
      c.sponge_thickness_m, c.sponge_rate_1_s, c.growth, c.cells_per_wavelength,
      r.incident_analytic_Pa, r.incident_Pa, r.returned_Pa, r.ratio, r.ratio_dB, r.ratio_no_sponge,
      r.ratio_no_sponge_dB, r.cells, r.steps, r.seconds);
}

void PrintSpongeHeader() {
  fmt::print(
      "{:>8} {:>9} {:>6} {:>6} | {:>9} {:>9} {:>9} {:>8} {:>7} | {:>8} {:>7} | {:>7} {:>5} "
      "{:>6}\n",
      "L (m)", "rate 1/s", "growth", "ppw", "inc anal", "incident", "returned", "ratio", "dB",
      "no spng", "dB", "cells", "steps", "s");
}

TEST(SpongeRadiation, PulseLeavingTheDomainReturnsBelowThreePercent) {
  // Issue: a pulse leaving the domain returns with ≤ 3 % (−30 dB) of its amplitude. Tam pulse
  // b = 30 mm (λ = 0.16 m) at 10 cells per wavelength, interior 0.3 m, receiver at 0.15 m on the
  // diagonal; sponge 0.3 m (≈ 2 λ), cells growing by 5 %, automatic rate 5c/L.
  const SpongeCase c;
  const SpongeResult r = RunSpongeAbsorption(c);
  PrintSpongeHeader();
  PrintSponge(c, r);
  // The direct passage matches the analytic peak within 5 %: the receiver's trilinear
  // interpolation between cell centres loses up to (kh)²/8 ≈ 5 % of a peak at kh = 2π/10.
  EXPECT_NEAR(r.incident_Pa, r.incident_analytic_Pa, 0.05 * r.incident_analytic_Pa);
  EXPECT_LE(r.ratio, 0.03);  // issue: −30 dB
  // The open face alone reflects several times more: the sponge is what absorbs.
  EXPECT_GT(r.ratio_no_sponge, 3.0 * r.ratio);
}

TEST(SpongeRadiation, DISABLED_DesignSweep) {
  // The table that chose SpongeCase's defaults (run with --gtest_also_run_disabled_tests).
  PrintSpongeHeader();
  struct Setting {
    double thickness_m, rate_factor, growth, ppw;
  };
  for (const Setting& s :
       {Setting{0.3, 5, 1.0, 10}, Setting{0.3, 10, 1.0, 10}, Setting{0.16, 5, 1.1, 10},
        Setting{0.3, 5, 1.1, 10}, Setting{0.5, 5, 1.1, 10}, Setting{0.3, 20, 1.1, 10},
        Setting{0.3, 5, 1.2, 10}, Setting{0.3, 5, 1.05, 10}, Setting{0.3, 10, 1.05, 10},
        Setting{0.3, 5, 1.1, 12}, Setting{0.3, 5, 1.05, 12}}) {
    SpongeCase c;
    c.sponge_thickness_m = s.thickness_m;
    c.sponge_rate_1_s = s.rate_factor * c.air.SoundSpeed_m_s() / s.thickness_m;
    c.growth = s.growth;
    c.cells_per_wavelength = s.ppw;
    PrintSponge(c, RunSpongeAbsorption(c));
    std::fflush(stdout);
  }
}

void PrintMonopole(const char* title, const GroundMonopoleResult& r) {
  fmt::print(
      "{}: h = {:.1f} mm, {} cells, {} steps, {:.2f} s\n{:>4} {:>7} {:>10} {:>10} {:>10} "
      "{:>8} {:>9}\n",
      title, 1e3 * r.spacing_m, r.cells, r.steps, r.seconds, "rcv", "f (Hz)", "computed",
      "analytic", "free fld", "dL (dB)", "dphi (rad)");
  for (const auto& t : r.tones)
    fmt::print("{:4} {:7.0f} {:10.4f} {:10.4f} {:10.4f} {:+8.2f} {:+9.3f}\n", t.receiver,
               t.frequency_Hz, t.computed_Pa, t.analytic_Pa, t.free_field_Pa, t.level_difference_dB,
               t.phase_difference_rad);
}

TEST(MonopoleRadiation, InterferenceAboveRigidGroundWithinOneDecibel) {
  // Issue: the interference pattern (direct + image source) within 1 dB at three receiver
  // positions. Reference: P = iωρ0 Q0 e^{−(kw)²/2} Σ e^{−ikr_n}/(4πr_n) (DESIGN.md §6) for the
  // source at 0.1 m and its image at −0.1 m; tones 500, 1000, 1600, 2500 Hz; receivers 100 mm
  // high at 0.15, 0.2, 0.25 m; quick size (8 cells per wavelength at 2500 Hz).
  const GroundMonopoleResult r = RunGroundMonopole(GroundMonopoleCase{});
  PrintMonopole("monopole above the rigid ground (kWall)", r);
  for (const auto& t : r.tones)
    EXPECT_LE(std::abs(t.level_difference_dB), 1.0)
        << "receiver " << t.receiver << " at " << t.frequency_Hz << " Hz";
}

TEST(MonopoleRadiation, DISABLED_StandardSizeAboveRigidGround) {
  // `--preset standard`'s size (14 cells per wavelength at 2500 Hz), the same 1 dB.
  GroundMonopoleCase c;
  c.size = VerificationSize::kStandard;
  const GroundMonopoleResult r = RunGroundMonopole(c);
  PrintMonopole("monopole above the rigid ground, standard size", r);
  EXPECT_LE(r.max_abs_level_difference_dB, 1.0);
}

TEST(MonopoleRadiation, RemovingTheGroundChangesTheLevelAsTheImageSourcePredicts) {
  // The image source is real: with the ground replaced by a sponge the computed level follows
  // the free field (1 dB), and it differs from the level above the ground where the analytic
  // interference makes them differ by more than 3 dB.
  GroundMonopoleCase c;
  const GroundMonopoleResult with = RunGroundMonopole(c);
  c.ground = false;
  const GroundMonopoleResult without = RunGroundMonopole(c);
  PrintMonopole("monopole, ground removed", without);
  int compared = 0;
  for (std::size_t n = 0; n < with.tones.size(); ++n) {
    const auto& a = with.tones[n];
    const auto& b = without.tones[n];
    EXPECT_LE(std::abs(b.level_difference_dB), 1.0)
        << "free field, receiver " << b.receiver << " at " << b.frequency_Hz << " Hz";
    const double analytic_dB = 20.0 * std::log10(a.analytic_Pa / a.free_field_Pa);
    if (std::abs(analytic_dB) < 3.0) continue;
    ++compared;
    const double computed_dB = 20.0 * std::log10(a.computed_Pa / b.computed_Pa);
    EXPECT_NEAR(computed_dB, analytic_dB, 1.5)
        << "receiver " << a.receiver << " at " << a.frequency_Hz << " Hz";
  }
  EXPECT_GE(compared, 2);
}

}  // namespace
}  // namespace tpn::fluid
