#include "contact/verification.hpp"

#include <cmath>

#include "pavement/motion.hpp"
#include "pavement/surface.hpp"
#include "structure/corotational.hpp"
#include "structure/shell_model.hpp"

namespace tpn::contact {
namespace {

// The one-node contact surface of SlideOneNode.
ContactSurface OneNodeSurface(const SlidingNode& p) {
  ContactSurface s;
  s.nodes = {0};
  s.offset_m = {0.0};
  s.normal = {Eigen::Vector3d(0, 0, -1)};  // the tread's outward normal at the bottom
  s.area_m2 = {p.area_m2};
  s.mesh_nodes = 1;
  s.node_spacing_m = std::sqrt(p.area_m2);
  s.normal_stiffness_Pa_m = p.normal_stiffness_Pa_m;
  s.tangential_stiffness_Pa_m = p.tangential_stiffness_Pa_m;
  s.friction = p.friction;
  return s;
}

}  // namespace

SlidingNodeRun SlideOneNode(const SlidingNode& p) {
  constexpr double kNodeHeight_m = -0.299;  // a crown node below the axle
  structure::ShellModel model;
  model.nodes_m = {Eigen::Vector3d(0, 0, kNodeHeight_m)};
  ContactSurface surface = OneNodeSurface(p);
  structure::ShellState state = structure::ShellState::AtRest(1);
  pavement::PavementMotion still;  // the road at rest, raised into the node
  still.height_m = kNodeHeight_m + p.penetration_m;
  const pavement::PavementPose pose = pavement::PoseAt(still, 0.0);
  const pavement::Surface road = pavement::Surface::Smooth();
  const auto evaluate = [&](double slide_m, const ContactHistory& history) {
    state.displacement_m[0].x() = slide_m;
    return EvaluateContact(surface, model, state, road, pose, history, true);
  };
  SlidingNodeRun run;
  run.landed = evaluate(0.0, {});
  run.stick = evaluate(p.stick_slide_m, run.landed.history);
  run.slip = evaluate(p.slip_slide_m, run.landed.history);
  run.back = evaluate(p.return_slide_m, run.slip.history);
  surface.friction = 0.0;
  run.frictionless = evaluate(p.slip_slide_m, run.landed.history);
  return run;
}

PatchGrid TireLikeGrid(int stations, int meridional, double hx, double hy,
                       const std::function<double(double, double)>& gap) {
  PatchGrid g;
  g.stations = stations;
  g.meridional = meridional;
  for (int j = 0; j < stations; ++j) {
    const double x = hx * (j < stations / 2 ? j : j - stations);
    for (int i = 0; i < meridional; ++i) {
      const double y = hy * (i - (meridional - 1) / 2);
      g.position_m.emplace_back(x, y);
      g.gap_m.push_back(gap(x, y));
    }
  }
  return g;
}

PatchGrid EllipticPatchGrid(const EllipticPatch& e) {
  const double a = e.semi_length_m, b = e.semi_width_m;
  return TireLikeGrid(e.stations, e.meridional, e.station_spacing_m, e.meridional_spacing_m,
                      [a, b](double x, double y) {
                        const double s = std::sqrt((x / a) * (x / a) + (y / b) * (y / b)) - 1.0;
                        return s <= 0.0 ? -1e-4 : 0.05 * s * s;
                      });
}

PatchGrid CylinderCutGrid(const CylinderCut& c) {
  return TireLikeGrid(c.stations, c.meridional, c.station_spacing_m, c.meridional_spacing_m,
                      [&c](double x, double y) {
                        return std::abs(y) <= 0.05 ? x * x / (2 * c.radius_m) - c.depth_m : 1.0;
                      });
}

RollingOptions RollingVerificationOptions(double friction, double revolutions,
                                          double settle_revolutions) {
  RollingOptions o;
  o.footprint.contact.friction = friction;
  if (friction == 0.0) {  // frictionless: no dissipation at all
    o.damping_ratio = 0.0;
    o.contact_damping_ratio = 0.0;
  }
  o.revolutions = revolutions;
  o.settle_revolutions = settle_revolutions;
  return o;
}

}  // namespace tpn::contact
