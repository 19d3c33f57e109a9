// SPL map on a horizontal plane: grid, time-weighted accumulation, Eq 4.23, CSV and SVG output.
#include "acoustics/spl_map.hpp"

#include <fmt/format.h>

#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>
#include <stdexcept>
#include <utility>

#include "acoustics/levels.hpp"
#include "core/error.hpp"
#include "io/csv_writer.hpp"
#include "io/svg_map.hpp"

namespace tpn::acoustics {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

bool PositiveFinite(double x) {
  return std::isfinite(x) && x > 0.0;
}

// Points along one direction: ceil(length/spacing) + 1, the 1e-9 absorbing round-off in the
// quotient (0.9/0.01 = 90.000000000000014).
double GridCount(double min_m, double max_m, double spacing_m) {
  return std::ceil((max_m - min_m) / spacing_m - 1e-9) + 1.0;
}

std::optional<core::InputErrorInfo> CheckRange(const char* axis, double min_m, double max_m) {
  if (std::isfinite(min_m) && std::isfinite(max_m) && min_m < max_m) return std::nullopt;
  return core::ValueError(
      fmt::format("spl_map.{}_max_m", axis), max_m,
      fmt::format("{0}_max_m must be finite and above {0}_min_m = {1:g}", axis, min_m),
      fmt::format("{}_min_m < {}_max_m (m, axle frame)", axis, axis));
}

std::optional<core::InputErrorInfo> CheckOptions(const SplMapOptions& o) {
  if (!PositiveFinite(o.height_m)) {
    return core::ValueError("spl_map.height_m", o.height_m, "must be positive and finite",
                            "> 0 (m above the road), e.g. 0.1 as in thesis Fig 4.26");
  }
  if (!PositiveFinite(o.spacing_m)) {
    return core::ValueError("spl_map.spacing_m", o.spacing_m, "must be positive and finite",
                            "> 0 (m), e.g. 0.01");
  }
  if (auto failure = CheckRange("x", o.x_min_m, o.x_max_m)) return failure;
  if (auto failure = CheckRange("y", o.y_min_m, o.y_max_m)) return failure;
  const double count =
      GridCount(o.x_min_m, o.x_max_m, o.spacing_m) * GridCount(o.y_min_m, o.y_max_m, o.spacing_m);
  if (count > static_cast<double>(SplMapOptions::kMaxPoints)) {
    return core::ValueError("spl_map.spacing_m", o.spacing_m,
                            fmt::format("the grid would have {:.0f} points, more than {}", count,
                                        SplMapOptions::kMaxPoints),
                            "a coarser spacing or a smaller plane");
  }
  return std::nullopt;
}

}  // namespace

bool SplMapOptions::IsValid(std::string* why) const {
  const auto failure = CheckOptions(*this);
  if (failure && why != nullptr) *why = failure->Message();
  return !failure;
}

SplMapOptions DefaultSplMap(const TireEnvelope& tire) {
  SplMapOptions o;
  o.height_m = 0.1;
  const double half_x = tire.outer_radius_m + 0.15;
  const double half_y = 0.5 * tire.section_width_m + 0.3;
  o.x_min_m = -half_x;
  o.x_max_m = half_x;
  o.y_min_m = tire.centre_y_m - half_y;
  o.y_max_m = tire.centre_y_m + half_y;
  return o;
}

SplMap::SplMap(const SplMapOptions& options, const TireEnvelope& tire) : options_(options) {
  if (auto failure = CheckOptions(options_)) throw core::InputError(*failure);
  RequireValid(tire);
  nx_ = static_cast<int>(GridCount(options_.x_min_m, options_.x_max_m, options_.spacing_m));
  ny_ = static_cast<int>(GridCount(options_.y_min_m, options_.y_max_m, options_.spacing_m));
  const double dx = (options_.x_max_m - options_.x_min_m) / (nx_ - 1);
  const double dy = (options_.y_max_m - options_.y_min_m) / (ny_ - 1);
  const std::size_t n = static_cast<std::size_t>(nx_) * static_cast<std::size_t>(ny_);
  points_.reserve(n);
  inside_.reserve(n);
  for (int j = 0; j < ny_; ++j) {
    for (int i = 0; i < nx_; ++i) {
      const Eigen::Vector3d p(options_.x_min_m + i * dx, options_.y_min_m + j * dy,
                              options_.height_m);
      points_.push_back(p);
      inside_.push_back(IsInsideTire(tire, p));
    }
  }
  mean_Pa_.assign(n, 0.0);
  m2_.assign(n, 0.0);
}

void SplMap::Accumulate(std::span<const double> pressures_Pa, double weight_s) {
  if (pressures_Pa.size() != points_.size()) {
    throw std::invalid_argument(fmt::format("SplMap::Accumulate: {} pressures for {} points",
                                            pressures_Pa.size(), points_.size()));
  }
  if (!(std::isfinite(weight_s) && weight_s >= 0.0)) {
    throw std::invalid_argument(
        fmt::format("SplMap::Accumulate: weight {} s must be finite and >= 0", weight_s));
  }
  if (weight_s == 0.0) return;
  for (std::size_t k = 0; k < points_.size(); ++k) {
    if (!inside_[k] && !std::isfinite(pressures_Pa[k])) {
      const Eigen::Vector3d& p = points_[k];
      throw core::NumericalError(fmt::format(
          "spl_map: pressure {} at point {} ({:g}, {:g}, {:g}) m after {:g} s accumulated (the "
          "air solver diverged?)",
          pressures_Pa[k], k, p.x(), p.y(), p.z(), total_weight_s_));
    }
  }
  const double total = total_weight_s_ + weight_s;
  const double share = weight_s / total;
  for (std::size_t k = 0; k < points_.size(); ++k) {
    if (inside_[k]) continue;
    const double delta = pressures_Pa[k] - mean_Pa_[k];
    mean_Pa_[k] += share * delta;
    m2_[k] += weight_s * delta * (pressures_Pa[k] - mean_Pa_[k]);
  }
  total_weight_s_ = total;
}

std::vector<double> SplMap::MeanPa() const {
  std::vector<double> mean(points_.size(), kNaN);
  if (total_weight_s_ <= 0.0) return mean;
  for (std::size_t k = 0; k < points_.size(); ++k) {
    if (!inside_[k]) mean[k] = mean_Pa_[k];
  }
  return mean;
}

std::vector<double> SplMap::MeanSquarePa2() const {
  std::vector<double> ms(points_.size(), kNaN);
  if (total_weight_s_ <= 0.0) return ms;
  for (std::size_t k = 0; k < points_.size(); ++k) {
    if (inside_[k]) continue;
    ms[k] = m2_[k] / total_weight_s_;
    if (!options_.remove_mean) ms[k] += mean_Pa_[k] * mean_Pa_[k];
  }
  return ms;
}

std::vector<double> SplMap::SplDb() const {
  std::vector<double> spl = MeanSquarePa2();
  for (double& v : spl) {
    if (!std::isnan(v)) v = LevelFromPowerDb(v);  // Eq 4.23, p_ref = 2e-5 Pa
  }
  return spl;
}

std::string SplMapCsv(const SplMap& map) {
  const std::vector<double> spl = map.SplDb();
  std::vector<std::vector<std::string>> rows;
  rows.reserve(spl.size());
  for (std::size_t k = 0; k < spl.size(); ++k) {
    const Eigen::Vector3d& p = map.Points()[k];
    rows.push_back({fmt::format("{:.9g}", p.x()), fmt::format("{:.9g}", p.y()),
                    fmt::format("{:.9g}", p.z()), fmt::format("{:.9g}", spl[k])});
  }
  return io::FormatCsv({"x_m", "y_m", "z_m", "spl_dB"}, rows);
}

std::string SplMapSvg(const SplMap& map, const TireEnvelope& tire, std::string title,
                      const std::vector<Probe>& microphones) {
  constexpr double kMm = 1000.0;
  io::ScalarMap m;
  m.title = std::move(title);
  m.value_label = "SPL (dB re 20 µPa)";
  for (const Eigen::Vector3d& p : map.Points()) m.points.push_back({p.x() * kMm, p.y() * kMm});
  const int nx = map.CountX();
  for (int j = 0; j + 1 < map.CountY(); ++j) {
    for (int i = 0; i + 1 < nx; ++i) {
      const int a = j * nx + i;
      m.quads.push_back({a, a + 1, a + 1 + nx, a + nx});
    }
  }
  m.point_values = map.SplDb();

  // The tire's section by the plane z = height: |x| ≤ √(R² − (z − h)²), |y − c| ≤ w/2.
  const double z = map.Options().height_m;
  const double dz = z - tire.axle_height_m;
  if (std::abs(dz) < tire.outer_radius_m) {
    const double hx = std::sqrt(tire.outer_radius_m * tire.outer_radius_m - dz * dz) * kMm;
    const double y0 = (tire.centre_y_m - 0.5 * tire.section_width_m) * kMm;
    const double y1 = (tire.centre_y_m + 0.5 * tire.section_width_m) * kMm;
    m.outlines.push_back({{-hx, y0}, {hx, y0}, {hx, y1}, {-hx, y1}});
  }
  m.footnote = fmt::format(
      "Plane z = {:.0f} mm above the road; SPL (Eq 4.23) of {} over {:.4g} s\n"
      "Blank: inside the tire (outline: its section by the plane)",
      z * kMm, map.Options().remove_mean ? "p minus its mean" : "p", map.AccumulatedTime_s());
  for (std::size_t k = 0; k < microphones.size(); ++k) {
    const Probe& probe = microphones[k];
    constexpr int kSides = 16;
    constexpr double kRadius_mm = 5.0;
    std::vector<std::array<double, 2>> circle;
    for (int s = 0; s < kSides; ++s) {
      const double a = 2.0 * std::numbers::pi * s / kSides;
      circle.push_back({probe.position_m.x() * kMm + kRadius_mm * std::cos(a),
                        probe.position_m.y() * kMm + kRadius_mm * std::sin(a)});
    }
    m.outlines.push_back(std::move(circle));
    // Three microphones per footnote line keep it within the 640 px canvas.
    m.footnote += k == 0 ? "\nMicrophones (circles; x, y, z in mm): " : (k % 3 == 0 ? ",\n" : ", ");
    m.footnote += fmt::format("{} ({:.0f}, {:.0f}, {:.0f})", probe.name, probe.position_m.x() * kMm,
                              probe.position_m.y() * kMm, probe.position_m.z() * kMm);
  }
  return io::ScalarMapSvg(m);
}

}  // namespace tpn::acoustics
