// Sound pressure level map on a horizontal plane near the road: the thesis's "SPL distribution
// on a horizontal cutting plane 100 mm above the tire bottom" (Figs 4.26, 5.19, 6.17), which
// contains the CPX microphones.
//
// Call order:
//   SplMap map(DefaultSplMap(tire), tire);
//   each solver step n with t_n > start time:
//     pressures = air solver interpolated at map.Points();   // NaN allowed inside the tire
//     map.Accumulate(pressures, dt_n);
//   at the end: SplMapCsv(map), SplMapSvg(map, tire, title) → io::WriteFileAtomically.
#pragma once

#include <Eigen/Core>
#include <span>
#include <string>
#include <vector>

#include "acoustics/microphones.hpp"

namespace tpn::io {
class ArchiveWriter;
class ArchiveReader;
}  // namespace tpn::io

namespace tpn::acoustics {

struct SplMapOptions {
  // Height of the plane above the road. 0.1 m: the thesis's plane (Figs 4.26, 5.19, 6.17), which
  // is also the CPX microphone height.
  double height_m = 0.1;
  // Extent of the plane in the axle frame. The defaults suit a passenger tire (R ≈ 0.3 m,
  // w ≈ 0.2 m); DefaultSplMap derives them from the actual envelope.
  double x_min_m = -0.45;
  double x_max_m = 0.45;
  double y_min_m = -0.40;
  double y_max_m = 0.40;
  // Requested grid spacing in x and y. Each direction gets n = ceil(length/spacing) + 1 points
  // spread evenly over [min, max], so the actual spacing is ≤ this. 10 mm resolves the leading
  // and trailing edge "horns" of Fig 4.26 and keeps ~7 000 points on the default plane.
  double spacing_m = 0.01;
  // Report the level of the fluctuation p − p̄ (p̄ the time-weighted mean at the point) rather
  // than of p itself. The air solver's pressure contains the steady aerodynamic field (stagnation
  // ahead of the tire, suction behind) which is not sound; Eq 4.23's p_rms is of the acoustic
  // pressure. For a zero-mean signal both choices agree. Turn off to compare with a solver that
  // already subtracts its mean.
  bool remove_mean = true;

  // False with "spl_map.key = value: problem; accepted: …" in *why if height_m or spacing_m is not
  // positive and finite, a range is empty or not finite, or the grid would exceed kMaxPoints.
  bool IsValid(std::string* why) const;

  static constexpr long kMaxPoints = 1'000'000;
};

// The plane of the thesis figures sized for `tire`: z = 0.1 m; x within ±(R + 0.15 m), which takes
// in the whole tire at that height plus 150 mm ahead of the leading and behind the trailing edge
// (where Fig 4.26 shows the highest levels) and the CPX positions at x = ±0.2 m; y within
// centre_y ± (w/2 + 0.3 m), both sides of the tire (Fig 6.17 compares them in cornering), the
// outer side reaching 100 mm beyond the CPX microphones at w/2 + 0.2 m.
SplMapOptions DefaultSplMap(const TireEnvelope& tire);

// Time-weighted mean square pressure at the grid points of the plane and the SPL of Eq 4.23.
// Points are ordered x fastest: index = j·CountX() + i at (x_i, y_j, height_m). Points inside the
// tire envelope (IsInsideTire) are marked: their pressures are ignored and their SPL is NaN.
//
// The mean and the mean square are accumulated with West's weighted update (mean += w·δ/W,
// M2 += w·δ·(p − mean_new)), so removing a large mean (e.g. an absolute pressure of 101 kPa
// around 20 mPa of sound) loses no digits the way Σp² − (Σp)²/W would.
class SplMap {
 public:
  // Throws core::InputError if the options (key "spl_map.…") or the envelope are invalid.
  SplMap(const SplMapOptions& options, const TireEnvelope& tire);

  [[nodiscard]] const SplMapOptions& Options() const { return options_; }
  [[nodiscard]] int CountX() const { return nx_; }
  [[nodiscard]] int CountY() const { return ny_; }
  [[nodiscard]] const std::vector<Eigen::Vector3d>& Points() const { return points_; }
  // inside[i] is true for the points in the tire.
  [[nodiscard]] const std::vector<bool>& InsideTire() const { return inside_; }

  // Adds one sample of the pressure at every point (pressures_Pa.size() == Points().size()),
  // weighted by weight_s (the step dt, so that the result is a time average over the accumulated
  // interval). Throws core::NumericalError naming the point for a non-finite pressure outside the
  // tire, std::invalid_argument (a programming error) for a wrong size or a negative or non-finite
  // weight. A zero weight adds nothing.
  void Accumulate(std::span<const double> pressures_Pa, double weight_s);

  [[nodiscard]] double AccumulatedTime_s() const { return total_weight_s_; }
  // Per point: time-weighted mean pressure, and mean square of p − p̄ (remove_mean) or of p.
  // NaN inside the tire and before any weight has been accumulated.
  [[nodiscard]] std::vector<double> MeanPa() const;
  [[nodiscard]] std::vector<double> MeanSquarePa2() const;
  // Eq 4.23: 10·log10(mean square / (2e-5 Pa)²); NaN inside the tire or with nothing
  // accumulated, −∞ where the pressure did not fluctuate.
  [[nodiscard]] std::vector<double> SplDb() const;

  // Checkpoints (recorder_archive.cpp): the running mean and sum of squares per point and the
  // accumulated time. Load() needs a map of the same points; core::InputError otherwise.
  void Save(io::ArchiveWriter& out) const;
  void Load(io::ArchiveReader& in);

 private:
  SplMapOptions options_;
  int nx_ = 0, ny_ = 0;
  std::vector<Eigen::Vector3d> points_;
  std::vector<bool> inside_;
  std::vector<double> mean_Pa_;
  std::vector<double> m2_;  // Σ w (p − mean)², West's running sum
  double total_weight_s_ = 0.0;
};

// spl_map.csv: columns x_m,y_m,z_m,spl_dB, one row per point in Points() order, {:.9g}; "nan"
// inside the tire (pandas and ParaView's CSV reader both parse it as NaN) and "-inf" where the
// pressure was constant.
std::string SplMapCsv(const SplMap& map);

// The map as an SVG (io::ScalarMapSvg): axes x and y in mm, SPL (dB) interpolated over the grid
// quads (quads touching an inside-tire point are left blank), the tire's section by the plane —
// the rectangle |x| ≤ √(R² − (z − h)²), |y − centre_y| ≤ w/2, none if the plane is above the
// tire — drawn as an outline, and each of `microphones` as a 10 mm circle outline, listed by name,
// position and height in the footnote.
std::string SplMapSvg(const SplMap& map, const TireEnvelope& tire, std::string title,
                      const std::vector<Probe>& microphones = {});

}  // namespace tpn::acoustics
