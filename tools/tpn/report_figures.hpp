// The plots of the run report (report.hpp), drawn with the SVG writers of engine/io (band chart,
// line chart, scalar map) from the outputs read back by report_inputs.hpp. Each returns a
// standalone SVG document; the page inlines it.
#pragma once

#include <cstddef>
#include <string>

#include "report_inputs.hpp"

namespace tpn::cli::report {

// (a) A-weighted one-third-octave levels, one bar series per microphone; the bands that hold an
// element-passing tone (spectra.csv `artefact`) shaded, tagged with the harmonic and explained in
// the legend and footnote.
std::string SpectraSvg(const RunOutputs& r);

// (b) The SPL map of spl_map.csv (requires r.spl_map) with the tire's section by the plane and
// the microphones. spl_map.csv does not carry the tire's envelope: the outline is the edge of the
// blank points (NaN, inside the tire), drawn halfway between the last blank and the first
// computed grid line, so it is exact to half a grid spacing.
std::string SplMapSvg(const RunOutputs& r);

// (c) The static footprint of footprint.csv (its first row): the file gives the patch's length,
// width, area and peak and mean stress, not its shape, so the map shows the length × width
// bounding box centred under the axle, coloured by the mean stress on a scale up to the peak.
std::string FootprintSvg(const RunOutputs& r);

// (c) The contact area while rolling (forces.csv contact_area_mm2) against the static area; empty
// if forces.csv has no such column.
std::string ContactAreaSvg(const RunOutputs& r);

// (d) The pavement's force on the tire while recording: Fz alone, and Fx with Fy (their scale is
// a tenth of Fz's or less, so one axis for all three would flatten them).
std::string VerticalForceSvg(const RunOutputs& r);
std::string TangentialForcesSvg(const RunOutputs& r);

// The energetic sum (Eq 6.1) of microphone `mic`'s band levels, without the marked bands when
// `without_marked` is set: what remains once the element-passing artefact's bands are taken out
// (with whatever else falls in them).
double SumOfBands_dBA(const Spectra& s, std::size_t mic, bool without_marked);

}  // namespace tpn::cli::report
