// Microphone placement (ISO 11819-2, AASHTO T 360) and the thesis §4.5 collection points.
#include "acoustics/microphones.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <utility>

#include "core/error.hpp"

namespace tpn::acoustics {
namespace {

// Clearance of the clamped collection points from the road and from the tire (see the header).
constexpr double kClearance_m = 0.005;

bool PositiveFinite(double x) {
  return std::isfinite(x) && x > 0.0;
}

std::optional<core::InputErrorInfo> CheckEnvelope(const TireEnvelope& t) {
  const std::pair<const char*, double> lengths[] = {{"outer_radius_m", t.outer_radius_m},
                                                    {"section_width_m", t.section_width_m},
                                                    {"axle_height_m", t.axle_height_m},
                                                    {"patch_half_length_m", t.patch_half_length_m}};
  for (const auto& [key, value] : lengths) {
    if (!PositiveFinite(value)) {
      return core::ValueError(fmt::format("tire_envelope.{}", key), value,
                              "must be positive and finite", "> 0 (m)");
    }
  }
  if (t.axle_height_m > t.outer_radius_m) {
    return core::ValueError(
        "tire_envelope.axle_height_m", t.axle_height_m,
        fmt::format("axle above the unloaded tread radius {:g} m (the tire "
                    "would not touch the road)",
                    t.outer_radius_m),
        fmt::format("0 < axle_height_m <= outer_radius_m = {:g} (m)", t.outer_radius_m));
  }
  if (!std::isfinite(t.centre_y_m)) {
    return core::ValueError("tire_envelope.centre_y_m", t.centre_y_m, "must be finite",
                            "a lateral position (m)");
  }
  return std::nullopt;
}

Eigen::Vector3d StandardPosition(const core::MicrophoneSpec& spec, const TireEnvelope& t) {
  const double sidewall_y = t.centre_y_m + 0.5 * t.section_width_m;
  using core::MicrophonePosition;
  switch (spec.position) {
    case MicrophonePosition::kCpxRear:
      return {-kCpxAxleDistance_m, sidewall_y + kCpxSidewallDistance_m, kCpxHeight_m};
    case MicrophonePosition::kCpxFront:
      return {kCpxAxleDistance_m, sidewall_y + kCpxSidewallDistance_m, kCpxHeight_m};
    case MicrophonePosition::kObsiLeading:
      return {t.patch_half_length_m, sidewall_y + kObsiSidewallDistance_m, kObsiHeight_m};
    case MicrophonePosition::kObsiTrailing:
      return {-t.patch_half_length_m, sidewall_y + kObsiSidewallDistance_m, kObsiHeight_m};
    case MicrophonePosition::kPoint:
      break;
  }
  return {spec.x_m, spec.y_m, spec.z_m};
}

[[noreturn]] void RejectPosition(const std::string& name, const Eigen::Vector3d& p,
                                 std::string problem, std::string accepted) {
  core::InputErrorInfo info;
  info.key = fmt::format("microphones.{}", name);
  info.value = fmt::format("({:g}, {:g}, {:g}) m", p.x(), p.y(), p.z());
  info.problem = std::move(problem);
  info.accepted = std::move(accepted);
  throw core::InputError(info);
}

double DistanceFromAxleXz(const TireEnvelope& t, const Eigen::Vector3d& p) {
  return std::hypot(p.x(), p.z() - t.axle_height_m);
}

}  // namespace

bool TireEnvelope::IsValid(std::string* why) const {
  const auto failure = CheckEnvelope(*this);
  if (failure && why != nullptr) *why = failure->Message();
  return !failure;
}

void RequireValid(const TireEnvelope& tire) {
  if (auto failure = CheckEnvelope(tire)) throw core::InputError(*failure);
}

bool IsInsideTire(const TireEnvelope& tire, const Eigen::Vector3d& point_m) {
  return DistanceFromAxleXz(tire, point_m) < tire.outer_radius_m &&
         std::abs(point_m.y() - tire.centre_y_m) < 0.5 * tire.section_width_m;
}

std::vector<Probe> PlaceMicrophones(const std::vector<core::MicrophoneSpec>& specs,
                                    const TireEnvelope& tire) {
  RequireValid(tire);
  std::vector<Probe> probes;
  probes.reserve(specs.size());
  for (const core::MicrophoneSpec& spec : specs) {
    Probe probe;
    probe.name =
        spec.name.empty() ? std::string(core::MicrophonePositionName(spec.position)) : spec.name;
    probe.position_m = StandardPosition(spec, tire);
    const Eigen::Vector3d& p = probe.position_m;
    if (!p.allFinite()) {
      RejectPosition(probe.name, p, "position is not finite", "finite x, y, z (m)");
    }
    if (p.z() < 0.0) {
      RejectPosition(probe.name, p, "below the road surface (z < 0)",
                     "z >= 0 (m, height above the road)");
    }
    if (IsInsideTire(tire, p)) {
      RejectPosition(
          probe.name, p,
          fmt::format("inside the tire (distance {:.4g} m from the axle in the x-z plane < "
                      "outer radius {:g} m and |y - {:g}| < half width {:g} m)",
                      DistanceFromAxleXz(tire, p), tire.outer_radius_m, tire.centre_y_m,
                      0.5 * tire.section_width_m),
          "a point in the air around the tire");
    }
    probes.push_back(std::move(probe));
  }
  return probes;
}

std::vector<Probe> ThesisCollectionPoints(const TireEnvelope& tire) {
  RequireValid(tire);
  // Thesis §4.5, origin at the axle, z up.
  const Eigen::Vector3d thesis[] = {{-0.1, 0.05, -0.31}, {-0.2, 0.29, -0.22}};
  const char* names[] = {"collection_1_patch", "collection_2_microphone"};
  std::vector<Probe> probes;
  for (int i = 0; i < 2; ++i) {
    Eigen::Vector3d p(thesis[i].x(), tire.centre_y_m + thesis[i].y(),
                      thesis[i].z() + tire.axle_height_m);
    p.z() = std::max(p.z(), kClearance_m);  // rule 1
    if (IsInsideTire(tire, p)) {            // rule 2
      const double r = tire.outer_radius_m + kClearance_m;
      const double dz = p.z() - tire.axle_height_m;  // |dz| < R since the point is inside
      p.x() = std::copysign(std::sqrt(r * r - dz * dz), p.x());
    }
    probes.push_back({names[i], p});
  }
  return probes;
}

}  // namespace tpn::acoustics
