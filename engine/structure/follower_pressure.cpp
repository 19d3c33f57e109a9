// Follower pressure forces and load stiffness; formulas and sources in follower_pressure.hpp.
#include "structure/follower_pressure.hpp"

#include <cmath>
#include <utility>

#include <Eigen/Geometry>

#include <fmt/format.h>

#include "core/error.hpp"
#include "structure/corotational.hpp"

namespace tpn::structure {
namespace {

// Bilinear shape functions on [−1, 1]² (node order of ElementNodes) and their ξ, η derivatives.
struct Bilinear {
  Eigen::Vector4d n, dxi, deta;
};
Bilinear BilinearAt(double xi, double eta) {
  static constexpr double kXi[4] = {-1, 1, 1, -1};
  static constexpr double kEta[4] = {-1, -1, 1, 1};
  Bilinear b;
  for (int a = 0; a < 4; ++a) {
    b.n(a) = 0.25 * (1 + kXi[a] * xi) * (1 + kEta[a] * eta);
    b.dxi(a) = 0.25 * kXi[a] * (1 + kEta[a] * eta);
    b.deta(a) = 0.25 * kEta[a] * (1 + kXi[a] * xi);
  }
  return b;
}

// The surface's tangent vectors x,ξ and x,η at a point.
std::pair<Eigen::Vector3d, Eigen::Vector3d> Tangents(const Bilinear& b, const ElementNodes& x) {
  Eigen::Vector3d x_xi = Eigen::Vector3d::Zero(), x_eta = Eigen::Vector3d::Zero();
  for (int a = 0; a < 4; ++a) {
    x_xi += b.dxi(a) * x[a];
    x_eta += b.deta(a) * x[a];
  }
  return {x_xi, x_eta};
}

constexpr double kGauss = 0.57735026918962576;  // 1/√3

void CheckInputs(const ShellModel& model, const std::vector<Eigen::Vector3d>& positions_m,
                 const std::vector<PressureLoad>& pressures) {
  if (positions_m.size() != model.nodes_m.size()) {
    core::InputErrorInfo info;
    info.key = "positions";
    info.value = fmt::format("{} positions", positions_m.size());
    info.problem = "follower pressure: one current position per node expected";
    info.accepted = fmt::format("{}", model.nodes_m.size());
    throw core::InputError(info);
  }
  const auto ne = static_cast<int>(model.quads.size());
  for (const PressureLoad& p : pressures) {
    if (p.element < 0 || p.element >= ne || !std::isfinite(p.pressure_Pa)) {
      core::InputErrorInfo info;
      info.key = "pressure load";
      info.value = fmt::format("element {}, {} Pa", p.element, p.pressure_Pa);
      info.problem = "follower pressure: element out of range or pressure not finite";
      info.accepted = fmt::format("elements 0 … {}, finite pressure", ne - 1);
      throw core::InputError(info);
    }
  }
}

ElementNodes CurrentNodes(const ShellModel& model, const std::vector<Eigen::Vector3d>& x, int e) {
  const auto& q = model.quads[static_cast<std::size_t>(e)];
  return {x[static_cast<std::size_t>(q[0])], x[static_cast<std::size_t>(q[1])],
          x[static_cast<std::size_t>(q[2])], x[static_cast<std::size_t>(q[3])]};
}

}  // namespace

Eigen::Matrix<double, 12, 1> FollowerPressureForces(const ElementNodes& x, double pressure_Pa) {
  Eigen::Matrix<double, 12, 1> f = Eigen::Matrix<double, 12, 1>::Zero();
  for (double xi : {-kGauss, kGauss}) {
    for (double eta : {-kGauss, kGauss}) {
      const Bilinear b = BilinearAt(xi, eta);
      const auto [x_xi, x_eta] = Tangents(b, x);
      const Eigen::Vector3d area = x_xi.cross(x_eta);  // dA·n per dξ dη (Gauss weights are 1)
      for (int a = 0; a < 4; ++a) f.segment<3>(3 * a) += pressure_Pa * b.n(a) * area;
    }
  }
  return f;
}

Eigen::Matrix<double, 12, 12> FollowerPressureStiffness(const ElementNodes& x, double pressure_Pa) {
  Eigen::Matrix<double, 12, 12> k = Eigen::Matrix<double, 12, 12>::Zero();
  for (double xi : {-kGauss, kGauss}) {
    for (double eta : {-kGauss, kGauss}) {
      const Bilinear b = BilinearAt(xi, eta);
      const auto [x_xi, x_eta] = Tangents(b, x);
      // δ(x,ξ × x,η) = δx,ξ × x,η + x,ξ × δx,η = −[x,η]× δx,ξ + [x,ξ]× δx,η.
      const Eigen::Matrix3d cxi = CrossProductMatrix(x_xi), ceta = CrossProductMatrix(x_eta);
      for (int a = 0; a < 4; ++a) {
        for (int c = 0; c < 4; ++c) {
          k.block<3, 3>(3 * a, 3 * c) += pressure_Pa * b.n(a) * (cxi * b.deta(c) - ceta * b.dxi(c));
        }
      }
    }
  }
  return k;
}

Eigen::VectorXd AssembleFollowerPressure(const ShellModel& model,
                                         const std::vector<Eigen::Vector3d>& positions_m,
                                         const std::vector<PressureLoad>& pressures) {
  CheckInputs(model, positions_m, pressures);
  Eigen::VectorXd f = Eigen::VectorXd::Zero(model.DofCount());
  for (const PressureLoad& p : pressures) {
    const auto fe =
        FollowerPressureForces(CurrentNodes(model, positions_m, p.element), p.pressure_Pa);
    const auto& q = model.quads[static_cast<std::size_t>(p.element)];
    for (int a = 0; a < 4; ++a) f.segment<3>(GlobalDof(q[a], 0)) += fe.segment<3>(3 * a);
  }
  return f;
}

Eigen::SparseMatrix<double> AssemblePressureLoadStiffness(
    const ShellModel& model, const std::vector<Eigen::Vector3d>& positions_m,
    const std::vector<PressureLoad>& pressures) {
  CheckInputs(model, positions_m, pressures);
  // Summed per element first (an element may carry several pressure loads), then scattered.
  std::vector<ElementMatrix> ke(model.quads.size(), ElementMatrix::Zero());
  for (const PressureLoad& p : pressures) {
    const Eigen::Matrix<double, 12, 12> kp =
        FollowerPressureStiffness(CurrentNodes(model, positions_m, p.element), p.pressure_Pa);
    const Eigen::Matrix<double, 12, 12> sym = 0.5 * (kp + kp.transpose());
    ElementMatrix& k = ke[static_cast<std::size_t>(p.element)];
    for (int a = 0; a < 4; ++a) {
      for (int c = 0; c < 4; ++c) {
        k.block<3, 3>(kDofsPerNode * a, kDofsPerNode * c) += sym.block<3, 3>(3 * a, 3 * c);
      }
    }
  }
  return ScatterElementMatrices(model, ke);
}

}  // namespace tpn::structure
