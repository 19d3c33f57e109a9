// Partitioned coupling of the air and the tire across their interface (thesis §4.4).
//
// The interface conditions are d_f = d_s (Eq 4.14) and n·τ_f = n·τ_s (Eq 4.15). Each time step
// solves the air with the structure's latest interface displacement (Eq 4.17). It then solves
// the structure under the air's traction (Eq 4.18). This repeats until both criteria hold:
//   r_τ = ‖τ_f^k − τ_f^(k−1)‖ / ‖τ_f^k‖ ≤ ε_τ                      (Eq 4.19)
//   r_d = ‖d_s^k − d_f^(k−1)‖ / ‖d_f^k‖ ≤ ε_d                      (Eq 4.20)
// Both tolerances are 0.1 % by default. Iterations are capped at 15 (the thesis's values).
//
// Written as a fixed point d = S(F(d)) on the interface displacement. F is the air: displacement
// to traction. S is the structure: traction to displacement. Plain iteration diverges when the
// air's added mass on the interface exceeds the structure's own. Two accelerations fix that:
//  - kAitken: Aitken's dynamic relaxation (Küttler & Wall 2008, Comput Mech 43:61).
//  - kIqnIls: the interface quasi-Newton method with an inverse Jacobian from a least-squares
//    model (IQN-ILS; Degroote, Bathe & Vierendeels 2009, Comput Struct 87:793). It keeps the
//    secant pairs of the last `reuse_steps` steps.
//
// The coupler only sees interface vectors. Each call of F or S must start from the state at the
// beginning of the step; restoring that state is the caller's job.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <deque>
#include <functional>
#include <string>

namespace tpn::io {
class ArchiveWriter;
class ArchiveReader;
}  // namespace tpn::io

namespace tpn::fsi {

enum class Acceleration {
  kNone,    // plain (Gauss–Seidel) iteration: d^(k+1) = S(F(d^k))
  kAitken,  // dynamic relaxation
  kIqnIls,  // interface quasi-Newton, least-squares inverse Jacobian
};

struct CouplingOptions {
  double stress_tolerance = 1e-3;        // ε_τ of Eq 4.19 (thesis: 0.1 %)
  double displacement_tolerance = 1e-3;  // ε_d of Eq 4.20 (thesis: 0.1 %)
  int max_iterations = 15;               // per step (thesis: 15)
  Acceleration acceleration = Acceleration::kIqnIls;
  // Relaxation of the first iteration of a step: Aitken's starting factor, and IQN-ILS's step
  // while it has no secant pair yet.
  double initial_relaxation = 0.5;
  // IQN-ILS: steps whose secant pairs are kept (0 = this step's only).
  int reuse_steps = 8;

  // False with the key, the value and what is accepted in *why.
  bool IsValid(std::string* why) const;
};

// One coupled step: how it converged.
struct CouplingStepReport {
  int iterations = 0;
  bool converged = false;
  double stress_residual = 0;        // r_τ of the last iteration (Eq 4.19)
  double displacement_residual = 0;  // r_d of the last iteration (Eq 4.20)
};

struct CouplingStatistics {
  std::int64_t steps = 0;
  std::int64_t iterations = 0;
  std::int64_t not_converged = 0;
  int most_iterations = 0;  // largest count in one step
  [[nodiscard]] double MeanIterations() const {
    return steps > 0 ? static_cast<double>(iterations) / static_cast<double>(steps) : 0.0;
  }
};

// The coupler of one run. It keeps the acceleration's memory and the last traction from step to
// step.
class InterfaceCoupling {
 public:
  using FluidSolve = std::function<Eigen::VectorXd(const Eigen::VectorXd& displacement)>;
  using StructureSolve = std::function<Eigen::VectorXd(const Eigen::VectorXd& traction)>;

  explicit InterfaceCoupling(CouplingOptions options = {});

  // One time step. On entry `displacement` holds the predictor (e.g. the last step's value). On
  // return it holds the structure's interface displacement of the last iteration, and `traction`
  // the air's traction there. When not converged within max_iterations, the report says so and
  // the last iterate is returned; the caller decides whether to stop or go on.
  CouplingStepReport Step(const FluidSolve& fluid, const StructureSolve& structure,
                          Eigen::VectorXd& displacement, Eigen::VectorXd& traction);

  [[nodiscard]] const CouplingStatistics& statistics() const { return statistics_; }
  [[nodiscard]] const CouplingOptions& options() const { return options_; }

  // Checkpoints: the statistics, the previous step's traction (τ⁰ of Eq 4.19) and the IQN-ILS
  // secant pairs of the earlier steps, so that a resumed run iterates as the uninterrupted one.
  void Save(io::ArchiveWriter& out) const;
  void Load(io::ArchiveReader& in);
  // Forgets the earlier steps (traction and secant pairs) and sets the statistics: the coupler
  // saved after a failed step, whose attempt must not be remembered (its memory is lost, so a
  // run resumed from there takes its first iterations without it).
  void Forget(const CouplingStatistics& statistics);

 private:
  CouplingOptions options_;
  CouplingStatistics statistics_;
  Eigen::VectorXd last_traction_;  // τ of the previous step: τ^0 of Eq 4.19
  // IQN-ILS secant pairs of earlier steps, newest first: ΔR (residual differences) and ΔH
  // (differences of S(F(d))), one matrix of columns per step.
  std::deque<Eigen::MatrixXd> old_residual_differences_;
  std::deque<Eigen::MatrixXd> old_output_differences_;
};

}  // namespace tpn::fsi
