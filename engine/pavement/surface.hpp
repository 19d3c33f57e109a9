// The rigid pavement surface z = h(x, y) in the PAVEMENT frame: x along the direction of travel,
// y lateral (left), z up. The tops of every surface lie on the plane z = 0, the plane the tire
// meets first: h ≤ 0 everywhere and max h = 0 (DESIGN.md §3, thesis §3.4.3, §8.3.1).
//
// Kinds:
//  - smooth: the plane h = 0 (IsSmooth(); contact may skip the queries);
//  - grooved: rectangular grooves (thesis §8.3.1 proposes groove width, spacing and depth as the
//    parameters of grooved concrete pavements), land at h = 0, groove floor at h = −depth;
//  - profile: a longitudinal profile z(x) (measured, or generated in texture.hpp) extruded across
//    the width, repeated periodically;
//  - grid: a 2-D height map, periodic in x and y.
// Profiles and grids are interpolated by periodic cubic splines (C², exact at the samples; a grid
// uses the tensor-product spline), so the gradient and Hessian that contact needs for normals and
// their derivatives are continuous.
//
// At() is O(1) and allocation-free: contact calls it 10⁵–10⁶ times per second.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/case.hpp"

namespace tpn::pavement {

// h, ∇h = (∂h/∂x, ∂h/∂y) and the Hessian [∂²h/∂x², ∂²h/∂x∂y; ∂²h/∂x∂y, ∂²h/∂y²] (1/m) at a point.
struct HeightSample {
  double height_m = 0;
  Eigen::Vector2d gradient = Eigen::Vector2d::Zero();
  Eigen::Matrix2d hessian_1_m = Eigen::Matrix2d::Zero();
};

class Surface {
 public:
  // The plane z = 0 (as Smooth()).
  Surface() = default;
  static Surface Smooth();

  // Rectangular grooves of `width_m` at centre-to-centre `spacing_m`, floor at −`depth_m`.
  // Transverse grooves run across the road (h varies with x), longitudinal ones along it (h varies
  // with y). The coordinate origin lies on land mid-way between two grooves: groove centres at
  // (k + ½)·spacing. The walls are sharp and vertical: a point belongs to the groove when it lies
  // strictly inside it, |u − spacing/2| < width/2 (u the coordinate modulo the spacing); a point
  // exactly on a wall is land (h = 0). The gradient and Hessian are zero everywhere — the wall's
  // infinite slope is not represented; contact sees the wall through the jump in h.
  // Throws core::InputError unless 0 < width < spacing and depth > 0.
  static Surface Grooved(core::GrooveDirection direction, double width_m, double spacing_m,
                         double depth_m);

  // A longitudinal profile z(x) extruded across the width: h(x, y) = s(x) − shift, s the periodic
  // cubic spline through the samples and shift = max s (the spline's exact maximum, found per
  // interval, so h ≤ 0 holds between samples too; DatumShift_m() returns it). The samples must be
  // uniformly spaced (each step within 1 % of the first, as measured profiles are) and x strictly
  // increasing. Sample i is placed at x_0 + i·Δx, Δx the mean step (x_n−1 − x_0)/(n − 1), so small
  // jitter in the written x is ignored and h(x_i, y) = z_i − shift for uniform x. The period is
  // n·Δx: after the last sample the profile goes on with the first one, one step later, so
  // h(x + k·n·Δx, y) = h(x, y). Throws core::InputError for fewer than 2 samples, sizes that
  // differ, non-finite values, x not strictly increasing or not uniform.
  static Surface FromProfile(std::vector<double> x_m, std::vector<double> z_m);

  // A height map: z_m(i, j) is the height at x = i·dx_m, y = j·dy_m, periodic with periods
  // rows·dx_m and cols·dy_m. Interpolated by the periodic tensor-product cubic spline, shifted so
  // its maximum is 0 (the maximum is located per cell where it can exceed the largest sample, by
  // sampling and Newton refinement: h ≤ 0 holds to rounding). Throws core::InputError for spacings
  // ≤ 0, fewer than 2 × 2 samples or non-finite heights.
  static Surface FromGrid(double dx_m, double dy_m, Eigen::MatrixXd z_m);

  // The height and its derivatives at (x, y) (finite coordinates, not checked).
  [[nodiscard]] HeightSample At(double x_m, double y_m) const;
  [[nodiscard]] double Height_m(double x_m, double y_m) const;
  // Unit upward normal (−∇h, 1)/√(1 + |∇h|²).
  [[nodiscard]] Eigen::Vector3d Normal(double x_m, double y_m) const;
  // True for the plane z = 0 only.
  [[nodiscard]] bool IsSmooth() const;
  // One line: "smooth plane", "transverse grooves 5 mm wide, 25 mm spacing, 5 mm deep",
  // "profile example_profile.csv, 1.2 m, MPD 0.62 mm", "height map 200 × 100 samples, …".
  [[nodiscard]] std::string Describe() const;

  // Where a profile or grid came from (a file name, "generated (seed 3)"), used by Describe().
  void SetSource(std::string source);
  // The height subtracted from the given samples so that max h = 0 (0 for smooth and grooved).
  [[nodiscard]] double DatumShift_m() const { return shift_m_; }
  // The period of a profile or grid along x (resp. y); the spacing of grooves across them; 0 where
  // the surface does not vary.
  [[nodiscard]] double PeriodX_m() const;
  [[nodiscard]] double PeriodY_m() const;

 private:
  enum class Kind { kSmooth, kGrooved, kProfile, kGrid };
  [[nodiscard]] HeightSample GroovedAt(double x_m, double y_m) const;
  [[nodiscard]] HeightSample ProfileAt(double x_m) const;
  [[nodiscard]] HeightSample GridAt(double x_m, double y_m) const;
  [[nodiscard]] double GridMaximum_m() const;

  Kind kind_ = Kind::kSmooth;
  core::GrooveDirection groove_direction_ = core::GrooveDirection::kTransverse;
  double groove_width_m_ = 0, groove_spacing_m_ = 0, groove_depth_m_ = 0;
  // Spline data: profile = n × 1, grid = rows × cols. z_ holds the shifted heights; zxx_, zyy_,
  // zxxyy_ the spline's nodal second derivatives ∂²/∂x², ∂²/∂y², ∂⁴/∂x²∂y² (the "moments").
  double x0_m_ = 0;  // position of sample 0 along x (profiles keep their x)
  double dx_m_ = 0, dy_m_ = 0;
  Eigen::MatrixXd z_, zxx_, zyy_, zxxyy_;
  double shift_m_ = 0;
  std::string source_;
};

// The case's surface: smooth; grooved from the spec; textured from spec.texture_file (read by
// ReadTextureFile, a relative path resolved against case_dir) or, when texture_file is empty, a
// profile generated by GenerateProfile_m with spec.texture_seed to spec.texture_mpd_m (default
// length and spectrum of GeneratedTextureOptions). Throws core::InputError from those functions.
Surface SurfaceFromCase(const core::PavementSpec& spec, const std::filesystem::path& case_dir);

}  // namespace tpn::pavement
