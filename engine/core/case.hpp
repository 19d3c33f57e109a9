// A case: everything one analysis needs — tire, operating point, pavement, air, mesh, run
// control, microphones, outputs. Plain data in SI units; the case file's keys carry their units
// and are converted on reading (case.cpp holds the key table: name, unit, range, doc).
// Later modules build their solver Options from these sections.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "core/config.hpp"
#include "core/tire_file.hpp"

namespace tpn::core {

struct TireSelection {
  std::filesystem::path file;   // tire file (resolved against the case file's folder)
  double width_m = 0.180;       // section width; Ch 7 varies 180–210 mm (Table 7.3)
  double inflation_Pa = 190e3;  // Table 4.1

  // False with "section.key = value: problem; accepted: …" in *why if a value is out of range
  // or a rule between keys is broken (the same checks as reading a case file).
  bool IsValid(std::string* why) const;
};

enum class Turning { kStraight, kLeft, kRight };

struct OperatingPoint {
  double speed_m_s = 70.0 / 3.6;  // vehicle speed = pavement speed in the axle frame; Table 4.1
  double load_N = 3000.0;         // wheel load; Table 4.1
  double friction = 0.7;          // dynamic Coulomb coefficient μ; Table 4.1
  double slip_ratio = 0.0;        // S = 1 − ωr/v (Eq 5.5); > 0 braking, < 0 driving
  double slip_angle_rad = 0.0;    // tire yaw α
  Turning turning = Turning::kStraight;
  double turning_radius_m = 100.0;  // r′ of the pavement's rotation about O′ (§6.2)
  // Lifted off the road, rolling in air (§4.7.1, ventilation noise): no contact, no load.
  bool in_air = false;

  // False with "section.key = value: problem; accepted: …" in *why if a value is out of range
  // or a rule between keys is broken (the same checks as reading a case file).
  bool IsValid(std::string* why) const;
};

enum class Surface { kSmooth, kGrooved, kTextured };
enum class GrooveDirection { kTransverse, kLongitudinal };

struct PavementSpec {
  Surface surface = Surface::kSmooth;
  GrooveDirection groove_direction = GrooveDirection::kTransverse;
  double groove_width_m = 0.005;    // §8.3.1 grooving
  double groove_spacing_m = 0.025;  // centre to centre
  double groove_depth_m = 0.005;
  std::string texture_file;       // x, z profile CSV; empty = generate from the spectrum
  double texture_mpd_m = 0.5e-3;  // target mean profile depth (ISO 13473-1) when generated
  std::int64_t texture_seed = 1;

  // False with "section.key = value: problem; accepted: …" in *why if a value is out of range
  // or a rule between keys is broken (the same checks as reading a case file).
  bool IsValid(std::string* why) const;
};

// What the air does far from the tire, in the axle frame.
enum class AirAmbient {
  kHood,  // at rest with the axle: the CPX hood shields the wind (thesis §4.2, "a zero speed is
          // given to the air")
  kWind,  // still air the vehicle drives through: −V along x in the axle frame
};

struct AirProperties {  // Table 4.2, air at 20 °C
  double temperature_C = 20.0;
  double kinematic_viscosity_m2_s = 1.51e-5;
  double bulk_modulus_Pa = 142000.0;   // κ in ρ = ρ0(1 + p/κ)
  double density_kg_m3 = 1.205;        // ρ0
  double smagorinsky_constant = 0.10;  // C of Eq 4.13
  AirAmbient ambient = AirAmbient::kHood;
  // The air domain: the box around the tire and the microphones, widened by margin_m, is the
  // interior Ω_i (cells ≤ λ/10 at run.fmax_Hz); the absorbing region Ω_e (sponge) of the given
  // thickness surrounds it except at the road, its cells growing by sponge_growth per cell.
  double margin_m = 0.05;
  double sponge_thickness_m = 0.2;
  double sponge_growth = 1.2;
  [[nodiscard]] double SoundSpeed_m_s() const;  // √(κ/ρ0)

  // False with "section.key = value: problem; accepted: …" in *why if a value is out of range
  // or a rule between keys is broken (the same checks as reading a case file).
  bool IsValid(std::string* why) const;
};

enum class MeshPreset { kQuick, kStandard, kFine };
enum class AirIndicator { kPressureGradient, kVelocityGradient, kBoth };  // Eq 4.21's field

struct MeshSpec {
  MeshPreset preset = MeshPreset::kStandard;     // DESIGN.md §7
  std::optional<int> circumferential_divisions;  // override of the preset
  std::optional<int> meridional_nodes;
  // The preset's meridional segments times this (rounded to an even count, so that a node stays
  // on the crown line), before the width adaptation of tire/mesh.hpp: 2 on quick gives 41 nodes
  // at the tire file's 180 mm and 45 at 210 mm, the same lateral pitch on both. Why: quick's 21
  // nodes put 4–5 across the patch, and its interpolated edge then moves with where the nodes
  // fall (a 180 mm tire's patch 104 mm wide, a 210 mm tire's 93 mm; 84–88 mm for both with 41
  // or 61 nodes). Not with meridional_nodes, which is used exactly as given.
  double meridional_refinement = 1.0;
  std::optional<std::int64_t> fluid_cells;  // target cell count of the air mesh
  // Adaptation of the air grid (Eq 4.21–4.25): the field of the criterion, the smallest cell
  // (0 = a quarter of the λ/10 size), and how often the grid is adapted during a run (in tire
  // revolutions; 0 = only once, after the first interval of 1/8 revolution), by default only
  // while the run settles: every regrid's transfer is heard at the microphones as a click.
  AirIndicator air_indicator = AirIndicator::kBoth;
  double air_h_min_m = 0.0;
  double air_adapt_interval_revolutions = 0.25;
  bool air_adapt_while_recording = false;
  // Circumferential grading c ∈ [0, 0.9): stations at φ = 2πu − c·sin 2πu (u = j/N), so the
  // spacing at the patch (φ = 0) is (1 − c)/(1 + c) of that at the top. 0 = uniform. For static
  // footprints (cheap fine patches for calibration); modal and rolling analyses need 0.
  double patch_grading = 0.0;
  // Contact points per side of each tread face (contact/contact.hpp): n × n points, each with its
  // own friction history; 0 = the node-to-surface contact, whose patch steps one station at a
  // time (the element-passing hammer, DESIGN.md §5 (e)).
  int contact_points = 4;

  // False with "section.key = value: problem; accepted: …" in *why if a value is out of range
  // or a rule between keys is broken (the same checks as reading a case file).
  bool IsValid(std::string* why) const;
};

enum class Coupling { kTwoWay, kOneWay };
enum class OnFailure { kStop, kContinue };
enum class StructuralDamping { kMass, kRayleigh };
enum class RollingStart { kSteady, kSpin };

struct RunControl {
  double revolutions = 1.0;         // recorded tire revolutions
  double settle_revolutions = 0.5;  // rolled before recording, to reach steady state
  // Rolled by the structure alone before the air starts (tpn run on the road): the structure's
  // start rings down at a tenth of the coupled step's cost. Exact one-way, where the air does
  // not act on the structure; two-way it starts from the air's absence. Standard case: F_z's
  // rms per 0.1 revolution falls 148 → 25 N over the first 0.5 revolution and stays at 12–18 N
  // after; CPX rear without the element-passing tones is 65.9 dB(A) (500–2500 Hz) with 0.5 alone
  // + 0.5 settled + 0.5 recorded, 66.0 with 1.0 settled coupled, 80.4 with 0.5 (README).
  double structure_settle_revolutions = 0.5;
  double time_step_s = 2e-5;  // the thesis's step (§6.1)
  double fmin_Hz = 100.0;     // analysed band range; fmax also sets the air mesh (λ/10)
  double fmax_Hz = 2500.0;    // the thesis's band top (§4.7.1, Eq 4.26: 500–2500 Hz)
  // One-way by default: two-way repeats each step ~3 times (Eq 4.17–4.20 at 0.1 %) for a
  // difference the README gives (the air's few pascals on a tread inflated to 190 kPa).
  Coupling coupling = Coupling::kOneWay;
  int fsi_max_iterations = 15;  // Eq 4.17–4.18
  double fsi_tolerance = 1e-3;  // Eq 4.19–4.20, relative
  OnFailure on_fsi_failure = OnFailure::kStop;
  // An air regrid whose cell-count search (Eq 4.25) cannot reach mesh.fluid_cells within its
  // tolerance: stop with the air as it was before the regrid, or go on with the closest grid.
  OnFailure on_adapt_failure = OnFailure::kStop;
  // The tire's damping while rolling (contact/rolling.hpp), the thesis's ζ = 0.04 "for all
  // frequencies" (§3.5) as near as a direct integration gets it: Rayleigh, ζ = 0.04 at 100 and
  // 2500 Hz and ≥ 0.0154 between (the default), or mass damping, ζ = 0.04 at 100 Hz and
  // 0.04·100 Hz/f above (0.0018 at the 2.2 kHz element-passing harmonic; ~1.4× faster).
  StructuralDamping structural_damping = StructuralDamping::kRayleigh;
  // How the tire is set rolling (contact/rolling.hpp, RollingOptions::steady_start): with the
  // velocities of steady rolling through the static footprint (the default), or the footprint
  // spun as a rigid body (F_z's start transient ≈ 5× larger).
  RollingStart rolling_start = RollingStart::kSteady;
  // ζ_N of the contact's normal damping while rolling (contact/contact.hpp, "Normal damping"):
  // 1 = critical, near the inelastic landing of the thesis's constraint contact; 0 = an undamped
  // penalty spring, on which the tread bounces at ≈ 1.5 kHz on the standard mesh.
  double contact_damping = 1.0;
  int threads = 0;  // 0 = all cores
  std::int64_t seed = 1;

  // False with "section.key = value: problem; accepted: …" in *why if a value is out of range
  // or a rule between keys is broken (the same checks as reading a case file).
  bool IsValid(std::string* why) const;
};

enum class MicrophonePosition { kCpxRear, kCpxFront, kObsiLeading, kObsiTrailing, kPoint };

struct MicrophoneSpec {
  std::string name;  // defaults to the position's name
  MicrophonePosition position = MicrophonePosition::kCpxRear;
  double x_m = 0, y_m = 0, z_m = 0;  // only for kPoint: axle frame, x forward, z up from the road

  // False with "section.key = value: problem; accepted: …" in *why if a value is out of range
  // or a rule between keys is broken (the same checks as reading a case file).
  bool IsValid(std::string* why) const;
};

struct OutputSpec {
  bool probes = true;              // probes.csv: pressure time series at each microphone
  bool fields = true;              // fields/*.vtu + .pvd for ParaView
  double field_interval_s = 1e-3;  // time between field snapshots
  bool spl_map = false;            // SPL map on the plane 100 mm above the road
  double spl_map_height_m = 0.1;   // thesis Figs 4.26, 5.19, 6.17
  double spl_map_spacing_m = 0.01;
  double probe_sample_rate_Hz = 50000.0;  // thesis §4.6.2

  // False with "section.key = value: problem; accepted: …" in *why if a value is out of range
  // or a rule between keys is broken (the same checks as reading a case file).
  bool IsValid(std::string* why) const;
};

struct Case {
  std::string name;  // defaults to the case file's stem
  std::string description;
  std::filesystem::path source_file;
  TireSelection tire;
  TireSpec tire_spec;  // the tire file, loaded and validated
  OperatingPoint operating;
  PavementSpec pavement;
  AirProperties air;
  MeshSpec mesh;
  RunControl run;
  std::vector<MicrophoneSpec> microphones;  // CPX rear and front when the file names none
  OutputSpec output;
  DocumentSource source;  // where each key was given (for messages and the resolved printout)

  // Every section valid, microphone names unique.
  bool IsValid(std::string* why) const;
};

// Reads and validates a case file and the tire file it names. Throws InputError naming the
// file, line, key, value and what is accepted. Nothing is written.
Case LoadCase(const std::filesystem::path& file);

// The case file with every key resolved (defaults filled in, units in comments), followed by
// the resolved tire file.
std::string ResolvedCaseText(const Case& c);

// Markdown reference of every key of case files and tire files.
std::string CaseSchemaMarkdown();
std::string TireSchemaMarkdown();

std::string_view MicrophonePositionName(MicrophonePosition position);

}  // namespace tpn::core
