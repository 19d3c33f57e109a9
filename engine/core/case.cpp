#include "core/case.hpp"

#include <fmt/format.h>

#include <cmath>

#include "core/error.hpp"
#include "core/units.hpp"

namespace tpn::core {
namespace {

std::vector<KeyBinding<Case>> CaseHeaderKeys() {
  return {StringKey("name", &Case::name,
                    "Case name; results go to results/<name>/. Default: the file's stem."),
          StringKey("description", &Case::description, "Free text shown in reports.")};
}

std::vector<KeyBinding<TireSelection>> TireKeys() {
  using T = TireSelection;
  return {
      Required(KeyBinding<T>{
          MakeKeySpec(
              "file", ValueType::kString, "",
              "Tire file, relative to this case file (e.g. \"../tires/piarc_smooth.toml\")."),
          [](const T& t) -> std::optional<ConfigValue> { return t.file.string(); },
          [](T& t, const ConfigValue& v) { t.file = std::get<std::string>(v); },
          {}}),
      RealKey("width_mm", &T::width_m, "mm", kMmToM, 160, 210,
              "Section width; overrides the tire file (Ch 7: 180/190/200/210)."),
      RealKey("inflation_kPa", &T::inflation_Pa, "kPa", kKpaToPa, 50, 500,
              "Inflation pressure, gauge (Table 4.1: 190)."),
  };
}

std::vector<KeyBinding<OperatingPoint>> OperatingKeys() {
  using O = OperatingPoint;
  return {
      RealKey("speed_kmh", &O::speed_m_s, "km/h", kKmhToMps, 0, 200,
              "Vehicle speed (Table 4.1: 50/70/90)."),
      RealKey("load_N", &O::load_N, "N", 1.0, 100, 20000, "Wheel load (Table 4.1: 3000)."),
      RealKey("friction", &O::friction, "", 1.0, 0, 2,
              "Dynamic Coulomb friction coefficient μ (Table 4.1: 0.7)."),
      RealKey("slip_ratio", &O::slip_ratio, "", 1.0, -1, 1,
              "Longitudinal slip S = 1 − ωr/v: > 0 braking, < 0 driving, 0 free rolling."),
      RealKey("slip_angle_deg", &O::slip_angle_rad, "deg", kDegToRad, -30, 30,
              "Slip angle α (tire yaw)."),
      ChoiceKey(
          "turning", &O::turning,
          {{"straight", Turning::kStraight}, {"left", Turning::kLeft}, {"right", Turning::kRight}},
          "Straight road, or cornering about a turning centre to the left or right (§6.2)."),
      OnlyWhen(RealKey("turning_radius_m", &O::turning_radius_m, "m", 1.0, 5, 100000,
                       "Turning radius r′ of the pavement's rotation (Ch 6: 65/80/100/120)."),
               R"(turning = "left" or "right")",
               [](const O& o) { return o.turning != Turning::kStraight; }),
      BooleanKey("in_air", &O::in_air,
                 "Tire lifted off the road, rolling in air (§4.7.1, ventilation noise): no "
                 "contact; `tpn run` turns the inflated tire in the air."),
  };
}

std::vector<KeyBinding<PavementSpec>> PavementKeys() {
  using P = PavementSpec;
  auto grooved = [](const P& p) { return p.surface == Surface::kGrooved; };
  auto textured = [](const P& p) { return p.surface == Surface::kTextured; };
  const std::string g = R"(surface = "grooved")";
  const std::string t = R"(surface = "textured")";
  return {
      ChoiceKey("surface", &P::surface,
                {{"smooth", Surface::kSmooth},
                 {"grooved", Surface::kGrooved},
                 {"textured", Surface::kTextured}},
                "Rigid pavement surface: a plane, a grooved plane (§8.3.1) or a textured one."),
      OnlyWhen(
          ChoiceKey("groove_direction", &P::groove_direction,
                    {{"transverse", GrooveDirection::kTransverse},
                     {"longitudinal", GrooveDirection::kLongitudinal}},
                    "Grooves across (transverse) or along (longitudinal) the driving direction."),
          g, grooved),
      OnlyWhen(
          RealKey("groove_width_mm", &P::groove_width_m, "mm", kMmToM, 0.5, 50, "Groove width."), g,
          grooved),
      OnlyWhen(RealKey("groove_spacing_mm", &P::groove_spacing_m, "mm", kMmToM, 1, 500,
                       "Groove spacing, centre to centre."),
               g, grooved),
      OnlyWhen(
          RealKey("groove_depth_mm", &P::groove_depth_m, "mm", kMmToM, 0.1, 50, "Groove depth."), g,
          grooved),
      OnlyWhen(
          StringKey("texture_file", &P::texture_file,
                    "Measured profile (x, z CSV), relative to this case file; empty = generated."),
          t, textured),
      OnlyWhen(RealKey("texture_mpd_mm", &P::texture_mpd_m, "mm", kMmToM, 0.01, 5,
                       "Target mean profile depth (ISO 13473-1) of a generated texture."),
               t, textured),
      OnlyWhen(IntegerKey("texture_seed", &P::texture_seed, 0, 4294967295.0,
                          "Seed of a generated texture."),
               t, textured),
  };
}

std::vector<KeyBinding<AirProperties>> AirKeys() {
  using A = AirProperties;
  return {
      RealKey("temperature_C", &A::temperature_C, "°C", 1.0, -30, 60,
              "Air temperature; spectra may be corrected to 20 °C by Eq 2.2."),
      RealKey("kinematic_viscosity_m2_s", &A::kinematic_viscosity_m2_s, "m²/s", 1.0, 1e-6, 1e-4,
              "ν (Table 4.2: 1.51e-5)."),
      RealKey("bulk_modulus_Pa", &A::bulk_modulus_Pa, "Pa", 1.0, 1e4, 1e6,
              "κ in ρ = ρ0(1 + p/κ) (Table 4.2: 142000; c = √(κ/ρ0) = 343 m/s)."),
      RealKey("density_kg_m3", &A::density_kg_m3, "kg/m³", 1.0, 0.5, 2.0, "ρ0 (Table 4.2: 1.205)."),
      RealKey("smagorinsky_constant", &A::smagorinsky_constant, "", 1.0, 0, 0.5,
              "C of the Smagorinsky model, Eq 4.13 (0.10)."),
      ChoiceKey("ambient", &A::ambient, {{"hood", AirAmbient::kHood}, {"wind", AirAmbient::kWind}},
                "Far air: at rest with the axle under the CPX hood (thesis §4.2), or the wind of "
                "driving through still air (−V)."),
      RealKey("margin_mm", &A::margin_m, "mm", kMmToM, 10, 1000,
              "Clearance of the interior Ω_i around the tire and the microphones."),
      RealKey("sponge_thickness_mm", &A::sponge_thickness_m, "mm", kMmToM, 20, 3000,
              "Thickness of the absorbing sponge Ω_e around Ω_i (not at the road)."),
      RealKey("sponge_growth", &A::sponge_growth, "", 1.0, 1.0, 1.5,
              "Growth of the cell size per cell through the sponge."),
  };
}

std::vector<KeyBinding<MeshSpec>> MeshKeys() {
  using M = MeshSpec;
  return {
      ChoiceKey("preset", &M::preset,
                {{"quick", MeshPreset::kQuick},
                 {"standard", MeshPreset::kStandard},
                 {"fine", MeshPreset::kFine}},
                "quick ≈ 24×20 shell, 3·10⁴ air cells; standard 80×51, 2·10⁵ (the thesis); fine "
                "160×101, 1.6·10⁶."),
      OptionalIntegerKey("circumferential_divisions", &M::circumferential_divisions, 8, 4000,
                         "Override of the preset's circumferential divisions."),
      OptionalIntegerKey("meridional_nodes", &M::meridional_nodes, 11, 401,
                         "Override of the preset's meridional nodes."),
      RealKey("meridional_refinement", &M::meridional_refinement, "", 1.0, 1.0, 8.0,
              "The preset's meridional segments times this (to an even count), then widened with "
              "the tire (2 on quick: 41 nodes at 180 mm, 45 at 210); not with meridional_nodes."),
      OptionalIntegerKey("fluid_cells", &M::fluid_cells, 1000, 1e9,
                         "Override of the preset's air cell target."),
      ChoiceKey("air_indicator", &M::air_indicator,
                {{"pressure_gradient", AirIndicator::kPressureGradient},
                 {"velocity_gradient", AirIndicator::kVelocityGradient},
                 {"both", AirIndicator::kBoth}},
                "Field of the adaptation criterion, Eq 4.21."),
      RealKey("air_h_min_mm", &M::air_h_min_m, "mm", kMmToM, 0, 1000,
              "Smallest air cell h_min of Eq 4.21; 0 = a quarter of the λ/10 size."),
      RealKey("air_adapt_interval_revolutions", &M::air_adapt_interval_revolutions, "", 1.0, 0, 100,
              "Air grid adapted every this many revolutions; 0 = once, after 1/8."),
      BooleanKey(
          "air_adapt_while_recording", &M::air_adapt_while_recording,
          "Keep adapting the air grid while recording (each regrid's transfer is heard "
          "as a click); false = only while settling, up to 0.1 revolution before recording."),
      RealKey("patch_grading", &M::patch_grading, "", 1.0, 0.0, 0.9,
              "Circumferential grading c: stations at φ = 2πu − c·sin 2πu, spacing at the patch "
              "(1 − c)/(1 + c) of the top's. 0 = uniform (needed by modes and rolling); e.g. 0.6 "
              "for static footprints: 80 divisions as fine at the patch as 320 uniform."),
      IntegerKey("contact_points", &M::contact_points, 0, 8,
                 "Contact points per side of each tread face (n × n per face, each with its own "
                 "friction history); 0 = at the nodes, whose patch grows one station at a time."),
  };
}

std::vector<KeyBinding<RunControl>> RunKeys() {
  using R = RunControl;
  return {
      RealKey("revolutions", &R::revolutions, "", 1.0, 0.05, 100, "Tire revolutions recorded."),
      RealKey("settle_revolutions", &R::settle_revolutions, "", 1.0, 0, 100,
              "Revolutions rolled before recording, to reach steady state."),
      RealKey("structure_settle_revolutions", &R::structure_settle_revolutions, "", 1.0, 0, 100,
              "tpn run: revolutions the structure rolls alone before the air starts and "
              "settle_revolutions begin (its start rings down at a tenth of the coupled cost)."),
      RealKey("time_step_s", &R::time_step_s, "s", 1.0, 1e-8, 1e-3,
              "Structural time step (thesis: 2e-5)."),
      RealKey("fmin_Hz", &R::fmin_Hz, "Hz", 1.0, 10, 20000, "Lowest band analysed (nominal)."),
      RealKey("fmax_Hz", &R::fmax_Hz, "Hz", 1.0, 10, 20000,
              "Highest band analysed; the air mesh must carry it at 10 points per wavelength."),
      ChoiceKey("coupling", &R::coupling,
                {{"two-way", Coupling::kTwoWay}, {"one-way", Coupling::kOneWay}},
                "Fluid–structure coupling: one-way (structure → air, the default: ~3× faster) "
                "or two-way (Eq 4.14–4.20)."),
      IntegerKey("fsi_max_iterations", &R::fsi_max_iterations, 1, 200,
                 "Coupling iterations per step (15)."),
      RealKey("fsi_tolerance", &R::fsi_tolerance, "", 1.0, 1e-10, 0.5,
              "Relative stress and displacement criteria, Eq 4.19–4.20 (0.001)."),
      ChoiceKey(
          "on_fsi_failure", &R::on_fsi_failure,
          {{"stop", OnFailure::kStop}, {"continue", OnFailure::kContinue}},
          "Unconverged coupling step: stop with the last good state, or continue with a warning."),
      ChoiceKey("on_adapt_failure", &R::on_adapt_failure,
                {{"stop", OnFailure::kStop}, {"continue", OnFailure::kContinue}},
                "Air regrid that cannot reach the cell target (Eq 4.25): stop with the air as "
                "before the regrid, or continue on the closest grid with a warning."),
      ChoiceKey("structural_damping", &R::structural_damping,
                {{"mass", StructuralDamping::kMass}, {"rayleigh", StructuralDamping::kRayleigh}},
                "Tire damping while rolling, ζ = 0.04 (§3.5): rayleigh = exact at 100 and 2500 "
                "Hz, ≥ 0.0154 between (stable step ≈ 0.76×); mass = exact at 100 Hz, "
                "0.04·100 Hz/f above."),
      ChoiceKey("rolling_start", &R::rolling_start,
                {{"steady", RollingStart::kSteady}, {"spin", RollingStart::kSpin}},
                "How the tire starts rolling: steady = the velocities of steady rolling through "
                "the static footprint; spin = the footprint turned as a rigid body (F_z's start "
                "transient ≈ 5× larger)."),
      RealKey("contact_damping", &R::contact_damping, "", 1.0, 0.0, 2.0,
              "Damping ratio of the contact's penalty spring while rolling: 1 = critical (near "
              "the constraint contact's inelastic landing), 0 = undamped (the tread bounces "
              "at ≈ 1.5 kHz)."),
      IntegerKey("threads", &R::threads, 0, 1024, "Worker threads; 0 = all cores."),
      IntegerKey("seed", &R::seed, 0, 4294967295.0, "Seed of every random choice (textures, GA)."),
  };
}

std::vector<KeyBinding<MicrophoneSpec>> MicrophoneKeys() {
  using M = MicrophoneSpec;
  auto point = [](const M& m) { return m.position == MicrophonePosition::kPoint; };
  const std::string when = "position = \"point\"";
  auto coordinate = [&](std::string key, double M::*field, std::string doc) {
    return OnlyWhen(
        Required(RealKey(std::move(key), field, "mm", kMmToM, -5000, 5000, std::move(doc))), when,
        point);
  };
  return {
      StringKey("name", &M::name, "Label in outputs; default: the position's name."),
      ChoiceKey(
          "position", &M::position,
          {{"cpx_rear", MicrophonePosition::kCpxRear},
           {"cpx_front", MicrophonePosition::kCpxFront},
           {"obsi_leading", MicrophonePosition::kObsiLeading},
           {"obsi_trailing", MicrophonePosition::kObsiTrailing},
           {"point", MicrophonePosition::kPoint}},
          "ISO 11819-2 CPX (200 mm from the sidewall, 200 mm fore/aft of the axle, 100 mm up), "
          "OBSI, or any point."),
      coordinate("x_mm", &M::x_m, "Forward of the axle."),
      coordinate("y_mm", &M::y_m, "Lateral, from the tire's mid-plane."),
      coordinate("z_mm", &M::z_m, "Height above the road."),
  };
}

std::vector<KeyBinding<OutputSpec>> OutputKeys() {
  using O = OutputSpec;
  return {
      BooleanKey("probes", &O::probes, "Write probes.csv (pressure at each microphone)."),
      BooleanKey("fields", &O::fields, "Write fields/*.vtu + .pvd for ParaView."),
      RealKey("field_interval_s", &O::field_interval_s, "s", 1.0, 1e-6, 10,
              "Time between field snapshots."),
      BooleanKey("spl_map", &O::spl_map, "Write the SPL map on a plane above the road."),
      RealKey("spl_map_height_mm", &O::spl_map_height_m, "mm", kMmToM, 1, 1000,
              "Height of the SPL map's plane (thesis: 100)."),
      RealKey("spl_map_spacing_mm", &O::spl_map_spacing_m, "mm", kMmToM, 1, 200,
              "Point spacing of the SPL map."),
      RealKey("probe_sample_rate_Hz", &O::probe_sample_rate_Hz, "Hz", 1.0, 1000, 1e6,
              "Sample rate of probes.csv (thesis: 50000)."),
  };
}

DocumentSchema CaseSchema(Case& c) {
  DocumentSchema schema;
  schema.kind = "case file";
  schema.sections.push_back(
      PlainSection("case", "Identification.", MakeSection(&c, CaseHeaderKeys())));
  schema.sections.push_back(PlainSection("tire", "Which tire, how wide, how inflated.",
                                         MakeSection(&c.tire, TireKeys()), true));
  schema.sections.push_back(
      PlainSection("operating", "Operating point.", MakeSection(&c.operating, OperatingKeys())));
  schema.sections.push_back(PlainSection("pavement", "Rigid pavement surface.",
                                         MakeSection(&c.pavement, PavementKeys())));
  schema.sections.push_back(
      PlainSection("air", "Air properties (Table 4.2).", MakeSection(&c.air, AirKeys())));
  schema.sections.push_back(PlainSection("mesh", "Mesh preset and overrides (DESIGN.md §7).",
                                         MakeSection(&c.mesh, MeshKeys())));
  schema.sections.push_back(PlainSection("run", "Run control.", MakeSection(&c.run, RunKeys())));
  schema.sections.push_back(
      ArraySection("microphones",
                   "Microphones, one [[microphones]] block each; none given = CPX rear and front.",
                   &c.microphones, MicrophoneKeys));
  schema.sections.push_back(PlainSection("output", "What is written under results/<name>/.",
                                         MakeSection(&c.output, OutputKeys())));
  return schema;
}

[[noreturn]] void Fail(const Case& c, const std::string& key, std::string value,
                       std::string problem, std::string accepted) {
  InputErrorInfo info;
  info.file = c.source_file.string();
  info.line = c.source.LineOf(key);
  info.key = key;
  info.value = std::move(value);
  info.problem = std::move(problem);
  info.accepted = std::move(accepted);
  throw InputError(info);
}

// A broken rule between keys: which key to blame, and the message parts.
struct Violation {
  std::string key, value, problem, accepted;
};

std::optional<Violation> RunRule(const RunControl& r) {
  if (r.fmin_Hz < r.fmax_Hz) return std::nullopt;
  return Violation{"run.fmax_Hz", fmt::format("{:g} Hz (fmin_Hz {:g} Hz)", r.fmax_Hz, r.fmin_Hz),
                   "the band range is empty", "run.fmin_Hz < run.fmax_Hz"};
}

std::optional<Violation> PavementRule(const PavementSpec& p) {
  if (p.surface != Surface::kGrooved || p.groove_spacing_m > p.groove_width_m) return std::nullopt;
  return Violation{"pavement.groove_spacing_mm", fmt::format("{:g}", p.groove_spacing_m * 1e3),
                   fmt::format("grooves {:g} mm wide cannot be spaced closer than their width",
                               p.groove_width_m * 1e3),
                   "groove_spacing_mm > groove_width_mm"};
}

std::optional<Violation> MeshRule(const MeshSpec& m) {
  if (m.meridional_refinement == 1.0 || !m.meridional_nodes) return std::nullopt;
  return Violation{"mesh.meridional_refinement", fmt::format("{:g}", m.meridional_refinement),
                   fmt::format("mesh.meridional_nodes = {} is set, and it is used exactly as given",
                               *m.meridional_nodes),
                   "one of mesh.meridional_nodes and mesh.meridional_refinement"};
}

std::optional<Violation> MicrophoneNamesRule(const std::vector<MicrophoneSpec>& microphones) {
  for (std::size_t i = 0; i < microphones.size(); ++i)
    for (std::size_t j = 0; j < i; ++j)
      if (microphones[j].name == microphones[i].name)
        return Violation{fmt::format("microphones[{}]", i), "\"" + microphones[i].name + "\"",
                         "two microphones share a name", "a unique name per [[microphones]] block"};
  return std::nullopt;
}

// IsValid of a section: its values against the key table, then its rule between keys.
template <class T>
bool SectionIsValid(const T& section, std::vector<KeyBinding<T>> keys, const std::string& name,
                    const std::optional<Violation>& rule, std::string* why) {
  T copy = section;
  const auto bad = FirstBadValue(*MakeSection(&copy, std::move(keys)), name);
  if (!bad && !rule) return true;
  if (why) {
    *why = bad ? *bad
               : fmt::format("{} = {}: {}; accepted: {}", rule->key, rule->value, rule->problem,
                             rule->accepted);
  }
  return false;
}

// Rules that involve more than one key, reported with the file and line of the key blamed.
void CheckCrossKeys(Case& c) {
  for (auto& m : c.microphones)
    if (m.name.empty()) m.name = std::string(MicrophonePositionName(m.position));
  for (const auto& rule : {RunRule(c.run), PavementRule(c.pavement), MeshRule(c.mesh),
                           MicrophoneNamesRule(c.microphones)})
    if (rule) Fail(c, rule->key, rule->value, rule->problem, rule->accepted);
  const auto folder = c.source_file.parent_path();
  if (c.pavement.surface == Surface::kTextured && !c.pavement.texture_file.empty())
    if (const std::string problem = RegularFileProblem(folder / c.pavement.texture_file);
        !problem.empty())
      Fail(c, "pavement.texture_file", "\"" + c.pavement.texture_file + "\"",
           fmt::format("{} ({})", problem, (folder / c.pavement.texture_file).string()),
           "a profile CSV relative to the case file");
}

}  // namespace

bool TireSelection::IsValid(std::string* why) const {
  return SectionIsValid(*this, TireKeys(), "tire", std::nullopt, why);
}
bool OperatingPoint::IsValid(std::string* why) const {
  return SectionIsValid(*this, OperatingKeys(), "operating", std::nullopt, why);
}
bool PavementSpec::IsValid(std::string* why) const {
  return SectionIsValid(*this, PavementKeys(), "pavement", PavementRule(*this), why);
}
bool AirProperties::IsValid(std::string* why) const {
  return SectionIsValid(*this, AirKeys(), "air", std::nullopt, why);
}
bool MeshSpec::IsValid(std::string* why) const {
  return SectionIsValid(*this, MeshKeys(), "mesh", MeshRule(*this), why);
}
bool RunControl::IsValid(std::string* why) const {
  return SectionIsValid(*this, RunKeys(), "run", RunRule(*this), why);
}
bool MicrophoneSpec::IsValid(std::string* why) const {
  return SectionIsValid(*this, MicrophoneKeys(), "microphones", std::nullopt, why);
}
bool OutputSpec::IsValid(std::string* why) const {
  return SectionIsValid(*this, OutputKeys(), "output", std::nullopt, why);
}

bool Case::IsValid(std::string* why) const {
  for (const auto& m : microphones)
    if (!m.IsValid(why)) return false;
  const auto names = MicrophoneNamesRule(microphones);
  return tire.IsValid(why) && operating.IsValid(why) && pavement.IsValid(why) && air.IsValid(why) &&
         mesh.IsValid(why) && run.IsValid(why) &&
         SectionIsValid(output, OutputKeys(), "output", names, why);
}

double AirProperties::SoundSpeed_m_s() const {
  return std::sqrt(bulk_modulus_Pa / density_kg_m3);
}

std::string_view MicrophonePositionName(MicrophonePosition position) {
  switch (position) {
    case MicrophonePosition::kCpxRear:
      return "cpx_rear";
    case MicrophonePosition::kCpxFront:
      return "cpx_front";
    case MicrophonePosition::kObsiLeading:
      return "obsi_leading";
    case MicrophonePosition::kObsiTrailing:
      return "obsi_trailing";
    case MicrophonePosition::kPoint:
      return "point";
  }
  return "";
}

Case LoadCase(const std::filesystem::path& file) {
  Case c;
  c.source_file = file;
  auto schema = CaseSchema(c);
  c.source = ReadDocument(file, schema);
  if (c.name.empty()) c.name = file.stem().string();
  CheckCrossKeys(c);
  if (c.microphones.empty()) {
    c.microphones.push_back({"cpx_rear", MicrophonePosition::kCpxRear});
    c.microphones.push_back({"cpx_front", MicrophonePosition::kCpxFront});
  }
  const auto tire_path = file.parent_path() / c.tire.file;
  if (const std::string problem = RegularFileProblem(tire_path); !problem.empty())
    Fail(c, "tire.file", "\"" + c.tire.file.string() + "\"",
         fmt::format("{} ({})", problem, tire_path.string()),
         "a tire file relative to the case file");
  std::error_code ec;
  c.tire.file = std::filesystem::weakly_canonical(tire_path, ec);  // reads back from anywhere
  if (ec) c.tire.file = tire_path;
  c.tire_spec = LoadTireFile(tire_path);
  if (!c.source.Given("tire.width_mm")) c.tire.width_m = c.tire_spec.geometry.section_width_m;
  return c;
}

std::string ResolvedCaseText(const Case& c) {
  Case copy = c;
  const auto schema = CaseSchema(copy);
  std::string out = FormatResolved(schema, c.source);
  out += fmt::format(
      "\n# derived: speed {:.4g} m/s; free-rolling ω = v/r_e = {:.4g} rad/s; "
      "speed of sound c = √(κ/ρ0) = {:.4g} m/s\n",
      c.operating.speed_m_s,
      c.operating.speed_m_s / c.tire_spec.geometry.effective_rolling_radius_m,
      c.air.SoundSpeed_m_s());
  out += "\n" + ResolvedTireText(c.tire_spec);
  return out;
}

std::string CaseSchemaMarkdown() {
  Case c;
  return SchemaMarkdown(CaseSchema(c));
}

std::string TireSchemaMarkdown() {
  TireSpec t;
  return SchemaMarkdown(TireSchema(t));
}

}  // namespace tpn::core
