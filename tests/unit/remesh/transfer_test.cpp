// remesh/transfer.hpp: conservation, exactness on constant and linear fields, observed order on a
// smooth field, the MC limiter's bounds, thread-count independence and the input checks.
#include "remesh/transfer.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <random>
#include <vector>

#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include "core/error.hpp"

namespace tpn::remesh {
namespace {

const std::array<double, 3> kBox{1.0, 0.8, 0.6};

// Random stretched faces on [0, length]: widths uniform in [0.3, 1.7] times the mean.
std::vector<double> RandomFaces(int n, double length, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(0.3, 1.7);
  std::vector<double> f{0.0};
  for (int i = 0; i < n; ++i) f.push_back(f.back() + u(rng));
  for (double& v : f) v *= length / f.back();
  f.back() = length;
  return f;
}

TensorGrid RandomGrid(std::array<int, 3> n, unsigned seed) {
  std::mt19937 rng(seed);
  TensorGrid g;
  for (int a = 0; a < 3; ++a) g.faces_m[a] = RandomFaces(n[a], kBox[a], rng);
  return g;
}

// Each cell split in two halves along every axis.
TensorGrid Refine(const TensorGrid& g) {
  TensorGrid r;
  for (int a = 0; a < 3; ++a) {
    const auto& f = g.faces_m[a];
    r.faces_m[a].push_back(f.front());
    for (std::size_t i = 0; i + 1 < f.size(); ++i) {
      r.faces_m[a].push_back(0.5 * (f[i] + f[i + 1]));
      r.faces_m[a].push_back(f[i + 1]);
    }
  }
  return r;
}

std::vector<double> Volumes(const TensorGrid& g) {
  const auto wx = CellWidths(g.faces_m[0]), wy = CellWidths(g.faces_m[1]),
             wz = CellWidths(g.faces_m[2]);
  std::vector<double> v(static_cast<std::size_t>(g.CellCount()));
  for (int k = 0; k < g.Cells(2); ++k)
    for (int j = 0; j < g.Cells(1); ++j)
      for (int i = 0; i < g.Cells(0); ++i) v[FlatIndex(g, i, j, k)] = wx[i] * wy[j] * wz[k];
  return v;
}

double Total(const std::vector<double>& q, const std::vector<double>& v) {
  long double s = 0;  // reference sum in extended precision
  for (std::size_t e = 0; e < q.size(); ++e) s += static_cast<long double>(q[e]) * v[e];
  return static_cast<double>(s);
}

// 1-D average of f over [a, b] by 5-point Gauss–Legendre (error ~ h¹⁰ f⁽¹⁰⁾, far below the
// transfer's error).
double GaussAverage(const std::function<double(double)>& f, double a, double b) {
  static const double x[5] = {0.0, -0.5384693101056831, 0.5384693101056831, -0.9061798459386640,
                              0.9061798459386640};
  static const double w[5] = {0.5688888888888889, 0.4786286704993665, 0.4786286704993665,
                              0.2369268850561891, 0.2369268850561891};
  double s = 0;
  for (int q = 0; q < 5; ++q) s += w[q] * f(0.5 * (a + b) + 0.5 * (b - a) * x[q]);
  return 0.5 * s;
}

// Exact cell averages of sin(2x) cos(3y) exp(z): the tensor Gauss rule of a separable function is
// the product of the 1-D rules.
std::vector<double> SmoothAverages(const TensorGrid& g) {
  const std::array<std::function<double(double)>, 3> f{[](double x) { return std::sin(2 * x); },
                                                       [](double y) { return std::cos(3 * y); },
                                                       [](double z) { return std::exp(z); }};
  std::array<std::vector<double>, 3> avg;
  for (int a = 0; a < 3; ++a)
    for (int i = 0; i < g.Cells(a); ++i)
      avg[a].push_back(GaussAverage(f[a], g.faces_m[a][i], g.faces_m[a][i + 1]));
  std::vector<double> q(static_cast<std::size_t>(g.CellCount()));
  for (int k = 0; k < g.Cells(2); ++k)
    for (int j = 0; j < g.Cells(1); ++j)
      for (int i = 0; i < g.Cells(0); ++i)
        q[FlatIndex(g, i, j, k)] = avg[0][i] * avg[1][j] * avg[2][k];
  return q;
}

std::vector<double> Transferred(const TensorGrid& from, const std::vector<double>& q,
                                const TensorGrid& to, Slope slope) {
  std::vector<double> out(static_cast<std::size_t>(to.CellCount()));
  TransferCellAverages(from, q, to, out, TransferOptions{slope});
  return out;
}

TEST(Transfer, ConservesTheIntegralForEverySlope) {
  const TensorGrid from = RandomGrid({17, 13, 11}, 1), to = RandomGrid({23, 9, 14}, 2);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(0.5, 1.5);
  std::vector<double> q(static_cast<std::size_t>(from.CellCount()));
  for (double& v : q) v = u(rng);
  const double before = Total(q, Volumes(from));
  for (Slope s : {Slope::kCentral, Slope::kMonotonizedCentral, Slope::kNone}) {
    const double after = Total(Transferred(from, q, to, s), Volumes(to));
    // Exact conservation up to round-off (transfer.hpp): 1e-13 relative.
    EXPECT_NEAR(after, before, 1e-13 * before) << "slope " << static_cast<int>(s);
  }
}

TEST(Transfer, ReproducesConstantAndLinearFields) {
  const TensorGrid from = RandomGrid({12, 10, 9}, 4), to = RandomGrid({15, 7, 11}, 5);
  const std::vector<double> c(static_cast<std::size_t>(from.CellCount()), 2.75);
  for (Slope s : {Slope::kCentral, Slope::kMonotonizedCentral, Slope::kNone})
    for (double v : Transferred(from, c, to, s)) EXPECT_NEAR(v, 2.75, 4e-15);  // a few ulp of 2.75
  // Linear field: its cell averages are its values at the centres; kCentral's slopes (three-point
  // and one-sided) are exact for linear data, so the target averages are exact to round-off.
  auto linear = [](double x, double y, double z) { return 1.0 + 2.0 * x - 3.0 * y + 0.5 * z; };
  auto averages = [&](const TensorGrid& g) {
    const auto xc = CellCentres(g.faces_m[0]), yc = CellCentres(g.faces_m[1]),
               zc = CellCentres(g.faces_m[2]);
    std::vector<double> q(static_cast<std::size_t>(g.CellCount()));
    for (int k = 0; k < g.Cells(2); ++k)
      for (int j = 0; j < g.Cells(1); ++j)
        for (int i = 0; i < g.Cells(0); ++i) q[FlatIndex(g, i, j, k)] = linear(xc[i], yc[j], zc[k]);
    return q;
  };
  const std::vector<double> out = Transferred(from, averages(from), to, Slope::kCentral);
  const std::vector<double> exact = averages(to);
  for (std::size_t e = 0; e < out.size(); ++e) EXPECT_NEAR(out[e], exact[e], 1e-13);  // round-off
}

TEST(Transfer, CentralSlopeConvergesAtSecondOrderOnASmoothField) {
  TensorGrid from = RandomGrid({8, 7, 6}, 6), to = RandomGrid({11, 9, 10}, 7);
  std::vector<double> errors;
  std::printf("level  cells(from)  cells(to)  L2 error     order\n");
  for (int level = 0; level < 3; ++level) {
    const std::vector<double> out = Transferred(from, SmoothAverages(from), to, Slope::kCentral);
    const std::vector<double> exact = SmoothAverages(to), vol = Volumes(to);
    double e2 = 0, v = 0;
    for (std::size_t e = 0; e < out.size(); ++e) {
      e2 += (out[e] - exact[e]) * (out[e] - exact[e]) * vol[e];
      v += vol[e];
    }
    errors.push_back(std::sqrt(e2 / v));
    const double order = level ? std::log2(errors[level - 1] / errors[level]) : 0.0;
    std::printf("%5d  %11lld  %9lld  %.4e  %s\n", level, (long long)from.CellCount(),
                (long long)to.CellCount(), errors.back(),
                level ? std::to_string(order).c_str() : "-");
    // Observed order ≥ 1.7 (second-order reconstruction; MFEM-style order test).
    if (level) {
      EXPECT_GE(order, 1.7) << "level " << level;
    }
    from = Refine(from);
    to = Refine(to);
  }
}

TEST(Transfer, MonotonizedCentralCreatesNoNewExtremaOnAStep) {
  const TensorGrid from = RandomGrid({40, 5, 4}, 8), to = RandomGrid({53, 6, 3}, 9);
  const auto xc = CellCentres(from.faces_m[0]);
  std::vector<double> q(static_cast<std::size_t>(from.CellCount()));
  for (int k = 0; k < from.Cells(2); ++k)
    for (int j = 0; j < from.Cells(1); ++j)
      for (int i = 0; i < from.Cells(0); ++i)
        q[FlatIndex(from, i, j, k)] = xc[i] < 0.43 ? 1.0 : 0.0;
  const std::vector<double> mc = Transferred(from, q, to, Slope::kMonotonizedCentral);
  // Within the old range [0, 1] up to round-off (1e-15).
  for (double v : mc) {
    EXPECT_GE(v, -1e-15);
    EXPECT_LE(v, 1 + 1e-15);
  }
  // The unlimited slope does overshoot here: the test would catch a limiter that does nothing.
  const std::vector<double> central = Transferred(from, q, to, Slope::kCentral);
  const auto [lo, hi] = std::minmax_element(central.begin(), central.end());
  EXPECT_TRUE(*lo < -1e-6 || *hi > 1 + 1e-6);
}

TEST(Transfer, BitIdenticalForOneAndTwoThreads) {
  const TensorGrid from = RandomGrid({40, 35, 30}, 10), to = RandomGrid({45, 30, 38}, 11);
  std::mt19937 rng(12);
  std::normal_distribution<double> n(0.0, 1.0);
  std::vector<double> q(static_cast<std::size_t>(from.CellCount()));
  for (double& v : q) v = n(rng);
  auto run = [&](int threads, Slope s) {
    const tbb::global_control limit(tbb::global_control::max_allowed_parallelism, threads);
    return Transferred(from, q, to, s);
  };
  for (Slope s : {Slope::kCentral, Slope::kMonotonizedCentral})
    EXPECT_TRUE(run(1, s) == run(2, s)) << "slope " << static_cast<int>(s);  // bit-identical
  // TransferFields gives the same as field-by-field transfers (same plans, same arithmetic).
  const std::vector<double> q2(q.rbegin(), q.rend());
  const auto both = TransferFields(from, {q, q2}, to);
  EXPECT_TRUE(both[0] == Transferred(from, q, to, Slope::kCentral));
  EXPECT_TRUE(both[1] == Transferred(from, q2, to, Slope::kCentral));
}

TEST(Transfer, RejectsMismatchedBoxesAndSizes) {
  const TensorGrid from = RandomGrid({5, 5, 5}, 13);
  TensorGrid to = RandomGrid({6, 4, 5}, 14);
  const std::vector<double> q(125, 1.0);
  std::vector<double> out(120);
  to.faces_m[1].back() = 0.81;  // box 0.8 in y
  try {
    TransferCellAverages(from, q, to, out);
    ADD_FAILURE() << "mismatched boxes accepted";
  } catch (const core::InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("to.faces_m[1]"), std::string::npos) << m;
    EXPECT_NE(m.find("same box"), std::string::npos) << m;
  }
  to.faces_m[1].back() = 0.8;
  std::vector<double> short_out(119);
  try {
    TransferCellAverages(from, q, to, short_out);
    ADD_FAILURE() << "wrong output size accepted";
  } catch (const core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("out"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("120 values"), std::string::npos) << e.what();
  }
  EXPECT_THROW(TransferCellAverages(from, std::vector<double>(124, 1.0), to, out),
               core::InputError);
}

}  // namespace
}  // namespace tpn::remesh
