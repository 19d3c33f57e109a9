// Tone separation (tones.hpp): the tone's lines replaced by the mean of its flanks.
#include "acoustics/tones.hpp"

#include <cmath>
#include <cstddef>
#include <limits>
#include <stdexcept>
#include <vector>

namespace tpn::acoustics {
namespace {

// The mean power of the flank bins of a tone, or of the nearest kept bins when it has none.
double FlankMeanPa2(const Spectrum& s, const std::vector<bool>& excluded, double tone_Hz,
                    double half_width_bins) {
  const std::size_t n = s.bin_power_Pa2.size();
  const double centre = tone_Hz / s.df_Hz;
  double sum = 0.0;
  int count = 0;
  for (std::size_t k = 1; k < n; ++k) {
    const double away = std::abs(static_cast<double>(k) - centre);
    if (away > half_width_bins && away <= 2.0 * half_width_bins && !excluded[k]) {
      sum += s.bin_power_Pa2[k];
      ++count;
    }
  }
  if (count > 0) return sum / count;
  // All flanks excluded (tones closer than their widths): the nearest kept bin on each side.
  const auto nearest = [&](double from, int direction) -> double {
    for (double k = std::round(from); k >= 1.0 && k < static_cast<double>(n); k += direction)
      if (!excluded[static_cast<std::size_t>(k)])
        return s.bin_power_Pa2[static_cast<std::size_t>(k)];
    return std::numeric_limits<double>::quiet_NaN();
  };
  const double below = nearest(centre - half_width_bins, -1);
  const double above = nearest(centre + half_width_bins, +1);
  if (std::isnan(below) && std::isnan(above)) return 0.0;
  if (std::isnan(below)) return above;
  if (std::isnan(above)) return below;
  return 0.5 * (below + above);
}

}  // namespace

Spectrum WithoutTones(const Spectrum& spectrum, std::span<const double> tones_Hz,
                      double half_width_bins) {
  if (!(std::isfinite(half_width_bins) && half_width_bins > 0.0))
    throw std::invalid_argument("WithoutTones: the half width must be positive and finite (bins)");
  for (const double f : tones_Hz)
    if (!(std::isfinite(f) && f > 0.0))
      throw std::invalid_argument("WithoutTones: tone frequencies must be positive and finite");
  Spectrum out = spectrum;
  const std::size_t n = spectrum.bin_power_Pa2.size();
  if (n < 2 || !(spectrum.df_Hz > 0.0)) return out;
  const double nyquist_Hz = spectrum.FrequencyHz(n - 1);
  std::vector<double> tones;
  for (const double f : tones_Hz)
    if (f < nyquist_Hz) tones.push_back(f);
  // Which bins belong to a tone, and to which (the nearest).
  std::vector<bool> excluded(n, false);
  std::vector<std::size_t> owner(n, 0);
  for (std::size_t k = 1; k < n; ++k) {
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t t = 0; t < tones.size(); ++t) {
      const double away = std::abs(static_cast<double>(k) - tones[t] / spectrum.df_Hz);
      if (away <= half_width_bins && away < best) {
        best = away;
        excluded[k] = true;
        owner[k] = t;
      }
    }
  }
  std::vector<double> replacement(tones.size());
  for (std::size_t t = 0; t < tones.size(); ++t)
    replacement[t] = FlankMeanPa2(spectrum, excluded, tones[t], half_width_bins);
  for (std::size_t k = 1; k < n; ++k)
    if (excluded[k]) out.bin_power_Pa2[k] = replacement[owner[k]];
  return out;
}

}  // namespace tpn::acoustics
