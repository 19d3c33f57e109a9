#include "pavement/surface.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>
#include <utility>

#include <fmt/format.h>
#include <Eigen/Dense>

#include "core/error.hpp"
#include "pavement/texture.hpp"

namespace tpn::pavement {
namespace {

[[noreturn]] void ThrowInput(std::string key, std::string value, std::string problem,
                             std::string accepted) {
  throw core::InputError(
      core::ValueError(std::move(key), std::move(value), std::move(problem), std::move(accepted)));
}

// Moments M (nodal second derivatives) of the periodic cubic spline through n uniformly spaced
// values z with step h: M_{i−1} + 4 M_i + M_{i+1} = 6 (z_{i−1} − 2 z_i + z_{i+1}) / h², indices
// modulo n (de Boor, A Practical Guide to Splines, 2001, ch. IV). The cyclic system is strictly
// diagonally dominant: each Gauss–Seidel sweep contracts the error at least 2× (off-diagonal row
// sum 2 over the diagonal 4; in practice about 4×), so < 60 sweeps reach rounding and this stays
// simple for any n ≥ 1 (n = 1, 2 included, where the neighbours coincide).
Eigen::VectorXd PeriodicMoments(const Eigen::VectorXd& z, double h) {
  const Eigen::Index n = z.size();
  auto wrap = [n](Eigen::Index i) { return (i % n + n) % n; };
  Eigen::VectorXd rhs(n);
  for (Eigen::Index i = 0; i < n; ++i)
    rhs[i] = 6.0 * (z[wrap(i - 1)] - 2.0 * z[i] + z[wrap(i + 1)]) / (h * h);
  Eigen::VectorXd m = rhs / 6.0;
  const double scale = std::max(rhs.cwiseAbs().maxCoeff(), 1e-300);
  for (int sweep = 0; sweep < 200; ++sweep) {
    double change = 0;
    for (Eigen::Index i = 0; i < n; ++i) {
      const double next = (rhs[i] - m[wrap(i - 1)] - m[wrap(i + 1)]) / 4.0;
      change = std::max(change, std::abs(next - m[i]));
      m[i] = next;
    }
    if (change <= 1e-15 * scale) break;  // rounding level
  }
  return m;
}

// Moments along each column (direction x, rows) or each row (direction y, columns) of a grid.
Eigen::MatrixXd MomentsAlongRows(const Eigen::MatrixXd& z, double h) {
  Eigen::MatrixXd m(z.rows(), z.cols());
  for (Eigen::Index j = 0; j < z.cols(); ++j) m.col(j) = PeriodicMoments(z.col(j), h);
  return m;
}
Eigen::MatrixXd MomentsAlongCols(const Eigen::MatrixXd& z, double h) {
  Eigen::MatrixXd m(z.rows(), z.cols());
  for (Eigen::Index i = 0; i < z.rows(); ++i)
    m.row(i) = PeriodicMoments(z.row(i).transpose(), h).transpose();
  return m;
}

// The cubic spline's basis on one interval of length h at local t ∈ [0, 1): weights of the two
// end values (A = 1 − t, B = t) and of the two end moments (C = (A³ − A)h²/6, D = (B³ − B)h²/6),
// with their first and second derivatives with respect to the coordinate.
struct Basis {
  double value[2], moment[2];      // weights
  double d_value[2], d_moment[2];  // d/dx
  double dd_value[2], dd_moment[2];
};

Basis SplineBasis(double t, double h) {
  const double a = 1.0 - t, b = t;
  Basis s{};
  s.value[0] = a;
  s.value[1] = b;
  s.moment[0] = (a * a * a - a) * h * h / 6.0;
  s.moment[1] = (b * b * b - b) * h * h / 6.0;
  s.d_value[0] = -1.0 / h;
  s.d_value[1] = 1.0 / h;
  s.d_moment[0] = -(3.0 * a * a - 1.0) * h / 6.0;
  s.d_moment[1] = (3.0 * b * b - 1.0) * h / 6.0;
  s.dd_value[0] = s.dd_value[1] = 0.0;
  s.dd_moment[0] = a;
  s.dd_moment[1] = b;
  return s;
}

// Index of the interval holding coordinate u (in steps) and the local t, periodic over n steps.
struct Cell {
  Eigen::Index i0, i1;
  double t;
};

Cell Locate(double u, Eigen::Index n) {
  const double floor_u = std::floor(u);
  auto i = static_cast<std::int64_t>(floor_u) % static_cast<std::int64_t>(n);
  if (i < 0) i += n;
  const auto i0 = static_cast<Eigen::Index>(i);
  return {i0, i0 + 1 == n ? 0 : i0 + 1, u - floor_u};
}

void CheckFinite(const char* key, double value, const char* accepted) {
  if (!std::isfinite(value)) ThrowInput(key, fmt::format("{}", value), "not finite", accepted);
}

}  // namespace

Surface Surface::Smooth() {
  return Surface();
}

Surface Surface::Grooved(core::GrooveDirection direction, double width_m, double spacing_m,
                         double depth_m) {
  CheckFinite("groove width_m", width_m, "a width in m");
  CheckFinite("groove spacing_m", spacing_m, "a spacing in m");
  CheckFinite("groove depth_m", depth_m, "a depth in m");
  if (!(width_m > 0))
    ThrowInput("groove width_m", fmt::format("{:g}", width_m), "not positive", "width > 0 m");
  if (!(spacing_m > width_m)) {
    ThrowInput("groove spacing_m", fmt::format("{:g}", spacing_m),
               fmt::format("grooves {:g} m wide need a larger spacing", width_m),
               "spacing > width");
  }
  if (!(depth_m > 0))
    ThrowInput("groove depth_m", fmt::format("{:g}", depth_m), "not positive", "depth > 0 m");
  Surface s;
  s.kind_ = Kind::kGrooved;
  s.groove_direction_ = direction;
  s.groove_width_m_ = width_m;
  s.groove_spacing_m_ = spacing_m;
  s.groove_depth_m_ = depth_m;
  return s;
}

Surface Surface::FromProfile(std::vector<double> x_m, std::vector<double> z_m) {
  if (x_m.size() != z_m.size()) {
    ThrowInput("profile z_m", fmt::format("{} values", z_m.size()),
               fmt::format("sizes differ ({} x values)", x_m.size()), "one z per x");
  }
  if (x_m.size() < 2)
    ThrowInput("profile", fmt::format("{} samples", x_m.size()), "too few", "at least 2 samples");
  for (std::size_t i = 0; i < x_m.size(); ++i) {
    if (!std::isfinite(x_m[i]) || !std::isfinite(z_m[i])) {
      ThrowInput(fmt::format("profile sample {}", i), fmt::format("({}, {})", x_m[i], z_m[i]),
                 "not finite", "finite x and z in m");
    }
  }
  const double first_step = x_m[1] - x_m[0];
  for (std::size_t i = 1; i < x_m.size(); ++i) {
    const double step = x_m[i] - x_m[i - 1];
    if (!(step > 0)) {
      ThrowInput(fmt::format("profile x_m[{}]", i), fmt::format("{:g}", x_m[i]),
                 fmt::format("x not strictly increasing (previous {:g})", x_m[i - 1]),
                 "strictly increasing x");
    }
    if (std::abs(step - first_step) > 0.01 * first_step) {
      ThrowInput(
          fmt::format("profile x_m[{}]", i), fmt::format("{:g}", x_m[i]),
          fmt::format("non-uniform spacing: step {:g} m, first step {:g} m", step, first_step),
          "uniform spacing (each step within 1 % of the first)");
    }
  }
  const auto n = static_cast<Eigen::Index>(z_m.size());
  Surface s;
  s.kind_ = Kind::kProfile;
  s.x0_m_ = x_m.front();
  s.dx_m_ = (x_m.back() - x_m.front()) / static_cast<double>(n - 1);  // the mean step
  s.z_ = Eigen::Map<const Eigen::VectorXd>(z_m.data(), n);
  s.zxx_ = PeriodicMoments(s.z_.col(0), s.dx_m_);
  // The spline's maximum: per interval at the ends or where ds/dt = a t² + b t + c = 0 (the
  // derivative of the basis form in t: a = h²(M1 − M0)/2, b = h² M0, c = z1 − z0 − h²(2M0 + M1)/6).
  double top = s.z_.maxCoeff();
  const double h2 = s.dx_m_ * s.dx_m_;
  for (Eigen::Index i = 0; i < n; ++i) {
    const Eigen::Index j = i + 1 == n ? 0 : i + 1;
    const double m0 = s.zxx_(i, 0), m1 = s.zxx_(j, 0), z0 = s.z_(i, 0), z1 = s.z_(j, 0);
    const double a = h2 * (m1 - m0) / 2.0, b = h2 * m0, c = z1 - z0 - h2 * (2.0 * m0 + m1) / 6.0;
    double roots[2];
    int count = 0;
    if (std::abs(a) <= 1e-14 * (std::abs(b) + std::abs(c))) {
      if (b != 0) roots[count++] = -c / b;
    } else {
      const double disc = b * b - 4.0 * a * c;
      if (disc >= 0) {
        const double q = -0.5 * (b + std::copysign(std::sqrt(disc), b));  // stable form
        roots[count++] = q / a;
        if (q != 0) roots[count++] = c / q;
      }
    }
    for (int k = 0; k < count; ++k) {
      if (roots[k] <= 0 || roots[k] >= 1) continue;
      top = std::max(top,
                     s.ProfileAt(s.x0_m_ + (static_cast<double>(i) + roots[k]) * s.dx_m_).height_m);
    }
  }
  s.shift_m_ = top;
  s.z_.array() -= top;  // moments are unchanged by a constant
  return s;
}

Surface Surface::FromGrid(double dx_m, double dy_m, Eigen::MatrixXd z_m) {
  if (!(dx_m > 0) || !std::isfinite(dx_m))
    ThrowInput("grid dx_m", fmt::format("{}", dx_m), "not a positive spacing", "dx > 0 m");
  if (!(dy_m > 0) || !std::isfinite(dy_m))
    ThrowInput("grid dy_m", fmt::format("{}", dy_m), "not a positive spacing", "dy > 0 m");
  if (z_m.rows() < 2 || z_m.cols() < 2) {
    ThrowInput("grid z_m", fmt::format("{} × {} samples", z_m.rows(), z_m.cols()), "too few",
               "at least 2 × 2 samples");
  }
  for (Eigen::Index i = 0; i < z_m.rows(); ++i) {
    for (Eigen::Index j = 0; j < z_m.cols(); ++j) {
      if (!std::isfinite(z_m(i, j))) {
        ThrowInput(fmt::format("grid z_m({}, {})", i, j), fmt::format("{}", z_m(i, j)),
                   "not finite", "finite heights in m");
      }
    }
  }
  Surface s;
  s.kind_ = Kind::kGrid;
  s.dx_m_ = dx_m;
  s.dy_m_ = dy_m;
  s.z_ = std::move(z_m);
  s.zxx_ = MomentsAlongRows(s.z_, dx_m);
  s.zyy_ = MomentsAlongCols(s.z_, dy_m);
  s.zxxyy_ = MomentsAlongCols(s.zxx_, dy_m);
  s.shift_m_ = s.GridMaximum_m();
  s.z_.array() -= s.shift_m_;
  return s;
}

// The maximum of the (unshifted) grid spline. In a cell s = Σ value·value·z + Σ moment·value·zxx
// + …; the value weights are a convex combination, and |C| + |D| ≤ h²/8 (at t = ½), so
// s ≤ max z + h_x²/8·max|zxx| + h_y²/8·max|zyy| + h_x²h_y²/64·max|zxxyy| over the cell's corners.
// Only cells whose bound exceeds the best value so far are searched: a 5 × 5 sampling, then
// Newton's method from the best sample, kept inside the cell.
double Surface::GridMaximum_m() const {
  const Eigen::Index rows = z_.rows(), cols = z_.cols();
  double top = z_.maxCoeff();
  for (Eigen::Index i = 0; i < rows; ++i) {
    const Eigen::Index i1 = i + 1 == rows ? 0 : i + 1;
    for (Eigen::Index j = 0; j < cols; ++j) {
      const Eigen::Index j1 = j + 1 == cols ? 0 : j + 1;
      auto corner_max = [&](const Eigen::MatrixXd& m) {
        return std::max(
            {std::abs(m(i, j)), std::abs(m(i1, j)), std::abs(m(i, j1)), std::abs(m(i1, j1))});
      };
      const double bound = std::max({z_(i, j), z_(i1, j), z_(i, j1), z_(i1, j1)}) +
                           dx_m_ * dx_m_ / 8.0 * corner_max(zxx_) +
                           dy_m_ * dy_m_ / 8.0 * corner_max(zyy_) +
                           dx_m_ * dx_m_ * dy_m_ * dy_m_ / 64.0 * corner_max(zxxyy_);
      if (bound <= top) continue;
      const double x0 = static_cast<double>(i) * dx_m_, y0 = static_cast<double>(j) * dy_m_;
      Eigen::Vector2d best(x0, y0);
      double best_h = GridAt(x0, y0).height_m;
      for (int a = 0; a <= 4; ++a) {
        for (int b = 0; b <= 4; ++b) {
          const Eigen::Vector2d p(x0 + 0.25 * a * dx_m_, y0 + 0.25 * b * dy_m_);
          const double h = GridAt(p.x(), p.y()).height_m;
          if (h > best_h) {
            best_h = h;
            best = p;
          }
        }
      }
      Eigen::Vector2d p = best;
      for (int iteration = 0; iteration < 20; ++iteration) {
        const HeightSample hs = GridAt(p.x(), p.y());
        if (hs.height_m > best_h) {
          best_h = hs.height_m;
          best = p;
        }
        if (hs.hessian_1_m.determinant() <= 0 || hs.hessian_1_m.trace() >= 0) break;
        const Eigen::Vector2d step = -hs.hessian_1_m.ldlt().solve(hs.gradient);
        p.x() = std::clamp(p.x() + step.x(), x0, x0 + dx_m_);
        p.y() = std::clamp(p.y() + step.y(), y0, y0 + dy_m_);
        if (step.norm() < 1e-15 * (dx_m_ + dy_m_)) break;
      }
      const double final_h = GridAt(p.x(), p.y()).height_m;
      top = std::max({top, best_h, final_h});
    }
  }
  return top;
}

HeightSample Surface::At(double x_m, double y_m) const {
  switch (kind_) {
    case Kind::kSmooth:
      return {};
    case Kind::kGrooved:
      return GroovedAt(x_m, y_m);
    case Kind::kProfile:
      return ProfileAt(x_m);
    case Kind::kGrid:
      return GridAt(x_m, y_m);
  }
  return {};
}

HeightSample Surface::GroovedAt(double x_m, double y_m) const {
  const double coordinate = groove_direction_ == core::GrooveDirection::kTransverse ? x_m : y_m;
  const double p = groove_spacing_m_;
  const double u = coordinate - p * std::floor(coordinate / p);
  HeightSample s;
  if (std::abs(u - 0.5 * p) < 0.5 * groove_width_m_) s.height_m = -groove_depth_m_;
  return s;
}

HeightSample Surface::ProfileAt(double x_m) const {
  const Eigen::Index n = z_.rows();
  const Cell c = Locate((x_m - x0_m_) / dx_m_, n);
  const Basis b = SplineBasis(c.t, dx_m_);
  const double z0 = z_(c.i0, 0), z1 = z_(c.i1, 0), m0 = zxx_(c.i0, 0), m1 = zxx_(c.i1, 0);
  HeightSample s;
  s.height_m = b.value[0] * z0 + b.value[1] * z1 + b.moment[0] * m0 + b.moment[1] * m1;
  s.gradient.x() = b.d_value[0] * z0 + b.d_value[1] * z1 + b.d_moment[0] * m0 + b.d_moment[1] * m1;
  s.hessian_1_m(0, 0) = b.dd_moment[0] * m0 + b.dd_moment[1] * m1;
  return s;
}

// The tensor-product spline: s = Σ_{k,l} [vx_k vy_l z + mx_k vy_l zxx + vx_k my_l zyy
// + mx_k my_l zxxyy] over the cell's corners (k, l), v the value and m the moment weights; the
// derivatives differentiate the weights.
HeightSample Surface::GridAt(double x_m, double y_m) const {
  const Cell cx = Locate(x_m / dx_m_, z_.rows());
  const Cell cy = Locate(y_m / dy_m_, z_.cols());
  const Basis bx = SplineBasis(cx.t, dx_m_);
  const Basis by = SplineBasis(cy.t, dy_m_);
  const Eigen::Index ix[2] = {cx.i0, cx.i1}, iy[2] = {cy.i0, cy.i1};
  double z[2][2], zxx[2][2], zyy[2][2], zxxyy[2][2];
  for (int k = 0; k < 2; ++k) {
    for (int l = 0; l < 2; ++l) {
      z[k][l] = z_(ix[k], iy[l]);
      zxx[k][l] = zxx_(ix[k], iy[l]);
      zyy[k][l] = zyy_(ix[k], iy[l]);
      zxxyy[k][l] = zxxyy_(ix[k], iy[l]);
    }
  }
  // Σ with the x weights (value, moment) = (xv, xm) and the y weights (yv, ym).
  auto sum = [&](const double* xv, const double* xm, const double* yv, const double* ym) {
    double total = 0;
    for (int k = 0; k < 2; ++k)
      for (int l = 0; l < 2; ++l)
        total += xv[k] * yv[l] * z[k][l] + xm[k] * yv[l] * zxx[k][l] + xv[k] * ym[l] * zyy[k][l] +
                 xm[k] * ym[l] * zxxyy[k][l];
    return total;
  };
  HeightSample s;
  s.height_m = sum(bx.value, bx.moment, by.value, by.moment);
  s.gradient.x() = sum(bx.d_value, bx.d_moment, by.value, by.moment);
  s.gradient.y() = sum(bx.value, bx.moment, by.d_value, by.d_moment);
  s.hessian_1_m(0, 0) = sum(bx.dd_value, bx.dd_moment, by.value, by.moment);
  s.hessian_1_m(1, 1) = sum(bx.value, bx.moment, by.dd_value, by.dd_moment);
  s.hessian_1_m(0, 1) = s.hessian_1_m(1, 0) = sum(bx.d_value, bx.d_moment, by.d_value, by.d_moment);
  return s;
}

double Surface::Height_m(double x_m, double y_m) const {
  return At(x_m, y_m).height_m;
}

Eigen::Vector3d Surface::Normal(double x_m, double y_m) const {
  const Eigen::Vector2d g = At(x_m, y_m).gradient;
  return Eigen::Vector3d(-g.x(), -g.y(), 1.0) / std::sqrt(1.0 + g.squaredNorm());
}

bool Surface::IsSmooth() const {
  return kind_ == Kind::kSmooth;
}

void Surface::SetSource(std::string source) {
  source_ = std::move(source);
}

double Surface::PeriodX_m() const {
  switch (kind_) {
    case Kind::kGrooved:
      return groove_direction_ == core::GrooveDirection::kTransverse ? groove_spacing_m_ : 0.0;
    case Kind::kProfile:
    case Kind::kGrid:
      return static_cast<double>(z_.rows()) * dx_m_;
    case Kind::kSmooth:
      break;
  }
  return 0.0;
}

double Surface::PeriodY_m() const {
  switch (kind_) {
    case Kind::kGrooved:
      return groove_direction_ == core::GrooveDirection::kLongitudinal ? groove_spacing_m_ : 0.0;
    case Kind::kGrid:
      return static_cast<double>(z_.cols()) * dy_m_;
    case Kind::kProfile:
    case Kind::kSmooth:
      break;
  }
  return 0.0;
}

std::string Surface::Describe() const {
  switch (kind_) {
    case Kind::kSmooth:
      return "smooth plane";
    case Kind::kGrooved:
      return fmt::format(
          "{} grooves {:g} mm wide, {:g} mm spacing, {:g} mm deep",
          groove_direction_ == core::GrooveDirection::kTransverse ? "transverse" : "longitudinal",
          groove_width_m_ * 1e3, groove_spacing_m_ * 1e3, groove_depth_m_ * 1e3);
    case Kind::kProfile: {
      const std::string name = source_.empty() ? fmt::format("of {} samples", z_.rows()) : source_;
      return fmt::format("profile {}, {:g} m, MPD {:.2f} mm", name, PeriodX_m(),
                         MeanProfileDepth_m(*this, std::max(1.0, PeriodX_m())) * 1e3);
    }
    case Kind::kGrid:
      return fmt::format("height map {}{} × {} samples, {:g} mm × {:g} mm, MPD {:.2f} mm at y = 0",
                         source_.empty() ? "" : source_ + ", ", z_.rows(), z_.cols(), dx_m_ * 1e3,
                         dy_m_ * 1e3, MeanProfileDepth_m(*this, std::max(1.0, PeriodX_m())) * 1e3);
  }
  return {};
}

Surface SurfaceFromCase(const core::PavementSpec& spec, const std::filesystem::path& case_dir) {
  switch (spec.surface) {
    case core::Surface::kSmooth:
      return Surface::Smooth();
    case core::Surface::kGrooved:
      return Surface::Grooved(spec.groove_direction, spec.groove_width_m, spec.groove_spacing_m,
                              spec.groove_depth_m);
    case core::Surface::kTextured:
      break;
  }
  if (!spec.texture_file.empty()) return ReadTextureFile(case_dir / spec.texture_file);
  GeneratedTextureOptions options;
  options.mpd_m = spec.texture_mpd_m;
  options.seed = static_cast<std::uint64_t>(spec.texture_seed);
  return GeneratedSurface(options);
}

}  // namespace tpn::pavement
