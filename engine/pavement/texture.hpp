// Pavement texture: the mean profile depth of ISO 13473-1, profiles generated from a texture
// spectrum, and texture files.
//
// Texture file formats (CSV, UTF-8, comma-separated, no quoting). Lines starting with '#' and
// blank lines are comments anywhere in the file; the first other line is the header, which is
// required and chooses the format and the unit:
//
//  1. A longitudinal profile, header `x_m,z_m` or `x_mm,z_mm`, then one `x,z` row per sample:
//       # my profile, laser profilometer, 0.5 mm sampling
//       x_mm,z_mm
//       0.0,-0.12
//       0.5,0.31
//     x strictly increasing and uniformly sampled (each step within 1 % of the first), at least
//     2 rows, every value a finite number. Read into Surface::FromProfile (extruded across the
//     width, periodic with period n·Δx).
//  2. A height grid, header `grid_z_m,dx_m=<dx>,dy_m=<dy>` or `grid_z_mm,dx_mm=<dx>,dy_mm=<dy>`,
//     then one row per x sample (row i at x = i·dx), each row the heights along y (column j at
//     y = j·dy), every row with the same number (≥ 2) of values, at least 2 rows:
//       grid_z_mm,dx_mm=1,dy_mm=2
//       0.0,-0.3,-0.1
//       -0.2,0.1,0.0
//     Read into Surface::FromGrid (periodic in x and y).
// Dropouts (missing values) are not accepted in files: fill them before (ISO 13473-1 interpolates
// them linearly); MeanProfileDepth_m of a vector does that for NaN samples.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "pavement/surface.hpp"

namespace tpn::pavement {

// Mean profile depth (ISO 13473-1:2019) of a longitudinal profile z_m sampled every spacing_m
// (≤ 1 mm recommended by the standard):
//  - the profile is cut into consecutive baselines of 100 mm from its first sample, each of
//    nb = round(0.1 m / spacing) samples; a shorter remainder at the end is not used (the
//    standard evaluates whole baselines only);
//  - per baseline the least-squares line through its samples is subtracted (slope suppression by
//    linear regression), which leaves the baseline's mean level at 0;
//  - MSD = ½(peak of the first half + peak of the second half) − mean level, the halves being the
//    first ⌊nb/2⌋ samples and the rest;
//  - MPD = the mean of the MSDs of all baselines.
// Left open by the standard and decided here: NaN samples are dropouts, replaced by linear
// interpolation between the nearest valid samples (the end values are held at the ends); a
// baseline with more than 10 % dropouts is not used (tpn's choice). MPD is positively
// homogeneous: MPD(c·z) = c·MPD(z) for c > 0, and invariant under adding a linear function of x.
// Throws core::InputError if spacing_m ≤ 0, the profile holds no whole baseline, or no baseline
// is usable.
double MeanProfileDepth_m(const std::vector<double>& z_m, double spacing_m);

// The MPD of a surface along the line y = y_m, x from 0 to length_m, sampled every 0.5 mm
// (exactly 0 for the smooth plane). The surface is periodic, so any length ≥ 0.1 m works.
double MeanProfileDepth_m(const Surface& surface, double length_m = 1.0, double y_m = 0.0);

// A profile synthesised from a texture spectrum by random-phase superposition:
//   z(x) = Σ_k a_k cos(2π k x / L + φ_k),  k = k_min … k_max,
// the wavenumbers k/L of the profile's length L between 1/max_wavelength and 1/min_wavelength
// (so the profile is exactly periodic over L, and Surface::FromProfile repeats it seamlessly),
// amplitudes a_k = √(2 G(n_k) / L) from the one-sided displacement PSD
//   G(n) = G0 (n / n0)^(−w)   (ISO 8608; n the spatial frequency in cycles/m)
// and phases φ_k uniform in [0, 2π) from std::mt19937_64(seed), one draw per k in increasing k,
// the uniform made from the raw 64-bit output, u = (r >> 11)·2⁻⁵³, so the profile is the same on
// every platform (std::uniform_real_distribution's output is implementation-defined). Components
// shorter than the Nyquist wavelength 2·spacing_m are left out (they would alias): with the
// defaults the profile holds 1–500 mm. L is length_m rounded to whole samples.
// The spectral shape is ISO 8608's: it sets w = 2 for road unevenness (wavelengths 0.1–100 m);
// carrying that slope down into texture wavelengths is a modelling assumption, not a fit to a
// measured spectrum — the one-third-octave texture level (ISO 13473-4) then rises by 10 dB per
// decade of wavelength; measured dense-asphalt spectra (e.g. Sandberg & Ejsmont, Tyre/Road Noise
// Reference Book, 2002) differ in detail and can be matched through psd_exponent and the band.
// G0 is irrelevant: the profile is scaled so that its MPD is mpd_m — MPD is linear in a positive
// scale factor (MPD(c·z) = c·MPD(z)), so one scaling hits the target to rounding, no iteration.
// The mean of z is 0.
struct GeneratedTextureOptions {
  // L: longer than the settling plus recorded roll of a default run (1.5 revolutions of a
  // 2.1 m circumference), so the period does not repeat within a run. ≥ 0.1 m (one baseline).
  double length_m = 4.0;
  double spacing_m = 0.5e-3;  // sample spacing; ISO 13473-1 recommends ≤ 1 mm for MPD
  double mpd_m = 0.5e-3;      // target MPD (> 0); case key pavement.texture_mpd_mm
  std::uint64_t seed = 1;     // case key pavement.texture_seed
  // The band: macro- and megatexture of ISO 13473-1 (0.5–50 mm, 50–500 mm); microtexture is left
  // out. 0 < min < max.
  double min_wavelength_m = 0.5e-3;
  double max_wavelength_m = 0.5;
  double psd_exponent = 2.0;  // w of ISO 8608 (its standard waviness); any finite value

  // False with "field = value: problem; accepted: …" in *why if a value is out of range.
  bool IsValid(std::string* why) const;
};

// The profile of `options`: length_m / spacing_m samples (rounded) at x = i·spacing_m. Throws
// core::InputError naming the field if !options.IsValid().
std::vector<double> GenerateProfile_m(const GeneratedTextureOptions& options);

// Surface::FromProfile of GenerateProfile_m, described as "generated (seed S)".
Surface GeneratedSurface(const GeneratedTextureOptions& options);

// Reads a texture file (formats above). Throws core::InputError naming the file, the line, the
// column, the value and what is accepted for: a missing or unreadable file, an empty file (no
// header), an unknown header, a row with the wrong number of fields, a missing (empty) or
// non-numeric value, NaN or infinity, x not strictly increasing, non-uniform x, fewer than 2 rows
// (grid: ragged rows, fewer than 2 × 2 values, bad spacings in the header). The surface's source
// (Describe) is the file name.
Surface ReadTextureFile(const std::filesystem::path& file);

}  // namespace tpn::pavement
