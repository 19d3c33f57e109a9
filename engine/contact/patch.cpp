// Interpolated contact patch by marching squares; see patch.hpp.
#include "contact/patch.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <stdexcept>
#include <utility>

namespace tpn::contact {
namespace {

using Point = Eigen::Vector2d;

// The grid's node ids and neighbours (stations periodic, meridional nodes not).
struct Grid {
  const PatchGrid& g;
  [[nodiscard]] int Id(int j, int i) const {
    const int n = g.stations;
    return ((j % n) + n) % n * g.meridional + i;
  }
  [[nodiscard]] bool InContact(int id) const { return g.gap_m[id] <= 0.0; }
};

// Where the edge crosses the grid line from node a (in contact) to its neighbour b (open); c is
// the node beyond b on the same line, or −1 (patch.hpp: the √g rule; when it puts the edge
// outside a–b the quadratic through a, b, c; without c, linear in g).
Point Crossing(const PatchGrid& g, int a, int b, int c) {
  const Point& pa = g.position_m[a];
  const Point& pb = g.position_m[b];
  const double ga = g.gap_m[a];
  const double gb = g.gap_m[b];
  const double ab = (pb - pa).norm();
  double t = ga / (ga - gb);  // linear interpolation of the gap, in [0, 1)
  if (c < 0 || !(g.gap_m[c] > gb) || !(ab > 0.0)) return pa + t * (pb - pa);
  const double gc = g.gap_m[c];
  const double bc = (g.position_m[c] - pb).norm();
  // Tangential departure: √g linear beyond the edge.
  const double before_b = std::sqrt(gb) * bc / (std::sqrt(gc) - std::sqrt(gb));
  if (before_b <= ab) return pa + (1.0 - before_b / ab) * (pb - pa);
  // Otherwise the gap crosses zero with a slope (a rigid-like surface cut by the road): the
  // quadratic through (0, g_a), (ab, g_b), (ab + bc, g_c) in the distance s from a, root in [0,
  // ab].
  const double sc = ab + bc;
  const double d1 = (gb - ga) / ab;
  const double d2 = ((gc - ga) / sc - d1) / bc;  // g = ga + s·(d1 + (s − ab)·d2)
  // g = q0 + q1 s + q2 s²
  const double q2 = d2;
  const double q1 = d1 - ab * d2;
  const double q0 = ga;
  double s = ab * t;
  if (std::abs(q2) > 0.0) {
    const double disc = q1 * q1 - 4.0 * q2 * q0;
    if (disc >= 0.0) {
      const double root = std::sqrt(disc);
      // The root with g rising through zero between a and b (q1 + 2 q2 s > 0 there).
      for (double candidate : {(-q1 + root) / (2.0 * q2), (-q1 - root) / (2.0 * q2)}) {
        if (candidate >= 0.0 && candidate <= ab && q1 + 2.0 * q2 * candidate >= 0.0) {
          s = candidate;
          break;
        }
      }
    }
  }
  return pa + (s / ab) * (pb - pa);
}

}  // namespace

PatchOutline TracePatch(const PatchGrid& grid) {
  const std::size_t nodes = static_cast<std::size_t>(grid.stations) * grid.meridional;
  if (grid.stations < 3 || grid.meridional < 2 || grid.position_m.size() != nodes ||
      grid.gap_m.size() != nodes) {
    throw std::invalid_argument("TracePatch: grid sizes do not match stations × meridional");
  }
  const Grid G{grid};
  PatchOutline out;
  for (std::size_t k = 0; k < nodes; ++k) out.nodes_in_contact += grid.gap_m[k] <= 0.0 ? 1 : 0;
  if (out.nodes_in_contact == 0) return out;

  // One crossing per grid edge, shared by the two cells on either side (so that the outline's
  // segments meet exactly): keyed by the (in-contact node, open node) pair.
  std::map<std::pair<int, int>, Point> crossings;
  auto crossing = [&](int ja, int ia, int jb, int ib) -> const Point& {
    const int a = G.Id(ja, ia);
    const int b = G.Id(jb, ib);
    auto [it, inserted] = crossings.try_emplace({a, b});
    if (inserted) {
      const int jc = jb + (jb - ja);
      const int ic = ib + (ib - ia);
      const int c = (ic >= 0 && ic < grid.meridional) ? G.Id(jc, ic) : -1;
      it->second = Crossing(grid, a, b, c);
    }
    return it->second;
  };

  // Outline segments keyed by their end crossings' edge keys, chained below.
  using Key = std::pair<int, int>;
  std::map<Key, std::pair<Key, Point>> next;  // segment start edge → (end edge, start point)
  double area = 0.0;
  for (int j = 0; j < grid.stations; ++j) {
    for (int i = 0; i + 1 < grid.meridional; ++i) {
      const std::array<std::array<int, 2>, 4> corner{
          {{j, i}, {j, i + 1}, {j + 1, i + 1}, {j + 1, i}}};
      std::array<bool, 4> in{};
      int count = 0;
      for (int k = 0; k < 4; ++k) {
        in[k] = G.InContact(G.Id(corner[k][0], corner[k][1]));
        count += in[k] ? 1 : 0;
      }
      if (count == 0) continue;
      // The cell's part in contact: corners in contact and crossings, in walk order; `edge` marks
      // crossings (with their edge key) so crossing-to-crossing edges become outline segments.
      std::array<Point, 8> poly;
      std::array<Key, 8> edge;
      std::array<bool, 8> is_crossing{};
      int m = 0;
      for (int k = 0; k < 4; ++k) {
        const int l = (k + 1) % 4;
        const auto& ck = corner[k];
        const auto& cl = corner[l];
        if (in[k]) poly[m++] = grid.position_m[G.Id(ck[0], ck[1])];
        if (in[k] != in[l]) {
          const bool forward = in[k];  // crossing from the in-contact end
          const auto& a = forward ? ck : cl;
          const auto& b = forward ? cl : ck;
          poly[m] = crossing(a[0], a[1], b[0], b[1]);
          edge[m] = {G.Id(a[0], a[1]), G.Id(b[0], b[1])};
          is_crossing[m] = true;
          ++m;
        }
      }
      double cell2 = 0.0;  // twice the signed area of the cell's part in contact
      for (int k = 0; k < m; ++k) {
        const Point& p = poly[k];
        const Point& q = poly[(k + 1) % m];
        cell2 += p.x() * q.y() - q.x() * p.y();
        if (is_crossing[k] && is_crossing[(k + 1) % m]) next[edge[k]] = {edge[(k + 1) % m], p};
      }
      area += 0.5 * std::abs(cell2);
    }
  }
  out.area_m2 = area;

  // Chain the segments into closed loops.
  out.min_m = Point::Constant(std::numeric_limits<double>::infinity());
  out.max_m = -out.min_m;
  while (!next.empty()) {
    std::vector<Point> loop;
    Key key = next.begin()->first;
    while (true) {
      auto it = next.find(key);
      if (it == next.end()) break;  // an open chain (cannot happen on a closed grid surface)
      loop.push_back(it->second.second);
      out.min_m = out.min_m.cwiseMin(it->second.second);
      out.max_m = out.max_m.cwiseMax(it->second.second);
      key = it->second.first;
      next.erase(it);
    }
    out.loops_m.push_back(std::move(loop));
  }
  if (out.loops_m.empty()) {  // every node in contact: no edge (cannot happen on a tire)
    for (const Point& p : grid.position_m) {
      out.min_m = out.min_m.cwiseMin(p);
      out.max_m = out.max_m.cwiseMax(p);
    }
  }
  out.length_m = out.max_m.x() - out.min_m.x();
  out.width_m = out.max_m.y() - out.min_m.y();
  return out;
}

}  // namespace tpn::contact
