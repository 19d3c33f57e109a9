// The run report: one self-contained HTML page, report.html, made from the outputs of `tpn run`
// in a results folder (DESIGN.md §8: "a report with plots that a person can open"). Inline CSS
// and inline SVG only — no script, no external resource, no network — so it opens from file://,
// from an archive or from a mail attachment, and prints.
//
// Contents, top to bottom: the case and the tpn versions (of the run and of the report); the
// levels at each microphone (overall dB(A) over the case's band and over 500–2500 Hz, the band
// the thesis reports, and without the bands marked as element-passing artefacts; without the
// tones over each half of the recording, and a note where they differ by more than 1 dB); the
// inputs echoed from summary.json; the run statistics (air grid and steps, structure step, regrids,
// timings, mean forces, footprint); then the figures, each a <figure id=…> with a caption:
//   spectra   A-weighted one-third-octave spectra per microphone, artefact bands shaded
//   spl-map   the SPL map with the tire's outline and the microphones (spl_map.csv; without it
//             a sentence says to run with --spl-map)
//   footprint the static footprint's extent and the contact area while rolling
//   forces    Fz, and Fx with Fy, against time over the recording
// and a list of the folder's output files, linked.
#pragma once

#include <filesystem>

namespace tpn::cli {

// Reads summary.json, spectra.csv, forces.csv, footprint.csv and (if present) spl_map.csv from
// `dir` (report_inputs.hpp) and writes dir/report.html atomically (io::WriteFileAtomically: a
// failure leaves any previous report as it was). The page depends only on the files, so equal
// folders give byte-identical reports. Throws core::InputError naming the file and the problem if
// a required file is missing or malformed; nothing is written then.
void WriteRunReport(const std::filesystem::path& dir);

}  // namespace tpn::cli
