#include "fluid/grid.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "core/error.hpp"

namespace tpn::fluid {

namespace {

std::size_t P(int i) {
  return static_cast<std::size_t>(i + kGhost);
}

}  // namespace

int Axis::CellOf(double x_m) const {
  const auto it = std::upper_bound(faces_m.begin(), faces_m.end(), x_m);
  const int i = static_cast<int>(it - faces_m.begin()) - 1;
  return std::clamp(i, 0, Cells() - 1);
}

int Axis::CentreBelow(double x_m) const {
  const auto it = std::upper_bound(centres_m.begin(), centres_m.end(), x_m);
  const int i = static_cast<int>(it - centres_m.begin()) - 1 - kGhost;
  return std::clamp(i, -kGhost, Cells() + kGhost - 2);
}

Axis MakeAxis(std::vector<double> faces_m, bool periodic) {
  const int n = static_cast<int>(faces_m.size()) - 1;
  if (n < 1)
    throw core::InputError(core::ValueError("grid axis", static_cast<double>(faces_m.size()),
                                            "too few faces", "at least 2 faces (1 cell)"));
  for (int i = 0; i < n; ++i)
    if (!(faces_m[static_cast<std::size_t>(i) + 1] > faces_m[static_cast<std::size_t>(i)]))
      throw core::InputError(core::ValueError(
          fmt::format("grid axis face {}", i + 1), faces_m[static_cast<std::size_t>(i) + 1],
          "faces not strictly increasing", "faces in increasing order"));
  if (periodic && n < kGhost)
    throw core::InputError(core::ValueError("periodic grid axis", n, "too few cells",
                                            fmt::format("at least {} cells", kGhost)));
  Axis a;
  a.faces_m = std::move(faces_m);
  a.periodic = periodic;
  const std::size_t padded = static_cast<std::size_t>(n + 2 * kGhost);
  a.centres_m.assign(padded, 0.0);
  a.widths_m.assign(padded, 0.0);
  for (int i = 0; i < n; ++i) {
    a.centres_m[P(i)] =
        0.5 * (a.faces_m[static_cast<std::size_t>(i)] + a.faces_m[static_cast<std::size_t>(i) + 1]);
    a.widths_m[P(i)] =
        a.faces_m[static_cast<std::size_t>(i) + 1] - a.faces_m[static_cast<std::size_t>(i)];
  }
  const double length = a.Upper_m() - a.Lower_m();
  for (int m = 0; m < kGhost; ++m) {
    const int lo = -1 - m;
    const int hi = n + m;
    if (periodic) {  // wrapped: the ghost is the cell at the other end, shifted by the length
      const int wl = ((lo % n) + n) % n;
      const int wh = hi % n;
      a.centres_m[P(lo)] = a.centres_m[P(wl)] - length;
      a.widths_m[P(lo)] = a.widths_m[P(wl)];
      a.centres_m[P(hi)] = a.centres_m[P(wh)] + length;
      a.widths_m[P(hi)] = a.widths_m[P(wh)];
    } else {  // mirrored across the end faces (walls and symmetry planes reflect the same way)
      const int ml = std::min(m, n - 1);
      const int mh = std::max(n - 1 - m, 0);
      a.centres_m[P(lo)] = 2.0 * a.Lower_m() - a.centres_m[P(ml)];
      a.widths_m[P(lo)] = a.widths_m[P(ml)];
      a.centres_m[P(hi)] = 2.0 * a.Upper_m() - a.centres_m[P(mh)];
      a.widths_m[P(hi)] = a.widths_m[P(mh)];
    }
  }
  a.inverse_metric.assign(padded, 0.0);
  a.inverse_central_width.assign(padded, 0.0);
  const auto& x = a.centres_m;
  for (std::size_t p = 0; p < padded; ++p) {
    // Fourth-order x_ξ = (−x₊₂ + 8x₊₁ − 8x₋₁ + x₋₂)/12 where the stencil fits, second order at
    // the outermost ghosts (only the filter, which needs no metric, reaches them).
    double x_xi = 0.0;
    if (p >= 2 && p + 2 < padded)
      x_xi = (-x[p + 2] + 8.0 * x[p + 1] - 8.0 * x[p - 1] + x[p - 2]) / 12.0;
    else if (p >= 1 && p + 1 < padded)
      x_xi = 0.5 * (x[p + 1] - x[p - 1]);
    else
      x_xi = a.widths_m[p];
    a.inverse_metric[p] = 1.0 / x_xi;
    a.inverse_central_width[p] =
        (p >= 1 && p + 1 < padded) ? 1.0 / (x[p + 1] - x[p - 1]) : 0.5 / a.widths_m[p];
  }
  return a;
}

Axis UniformAxis(double lower_m, double upper_m, int cells, bool periodic) {
  if (cells < 1 || !(upper_m > lower_m))
    throw core::InputError(core::ValueError(
        "grid axis", fmt::format("[{}, {}] m in {} cells", lower_m, upper_m, cells), "empty axis",
        "upper > lower and at least 1 cell"));
  std::vector<double> faces(static_cast<std::size_t>(cells) + 1);
  for (int i = 0; i <= cells; ++i)
    faces[static_cast<std::size_t>(i)] = lower_m + (upper_m - lower_m) * i / cells;
  return MakeAxis(std::move(faces), periodic);
}

namespace {
constexpr double kGrowthRampCells = 6.0;
}  // namespace

Axis GradedAxis(double inner_lower_m, double inner_upper_m, double h_m, double lower_layer_m,
                double upper_layer_m, double growth) {
  if (!(inner_upper_m > inner_lower_m) || !(h_m > 0) || !(lower_layer_m >= 0) ||
      !(upper_layer_m >= 0) || !(growth >= 1.0 && growth <= 1.5))
    throw core::InputError(core::ValueError(
        "graded grid axis",
        fmt::format("[{}, {}] m, h = {} m, layers {} and {} m, growth {}", inner_lower_m,
                    inner_upper_m, h_m, lower_layer_m, upper_layer_m, growth),
        "invalid axis", "upper > lower, h > 0, layers ≥ 0, growth 1 to 1.5"));
  const int n =
      std::max(1, static_cast<int>(std::ceil((inner_upper_m - inner_lower_m) / h_m - 1e-9)));
  const double h = (inner_upper_m - inner_lower_m) / n;
  // Layer widths outward from the interior: h·g, h·g², …, the last one ending on the outer face
  // (merged into its neighbour when it would be thinner than half of it).
  const auto layer = [&](double thickness) {
    std::vector<double> widths;
    double used = 0.0, w = h;
    while (used < thickness - 1e-12 * thickness) {
      // The growth ramps up over the first cells: a sudden change of the stretching rate is a
      // kink in x(ξ) that reflects short waves.
      w *= 1.0 + (growth - 1.0) *
                     std::min(1.0, static_cast<double>(widths.size() + 1) / kGrowthRampCells);
      const double rest = thickness - used;
      if (rest < 1.5 * w) {  // the last cell: between ½ and 1½ of the next width, or merged
        if (rest >= 0.5 * w || widths.empty())
          widths.push_back(rest);
        else
          widths.back() += rest;
        break;
      }
      widths.push_back(w);
      used += w;
    }
    return widths;
  };
  const auto lower = layer(lower_layer_m);
  const auto upper = layer(upper_layer_m);
  std::vector<double> faces;
  double x = inner_lower_m - lower_layer_m;
  faces.push_back(x);
  for (auto it = lower.rbegin(); it != lower.rend(); ++it) faces.push_back(x += *it);
  faces.back() = inner_lower_m;
  for (int i = 1; i <= n; ++i) faces.push_back(inner_lower_m + h * i);
  faces.back() = inner_upper_m;
  x = inner_upper_m;
  for (double w : upper) faces.push_back(x += w);
  if (!upper.empty()) faces.back() = inner_upper_m + upper_layer_m;
  return MakeAxis(std::move(faces));
}

std::int64_t Grid::CellCount() const {
  return static_cast<std::int64_t>(Cells(0)) * Cells(1) * Cells(2);
}

std::size_t Grid::PaddedSize() const {
  return static_cast<std::size_t>(Padded(0)) * static_cast<std::size_t>(Padded(1)) *
         static_cast<std::size_t>(Padded(2));
}

double Grid::MinSpacing_m() const {
  double h = 1e300;
  for (const auto& a : axes)
    for (int i = 0; i < a.Cells(); ++i) h = std::min(h, a.Width_m(i));
  return h;
}

double Grid::MaxSpacing_m() const {
  double h = 0.0;
  for (const auto& a : axes)
    for (int i = 0; i < a.Cells(); ++i) h = std::max(h, a.Width_m(i));
  return h;
}

TrilinearStencil TrilinearAt(const Grid& g, const std::array<double, 3>& x) {
  std::array<int, 3> lo{};
  std::array<double, 3> t{};
  for (std::size_t a = 0; a < 3; ++a) {
    const auto& ax = g.axes[a];
    lo[a] = ax.CentreBelow(x[a]);
    const double x0 = ax.Centre_m(lo[a]);
    const double x1 = ax.Centre_m(lo[a] + 1);
    t[a] = std::clamp((x[a] - x0) / (x1 - x0), 0.0, 1.0);
  }
  TrilinearStencil r{};
  std::size_t n = 0;
  for (int c = 0; c < 2; ++c)
    for (int b = 0; b < 2; ++b)
      for (int a = 0; a < 2; ++a) {
        r.cell[n] = {lo[0] + a, lo[1] + b, lo[2] + c};
        r.weight[n] = (a ? t[0] : 1 - t[0]) * (b ? t[1] : 1 - t[1]) * (c ? t[2] : 1 - t[2]);
        ++n;
      }
  return r;
}

Grid MakeGrid(Axis x, Axis y, Axis z) {
  return Grid{{std::move(x), std::move(y), std::move(z)}};
}

}  // namespace tpn::fluid
