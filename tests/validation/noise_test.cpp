// The coupled noise run against the thesis's noise findings (issue 6, "Validation"), on the quick
// preset's air (≈ 30 000 cells, band 100–1000 Hz) with the thesis's 80 circumferential divisions
// (§3.4.2) in place of the preset's 24, one-way coupled: 0.5 revolution of the structure alone,
// 0.5 settled with the air, 1.0 recorded on the road (≈ 55 s), 0.5 + 0.5 in air (≈ 15 s).
// Why 80 divisions and a whole revolution: with 24 the patch spans 1.1–2.1 elements and the
// faceted tire hops from one to the next, and a half revolution is too short to take the
// element-passing tones out cleanly (acoustics/analysis.hpp); the levels without the tones were
// then the mesh's (tests/validation/study_trends_test.cpp says more). The tests compare the levels
// without those tones (DESIGN.md §5 (e): the artefact is never counted as physics) and print
// both. The trends over speed, load, width, friction, cornering and front/rear are checked in
// tests/validation/study_trends_test.cpp.
#include <cmath>
#include <filesystem>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "acoustics/analysis.hpp"
#include "core/case.hpp"
#include "fsi/air_run.hpp"
#include "fsi/coupled_run.hpp"
#include "support/sanitizers.hpp"

namespace tpn::fsi {
namespace {

struct Levels {
  double rear_dBA = 0;   // CPX rear, over the case's band
  double front_dBA = 0;  // CPX front
};

core::Case QuickCase(double speed_kmh, double friction) {
  core::Case c =
      core::LoadCase(std::filesystem::path(TPN_SOURCE_DIR) / "data/cases/quick_70kmh.toml");
  c.operating.speed_m_s = speed_kmh / 3.6;
  c.operating.friction = friction;
  c.mesh.circumferential_divisions = 80;  // the thesis's (§3.4.2); why: the header
  return c;
}

// The levels over the case's band without the element-passing tones (DESIGN.md §5 (e): the
// mesh's artefact is never counted as physics; acoustics/tones.hpp), and with them.
struct AllLevels {
  Levels without_tones, with_tones;
};

AllLevels LevelsOf(const core::Case& c, const AirRunResult& air,
                   const std::vector<double>& tones_Hz) {
  acoustics::AnalysisOptions ao;
  ao.fmin_Hz = c.run.fmin_Hz;
  ao.fmax_Hz = c.run.fmax_Hz;
  ao.separated_tones_Hz = tones_Hz;
  const auto analyses = acoustics::AnalyseProbes(*air.recorder, ao);
  AllLevels l;
  for (std::size_t p = 0; p < analyses.size(); ++p) {
    const acoustics::AnalysisResult& a = analyses[p];
    EXPECT_TRUE(a.tones_separated) << air.probes[p].name << ": " << a.tone_spacing_bins;
    if (air.probes[p].name == "cpx_rear") {
      l.without_tones.rear_dBA = a.overall_broadband_weighted_dB;
      l.with_tones.rear_dBA = a.overall_weighted_dB;
    }
    if (air.probes[p].name == "cpx_front") {
      l.without_tones.front_dBA = a.overall_broadband_weighted_dB;
      l.with_tones.front_dBA = a.overall_weighted_dB;
    }
  }
  return l;
}

// Each operating point is run once per process and shared by the tests.
const Levels& OnRoad(double speed_kmh, double friction) {
  static std::map<std::pair<double, double>, Levels> cache;
  const auto key = std::make_pair(speed_kmh, friction);
  if (auto it = cache.find(key); it != cache.end()) return it->second;
  const core::Case c = QuickCase(speed_kmh, friction);
  CoupledRunOptions o = CoupledRunOptionsFromCase(c);
  o.settle_revolutions = 0.5;  // 0.25 left the air's start in the record (study_trends_test.cpp)
  o.revolutions = 1.0;         // a segment of ≥ 12 tone periods (acoustics/analysis.hpp)
  o.progress_interval_s = 1e9;
  const CoupledRunResult r = RunCoupled(c, o);
  const AllLevels l = LevelsOf(c, r.air,
                               ElementPassingTones_Hz(r.circumferential_divisions,
                                                      r.rolling.mean_omega_rad_s, c.run.fmax_Hz));
  fmt::print(
      "on the road, {:.0f} km/h, μ = {:g}: without the element-passing tones CPX rear {:.1f} "
      "dB(A), front {:.1f} dB(A); with them {:.1f} and {:.1f} dB(A)\n",
      speed_kmh, friction, l.without_tones.rear_dBA, l.without_tones.front_dBA,
      l.with_tones.rear_dBA, l.with_tones.front_dBA);
  return cache.emplace(key, l.without_tones).first->second;
}

const Levels& InAir(double speed_kmh) {
  static std::map<double, Levels> cache;
  if (auto it = cache.find(speed_kmh); it != cache.end()) return it->second;
  core::Case c = QuickCase(speed_kmh, 0.7);
  c.operating.in_air = true;
  AirRunOptions o;
  o.on_road = false;
  o.settle_revolutions = 0.5;
  o.revolutions = 0.5;
  o.progress_interval_s = 1e9;
  const AirRunResult r = RunAir(c, o);
  // In air nothing strikes the road: no element-passing tone is taken out.
  const Levels l = LevelsOf(c, r, {}).without_tones;
  fmt::print("in air, {:.0f} km/h: CPX rear {:.1f} dB(A), front {:.1f} dB(A)\n", speed_kmh,
             l.rear_dBA, l.front_dBA);
  return cache.emplace(speed_kmh, l).first->second;
}

TEST(NoiseValidation, ContactMakesTheTireMuchLouderThanRollingInAir) {
  if (tpn::testing::kSanitizedBuild) {
    GTEST_SKIP() << "55 s in Release; CoupledRun.TwoWayStops* and AirRun.ARegrid* run the coupled "
                    "and in-air runs "
                    "under the sanitizers";
  }
  // Thesis Fig 4.26: with contact the leading and trailing edges are 27–30 dB louder than the
  // tire rolling in air at 70 km/h. Checked: louder by at least 10 dB at CPX rear. tpn: 55.9
  // against 33.9 dB(A), +22.0 dB, from whole records (the first halves alone: 56.0 against 26.0,
  // +30.0; the in-air record is not stationary, below). With 0.25 revolution settled: 60.9
  // against 35.6, +25.3, the air's start in both; with 24 divisions and half a revolution: 83.1
  // against 35.9, +47.2, the tones' leakage and the tire's hopping. With 2.0 revolutions settled
  // (stop 29): 57.1 against 15.2, +41.9, the in-air level above being mostly the air's start.
  const double road = OnRoad(70, 0.7).rear_dBA;
  const double air = InAir(70).rear_dBA;
  fmt::print(
      "contact − in air at 70 km/h, CPX rear: tpn {:+.1f} dB | thesis +27…+30 dB (Fig 4.26)\n",
      road - air);
  EXPECT_GT(road - air, 10.0);  // thesis +27…+30 dB (Fig 4.26); asserted: > +10 dB
}

TEST(NoiseValidation, DISABLED_InAirTheLevelRisesWithSpeed) {
  // Thesis Fig 4.18: rolling in air, ≈ +10 dB per +20 km/h. Checked: rising from 50 to 70 to
  // 90 km/h at CPX rear. Disabled: tpn gives 31.8 / 33.9 / 47.7 dB(A) (+2.1 and +13.8 dB; front
  // 39.2 / 44.8 / 54.4), rising, but from records that are not stationary: the halves of the
  // half-revolution record read 21.8 / 35.8 at 50 km/h, 26.0 / 36.5 at 70 and 47.4 / 47.9 at 90
  // (`tpn run` of the same case). The level grows by 10–14 dB within the record at 50 and
  // 70 km/h, so the rise is the growth's, not the speed's (the tire's wake reaching the rear
  // microphone as hydrodynamic pressure was the guess). With the first halves alone it was 28.0 /
  // 26.0 / 47.4, falling from 50 to 70; with 0.25 revolution settled 31.1 / 35.6 / 40.8. The
  // growth is the air's start (stop 29): settled 2.0 revolutions (0.5 + 2.0 + 1.0) the same three
  // read 9.0 / 15.2 / 25.8 dB(A), rising (+6.2 and +10.6 dB), but the 50 and 70 km/h records
  // still grow (halves 4.0 / 11.4 and 9.6 / 17.5), and the three runs would cost CI ≈ 5 min.
  const double l50 = InAir(50).rear_dBA;
  const double l70 = InAir(70).rear_dBA;
  const double l90 = InAir(90).rear_dBA;
  fmt::print(
      "in air, CPX rear: 50 / 70 / 90 km/h = {:.1f} / {:.1f} / {:.1f} dB(A); per +20 km/h tpn "
      "{:+.1f}, {:+.1f} dB | thesis ≈ +10 dB (Fig 4.18)\n",
      l50, l70, l90, l70 - l50, l90 - l70);
  EXPECT_GT(l70, l50);  // rises (thesis/measured, see above); asserted: by any margin > 0 dB
  EXPECT_GT(l90, l70);
}

}  // namespace
}  // namespace tpn::fsi
