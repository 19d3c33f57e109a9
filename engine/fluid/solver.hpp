// The air solver: slightly compressible Navier–Stokes LES on the stretched Cartesian grid.
//
// Equations (Eq 4.8–4.9 on fixed cells, W = 0): for the conservative variables ρ and ρU,
//   ∂ρ/∂t + ∇·(ρU) = ρ0 q                         (q: volume source, s⁻¹, e.g. a monopole)
//   ∂(ρU)/∂t + ∇·(ρUU + pI − τ) = −σ_s (ρU − ρ0 U_∞)   (σ_s > 0 only in the sponge layers)
// with the barotropic law of the thesis, ρ = ρ0(1 + p/κ) (so c² = κ/ρ0, Table 4.2), the stress
// τ = 2μe − ⅔μ(∇·U)I (Eq 4.10–4.11 with Stokes' λ1 = −⅔μ) and μ = ρ0ν + μ_t (Eq 4.12, μ_t of
// Eq 4.13, les.hpp). The sponge relaxes ρ the same way.
//
// Discretisation: eighth-order central differences of the inviscid fluxes in ξ (times dξ/dx),
// the viscous stress from fourth-order velocity gradients and a second-order divergence (the
// viscous terms matter little for acoustics at Re_h ~ 10⁴ and this keeps the stencil within the
// ghost layers), an eighth-order explicit filter of the conservative variables after each step
// (it removes the odd–even modes central differences cannot see; its error is O(h⁸) per step),
// and the 4th-order five-stage low-storage Runge–Kutta of Carpenter & Kennedy (1994). All three
// directions are filtered at once from the same field, so the ghosts are consistent.
//
// Waves: at 10 cells per wavelength (kh = 0.63) the scheme's phase-speed error is 2·10⁻⁵ and the
// filter and RK dissipation are below 10⁻⁵ per step — the λ/10 rule the thesis applies (§4.5).
// The scheme's design order is 4 (eighth order in space, fourth in time at a fixed Courant
// number; the verification asserts the observed order against 4).
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "fluid/grid.hpp"

namespace tpn::fluid {

// Air properties in the solver's own terms (Table 4.2 defaults).
struct AirModel {
  double density_kg_m3 = 1.205;               // ρ0
  double bulk_modulus_Pa = 142000.0;          // κ
  double kinematic_viscosity_m2_s = 1.51e-5;  // ν, μ0 = ρ0 ν
  double smagorinsky_constant = 0.10;         // C of Eq 4.13; 0 switches the sub-grid model off
  [[nodiscard]] double SoundSpeed_m_s() const;
};

enum class BoundaryKind {
  kOpen,      // zero normal gradient of every variable (the thesis's hood boundary Γ_H); put a
              // sponge in front of it to absorb outgoing waves
  kWall,      // wall moving tangentially with wall_velocity (the pavement Γ_P): no slip, by
              // the wall model below or by mirrored ghosts (wall_model = false)
  kSlip,      // symmetry plane: zero normal velocity, zero normal gradient of the rest
  kPeriodic,  // both faces of the axis; the axis must be made periodic
};

// Face ids: 0 = −x, 1 = +x, 2 = −y, 3 = +y, 4 = −z, 5 = +z.
struct FaceBoundary {
  BoundaryKind kind = BoundaryKind::kOpen;
  // kWall: the wall's velocity at a point of the face (the pavement moves at −V along x, or
  // rotates about O′ when cornering). Empty = at rest.
  std::function<Eigen::Vector3d(const Eigen::Vector3d& point_m)> wall_velocity;
  // kWall: how no slip is imposed. true (default): a wall model — the ghosts mirror the
  // tangential velocity (the wall is acoustically rigid) and the wall shear τ_w of the law of
  // the wall (laminar τ_w = μ0 u/y below y⁺ = 11.2, else u/u_τ = ln(E y⁺)/κ, κ = 0.41, E = 9.8;
  // u relative to the wall at the first cell's centre y) acts on the first cell's momentum.
  // The acoustic boundary layer (√(2ν/ω) < 0.1 mm above 500 Hz) and the viscous sublayer are far
  // thinner than the air's cells, so mirrored no-slip ghosts would put a spurious one-cell shear
  // layer on the wall that damps grazing sound (+1.2 dB error in the interference dip of the
  // ground-monopole verification at 8 cells per wavelength, −0.1 dB with the model). No shear
  // in Euler mode (viscous = false). false: ghosts u_g = 2u_wall − u_s, for resolved walls.
  bool wall_model = true;
  // Sponge layer inside the domain along this face: thickness (0 = none) and peak relaxation
  // rate σ_max at the face; σ rises as (d/L)² from the inner edge. 0 = automatic: 5·c/L.
  double sponge_thickness_m = 0.0;
  double sponge_rate_1_s = 0.0;
};

// A compact volume source (monopole): q(x, t) = Q(t)·G(x) with G a Gaussian of the given width,
// normalised on the grid so that Σ G·V = 1, hence ∫q dV = Q exactly.
struct VolumeSource {
  Eigen::Vector3d centre_m = Eigen::Vector3d::Zero();
  double width_m = 0.01;                    // G ∝ exp(−r²/(2 w²))
  std::function<double(double)> flow_m3_s;  // Q(t)
};

struct SolverOptions {
  AirModel air;
  std::array<FaceBoundary, 6> faces;
  // Velocity of the undisturbed air, the sponges' target. Zero: air at rest in the axle frame,
  // as under the CPX hood (thesis §4.2: "a zero speed is given to the air").
  Eigen::Vector3d ambient_velocity_m_s = Eigen::Vector3d::Zero();
  // Courant number of the step: dt·Σ_d (|u_d| + c)/h_d. The scheme's stability limit is about
  // 2.0 (the RK's imaginary-axis bound 3.34 over the stencil's peak wavenumber 1.67); 1.0 keeps
  // the time error of waves negligible.
  double courant = 1.0;
  // Filter strength σ ∈ [0, 0.5]: the grid-scale (odd–even) mode is reduced by the factor 1 − σ
  // per step and direction, a wave at 10 cells per wavelength by σ·sin⁸(π/10) = 4·10⁻⁶.
  double filter_strength = 0.05;
  // Extra filter strength in the sponge layers, rising as (d/L)² to this value at the outer
  // face (the total capped at 0.5; no effect when filter_strength = 0). Stretched sponge cells
  // reflect the short waves of a pulse before the relaxation can damp them (3.7 % echo at a growth
  // of 1.1, 9 % at 1.2, with no extra filtering); filtering them as they enter removes that echo.
  double sponge_filter_strength = 0.45;
  // Filter strength at the fluid cells whose stencil reaches an immersed body's ghost cells
  // (within kGhost cells along an axis; the larger of this and the sponge's strength applies).
  double body_filter_strength = 0.2;
  bool viscous = true;  // false: Euler equations (verification of the acoustics)

  bool IsValid(std::string* why) const;
};

// Per-cell flags for the immersed body: fluid cells are solved, ghost cells (solid cells within
// kGhost of a fluid cell) get values from the boundary condition, solid cells are idle.
enum class CellKind : std::uint8_t { kFluid = 0, kGhost = 1, kSolid = 2 };

// The conservative variables on the padded grid.
struct FlowState {
  std::vector<double> density_kg_m3;
  std::array<std::vector<double>, 3> momentum_kg_m2_s;
  void Resize(std::size_t n);
};

// Totals and extremes of a state over the fluid cells (plain data for logs and tests).
struct FlowDiagnostics {
  double mass_kg = 0;
  std::array<double, 3> momentum_kg_m_s{};
  double kinetic_energy_J = 0;
  double max_speed_m_s = 0;
  double max_abs_pressure_Pa = 0;
  bool finite = true;
};

class Solver {
 public:
  // Throws core::InputError for invalid options or boundaries that do not match the axes
  // (kPeriodic on one face only, or on an axis that is not periodic).
  Solver(Grid grid, SolverOptions options);

  // Sets the state from pressure and velocity at each cell centre (ghosts follow).
  void SetState(const std::function<void(const Eigen::Vector3d& x_m, double* pressure_Pa,
                                         Eigen::Vector3d* velocity_m_s)>& init);
  void SetUniform(double pressure_Pa, const Eigen::Vector3d& velocity_m_s);

  void AddSource(VolumeSource source);

  // The largest step the Courant number allows for the current state (and the viscous bound).
  [[nodiscard]] double StableStep() const;
  // One Runge–Kutta step of dt, then the filter. Throws core::NumericalError (naming the time,
  // the cell and the quantity) if the density becomes non-finite or negative; the solver is then
  // back at the last good state, at most 10 steps old (its time is Time_s()). At the first step
  // and with every copy of the good state (every 10 steps), dt is checked against the flow's
  // stable step: a Courant number above the scheme's limit (kCourantLimit) is refused with a
  // core::NumericalError before the step, the state unchanged.
  void Step(double dt);
  // The Courant number dt·Σ_d (|u_d| + c)/h_d beyond which the scheme is unstable: the RK's
  // imaginary-axis bound 3.34 over the stencil's peak wavenumber 1.67 (SolverOptions::courant).
  static constexpr double kCourantLimit = 2.0;

  [[nodiscard]] double Time_s() const { return time_s_; }
  void SetTime(double t) { time_s_ = t; }
  [[nodiscard]] const Grid& grid() const { return grid_; }
  [[nodiscard]] const SolverOptions& options() const { return options_; }
  [[nodiscard]] const FlowState& state() const { return q_; }
  [[nodiscard]] FlowState& mutable_state() { return q_; }
  [[nodiscard]] std::vector<CellKind>& cell_kinds() { return kind_; }
  [[nodiscard]] const std::vector<CellKind>& cell_kinds() const { return kind_; }
  // To be called after cell_kinds() changed: sets the body filter next to the non-fluid cells.
  void CellKindsChanged();

  // Pressure (ρ − ρ0)κ/ρ0 and velocity at cell (i, j, k) (ghosts included).
  [[nodiscard]] double Pressure_Pa(std::size_t index) const;
  [[nodiscard]] Eigen::Vector3d Velocity_m_s(std::size_t index) const;
  // Interpolation between cell centres (clamped to the padded grid): tricubic Lagrange for the
  // pressure (microphones, maps), trilinear for the velocity.
  [[nodiscard]] double InterpolatePressure_Pa(const Eigen::Vector3d& x_m) const;
  [[nodiscard]] Eigen::Vector3d InterpolateVelocity_m_s(const Eigen::Vector3d& x_m) const;

  [[nodiscard]] FlowDiagnostics Diagnostics() const;

  // Called after the domain boundaries are applied, before every right-hand side and the
  // filter: the immersed body fills its ghost cells here. Set by the body (immersed.hpp).
  using GhostFill = std::function<void(Solver&, FlowState&, double time_s)>;
  void SetGhostFill(GhostFill fill) { ghost_fill_ = std::move(fill); }
  // Distance to the nearest wall per padded cell (pavement and immersed body), used by the
  // near-wall limit of the Smagorinsky length; the body lowers it near itself.
  void SetWallDistance(std::vector<double> distance_m);
  [[nodiscard]] const std::vector<double>& wall_distance() const { return wall_distance_m_; }

  // Applies the domain boundaries and the body's ghost fill to q (public for the body and tests).
  void FillGhosts(FlowState& q, double time_s);

  // Checkpoints (solver_archive.cpp): the conservative state on the padded grid and the time.
  // The grid goes apart (SaveGrid / LoadGrid, grid.hpp) because a solver is built on its grid:
  //   Solver s(LoadGrid(in), options);  /* attach the body */  s.LoadState(in);
  // Not saved: what the constructor and the immersed body derive again (sponges, filter
  // ratios, cell kinds, wall distance), the sources (the caller's), and the backup of the last
  // good state, which is taken again at the next step (it is only read when a step fails).
  // LoadState throws core::InputError for a state of another grid size.
  void SaveState(io::ArchiveWriter& out) const;
  void LoadState(io::ArchiveReader& in);

 private:
  // Runge–Kutta stage `stage` (0 … 4) of a step of dt: fills the ghosts of q_, evaluates the
  // right-hand side row by row and updates dq_ and q_ (through next_, then swapped).
  void RkStage(int stage, double dt);
  void ApplyFilter(FlowState& q);
  // The wall model's shear on the first cells of row (j, k) (FaceBoundary::wall_model).
  void AddWallShear(int j, int k, const std::array<double*, 3>& vel,
                    const std::array<double*, 4>& r) const;
  void FillFace(FlowState& q, int face) const;
  void UpdateMixingLength();

  Grid grid_;
  SolverOptions options_;
  FlowState q_, dq_, next_, scratch_, last_good_;
  static constexpr int kBackupInterval = 10;  // steps between copies of the last good state
  double last_good_time_s_ = 0.0;
  int steps_since_backup_ =
      kBackupInterval;  // the first step takes a copy  // next_: the output of an RK stage
  std::vector<CellKind> kind_;
  std::vector<double> sponge_rate_1_s_;      // per padded cell
  std::vector<double> filter_ratio_;         // per padded cell: local filter strength / σ
  std::vector<double> sponge_filter_ratio_;  // the same from the sponges alone
  std::vector<double> wall_distance_m_;
  std::vector<double> mixing_length2_m2_;
  std::array<std::vector<Eigen::Vector3d>, 6> wall_velocity_;  // per face point, kWall faces
  std::vector<VolumeSource> sources_;
  std::vector<std::vector<std::pair<std::size_t, double>>> source_weights_;  // G per cell
  // Work arrays: primitive variables and the viscous stress (xx, yy, zz, xy, xz, yz).
  std::array<std::vector<double>, 3> velocity_;
  std::vector<double> pressure_;
  std::array<std::vector<double>, 6> stress_;
  // The momentum fluxes F_cz = m_c u_z + p δ_cz (those along x are formed per row in line
  // buffers, those along y at the stencil points).
  std::array<std::vector<double>, 3> flux_;
  GhostFill ghost_fill_;
  double time_s_ = 0.0;
};

}  // namespace tpn::fluid
