// A pulsating sphere made by the immersed boundary's moving surface radiates the exact monopole
// field |p| = ρ0 c U0 (a/r) ka/√(1 + (ka)²) (e.g. Pierce, Acoustics, §4.3).
#include <fmt/format.h>
#include <gtest/gtest.h>

#include "fluid/verification.hpp"

namespace tpn::fluid {
namespace {

TEST(PulsatingSphere, RadiatedAmplitudeWithinOneDecibelFrom500To2500Hz) {
  // Issue 5: within 1 dB from 500 to 2500 Hz (a = 50 mm, r = 0.2 m, 10 cells per wavelength
  // at 2500 Hz).
  const SphereResult r = RunPulsatingSphere(SphereCase{});
  fmt::print("pulsating sphere: h = {:.1f} mm, {} cells ({} ghosts), {} steps, {:.1f} s\n",
             1e3 * r.spacing_m, r.cells, r.ghost_cells, r.steps, r.seconds);
  for (const auto& t : r.tones) {
    fmt::print("  {:6.0f} Hz: {:.4e} Pa computed, {:.4e} Pa analytic, {:+.2f} dB\n", t.frequency_Hz,
               t.computed_Pa, t.analytic_Pa, t.difference_dB);
    EXPECT_LE(std::abs(t.difference_dB), 1.0) << t.frequency_Hz << " Hz";
  }
}

}  // namespace
}  // namespace tpn::fluid
