// The static problems of verification.hpp: the MacNeal–Harder set, the pressurised cylinder and
// the cantilever rolled up by an end moment. Their definitions (and sources) are in the header.
#include "structure/verification.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <numbers>
#include <vector>

#include <Eigen/Geometry>

#include "structure/benchmark_mesh.hpp"
#include "structure/linear_static.hpp"
#include "structure/nonlinear_static.hpp"
#include "structure/stress_resultants.hpp"

namespace tpn::structure {
namespace {

constexpr double kPi = std::numbers::pi;

// Exact local DOFs [u v w θx θy θz] of the patch test's field at (x, y).
Eigen::Matrix<double, 6, 1> PatchField(PatchState state, double x, double y) {
  Eigen::Matrix<double, 6, 1> d = Eigen::Matrix<double, 6, 1>::Zero();
  if (state != PatchState::kBending) {
    d[0] = 1e-3 * (x + y / 2);
    d[1] = 1e-3 * (y + x / 2);
  }
  if (state != PatchState::kMembrane) {
    d[2] = 1e-3 * (x * x + x * y + y * y) / 2;
    d[3] = 1e-3 * (x / 2 + y);   // w,y
    d[4] = -1e-3 * (x + y / 2);  // −w,x
  }
  return d;
}

StaticBenchmarkValue Solve(const ShellModel& model, const LinearStaticProblem& p,
                           const LinearStaticOptions& options, int dof, double sign) {
  LinearStaticSummary summary;
  const Eigen::VectorXd u = SolveLinearStatic(model, p, options, &summary);
  return {sign * u[dof], summary.relative_residual, summary.negative_pivots};
}

}  // namespace

ShellSection PatchTestSection(PatchState state) {
  ShellSection s = IsotropicSection(1e6, 0.25, 0.001, 0);
  if (state == PatchState::kMembraneAndBending) s.B = -1e-4 * s.A;  // offset reference surface
  return s;
}

double PatchTestError(PatchState state, bool rotated) {
  const Eigen::Matrix3d q =
      rotated
          ? Eigen::AngleAxisd(1.1, Eigen::Vector3d(0.3, -0.8, 0.5).normalized()).toRotationMatrix()
          : Eigen::Matrix3d::Identity();
  const Eigen::Vector3d shift = rotated ? Eigen::Vector3d(2.0, -1.0, 0.5) : Eigen::Vector3d::Zero();
  const std::vector<Eigen::Vector2d> xy = {{0, 0},       {0.24, 0},    {0.24, 0.12}, {0, 0.12},
                                           {0.04, 0.02}, {0.18, 0.03}, {0.16, 0.08}, {0.08, 0.08}};
  ShellModel m;
  for (const auto& p : xy) m.nodes_m.push_back(q * Eigen::Vector3d(p.x(), p.y(), 0) + shift);
  m.quads = {{0, 1, 5, 4}, {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}, {4, 5, 6, 7}};
  m.section_of_element.assign(5, 0);
  m.sections = {PatchTestSection(state)};
  const auto global = [&](std::size_t n) {
    const Eigen::Matrix<double, 6, 1> d = PatchField(state, xy[n].x(), xy[n].y());
    Eigen::Matrix<double, 6, 1> g;
    g << q * d.head<3>(), q * d.tail<3>();
    return g;
  };
  LinearStaticProblem p;
  for (int n = 0; n < 4; ++n) {
    const auto g = global(static_cast<std::size_t>(n));
    for (int c = 0; c < 6; ++c) p.constraints.push_back({n, c, g[c]});
  }
  LinearStaticSummary summary;
  const Eigen::VectorXd u = SolveLinearStatic(m, p, LinearStaticOptions{}, &summary);
  double err = 0, scale = 0;
  for (int n = 0; n < 8; ++n) {
    const auto g = global(static_cast<std::size_t>(n));
    scale = std::max(scale, g.cwiseAbs().maxCoeff());
    if (n >= 4) err = std::max(err, (u.segment<6>(GlobalDof(n, 0)) - g).cwiseAbs().maxCoeff());
  }
  return err / scale;
}

StaticBenchmarkValue ScordelisLoMidsideDeflection(int n, const ShellElementOptions& element) {
  const double radius = 25, half_length = 25, half_angle = 40 * kPi / 180;
  // s: x from midspan (0) to the diaphragm (1); t: from the crown (0) to the free edge (1).
  const GridMesh g = MapGrid(
      n, n,
      [&](double s, double t) {
        const double phi = half_angle * t;
        return Eigen::Vector3d(half_length * s, radius * std::sin(phi), radius * std::cos(phi));
      },
      IsotropicSection(4.32e8, 0.0, 0.25, 0.0));
  LinearStaticProblem p;
  FixLineI(g, n, {1, 2, 3}, &p);  // diaphragm: u_y = u_z = θ_x = 0
  FixLineI(g, 0, {0, 4, 5}, &p);  // symmetry x = 0: u_x = θ_y = θ_z = 0
  FixLineJ(g, 0, {1, 3, 5}, &p);  // symmetry y = 0: u_y = θ_x = θ_z = 0
  Deduplicate(&p);
  for (int e = 0; e < n * n; ++e) p.tractions.push_back({e, Eigen::Vector3d(0, 0, -90.0)});
  LinearStaticOptions options;
  options.assembly.element = element;
  return Solve(g.model, p, options, GlobalDof(g.Node(0, n), 2), -1.0);
}

StaticBenchmarkValue PinchedCylinderDeflection(int n) {
  const double radius = 300, half_length = 300;
  // s: x from the load plane to the diaphragm; t: φ from the loaded generator to 90°.
  const GridMesh g = MapGrid(
      n, n,
      [&](double s, double t) {
        const double phi = 0.5 * kPi * t;
        return Eigen::Vector3d(half_length * s, radius * std::sin(phi), radius * std::cos(phi));
      },
      IsotropicSection(3e6, 0.3, 3.0, 0.0));
  LinearStaticProblem p;
  FixLineI(g, n, {1, 2, 3}, &p);  // diaphragm x = L/2: u_y = u_z = θ_x = 0
  FixLineI(g, 0, {0, 4, 5}, &p);  // symmetry x = 0
  FixLineJ(g, 0, {1, 3, 5}, &p);  // symmetry y = 0
  FixLineJ(g, n, {2, 3, 4}, &p);  // symmetry z = 0
  Deduplicate(&p);
  NodalLoad load;  // P/4 on the eighth
  load.node = g.Node(0, 0);
  load.load[2] = -0.25;
  p.nodal_loads.push_back(load);
  return Solve(g.model, p, LinearStaticOptions{}, GlobalDof(g.Node(0, 0), 2), -1.0);
}

StaticBenchmarkValue PinchedHemisphereDeflection(int n) {
  const double radius = 10;
  // s: azimuth 0 … 90°, t: polar angle from 90° (equator) to 18° (hole edge).
  const GridMesh g = MapGrid(
      n, n,
      [&](double s, double t) {
        const double phi = 0.5 * kPi * s;
        const double psi = (90.0 - 72.0 * t) * kPi / 180;
        return Eigen::Vector3d(radius * std::sin(psi) * std::cos(phi),
                               radius * std::sin(psi) * std::sin(phi), radius * std::cos(psi));
      },
      IsotropicSection(6.825e7, 0.3, 0.04, 0.0));
  LinearStaticProblem p;
  FixLineI(g, 0, {1, 3, 5}, &p);                    // symmetry y = 0: u_y = θ_x = θ_z = 0
  FixLineI(g, n, {0, 4, 5}, &p);                    // symmetry x = 0: u_x = θ_y = θ_z = 0
  p.constraints.push_back({g.Node(0, 0), 2, 0.0});  // the loads are self-equilibrated
  Deduplicate(&p);
  NodalLoad out, in;
  out.node = g.Node(0, 0);  // (R, 0, 0): +1 along x
  out.load[0] = 1.0;
  in.node = g.Node(n, 0);  // (0, R, 0): −1 along y
  in.load[1] = -1.0;
  p.nodal_loads = {out, in};
  return Solve(g.model, p, LinearStaticOptions{}, GlobalDof(g.Node(0, 0), 0), 1.0);
}

StaticBenchmarkValue TwistedBeamTipDisplacement(int k, TwistedBeamLoad load) {
  const int along = 12 * k, across = 2 * k;
  const int direction = load == TwistedBeamLoad::kInPlane ? 2 : 1;
  const GridMesh g = MapGrid(
      along, across,
      [](double s, double q) {
        const double twist = 0.5 * kPi * s, y = 1.1 * (q - 0.5);
        return Eigen::Vector3d(12.0 * s, y * std::cos(twist), y * std::sin(twist));
      },
      IsotropicSection(29e6, 0.22, 0.32, 0.0));
  LinearStaticProblem p;
  FixLineI(g, 0, {0, 1, 2, 3, 4, 5}, &p);
  for (int j = 0; j <= across; ++j) {  // unit load spread consistently over the tip edge
    NodalLoad l;
    l.node = g.Node(along, j);
    l.load[direction] = (j == 0 || j == across ? 0.5 : 1.0) / across;
    p.nodal_loads.push_back(l);
  }
  return Solve(g.model, p, LinearStaticOptions{}, GlobalDof(g.Node(along, k), direction), 1.0);
}

EndMomentTip CantileverEndMomentTip(const EndMomentStrip& strip, int elements, double lambda,
                                    int load_steps) {
  const ShellSection section = IsotropicSection(strip.E, 0.0, strip.thickness, 1.0);
  const GridMesh g = MapGrid(
      elements, 1,
      [&](double s, double t) { return Eigen::Vector3d(strip.length * s, strip.width * t, 0); },
      section);
  LinearStaticProblem p;
  FixLineI(g, 0, {0, 1, 2, 3, 4, 5}, &p);
  const double moment = lambda * 2 * kPi * strip.BendingStiffness() / strip.length;
  for (int j = 0; j <= 1; ++j) {
    NodalLoad load;
    load.node = g.Node(elements, j);
    load.load(4) = -moment / 2;  // about −y: the strip curls up towards +z
    p.nodal_loads.push_back(load);
  }
  NewtonOptions options;
  options.load_steps = load_steps;
  options.tangent = Tangent::kConsistent;  // full Newton, quadratic convergence
  options.refactor_ratio = 0.0;
  const NonlinearStaticResult r = SolveNonlinearStatic(g.model, p, options);
  const Eigen::Vector3d tip = r.state.displacement_m[static_cast<std::size_t>(g.Node(elements, 0))];
  return {tip.x(), tip.z(), static_cast<int>(r.report.iterations.size())};
}

PressurisedCylinderResult SolvePressurisedCylinder(const PressurisedCylinder& c, int n_theta,
                                                   bool closed_ends) {
  const int nx = 4;  // both states are uniform along x: no edge bending to resolve
  const GridMesh g = MapGrid(
      nx, n_theta,
      [&](double s, double t) {
        const double phi = 0.5 * kPi * t;
        return Eigen::Vector3d(c.half_length_m * s, c.radius_m * std::sin(phi),
                               c.radius_m * std::cos(phi));
      },
      IsotropicSection(c.E_Pa, c.nu, c.thickness_m, 0.0));
  LinearStaticProblem p;
  FixLineI(g, 0, {0, 4, 5}, &p);        // symmetry x = 0
  FixLineJ(g, 0, {1, 3, 5}, &p);        // symmetry y = 0
  FixLineJ(g, n_theta, {2, 3, 4}, &p);  // symmetry z = 0
  Deduplicate(&p);
  for (int e = 0; e < static_cast<int>(g.model.quads.size()); ++e) {
    p.pressures.push_back({e, c.pressure_Pa});  // normals point outwards: inflation
  }
  if (closed_ends) {  // N_xx = pR/2 on the end edge, as consistent nodal forces
    for (int j = 0; j < n_theta; ++j) {
      const int a = g.Node(nx, j), b = g.Node(nx, j + 1);
      const double chord = (g.model.nodes_m[static_cast<std::size_t>(a)] -
                            g.model.nodes_m[static_cast<std::size_t>(b)])
                               .norm();
      for (int node : {a, b}) {
        NodalLoad load;
        load.node = node;
        load.load[0] = 0.5 * (0.5 * c.pressure_Pa * c.radius_m) * chord;
        p.nodal_loads.push_back(load);
      }
    }
  }
  LinearStaticSummary summary;
  const Eigen::VectorXd u = SolveLinearStatic(g.model, p, LinearStaticOptions{}, &summary);
  const std::vector<Eigen::Vector3d> n = ElementMembraneResultants(g.model, u);
  // Local e1 is the axial direction for this numbering: N = (N_xx, N_θθ, N_xθ).
  const auto element = static_cast<std::size_t>((n_theta / 2) * nx + nx / 2);
  const int node = g.Node(nx / 2, n_theta / 2);
  const Eigen::Vector3d x = g.model.nodes_m[static_cast<std::size_t>(node)];
  const Eigen::Vector3d radial(0, x.y() / c.radius_m, x.z() / c.radius_m);
  PressurisedCylinderResult r;
  r.axial_N_m = n[element][0];
  r.hoop_N_m = n[element][1];
  r.radial_growth_m = u.segment<3>(GlobalDof(node, 0)).dot(radial);
  r.relative_residual = summary.relative_residual;
  return r;
}

}  // namespace tpn::structure
