#include "air_outputs.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "acoustics/probes.hpp"
#include "acoustics/spl_map.hpp"
#include "core/error.hpp"
#include "fsi/coupled_run.hpp"
#include "io/atomic_file.hpp"
#include "io/csv_writer.hpp"
#include "io/vtk.hpp"

namespace tpn::cli {

namespace {

std::string AirForcesCsv(const fsi::AirRunResult& r) {
  std::vector<std::vector<std::string>> rows;
  for (const auto& f : r.forces)
    rows.push_back({fmt::format("{:.7f}", f.time_s), fmt::format("{:.5f}", f.force_N.x()),
                    fmt::format("{:.5f}", f.force_N.y()), fmt::format("{:.5f}", f.force_N.z())});
  return io::FormatCsv({"time_s", "Fx_N", "Fy_N", "Fz_N"}, rows);
}

io::VtrGrid AirField(const fsi::AirSnapshot& s) {
  io::VtrGrid g;
  g.coordinates = s.centres_m;
  g.point_scalars.push_back({"pressure_Pa", s.pressure_Pa});
  io::VtuVectorArray u{"velocity_m_s", {}};
  for (const auto& v : s.velocity_m_s) u.values.push_back({v.x(), v.y(), v.z()});
  g.point_vectors.push_back(std::move(u));
  g.point_ints.push_back({"cell_kind", s.kind});  // 0 fluid, 1 ghost, 2 solid
  return g;
}

}  // namespace

std::vector<MarkedTone> ElementPassingTones(int stations, double omega_rad_s, double fmax_Hz) {
  std::vector<MarkedTone> tones;
  int k = 0;
  for (const double f : fsi::ElementPassingTones_Hz(stations, omega_rad_s, fmax_Hz))
    tones.push_back({f, fmt::format("element passing ×{}", ++k)});
  return tones;
}

namespace {

acoustics::AnalysisOptions AnalysisOptionsOf(const core::Case& c,
                                             const std::vector<MarkedTone>& tones) {
  acoustics::AnalysisOptions ao;
  ao.fmin_Hz = c.run.fmin_Hz;
  ao.fmax_Hz = c.run.fmax_Hz;
  for (const MarkedTone& t : tones) ao.separated_tones_Hz.push_back(t.frequency_Hz);
  return ao;
}

}  // namespace

std::vector<acoustics::AnalysisResult> AnalyseAir(const core::Case& c, const fsi::AirRunResult& r,
                                                  const std::vector<MarkedTone>& tones) {
  return acoustics::AnalyseProbes(*r.recorder, AnalysisOptionsOf(c, tones));
}

std::vector<std::optional<acoustics::RecordHalves>> AnalyseAirHalves(
    const core::Case& c, const fsi::AirRunResult& r, const std::vector<MarkedTone>& tones) {
  const acoustics::AnalysisOptions ao = AnalysisOptionsOf(c, tones);
  std::vector<std::optional<acoustics::RecordHalves>> halves;
  for (int i = 0; i < r.recorder->ProbeCount(); ++i) {
    try {
      halves.emplace_back(acoustics::AnalyseHalves(r.recorder->Samples(i),
                                                   r.recorder->Options().sample_rate_Hz, ao));
    } catch (const core::InputError&) {
      halves.emplace_back();  // a half too short for one segment: no figure, not an error
    }
  }
  return halves;
}

nlohmann::ordered_json SettlingJson(const std::optional<acoustics::RecordHalves>& halves) {
  if (!halves) return nullptr;
  return {{"first_half_dBA_without_tones", halves->first.overall_broadband_weighted_dB},
          {"second_half_dBA_without_tones", halves->second.overall_broadband_weighted_dB},
          {"shared_fraction", halves->SharedFraction()},
          {"change_dB", halves->BroadbandChange_dB()}};
}

void PrintSettlingNotes(const fsi::AirRunResult& r,
                        const std::vector<std::optional<acoustics::RecordHalves>>& halves,
                        double threshold_dB) {
  for (std::size_t p = 0; p < halves.size() && p < r.probes.size(); ++p) {
    // Shared samples only shrink the change (acoustics::RecordHalves), so a change past the
    // threshold is the record's own however much the halves share.
    if (!halves[p] || std::abs(halves[p]->BroadbandChange_dB()) <= threshold_dB) continue;
    const acoustics::RecordHalves& h = *halves[p];
    const std::string shared =
        h.SharedFraction() > 0
            ? fmt::format("; the halves share {:.0f} % of their samples, so the record moves more",
                          100.0 * h.SharedFraction())
            : "";
    fmt::print(
        "note: {}: without the tones {:.1f} dB(A) over the recording's first half, {:.1f} over "
        "its second ({:+.1f} dB{}): the run has not settled, and its level depends on how long "
        "it is recorded (more run.settle_revolutions)\n",
        r.probes[p].name, h.first.overall_broadband_weighted_dB,
        h.second.overall_broadband_weighted_dB, h.BroadbandChange_dB(), shared);
  }
}

void PrintToneSeparationNote(const std::vector<acoustics::AnalysisResult>& analyses,
                             int circumferential_divisions) {
  // tpn run separates the tones with the default tone options (AnalysisOptionsOf).
  const double needed = acoustics::RequiredToneSpacingBins(acoustics::AnalysisOptions{});
  for (const acoustics::AnalysisResult& a : analyses) {
    if (a.tones_separated) continue;
    fmt::print(
        "note: an analysis segment holds {:.1f} element-passing periods, fewer than the {:.0f} "
        "that separate the tones cleanly, so the levels without the tones still carry some of "
        "their leakage. Record more revolutions (run.revolutions): a segment must last {:.2g} "
        "of a revolution on this mesh, and the automatic segment is a third to all of the "
        "record\n",
        a.tone_spacing_bins, needed, needed / std::max(1, circumferential_divisions));
    return;  // the same segments at every microphone
  }
}

std::string SpectraCsv(const fsi::AirRunResult& r, const std::vector<acoustics::AnalysisResult>& a,
                       const std::vector<MarkedTone>& tones) {
  std::vector<std::string> header = {"microphone", "band_Hz", "power_Pa2", "level_dB", "level_dBA"};
  if (!tones.empty()) {
    header.emplace_back("level_dBA_without_tones");
    header.emplace_back("artefact");
  }
  std::vector<std::vector<std::string>> rows;
  for (std::size_t p = 0; p < a.size(); ++p)
    for (const auto& b : a[p].bands) {
      std::vector<std::string> row = {r.probes[p].name, fmt::format("{:g}", b.band.nominal_Hz),
                                      fmt::format("{:.4e}", b.power_Pa2),
                                      fmt::format("{:.2f}", b.z_dB),
                                      fmt::format("{:.2f}", b.weighted_dB)};
      if (!tones.empty()) {
        row.push_back(fmt::format("{:.2f}", b.broadband_weighted_dB));
        std::string marks;
        for (const auto& t : tones)
          if (t.frequency_Hz >= b.band.lower_Hz && t.frequency_Hz < b.band.upper_Hz)
            marks += (marks.empty() ? "" : "; ") + t.name;
        row.push_back(marks);
      }
      rows.push_back(std::move(row));
    }
  return io::FormatCsv(header, rows);
}

void WriteAirFiles(const std::filesystem::path& out, const core::Case& c,
                   const fsi::AirRunResult& r, const std::vector<acoustics::AnalysisResult>& a,
                   const std::vector<MarkedTone>& tones, const std::string& air_forces_file,
                   const std::string& map_title) {
  if (c.output.probes)
    io::WriteFileAtomically(out / "probes.csv", acoustics::ProbesCsv(*r.recorder));
  io::WriteFileAtomically(out / "spectra.csv", SpectraCsv(r, a, tones));
  io::WriteFileAtomically(out / air_forces_file, AirForcesCsv(r));
  if (r.spl_map) {
    io::WriteFileAtomically(out / "spl_map.csv", acoustics::SplMapCsv(*r.spl_map));
    io::WriteFileAtomically(out / "spl_map.svg",
                            acoustics::SplMapSvg(*r.spl_map, r.envelope, map_title, r.probes));
  }
  if (!r.snapshots.empty()) {
    io::CreateOutputDirectory(out / "fields");
    std::vector<io::PvdEntry> entries;
    for (std::size_t s = 0; s < r.snapshots.size(); ++s) {
      const std::string name = fmt::format("air_{:04d}.vtr", s);
      io::WriteVtr(out / "fields" / name, AirField(r.snapshots[s]));
      entries.push_back({r.snapshots[s].time_s, name});
    }
    io::WritePvd(out / "fields" / "air.pvd", entries);
  }
}

nlohmann::json RegridsJson(const fsi::AirRunResult& r) {
  nlohmann::json regrids = nlohmann::json::array();
  for (const auto& g : r.regrids)
    regrids.push_back({{"time_s", g.time_s},
                       {"cells_before", g.cells_before},
                       {"cells_after", g.cells_after},
                       {"h_ep_iterations", g.iterations},
                       {"h_ep_mm", 1e3 * g.h_ep_m},
                       {"converged", g.converged},
                       {"message", g.message}});
  return regrids;
}

nlohmann::json RegridSeconds(const fsi::AirRunResult& r) {
  nlohmann::json seconds = nlohmann::json::array();
  for (const auto& g : r.regrids) seconds.push_back(g.seconds);
  return seconds;
}

nlohmann::json AirJson(const fsi::AirRunResult& r) {
  return {{"cells", r.cells},
          {"ghost_cells", r.ghost_cells},
          {"min_spacing_mm", 1e3 * r.min_spacing_m},
          {"wave_spacing_mm", 1e3 * r.domain.wave_spacing_m},
          {"steps", r.steps},
          {"mean_step_s", r.mean_step_s},
          {"revolution_s", r.revolution_s}};
}

void PrintLevels(const fsi::AirRunResult& r, const std::vector<acoustics::AnalysisResult>& a,
                 bool with_tones) {
  fmt::print("\n  microphone                 dB(A)  dB(A) 500–2500 Hz{}\n",
             with_tones ? "   without the element-passing tones: dB(A), 500–2500 Hz" : "");
  for (std::size_t p = 0; p < a.size(); ++p) {
    fmt::print("  {:24} {:7.1f}  {:7.1f}", r.probes[p].name, a[p].overall_weighted_dB,
               a[p].band_limited_weighted_dB);
    if (with_tones)
      fmt::print("           {:7.1f}  {:7.1f}", a[p].overall_broadband_weighted_dB,
                 a[p].band_limited_broadband_weighted_dB);
    fmt::print("\n");
  }
}

}  // namespace tpn::cli
