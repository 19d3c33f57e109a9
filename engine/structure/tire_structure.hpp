// The tire as a structural model (issue 3, "Shell finite element" and "Modal analysis"): the
// revolved shell mesh of a case turned into a ShellModel with one A/B/D section per element, the
// rigid rim, the inflation load, and the modal analysis of the inflated tire.
//
// Element orientation. tire::ShellMesh numbers quad (j, i) as [a, b, c, d] = [(j, i), (j, i+1),
// (j+1, i+1), (j+1, i)]: counter-clockwise seen from outside, edge a→b meridional. The shell
// element takes its material axis 1 from the 1→2 edge (shell_section.hpp), and the laminate's
// axis 1 is circumferential (laminate.hpp), so the quad is re-ordered cyclically to [d, a, b, c]:
// the 1→2 edge d→a runs along the circumference, the cyclic shift keeps the counter-clockwise
// order, hence e3 = outward (away from the cavity) on every element.
//
// Sections (per element, from its group's material and its thickness t):
//   A, B, D   tire::SingleLayerStiffness (Tables 3.1/3.3: A = Q t, B = 0, D = Q t³/12), or the
//             laminate A/B/D (Eq 3.18–3.20) when the group lists plies;
//   shear     κ·G13·t with κ = TireStructureOptions::transverse_shear_ratio (5/6). ASSUMPTION:
//             the thesis gives no out-of-plane shear modulus; G13 = the group's in-plane G is
//             taken. It matters little for the (n, 0) tread modes, whose half-wavelengths are
//             ≥ 170 mm against the 15 mm tread: κ from 0.5 to 1 moves them by −2.0 … +0.7 %
//             (standard mesh, tests/validation/tire_modes_test.cpp);
//   mass      ρ t per area, rotary inertia ρ t³/12.
//
// Rim: the rim and hub are one rigid body, the 6-DOF reference node hub_node at the axle centre
// (an extra node of the model, used by no element), with every bead node tied to it (rim_tie,
// rigid_tie.hpp: u_bead = u_hub + θ_hub × (x_bead − x_hub), θ_bead = θ_hub). For modal work and
// inflation the hub is held, and then the tie is the same as clamping the beads: rim_constraints
// holds all 6 DOFs of the beads and of the hub (tests/unit/structure/tire_structure_test.cpp
// checks the two give the same operators). The rolling analysis moves the hub instead.
//
// Inflation: a uniform pressure on every element, positive along the outward e3, i.e. the cavity
// pushing the shell out (linear_static.hpp, PressureLoad).
//
// Inflated modes (InflatedModes), in this order:
//   1. K, M assembled (consistent mass);
//   2. the inflation as a geometrically nonlinear static problem: the co-rotational shell
//      (corotational.hpp) under the FOLLOWER pressure (follower_pressure.hpp), rim fixed, solved by
//      Newton (nonlinear_static.hpp; TireStructureOptions::inflation);
//   3. the tangent at the inflated equilibrium, K_t − L: the consistent tangent of the
//      co-rotational shell (material stiffness about the deformed geometry plus the exact
//      geometric part) and the pressure's load stiffness L (its symmetric part is the whole: the
//      loaded surface ends on the held beads);
//   4. K_t − L and M reduced to the free DOFs (rim DOFs removed), lowest modes by shift-invert
//      Lanczos (modal.hpp), shapes expanded back (zeros on the rim);
//   5. each mode classified by (n, m, kind) (tire/mode_classification.hpp).
// The load stiffness raises the pre-tension term of an inextensional ring mode from T0·(n²−1)²
// (dead pressure) to T0·n²(n²−1) (tire/ring_model.hpp); inflation.follower_pressure = false drops
// it, for comparison. Not included: rotation (centrifugal, Coriolis), contact, the air cavity.
#pragma once

#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>
#include <Eigen/SparseCore>

#include "core/case.hpp"
#include "structure/linear_static.hpp"
#include "structure/modal.hpp"
#include "structure/nonlinear_static.hpp"
#include "structure/rigid_tie.hpp"
#include "structure/shell_model.hpp"
#include "tire/mesh.hpp"
#include "tire/mode_classification.hpp"

namespace tpn::structure {

// NewtonOptions with the residual and increment tolerances at 1e-6 (see TireStructureOptions).
NewtonOptions InflationNewtonOptions();

struct TireStructureOptions {
  // Shear correction factor κ in the transverse shear stiffness κ·G13·t. 5/6 is Reissner's value
  // for a homogeneous section; a laminate with soft rubber between stiff cords has a lower one.
  double transverse_shear_ratio = 5.0 / 6.0;
  // Element options (drilling ratio, incompatible modes) and the mass kind for the modal analysis.
  AssemblyOptions assembly;
  // The profile's node placement and bead spacing (tire/profile.hpp).
  tire::ProfileOptions profile;
  // The inflation solve (nonlinear_static.hpp); its `assembly` is replaced by the one above.
  // Follower pressure by default; one load step suffices for 190 kPa. Tolerances 1e-6: the
  // (n, 0) frequencies then differ from a 1e-10 solve by < 0.01 Hz, and two iterations are saved.
  NewtonOptions inflation = InflationNewtonOptions();
  // The stiffness the modes are computed with at the inflated state (corotational.hpp). The
  // consistent tangent is the linearisation of the discrete model; the initial-stress one puts
  // the (n, 0) tread modes 3–5 % higher on the quick mesh and is kept for comparison.
  Tangent modal_tangent = Tangent::kConsistent;

  // False with "field = value: rule" in *why (if non-null).
  bool IsValid(std::string* why) const;
};

struct TireStructure {
  // nodes = mesh.nodes_m (same ids) and the hub node last; quads re-ordered (file comment)
  ShellModel model;
  int hub_node = 0;  // the rim/hub reference node, at the axle centre (the origin, mesh.hpp)
  RigidTie rim_tie;  // every bead node tied to hub_node
  // All 6 DOFs of every bead node and of the hub held at 0: the rim/hub as a fixed rigid body.
  std::vector<DofConstraint> rim_constraints;
  // One PressureLoad per element, case.tire.inflation_Pa, positive outward.
  std::vector<PressureLoad> inflation;
  tire::ShellMesh mesh;  // the revolved mesh the model was built from (for classification, VTK)
  TireStructureOptions options;
  double inflation_Pa = 0.0;
};

// The structural model of the case's tire: mesh by tire::BuildShellMesh(case.mesh, geometry,
// case.tire.width_m), sections, rim constraints and inflation as described in the file comment.
// Throws core::InputError for invalid options or an inadmissible material (naming the tire-file
// key), or whatever BuildShellMesh throws for an impossible geometry.
TireStructure BuildTireStructure(const core::Case& c, const TireStructureOptions& options = {});

// A progress line ("inflation solve: 0.42 s …") after each stage; may be empty.
using ProgressFn = std::function<void(const std::string&)>;

// The tire's operators linearised about its inflated state (or, uninflated, about the unloaded
// one), with the rim DOFs removed: what the modal analysis and the frequency response work on.
struct TireOperators {
  Eigen::SparseMatrix<double> stiffness;  // free × free: K, or K_t − L at the inflated state
  Eigen::SparseMatrix<double> mass;       // free × free, consistent or lumped per the options
  FreeDofs free;                          // numbering of the free DOFs among all DOFs
  int dofs = 0;                           // all DOFs of the model (ShellModel::DofCount())
  bool prestressed = false;
  double inflation_Pa = 0.0;               // pressure of the pre-stress (0 when not prestressed)
  NonlinearStaticReport inflation;         // the inflation solve (empty when not prestressed)
  double radial_growth_m = 0.0;            // as ModalAnalysis
  double tread_mean_hoop_N_m = 0.0;        // as ModalAnalysis
  double tread_mean_meridional_N_m = 0.0;  // as ModalAnalysis
  double assembly_s = 0.0;
  double prestress_s = 0.0;
  double reduction_s = 0.0;
  double total_s = 0.0;
};

// The operators of the tire inflated to structure.inflation_Pa, rim fixed. Throws
// core::NumericalError if the inflation solve fails.
TireOperators InflatedOperators(const TireStructure& structure, const ProgressFn& progress = {});
// The same without inflation (K alone).
TireOperators UninflatedOperators(const TireStructure& structure, const ProgressFn& progress = {});

// Modal analysis of the tire on its fixed rim.
struct ModalAnalysis {
  bool prestressed = false;              // about the inflated state (K_t − L)
  double inflation_Pa = 0.0;             // pressure of the pre-stress (0 when not prestressed)
  std::vector<double> frequencies_Hz;    // ascending (signed, modal.hpp)
  std::vector<tire::ModeClass> classes;  // one per mode
  Eigen::MatrixXd shapes;                // DofCount() × modes, zero on the rim, φᵀMφ = 1
  NonlinearStaticReport inflation;       // the inflation solve (empty when not prestressed)
  double radial_growth_m = 0.0;          // mean radial crown displacement when inflated
  ModalResult::Summary modal;            // factor and Lanczos of the reduced pencil
  // Membrane resultants of the inflation on the tread elements (N/m, local axes: 11 hoop,
  // 22 meridional): means over the tread group, > 0 in tension.
  double tread_mean_hoop_N_m = 0.0;
  double tread_mean_meridional_N_m = 0.0;
  double assembly_s = 0.0;   // K and M
  double prestress_s = 0.0;  // tangent K_t − L at the inflated state
  double reduction_s = 0.0;  // removal of the rim DOFs, expansion of the shapes
  double classify_s = 0.0;
  double total_s = 0.0;

  // Index of the lowest mode with this (n, m, kind), or −1.
  [[nodiscard]] int Find(int n, int m, std::string_view kind) const;
};

// The lowest options.modes modes of the operators, shapes on all DOFs, each classified on
// structure.mesh. Throws core::InputError for invalid options or a graded mesh
// (mesh.patch_grading ≠ 0), core::NumericalError if the Lanczos fails.
ModalAnalysis ModesOf(const TireStructure& structure, const TireOperators& operators,
                      const ModalOptions& options, const ProgressFn& progress = {});

// The lowest options.modes modes of the tire inflated to structure.inflation_Pa (K_t − L, M),
// rim fixed. Throws core::InputError for invalid options, core::NumericalError if a solve or the
// Lanczos fails.
ModalAnalysis InflatedModes(const TireStructure& structure, const ModalOptions& options,
                            const ProgressFn& progress = {});

// The same without the inflation pre-stress (K alone, p = 0), for comparison.
ModalAnalysis UninflatedModes(const TireStructure& structure, const ModalOptions& options,
                              const ProgressFn& progress = {});

}  // namespace tpn::structure
