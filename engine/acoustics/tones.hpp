// Known tones taken out of a spectrum, leaving the broadband under them.
//
// Why: a faceted tire mesh strikes the road N times a revolution, and that element-passing tone
// N·ω/2π and its harmonics (DESIGN.md §5 (e)) are a numerical artefact, not tire noise. Their
// frequencies are known from the mesh and the measured rotation, so they can be separated the
// way tonal assessments separate a tone from the noise that masks it (ISO 1996-2:2017 Annex J,
// ECMA-418-1 §6): the lines of the tone are replaced by the mean level of the spectrum beside
// them. Whole one-third-octave bands are not dropped, so a band keeps the broadband that lies
// under its tone.
#pragma once

#include <span>

#include "acoustics/spectrum.hpp"

namespace tpn::acoustics {

// The spectrum without the tones at tones_Hz: every bin within half_width_bins·df of a tone is
// replaced by the mean bin power of its flanks, the bins between half_width_bins and
// 2·half_width_bins bins from that tone on either side that are within reach of no tone (not
// the DC bin). A tone whose flanks are all excluded (or off the spectrum) takes the mean of the
// nearest kept bins on each side. The default half width suits a Hann window (main lobe ±2 bins)
// with a bin of frequency drift: 3. Tones at or above the Nyquist frequency are ignored.
// Throws std::invalid_argument for a non-positive or non-finite half width or tone.
Spectrum WithoutTones(const Spectrum& spectrum, std::span<const double> tones_Hz,
                      double half_width_bins = 3.0);

}  // namespace tpn::acoustics
