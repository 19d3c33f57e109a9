// ExplicitIntegrator::Save / Load (explicit_dynamics.hpp): the integrator's state between steps.
#include <fmt/format.h>

#include <cmath>

#include "io/archive.hpp"
#include "structure/explicit_dynamics.hpp"

namespace tpn::structure {

void ExplicitIntegrator::Save(io::ArchiveWriter& out) const {
  out.PutInt("integrator.nodes", nodes_);
  out.PutDouble("integrator.time_step_s", dt_s_);
  out.PutDouble("integrator.time_s", time_s_);
  out.PutInt("integrator.step", step_);
  out.PutVectors3("integrator.displacement_m", state_.displacement_m);
  out.PutMatrices3("integrator.rotation", state_.rotation);
  out.PutVectors3("integrator.velocity_m_s", v_);
  out.PutVectors3("integrator.angular_velocity_rad_s", w_);
  out.PutVectors3("integrator.acceleration_m_s2", a_);
  out.PutVectors3("integrator.angular_acceleration_rad_s2", alpha_);
  out.PutVector("integrator.force", force_);
  out.PutVector("integrator.pressure_force", pressure_);
  out.PutVector("integrator.callback_force", callback_);
  const ExplicitEnergies& e = energies_;
  out.PutDoubles("integrator.energies_J",
                 std::vector<double>{e.kinetic_J, e.strain_J, e.pressure_work_J, e.callback_work_J,
                                     e.hub_work_J, e.damping_J, e.balance_error});
  out.PutDoubles(
      "integrator.energy_extremes_J",
      std::vector<double>{initial_energy_J_, max_energy_J_, max_imbalance_J_, damping_power_W_});
  const HubState& h = hub_;
  out.PutDoubles("integrator.hub",
                 std::vector<double>{h.angle_rad, h.angular_velocity_rad_s,
                                     h.angular_acceleration_rad_s2, h.torque_N_m, h.bead_moment_N_m,
                                     h.damping_moment_N_m, h.rotary_inertia_kg_m2});
  const ExplicitSummary& s = summary_;
  out.PutInt("integrator.summary_steps", s.steps);
  out.PutDoubles("integrator.summary",
                 std::vector<double>{s.max_balance_error, s.internal_force_s, s.pressure_s,
                                     s.callback_s, s.update_s, s.total_s});
}

void ExplicitIntegrator::Load(io::ArchiveReader& in) {
  const auto n = static_cast<std::size_t>(nodes_);
  if (const int saved = in.GetInt32("integrator.nodes"); saved != nodes_)
    in.Fail("integrator.nodes", fmt::format("saved for {} nodes", saved),
            fmt::format("the {} nodes of this model (the same mesh)", nodes_));
  const double dt_s = in.GetDouble("integrator.time_step_s");
  if (!(std::abs(dt_s - dt_s_) <= 1e-9 * dt_s_))
    in.Fail("integrator.time_step_s", fmt::format("{:.17g} s saved", dt_s),
            fmt::format("this model's stable step {:.17g} s within 1e-9", dt_s_));
  dt_s_ = dt_s;
  summary_.time_step_s = dt_s;
  time_s_ = in.GetDouble("integrator.time_s");
  step_ = in.GetInt32("integrator.step");
  state_.displacement_m = in.GetVectors3("integrator.displacement_m", n);
  state_.rotation = in.GetMatrices3("integrator.rotation");
  if (state_.rotation.size() != n)
    in.Fail("integrator.rotation", fmt::format("{} entries", state_.rotation.size()),
            fmt::format("{}", n));
  // The trial state's fixed nodes are never written by Step(): they must be the state's.
  trial_ = state_;
  v_ = in.GetVectors3("integrator.velocity_m_s", n);
  w_ = in.GetVectors3("integrator.angular_velocity_rad_s", n);
  a_ = in.GetVectors3("integrator.acceleration_m_s2", n);
  alpha_ = in.GetVectors3("integrator.angular_acceleration_rad_s2", n);
  const Eigen::Index dofs = force_.size();
  force_ = in.GetVector("integrator.force", dofs);
  pressure_ = in.GetVector("integrator.pressure_force", dofs);
  callback_ = in.GetVector("integrator.callback_force", dofs);
  const std::vector<double> e = in.GetDoubles("integrator.energies_J", 7);
  energies_ = {e[0], e[1], e[2], e[3], e[4], e[5], e[6]};
  const std::vector<double> x = in.GetDoubles("integrator.energy_extremes_J", 4);
  initial_energy_J_ = x[0];
  max_energy_J_ = x[1];
  max_imbalance_J_ = x[2];
  damping_power_W_ = x[3];
  const std::vector<double> h = in.GetDoubles("integrator.hub", 7);
  hub_ = {h[0], h[1], h[2], h[3], h[4], h[5], h[6]};
  summary_.steps = in.GetInt32("integrator.summary_steps");
  const std::vector<double> s = in.GetDoubles("integrator.summary", 6);
  summary_.max_balance_error = s[0];
  summary_.internal_force_s = s[1];
  summary_.pressure_s = s[2];
  summary_.callback_s = s[3];
  summary_.update_s = s[4];
  summary_.total_s = s[5];
}

}  // namespace tpn::structure
