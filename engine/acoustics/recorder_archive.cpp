// Checkpoints of what the microphones and the SPL map have recorded (probes.hpp, spl_map.hpp).
#include <fmt/format.h>

#include "acoustics/probes.hpp"
#include "acoustics/spl_map.hpp"
#include "io/archive.hpp"

namespace tpn::acoustics {

void ProbeRecorder::Save(io::ArchiveWriter& out) const {
  std::string names;
  for (const Probe& p : probes_) names += p.name + "\n";
  out.PutString("probes.names", names);
  out.PutDouble("probes.sample_rate_Hz", options_.sample_rate_Hz);
  out.PutDoubles("probes.times_s", times_s_);
  for (std::size_t i = 0; i < samples_Pa_.size(); ++i)
    out.PutDoubles(fmt::format("probes.{}.samples_Pa", i), samples_Pa_[i]);
  out.PutDoubles("probes.previous_Pa", previous_Pa_);
  out.PutDoubles("probes.times", std::vector<double>{previous_s_, t0_s_, largest_step_s_});
  out.PutInt("probes.steps", steps_);
}

void ProbeRecorder::Load(io::ArchiveReader& in) {
  std::string names;
  for (const Probe& p : probes_) names += p.name + "\n";
  if (const std::string saved = in.GetString("probes.names"); saved != names)
    in.Fail("probes.names", "other microphones: " + saved,
            "the case's microphones and collection points: " + names);
  if (const double rate = in.GetDouble("probes.sample_rate_Hz"); rate != options_.sample_rate_Hz)
    in.Fail("probes.sample_rate_Hz", fmt::format("{:g} Hz saved", rate),
            fmt::format("the case's output.probe_sample_rate_Hz = {:g}", options_.sample_rate_Hz));
  times_s_ = in.GetDoubles("probes.times_s");
  for (std::size_t i = 0; i < samples_Pa_.size(); ++i)
    samples_Pa_[i] = in.GetDoubles(fmt::format("probes.{}.samples_Pa", i), times_s_.size());
  previous_Pa_ = in.GetDoubles("probes.previous_Pa");
  if (!previous_Pa_.empty() && previous_Pa_.size() != probes_.size())
    in.Fail("probes.previous_Pa", fmt::format("{} entries", previous_Pa_.size()),
            fmt::format("one per probe ({}) or none", probes_.size()));
  const std::vector<double> t = in.GetDoubles("probes.times", 3);
  previous_s_ = t[0];
  t0_s_ = t[1];
  largest_step_s_ = t[2];
  steps_ = static_cast<long>(in.GetInt("probes.steps"));
}

void SplMap::Save(io::ArchiveWriter& out) const {
  out.PutInt("spl_map.points", static_cast<std::int64_t>(points_.size()));
  out.PutDoubles("spl_map.mean_Pa", mean_Pa_);
  out.PutDoubles("spl_map.m2_Pa2_s", m2_);
  out.PutDouble("spl_map.total_weight_s", total_weight_s_);
}

void SplMap::Load(io::ArchiveReader& in) {
  const std::int64_t n = in.GetInt("spl_map.points");
  if (n != static_cast<std::int64_t>(points_.size()))
    in.Fail("spl_map.points", fmt::format("{} points saved", n),
            fmt::format("the {} of this case's map (output.spl_map_spacing_m)", points_.size()));
  mean_Pa_ = in.GetDoubles("spl_map.mean_Pa", points_.size());
  m2_ = in.GetDoubles("spl_map.m2_Pa2_s", points_.size());
  total_weight_s_ = in.GetDouble("spl_map.total_weight_s");
}

}  // namespace tpn::acoustics
