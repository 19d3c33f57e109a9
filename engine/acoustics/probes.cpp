// Probe recording with on-the-fly linear resampling, probes.csv and per-probe analysis.
#include "acoustics/probes.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <set>
#include <stdexcept>
#include <utility>

#include "acoustics/option_checks.hpp"
#include "core/error.hpp"
#include "io/csv_writer.hpp"

namespace tpn::acoustics {

bool ProbeRecorderOptions::IsValid(std::string* why) const {
  if (std::isfinite(sample_rate_Hz) && sample_rate_Hz > 0.0) return true;
  if (why != nullptr) {
    *why = core::ValueError("sample_rate_Hz", sample_rate_Hz,
                            "sample rate must be positive and finite",
                            "> 0 (Hz), e.g. 50000 as in the thesis (§4.6.2)")
               .Message();
  }
  return false;
}

ProbeRecorder::ProbeRecorder(std::vector<Probe> probes, ProbeRecorderOptions options)
    : probes_(std::move(probes)), options_(options), samples_Pa_(probes_.size()) {
  detail::RequireSampleRate(options_.sample_rate_Hz);
  std::set<std::string> names;
  for (const Probe& p : probes_) {
    if (!names.insert(p.name).second) {
      throw core::InputError(core::ValueError("microphones.name", "\"" + p.name + "\"",
                                              "two probes share this name",
                                              "unique names (probes.csv columns)"));
    }
  }
}

void ProbeRecorder::Record(double time_s, std::span<const double> pressures_Pa) {
  if (pressures_Pa.size() != probes_.size()) {
    throw std::invalid_argument(fmt::format("ProbeRecorder::Record: {} pressures for {} probes",
                                            pressures_Pa.size(), probes_.size()));
  }
  if (!std::isfinite(time_s)) {
    throw core::NumericalError(fmt::format("probes: time {} is not finite", time_s));
  }
  if (steps_ > 0 && !(time_s > previous_s_)) {
    throw core::NumericalError(
        fmt::format("probes: time {:.12g} s is not after the previous step's {:.12g} s (times "
                    "must increase strictly)",
                    time_s, previous_s_));
  }
  for (std::size_t i = 0; i < probes_.size(); ++i) {
    if (!std::isfinite(pressures_Pa[i])) {
      throw core::NumericalError(fmt::format(
          "probes: pressure at probe '{}' is {} at t = {:.12g} s (the air solver diverged?)",
          probes_[i].name, pressures_Pa[i], time_s));
    }
  }

  const double fs = options_.sample_rate_Hz;
  if (steps_ == 0) {
    t0_s_ = time_s;
    times_s_.push_back(time_s);
    for (std::size_t i = 0; i < probes_.size(); ++i) samples_Pa_[i].push_back(pressures_Pa[i]);
  } else {
    const double step = time_s - previous_s_;
    largest_step_s_ = std::max(largest_step_s_, step);
    // Output instants in (previous, time_s]; the first one is due at index times_s_.size().
    for (;;) {
      const double t_k = t0_s_ + static_cast<double>(times_s_.size()) / fs;
      if (t_k > time_s) break;
      const double w = (t_k - previous_s_) / step;  // in (0, 1]
      times_s_.push_back(t_k);
      for (std::size_t i = 0; i < probes_.size(); ++i) {
        samples_Pa_[i].push_back(previous_Pa_[i] + w * (pressures_Pa[i] - previous_Pa_[i]));
      }
    }
  }
  previous_Pa_.assign(pressures_Pa.begin(), pressures_Pa.end());
  previous_s_ = time_s;
  ++steps_;
}

double MaxUsefulFrequency_Hz(double solver_step_s) {
  if (!(std::isfinite(solver_step_s) && solver_step_s > 0.0)) {
    throw std::invalid_argument(
        fmt::format("MaxUsefulFrequency_Hz: solver step {} s must be positive", solver_step_s));
  }
  // sinc²(x) falls monotonically from 1 at x = 0 to 0 at x = 1; bisect for the −1 dB point.
  const double target = std::pow(10.0, -1.0 / 20.0);
  double lo = 0.0, hi = 1.0;
  for (int it = 0; it < 60; ++it) {
    const double x = 0.5 * (lo + hi);
    const double sinc = std::sin(std::numbers::pi * x) / (std::numbers::pi * x);
    (sinc * sinc > target ? lo : hi) = x;
  }
  return 0.5 * (lo + hi) / solver_step_s;
}

std::string ProbesCsv(const ProbeRecorder& recorder) {
  std::vector<std::string> header{"time_s"};
  for (int i = 0; i < recorder.ProbeCount(); ++i) header.push_back(recorder.Name(i) + "_Pa");
  const std::vector<double>& times = recorder.Times();
  std::vector<std::vector<std::string>> rows(times.size());
  for (std::size_t k = 0; k < times.size(); ++k) {
    rows[k].reserve(header.size());
    rows[k].push_back(fmt::format("{:.9g}", times[k]));
    for (int i = 0; i < recorder.ProbeCount(); ++i) {
      rows[k].push_back(fmt::format("{:.9g}", recorder.Samples(i)[k]));
    }
  }
  return io::FormatCsv(header, rows);
}

std::vector<AnalysisResult> AnalyseProbes(const ProbeRecorder& recorder,
                                          const AnalysisOptions& options) {
  std::vector<AnalysisResult> results;
  results.reserve(static_cast<std::size_t>(recorder.ProbeCount()));
  for (int i = 0; i < recorder.ProbeCount(); ++i) {
    try {
      results.push_back(
          AnalysePressure(recorder.Samples(i), recorder.Options().sample_rate_Hz, options));
    } catch (const core::InputError& e) {
      // AnalysePressure leaves the record's name to the caller.
      core::InputErrorInfo info = e.info();
      info.problem = fmt::format("probe '{}': {}", recorder.Name(i), info.problem);
      throw core::InputError(info);
    }
  }
  return results;
}

}  // namespace tpn::acoustics
