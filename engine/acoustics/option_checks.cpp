#include "acoustics/option_checks.hpp"

#include <fmt/format.h>

#include <cmath>
#include <string>

namespace tpn::acoustics::detail {
namespace {

bool PositiveFinite(double x) {
  return std::isfinite(x) && x > 0.0;
}

}  // namespace

std::optional<core::InputErrorInfo> CheckWelchOptions(const WelchOptions& options) {
  if (!(options.overlap >= 0.0 && options.overlap < 1.0)) {
    return core::ValueError(
        "welch_overlap", options.overlap, "overlap must lie in [0, 1)",
        "0 <= overlap < 1 (fraction of a segment; 0.5 is usual for a Hann window)");
  }
  if (options.segment_length != 0 && options.segment_length < kMinSegmentLength) {
    return core::ValueError(
        "welch_segment", static_cast<double>(options.segment_length),
        fmt::format("segment_length below the minimum of {} samples", kMinSegmentLength),
        fmt::format("0 (automatic: df <= 1 Hz) or an integer >= {} (samples)", kMinSegmentLength));
  }
  return std::nullopt;
}

std::optional<core::InputErrorInfo> CheckAnalysisOptions(const AnalysisOptions& options) {
  if (!PositiveFinite(options.fmin_Hz)) {
    return core::ValueError("fmin_Hz", options.fmin_Hz, "fmin_Hz must be positive and finite",
                            "10 to 20000 (Hz, a one-third-octave nominal frequency)");
  }
  if (!(std::isfinite(options.fmax_Hz) && options.fmax_Hz >= options.fmin_Hz)) {
    return core::ValueError("fmax_Hz", options.fmax_Hz, "fmax_Hz must be finite and >= fmin_Hz",
                            fmt::format("{} to 20000 (Hz)", options.fmin_Hz));
  }
  if (!PositiveFinite(options.band_limited_fmin_Hz)) {
    return core::ValueError("band_limited_fmin_Hz", options.band_limited_fmin_Hz,
                            "band_limited_fmin_Hz must be positive and finite", "e.g. 500 (Hz)");
  }
  if (!(std::isfinite(options.band_limited_fmax_Hz) &&
        options.band_limited_fmax_Hz >= options.band_limited_fmin_Hz)) {
    return core::ValueError(
        "band_limited_fmax_Hz", options.band_limited_fmax_Hz,
        "band_limited_fmax_Hz must be finite and >= band_limited_fmin_Hz",
        fmt::format("{} or more (Hz), e.g. 2500", options.band_limited_fmin_Hz));
  }
  if (!PositiveFinite(options.tone_half_width_bins)) {
    return core::ValueError("tone_half_width_bins", options.tone_half_width_bins,
                            "the half width of a separated tone must be positive and finite",
                            "> 0 (bins; 5 suits the Blackman-Harris window)");
  }
  if (!PositiveFinite(options.coarse_tone_half_width_bins)) {
    return core::ValueError("coarse_tone_half_width_bins", options.coarse_tone_half_width_bins,
                            "the half width of a separated tone must be positive and finite",
                            "> 0 (bins; 3 suits the Hann window)");
  }
  for (const double f : options.separated_tones_Hz)
    if (!PositiveFinite(f))
      return core::ValueError("separated_tones_Hz", f, "a separated tone's frequency", "> 0 (Hz)");
  return CheckWelchOptions(options.welch);
}

bool ReportCheck(const std::optional<core::InputErrorInfo>& failure, std::string* why) {
  if (!failure) return true;
  if (why != nullptr) *why = failure->Message();
  return false;
}

void ThrowIfFailed(const std::optional<core::InputErrorInfo>& failure) {
  if (failure) throw core::InputError(*failure);
}

void RequireSampleRate(double sample_rate_Hz) {
  if (!PositiveFinite(sample_rate_Hz)) {
    throw core::InputError(core::ValueError("sample_rate_Hz", sample_rate_Hz,
                                            "sample rate must be positive and finite",
                                            "> 0 (Hz), e.g. 20000 as in the thesis"));
  }
}

void RequireSamples(std::size_t samples, std::size_t minimum) {
  if (samples < minimum) {
    core::InputErrorInfo info;
    info.key = "samples";
    info.value = fmt::format("{}", samples);
    info.problem = fmt::format("record has {} samples, fewer than the {} needed", samples, minimum);
    info.accepted = fmt::format("a record of at least {} samples", minimum);
    throw core::InputError(info);
  }
}

}  // namespace tpn::acoustics::detail
