#include "remesh/transfer.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include <fmt/format.h>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "core/error.hpp"
#include "remesh/detail.hpp"

namespace tpn::remesh {
namespace {

// The overlap of new cell `target` with old cell `source`: length and the offset of its midpoint
// from the old centre, so that ∫ (q + s (x − x_i)) dx = length (q + s offset).
struct Overlap {
  int target, source;
  double length_m, offset_m;
};

// Overlaps along one axis, sorted by target cell, and each new cell's total overlap length (its
// width up to round-off; dividing by it reproduces constants to round-off).
struct AxisPlan {
  std::vector<double> old_faces, old_centres;
  std::vector<Overlap> overlaps;
  std::vector<int> first;  // overlaps of target t: [first[t], first[t+1])
  std::vector<double> length;
  int old_cells = 0, new_cells = 0;
};

AxisPlan BuildPlan(std::vector<double> old_faces, std::vector<double> new_faces) {
  // The grids share the box (checked); the ends are made identical so the overlaps tile exactly.
  new_faces.front() = old_faces.front();
  new_faces.back() = old_faces.back();
  AxisPlan p;
  p.old_cells = static_cast<int>(old_faces.size()) - 1;
  p.new_cells = static_cast<int>(new_faces.size()) - 1;
  p.old_centres = CellCentres(old_faces);
  p.first.assign(p.new_cells + 1, 0);
  p.length.assign(p.new_cells, 0.0);
  int i = 0;
  for (int t = 0; t < p.new_cells; ++t) {
    p.first[t] = static_cast<int>(p.overlaps.size());
    const double a = new_faces[t], b = new_faces[t + 1];
    while (i + 1 < p.old_cells && old_faces[i + 1] <= a) ++i;
    for (int s = i; s < p.old_cells && old_faces[s] < b; ++s) {
      const double lo = std::max(a, old_faces[s]), hi = std::min(b, old_faces[s + 1]);
      if (hi <= lo) continue;
      p.overlaps.push_back({t, s, hi - lo, 0.5 * (lo + hi) - p.old_centres[s]});
      p.length[t] += hi - lo;
    }
  }
  p.first[p.new_cells] = static_cast<int>(p.overlaps.size());
  p.old_faces = std::move(old_faces);
  return p;
}

double Minmod(double a, double b, double c) {
  if (a > 0 && b > 0 && c > 0) return std::min({a, b, c});
  if (a < 0 && b < 0 && c < 0) return std::max({a, b, c});
  return 0.0;
}

// Slopes of the reconstruction along one line (q at stride `stride` from `q0`).
void Slopes(const AxisPlan& p, const double* q0, std::int64_t stride, Slope kind,
            std::vector<double>& s) {
  const int n = p.old_cells;
  s.assign(n, 0.0);
  if (kind == Slope::kNone || n < 2) return;
  const std::vector<double>& x = p.old_centres;
  auto q = [&](int i) { return q0[i * stride]; };
  for (int i = 0; i < n; ++i) {
    if (i == 0 || i == n - 1) {
      if (kind == Slope::kMonotonizedCentral) continue;  // no outer bound: zero slope
      const int a = i == 0 ? 0 : n - 2;
      s[i] = (q(a + 1) - q(a)) / (x[a + 1] - x[a]);
      continue;
    }
    const double hm = x[i] - x[i - 1], hp = x[i + 1] - x[i];
    const double dm = q(i) - q(i - 1), dp = q(i + 1) - q(i);
    const double central = (hm / hp * dp + hp / hm * dm) / (hm + hp);
    if (kind == Slope::kCentral) {
      s[i] = central;
    } else {
      const double h = p.old_faces[i + 1] - p.old_faces[i];
      s[i] = Minmod(central, 2 * dp / h, 2 * dm / h);
    }
  }
}

// One pass along `axis`: in has dims n (old cells along axis), returns dims with the new count.
std::vector<double> Pass(const AxisPlan& p, int axis, std::array<int, 3> n,
                         std::span<const double> in, Slope kind) {
  std::array<int, 3> m = n;
  m[axis] = p.new_cells;
  const std::array<std::int64_t, 3> in_stride{1, n[0], static_cast<std::int64_t>(n[0]) * n[1]};
  const std::array<std::int64_t, 3> out_stride{1, m[0], static_cast<std::int64_t>(m[0]) * m[1]};
  const int b = axis == 0 ? 1 : 0, c = axis == 2 ? 1 : 2;
  std::vector<double> out(static_cast<std::size_t>(m[0]) * m[1] * m[2]);
  tbb::parallel_for(tbb::blocked_range<int>(0, n[b] * n[c]), [&](const tbb::blocked_range<int>& r) {
    std::vector<double> s;
    for (int line = r.begin(); line < r.end(); ++line) {
      const int pb = line % n[b], pc = line / n[b];
      const double* q = in.data() + pb * in_stride[b] + pc * in_stride[c];
      double* o = out.data() + pb * out_stride[b] + pc * out_stride[c];
      Slopes(p, q, in_stride[axis], kind, s);
      for (int t = 0; t < p.new_cells; ++t) {
        double integral = 0;
        for (int k = p.first[t]; k < p.first[t + 1]; ++k) {
          const Overlap& v = p.overlaps[k];
          integral += v.length_m * (q[v.source * in_stride[axis]] + s[v.source] * v.offset_m);
        }
        o[t * out_stride[axis]] = integral / p.length[t];
      }
    }
  });
  return out;
}

void CheckSameBox(const TensorGrid& from, const TensorGrid& to) {
  CheckGrid(from, "from");
  CheckGrid(to, "to");
  for (int a = 0; a < 3; ++a) {
    const double tol = 1e-12 * from.Length(a);
    const double lo = from.faces_m[a].front(), hi = from.faces_m[a].back();
    const double tlo = to.faces_m[a].front(), thi = to.faces_m[a].back();
    if (std::abs(tlo - lo) > tol || std::abs(thi - hi) > tol)
      throw core::InputError(core::ValueError(fmt::format("to.faces_m[{}]", a),
                                              fmt::format("[{:.17g}, {:.17g}]", tlo, thi),
                                              "the grids must span the same box",
                                              fmt::format("[{:.17g}, {:.17g}] (m, the box of "
                                                          "'from', to 1e-12 of its length)",
                                                          lo, hi)));
  }
}

std::array<AxisPlan, 3> Plans(const TensorGrid& from, const TensorGrid& to) {
  return {BuildPlan(from.faces_m[0], to.faces_m[0]), BuildPlan(from.faces_m[1], to.faces_m[1]),
          BuildPlan(from.faces_m[2], to.faces_m[2])};
}

std::vector<double> Transfer(const std::array<AxisPlan, 3>& plans, const TensorGrid& from,
                             std::span<const double> values, Slope kind) {
  std::array<int, 3> n{from.Cells(0), from.Cells(1), from.Cells(2)};
  std::vector<double> cur = Pass(plans[0], 0, n, values, kind);
  n[0] = plans[0].new_cells;
  cur = Pass(plans[1], 1, n, cur, kind);
  n[1] = plans[1].new_cells;
  return Pass(plans[2], 2, n, cur, kind);
}

}  // namespace

void TransferCellAverages(const TensorGrid& from, std::span<const double> values,
                          const TensorGrid& to, std::span<double> out,
                          const TransferOptions& options) {
  CheckSameBox(from, to);
  detail::CheckSize("values", values.size(), static_cast<std::size_t>(from.CellCount()));
  detail::CheckSize("out", out.size(), static_cast<std::size_t>(to.CellCount()));
  const std::vector<double> result = Transfer(Plans(from, to), from, values, options.slope);
  std::copy(result.begin(), result.end(), out.begin());
}

std::vector<std::vector<double>> TransferFields(const TensorGrid& from,
                                                const std::vector<std::span<const double>>& fields,
                                                const TensorGrid& to,
                                                const TransferOptions& options) {
  CheckSameBox(from, to);
  for (std::size_t f = 0; f < fields.size(); ++f)
    detail::CheckSize(fmt::format("fields[{}]", f), fields[f].size(),
                      static_cast<std::size_t>(from.CellCount()));
  const std::array<AxisPlan, 3> plans = Plans(from, to);
  std::vector<std::vector<double>> out;
  out.reserve(fields.size());
  for (const auto& field : fields) out.push_back(Transfer(plans, from, field, options.slope));
  return out;
}

}  // namespace tpn::remesh
