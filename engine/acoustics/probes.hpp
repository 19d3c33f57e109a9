// Pressure time series at the probes: recorded once per solver step, resampled on the fly to
// the output rate, written as probes.csv and analysed into band tables.
//
// Call order (one recorder per run):
//   ProbeRecorder recorder(PlaceMicrophones(specs, tire), options);
//   each solver step n:  recorder.Record(t_n, pressures);  // pressures[i] at probe i, at t_n
//   at the end:          io::WriteFileAtomically(dir / "probes.csv", ProbesCsv(recorder));
//                        AnalyseProbes(recorder, analysis_options);
// The pressures are the acoustic (gauge) pressure p − p_ambient, as the air solver's
// interpolation callback returns it; nothing here removes a mean.
#pragma once

#include <span>
#include <string>
#include <vector>

#include "acoustics/analysis.hpp"
#include "acoustics/microphones.hpp"

namespace tpn::io {
class ArchiveWriter;
class ArchiveReader;
}  // namespace tpn::io

namespace tpn::acoustics {

struct ProbeRecorderOptions {
  // Output sample rate f_s. 50 kHz is the thesis's (§4.6.2): Nyquist 25 kHz covers the 20 kHz
  // one-third-octave band. Lower it only to shrink probes.csv; the highest analysed band is the
  // last one whose upper edge is below f_s/2.
  double sample_rate_Hz = 50000.0;

  // False with "sample_rate_Hz = value: problem; accepted: …" in *why unless positive and finite.
  bool IsValid(std::string* why) const;
};

// Resampling: the output instants are t_k = t0 + k/f_s (t0 the first time recorded, computed as
// t0 + k/f_s each time, so they do not drift); sample k is the linear interpolation, in time,
// between the two solver steps that bracket t_k. Solver steps may be of any, varying, size.
//
// Accuracy: linear interpolation between solver samples h apart is a convolution with a triangle
// of half-width h, whose gain is sinc²(f·h) — it low-passes the signal, and more so the larger
// the solver step (for h = 1/f_s = 20 µs: −1 dB at 9.3 kHz; for h = 10 µs: −1 dB at 18.6 kHz).
// MaxUsefulFrequency_Hz gives that −1 dB frequency; bands above it read low. When h < 1/f_s the
// recorder decimates without an anti-alias filter: content between f_s/2 and 1/(2h) folds back
// below f_s/2. The air solver's own dissipation normally removes it; if not, raise f_s.
class ProbeRecorder {
 public:
  // Throws core::InputError if the options are invalid or two probes share a name.
  explicit ProbeRecorder(std::vector<Probe> probes, ProbeRecorderOptions options = {});

  // Adds the solver state at time_s: pressures_Pa[i] is the pressure at probe i. Emits every
  // output sample with t_k <= time_s. Throws core::NumericalError naming the probe, time and value
  // for a non-finite pressure, or naming both times if time_s is not above the previous one
  // (nothing is recorded then); std::invalid_argument (a programming error) if the span size is
  // not ProbeCount().
  void Record(double time_s, std::span<const double> pressures_Pa);

  [[nodiscard]] int ProbeCount() const { return static_cast<int>(probes_.size()); }
  [[nodiscard]] const std::vector<Probe>& Probes() const { return probes_; }
  [[nodiscard]] const std::string& Name(int probe) const { return probes_.at(probe).name; }
  [[nodiscard]] const ProbeRecorderOptions& Options() const { return options_; }
  // Output instants t_k, and the resampled pressure of each probe at them (same length).
  [[nodiscard]] const std::vector<double>& Times() const { return times_s_; }
  [[nodiscard]] const std::vector<double>& Samples(int probe) const {
    return samples_Pa_.at(probe);
  }
  // Solver steps seen so far and the largest one (0 before the second Record).
  [[nodiscard]] long StepCount() const { return steps_; }
  [[nodiscard]] double LargestStep_s() const { return largest_step_s_; }

  // Checkpoints (recorder_archive.cpp): the samples so far and the last step's pressures and
  // time, from which the next Record() interpolates. Load() needs a recorder of the same probes
  // (names and count) and sample rate; it throws core::InputError naming the key otherwise.
  void Save(io::ArchiveWriter& out) const;
  void Load(io::ArchiveReader& in);

 private:
  std::vector<Probe> probes_;
  ProbeRecorderOptions options_;
  std::vector<double> times_s_;
  std::vector<std::vector<double>> samples_Pa_;
  std::vector<double> previous_Pa_;  // the last step's pressures
  double previous_s_ = 0.0;
  double t0_s_ = 0.0;
  long steps_ = 0;
  double largest_step_s_ = 0.0;
};

// The frequency at which linear interpolation between solver samples solver_step_s apart
// attenuates by 1 dB: the f solving sinc²(f·h) = 10^(−1/20) (sinc x = sin πx / πx), f ≈ 0.186/h.
// Throws std::invalid_argument unless solver_step_s is positive and finite.
double MaxUsefulFrequency_Hz(double solver_step_s);

// probes.csv: header "time_s,<name1>_Pa,<name2>_Pa,…", one row per output instant, values
// written with {:.9g} (nine significant digits: 10 ns at t = 1 s, 1e-9 relative in pressure).
// The caller writes it with io::WriteFileAtomically.
std::string ProbesCsv(const ProbeRecorder& recorder);

// Each probe's resampled record through AnalysePressure (Welch → bands → levels), in probe order.
// Throws core::InputError naming the probe if its record is too short for one Welch segment or the
// options are invalid.
std::vector<AnalysisResult> AnalyseProbes(const ProbeRecorder& recorder,
                                          const AnalysisOptions& options);

}  // namespace tpn::acoustics
