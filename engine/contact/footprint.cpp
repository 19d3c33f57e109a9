// Static footprints under load control; see footprint.hpp.
#include "contact/footprint.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <optional>

#include <fmt/format.h>
#include <Eigen/SparseCholesky>

#include "core/error.hpp"
#include "core/timing.hpp"
#include "pavement/motion.hpp"
#include "structure/explicit_dynamics.hpp"
#include "structure/follower_pressure.hpp"
#include "structure/linear_static.hpp"

namespace tpn::contact {
namespace {

using core::Clock;
using core::SecondsSince;
using SparseMatrix = Eigen::SparseMatrix<double>;

pavement::PavementPose StaticPose(double height_m) {
  pavement::PavementMotion still;
  still.height_m = height_m;
  return pavement::PoseAt(still, 0.0);
}

// The centrifugal load of a tire spinning at ω about the y axis: m_i ω² (x_i, 0, z_i) on node
// i's translations, at the positions given (FootprintOptions::spin_rad_s).
Eigen::VectorXd CentrifugalForce(const std::vector<double>& mass_kg, double spin_rad_s,
                                 const std::vector<Eigen::Vector3d>& positions_m) {
  Eigen::VectorXd f = Eigen::VectorXd::Zero(6 * static_cast<Eigen::Index>(positions_m.size()));
  const double w2 = spin_rad_s * spin_rad_s;
  for (std::size_t n = 0; n < mass_kg.size() && n < positions_m.size(); ++n) {
    const auto row = 6 * static_cast<Eigen::Index>(n);
    f(row) = mass_kg[n] * w2 * positions_m[n].x();
    f(row + 2) = mass_kg[n] * w2 * positions_m[n].z();
  }
  return f;
}

// Everything the load steps share.
struct Solver {
  Solver(const structure::TireStructure& t, const pavement::Surface& s, const FootprintOptions& o,
         const structure::CorotationalModel& c, const ContactSurface& cs,
         const FootprintProgress& p)
      : tire(t), surface(s), options(o), cr(c), contact(cs), progress(p) {}
  const structure::TireStructure& tire;
  const pavement::Surface& surface;
  const FootprintOptions& options;
  const structure::CorotationalModel& cr;
  const ContactSurface& contact;
  const FootprintProgress& progress;
  structure::FreeDofs free;
  std::vector<double> mass_kg;  // lumped translational masses when spinning, else empty
  Eigen::SimplicialLDLT<SparseMatrix, Eigen::Lower, Eigen::AMDOrdering<int>> ldlt;
  bool analyzed = false;
  bool factored = false;     // ldlt holds a usable factorisation
  int factored_active = -1;  // nodes in contact and slipping when it was computed
  int factored_slipping = -1;
  int factorizations = 0;
  double last_schur = 0.0;  // β − bᵀK⁻¹b of the last iteration: the loaded tire's k_v
  double assembly_s = 0.0, factor_s = 0.0, solve_s = 0.0;

  struct Iterate {
    structure::InternalForces internal;
    Eigen::VectorXd pressure;
    ContactEvaluation contact;
    Eigen::VectorXd residual;
  };

  // Forces at (q, z); the contact with its stiffness and height derivative (cheap), the shell
  // without its tangent (Factorize adds it when a factorisation is due).
  Iterate Evaluate(const structure::ShellState& q, double height_m,
                   const ContactHistory& history) const {
    Iterate it;
    const std::vector<Eigen::Vector3d> positions_m = q.Positions(tire.model);
    it.internal = structure::CorotationalInternalForces(cr, q, structure::Tangent::kNone);
    it.pressure = structure::AssembleFollowerPressure(tire.model, positions_m, tire.inflation);
    it.contact =
        EvaluateContact(contact, tire.model, q, surface, StaticPose(height_m), history, true);
    it.residual = it.internal.force - it.pressure - it.contact.force;
    if (!mass_kg.empty()) it.residual -= CentrifugalForce(mass_kg, options.spin_rad_s, positions_m);
    return it;
  }

  // Factorises K = K_t − L + K_c at the iterate (footprint.hpp); false if singular.
  bool Factorize(const structure::ShellState& q, const Iterate& e) {
    SparseMatrix k =
        structure::CorotationalInternalForces(cr, q, structure::Tangent::kInitialStress).tangent;
    k -= structure::AssemblePressureLoadStiffness(tire.model, q.Positions(tire.model),
                                                  tire.inflation);
    SparseMatrix kc(k.rows(), k.cols());
    kc.setFromTriplets(e.contact.stiffness.begin(), e.contact.stiffness.end());
    k += kc;
    // The centrifugal load's tangent: ∂(m ω² r⊥)/∂x = m ω² P⊥, so K loses it (spin softening);
    // on the translations' diagonal, which the shell's K already holds.
    const double w2 = options.spin_rad_s * options.spin_rad_s;
    for (std::size_t n = 0; n < mass_kg.size(); ++n) {
      const auto row = 6 * static_cast<Eigen::Index>(n);
      k.coeffRef(row, row) -= mass_kg[n] * w2;
      k.coeffRef(row + 2, row + 2) -= mass_kg[n] * w2;
    }
    const SparseMatrix k_ff = structure::RestrictToFree(k, free);
    const Clock::time_point t0 = Clock::now();
    if (!analyzed) {
      ldlt.analyzePattern(k_ff);
      analyzed = true;
    }
    ldlt.factorize(k_ff);
    ++factorizations;
    factor_s += SecondsSince(t0);
    factored = ldlt.info() == Eigen::Success;
    return factored;
  }

  // Newton on the bordered system to F_z = load_N from (q, z, history). Returns the converged
  // evaluation; q, z updated. Modified Newton: the factorisation is kept (also into the next
  // load, where its first iteration is then the tangent predictor) while the set of nodes in
  // contact and slipping is that of the factorisation and the residual falls by refactor_ratio
  // per iteration. Throws core::NumericalError when it does not converge.
  Iterate Solve(double load_N, structure::ShellState* q, double* height_m,
                const ContactHistory& history, int* iterations) {
    const double h = contact.node_spacing_m;
    const double max_dz = options.max_height_step_ratio * h;
    int previous_active = -1;
    double last_residual = 0.0;
    double previous_residual = 0.0;
    std::optional<Iterate> accepted;  // the line search's evaluation of the point it took
    for (int it = 1; it <= options.max_iterations; ++it) {
      Clock::time_point t0 = Clock::now();
      Iterate e = accepted ? std::move(*accepted) : Evaluate(*q, *height_m, history);
      accepted.reset();
      const Eigen::VectorXd r_free = structure::RestrictToFree(e.residual, free);
      const double reference = structure::RestrictToFree(e.pressure, free).norm();
      const double residual = r_free.norm() / reference;
      const double fz = e.contact.resultants.force_N.z();
      const int active = e.contact.resultants.nodes_in_contact;
      const int slipping = e.contact.resultants.nodes_slipping;
      last_residual = residual;
      if (!std::isfinite(residual)) break;
      if (residual <= options.residual_tolerance &&
          std::abs(fz - load_N) <= options.load_tolerance * load_N && active == previous_active) {
        *iterations += it - 1;
        return e;
      }
      previous_active = active;
      if (active == 0) {  // nothing touches yet: raise the pavement, nothing to solve
        *height_m += 0.1 * h;
        continue;
      }
      const bool slow = it > 1 && residual > options.refactor_ratio * previous_residual;
      previous_residual = residual;
      const bool refactor =
          !factored || slow || active != factored_active || slipping != factored_slipping;
      assembly_s += SecondsSince(t0);
      if (refactor) {
        if (!Factorize(*q, e)) break;
        factored_active = active;
        factored_slipping = slipping;
      }
      t0 = Clock::now();
      const Eigen::VectorXd a = ldlt.solve(-r_free);
      double dz = 0.0;
      Eigen::VectorXd dq = a;
      const double beta = e.contact.force_z_per_height;
      if (beta > 0.0) {
        const Eigen::VectorXd b = structure::RestrictToFree(e.contact.force_per_height, free);
        const Eigen::VectorXd c = ldlt.solve(b);
        const double schur = beta - b.dot(c);
        last_schur = schur;
        dz = schur > 0.0 ? (load_N - fz + b.dot(a)) / schur : max_dz;
        dz = std::clamp(dz, -max_dz, max_dz);
        dq += dz * c;
      }
      solve_s += SecondsSince(t0);
      if (options.report_iterations && progress) {
        progress(
            fmt::format("    iteration {:2d}: F_z {:8.1f} N (target {:.1f}), relative residual "
                        "{:.2e}, {} nodes in contact ({} slipping), pavement at {:.3f} mm{}",
                        it, fz, load_N, residual, active, slipping, *height_m * 1e3,
                        refactor ? ", refactored" : ""));
      }
      if (!dq.allFinite()) break;
      // Backtracking on the merit ‖r‖/‖f_p‖ + |F_z − W|/W: stick–slip switches can make the full
      // step cycle between two active sets (seen on textured surfaces); halving it breaks that.
      const Eigen::VectorXd dq_all = structure::ExpandFromFree(dq, free);
      const double merit = residual + std::abs(fz - load_N) / load_N;
      double step = 1.0;
      for (int halving = 0; halving < options.max_step_halvings; ++halving) {
        structure::ShellState trial = *q;
        trial.Apply(step * dq_all);
        try {
          Iterate t = Evaluate(trial, *height_m + step * dz, history);
          const double trial_merit = structure::RestrictToFree(t.residual, free).norm() /
                                         structure::RestrictToFree(t.pressure, free).norm() +
                                     std::abs(t.contact.resultants.force_N.z() - load_N) / load_N;
          if (std::isfinite(trial_merit) && trial_merit < merit) {
            accepted = std::move(t);  // the next iteration starts from this evaluation
            break;
          }
        } catch (const core::NumericalError&) {
          // an element turned inside out: a shorter step
        }
        step *= 0.5;
      }
      q->Apply(step * dq_all);
      *height_m += step * dz;
    }
    throw core::NumericalError(fmt::format(
        "footprint: the load step to {:.1f} N did not converge in {} Newton iterations (relative "
        "residual {:.3e}, pavement height {:.4f} m); try more footprint load steps or a finer mesh",
        load_N, options.max_iterations, last_residual, *height_m));
  }
};

}  // namespace

bool FootprintOptions::IsValid(std::string* why) const {
  auto fail = [why](std::string message) {
    if (why != nullptr) *why = std::move(message);
    return false;
  };
  if (!contact.IsValid(why)) return false;
  if (!(load_tolerance > 0.0 && load_tolerance <= 0.05))
    return fail(fmt::format("load_tolerance = {:g}: must be in (0, 0.05]", load_tolerance));
  if (!(residual_tolerance > 0.0 && residual_tolerance < 1.0))
    return fail(fmt::format("residual_tolerance = {:g}: must be in (0, 1)", residual_tolerance));
  if (max_iterations < 1)
    return fail(fmt::format("max_iterations = {}: must be ≥ 1", max_iterations));
  if (load_steps < 1) return fail(fmt::format("load_steps = {}: must be ≥ 1", load_steps));
  if (max_increment_cuts < 0 || max_increment_cuts > 10)
    return fail(fmt::format("max_increment_cuts = {}: must be in [0, 10]", max_increment_cuts));
  if (max_step_halvings < 0)
    return fail(fmt::format("max_step_halvings = {}: must be ≥ 0", max_step_halvings));
  if (!(refactor_ratio >= 0.0 && refactor_ratio < 1.0))
    return fail(fmt::format("refactor_ratio = {:g}: must be in [0, 1)", refactor_ratio));
  if (!(max_height_step_ratio > 0.0))
    return fail(fmt::format("max_height_step_ratio = {:g}: must be > 0", max_height_step_ratio));
  if (!(spin_rad_s >= 0.0 && spin_rad_s < 2000.0))
    return fail(fmt::format("spin_rad_s = {:g}: must be in [0, 2000)", spin_rad_s));
  return true;
}

FootprintRun SolveFootprints(const structure::TireStructure& tire, const pavement::Surface& surface,
                             std::vector<double> loads_N, const FootprintOptions& options,
                             const FootprintProgress& progress) {
  const Clock::time_point start = Clock::now();
  std::string why;
  if (!options.IsValid(&why)) {
    core::InputErrorInfo info;
    info.problem = "footprint options: " + why;
    throw core::InputError(info);
  }
  if (loads_N.empty()) {
    throw core::InputError(
        core::ValueError("--load-N", "", "no load given", "one or more loads > 0 N"));
  }
  for (double w : loads_N) {
    if (!(w > 0.0 && w < 1e5)) {
      throw core::InputError(
          core::ValueError("--load-N", w, "not a wheel load", "0 < load < 100000 N"));
    }
  }
  std::sort(loads_N.begin(), loads_N.end());
  auto say = [&](const std::string& s) {
    if (progress) progress(s);
  };

  FootprintRun run;
  run.contact = BuildContactSurface(tire.mesh, tire.inflation_Pa, options.contact);
  const structure::CorotationalModel cr =
      structure::MakeCorotationalModel(tire.model, tire.options.inflation.assembly);

  // 1. Inflation on the fixed rim (tire_structure.hpp), spinning if asked (at the rest positions:
  //    the load steps below take it where the nodes are).
  Clock::time_point t0 = Clock::now();
  structure::LinearStaticProblem inflate;
  inflate.constraints = tire.rim_constraints;
  inflate.pressures = tire.inflation;
  std::vector<double> spin_mass_kg;
  if (options.spin_rad_s > 0.0) {
    spin_mass_kg = structure::LumpMass(tire.model, structure::ExplicitOptions{}).translational_kg;
    const Eigen::VectorXd f =
        CentrifugalForce(spin_mass_kg, options.spin_rad_s, tire.model.nodes_m);
    for (std::size_t n = 0; n < spin_mass_kg.size(); ++n) {
      structure::NodalLoad load;
      load.node = static_cast<int>(n);
      load.load = f.segment<6>(6 * static_cast<Eigen::Index>(n));
      if (load.load.squaredNorm() > 0.0) inflate.nodal_loads.push_back(load);
    }
  }
  structure::NonlinearStaticResult inflated =
      structure::SolveNonlinearStatic(cr, inflate, tire.options.inflation);
  run.inflation = inflated.report;
  run.inflation_s = SecondsSince(t0);
  say(fmt::format(
      "inflation to {:.0f} kPa{}: {}", tire.inflation_Pa * 1e-3,
      options.spin_rad_s > 0.0
          ? fmt::format(", spinning at {:.3f} rad/s (centrifugal load)", options.spin_rad_s)
          : "",
      inflated.report.BriefReport()));

  Solver solver(tire, surface, options, cr, run.contact, progress);
  solver.free = structure::FreeDofsAfter(tire.model.DofCount(), tire.rim_constraints);
  solver.mass_kg = std::move(spin_mass_kg);
  auto timings = [&] {
    say(fmt::format("    assembly {:.2f} s, factor {:.2f} s ({}), solve {:.2f} s",
                    solver.assembly_s, solver.factor_s, solver.factorizations, solver.solve_s));
  };

  // 2. First touch: the pavement at the lowest outer point of the inflated tire.
  structure::ShellState q = inflated.state;
  {
    const ContactEvaluation ev =
        EvaluateContact(run.contact, tire.model, q, surface, StaticPose(0.0), {}, false);
    double lowest = std::numeric_limits<double>::infinity();
    for (const NodeContact& n : ev.nodes)
      lowest = std::min(lowest, n.point_m.z() - surface.Height_m(n.point_m.x(), n.point_m.y()));
    run.first_touch_height_m = lowest;
  }
  // Start of the first load: a membrane tire carries its load at about the inflation pressure
  // over the flattened patch, which is about half the area the undeformed tire would cut from
  // the plane (a pressed torus or sphere; e.g. Clark, "Mechanics of Pneumatic Tires", 1981,
  // ch. 8). The depth δ0 with p·A_cut(δ0)/2 = W is found from the inflated geometry, and Newton
  // starts at 0.7 δ0 — below the answer, so few nodes start deep inside.
  double height = run.first_touch_height_m;
  ContactHistory history;
  {
    const ContactEvaluation ev =
        EvaluateContact(run.contact, tire.model, q, surface, StaticPose(height), {}, false);
    std::vector<std::pair<double, double>> depth_area;  // height above first touch, area
    for (std::size_t k = 0; k < ev.nodes.size(); ++k)
      depth_area.emplace_back(ev.nodes[k].gap_m, run.contact.area_m2[k]);
    std::sort(depth_area.begin(), depth_area.end());
    double cut_m2 = 0.0;
    double delta0 = 0.0;
    for (const auto& [depth, area] : depth_area) {
      if (0.5 * tire.inflation_Pa * cut_m2 >= loads_N.front()) break;
      cut_m2 += area;
      delta0 = depth;
    }
    height += 0.7 * delta0;
    // Every node's stick point starts on the surface below where it is on the inflated tire
    // (contact.hpp; the same at any pavement height).
    history = ev.history;
  }
  double previous_load = 0.0;

  // 3. Each load from the previous one in load_steps increments; a failing increment is cut in
  // two halves from the last converged state (FootprintOptions::max_increment_cuts).
  for (double load : loads_N) {
    t0 = Clock::now();
    Footprint fp;
    fp.target_load_N = load;
    const int factorizations_before = solver.factorizations;
    Solver::Iterate e;
    const auto increment = [&](const auto& self, double from_N, double to_N, int cuts) -> void {
      const structure::ShellState q0 = q;
      const double height0 = height;
      const ContactHistory history0 = history;
      try {
        e = solver.Solve(to_N, &q, &height, history, &fp.iterations);
        history = e.contact.history;  // accept the friction state of the increment
        ++fp.increments;
      } catch (const core::NumericalError& failure) {
        if (cuts >= options.max_increment_cuts) {
          if (cuts == 0) throw;
          throw core::NumericalError(
              fmt::format("{} (the increment cut in halves {} times)", failure.what(), cuts));
        }
        q = q0;
        height = height0;
        history = history0;
        solver.factored = false;  // the factorisation was of the failed iterates
        const double middle_N = 0.5 * (from_N + to_N);
        say(fmt::format("load step {:.1f} → {:.1f} N did not converge ({}); in two halves", from_N,
                        to_N, failure.what()));
        self(self, from_N, middle_N, cuts + 1);
        self(self, middle_N, to_N, cuts + 1);
      }
    };
    for (int s = 1; s <= options.load_steps; ++s) {
      const double from = previous_load + (load - previous_load) * (s - 1) / options.load_steps;
      const double w = previous_load + (load - previous_load) * s / options.load_steps;
      increment(increment, from, w, 0);
    }
    previous_load = load;
    fp.load_N = e.contact.resultants.force_N.z();
    fp.pavement_height_m = height;
    fp.deflection_m = height - run.first_touch_height_m;
    fp.resultants = e.contact.resultants;
    fp.patch = TracePatch(ContactPatchGrid(tire.mesh, run.contact, e.contact));
    for (const NodeContact& n : e.contact.nodes) {
      fp.peak_pressure_Pa = std::max(fp.peak_pressure_Pa, n.pressure_Pa);
      fp.peak_longitudinal_Pa = std::max(fp.peak_longitudinal_Pa, std::abs(n.traction_Pa.x()));
      fp.peak_lateral_Pa = std::max(fp.peak_lateral_Pa, std::abs(n.traction_Pa.y()));
    }
    fp.mean_pressure_Pa = fp.patch.area_m2 > 0 ? fp.load_N / fp.patch.area_m2 : 0.0;
    fp.nodes = std::move(e.contact.nodes);
    fp.history = history;
    fp.vertical_stiffness_N_m = solver.last_schur;
    fp.state = q;
    fp.factorizations = solver.factorizations - factorizations_before;
    fp.seconds = SecondsSince(t0);
    say(
        fmt::format("load {:.0f} N: {} iterations, {:.2f} s; length {:.1f} mm, width {:.1f} mm, "
                    "area {:.0f} mm², peak {:.0f} kPa",
                    load, fp.iterations, fp.seconds, fp.patch.length_m * 1e3,
                    fp.patch.width_m * 1e3, fp.patch.area_m2 * 1e6, fp.peak_pressure_Pa * 1e-3));
    run.footprints.push_back(std::move(fp));
    if (options.report_iterations) timings();
  }
  run.total_s = SecondsSince(start);
  return run;
}

}  // namespace tpn::contact
