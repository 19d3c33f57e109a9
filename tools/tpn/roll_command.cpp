// `tpn roll CASE`: the rolling tire in time (issue 4, "Rolling"; contact/rolling.hpp): static
// footprint, then explicit dynamics with the pavement moving under the axle. Writes forces.csv
// (t, Fx, Fy, Fz, Mz, hub ω and torque, contact counts), tread_motion.csv (velocity and
// acceleration of the crown centre line at every station, the air model's input), patch.csv (the
// contact stresses at the end), summary.json and a ParaView time series fields/roll.pvd.
#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <numbers>

#include "cli_options.hpp"
#include "commands.hpp"
#include "contact/rolling.hpp"
#include "core/case.hpp"
#include "io/atomic_file.hpp"
#include "io/csv_writer.hpp"
#include "io/vtk.hpp"
#include "pavement/surface.hpp"
#include "pavement/texture.hpp"
#include "rolling_outputs.hpp"
#include "structure/tire_structure.hpp"
#include "tpn_version.hpp"
#include "vtk_convert.hpp"

namespace tpn::cli {
namespace {

struct RollArgs {
  std::string case_file;
  std::string out;
  std::string preset;
  std::string surface_file;
  double revolutions = -1;         // < 0: the case's run.revolutions
  double settle_revolutions = -1;  // < 0: the case's run.settle_revolutions
  double slip_ratio = std::nan("");
  double slip_angle_deg = std::nan("");
  double turn_radius_m = std::nan("");
  std::string turn;  // left | right | straight; empty: the case's
  double speed_kmh = std::nan("");
  double load_N = std::nan("");
  double free_rolling_omega = std::nan("");
  double mass_scaling = 1.0;
  int snapshots_per_revolution = 20;
};

std::string PatchCsv(const contact::RollingResult& r) {
  std::vector<std::vector<std::string>> rows;
  const auto& nodes = r.last_contact.nodes;
  for (std::size_t k = 0; k < nodes.size(); ++k) {
    const contact::NodeContact& n = nodes[k];
    if (n.state == contact::NodeState::kOpen) continue;
    rows.push_back(
        {std::to_string(r.footprint.contact.nodes[k]), fmt::format("{:.3f}", n.point_m.x() * 1e3),
         fmt::format("{:.3f}", n.point_m.y() * 1e3), fmt::format("{:.2f}", n.pressure_Pa * 1e-3),
         fmt::format("{:.2f}", n.traction_Pa.x() * 1e-3),
         fmt::format("{:.2f}", n.traction_Pa.y() * 1e-3),
         n.state == contact::NodeState::kStick ? "stick" : "slip",
         fmt::format("{:.4f}", n.slip_m * 1e3)});
  }
  return io::FormatCsv({"node", "x_mm", "y_mm", "vertical_kPa", "longitudinal_kPa", "lateral_kPa",
                        "state", "slip_mm"},
                       rows);
}

int RunRoll(RollArgs args) {
  core::Case c = core::LoadCase(args.case_file);
  ApplyPresetOption(args.preset, c.mesh);
  if (!args.surface_file.empty()) {
    c.pavement.surface = core::Surface::kTextured;
    c.pavement.texture_file = std::filesystem::absolute(args.surface_file).string();
  }
  if (std::isfinite(args.slip_ratio)) c.operating.slip_ratio = args.slip_ratio;
  if (std::isfinite(args.slip_angle_deg))
    c.operating.slip_angle_rad = args.slip_angle_deg * std::numbers::pi / 180.0;
  if (std::isfinite(args.speed_kmh)) c.operating.speed_m_s = args.speed_kmh / 3.6;
  if (std::isfinite(args.load_N)) c.operating.load_N = args.load_N;
  if (!args.turn.empty()) {
    c.operating.turning = args.turn == "left"    ? core::Turning::kLeft
                          : args.turn == "right" ? core::Turning::kRight
                                                 : core::Turning::kStraight;
  }
  if (std::isfinite(args.turn_radius_m)) {
    c.operating.turning_radius_m = args.turn_radius_m;
    if (c.operating.turning == core::Turning::kStraight) c.operating.turning = core::Turning::kLeft;
  }
  std::string why;
  if (!c.operating.IsValid(&why)) throw OptionError("operating point", "", why, "see --help");
  contact::RollingOptions options = contact::RollingOptionsOf(c);
  if (args.revolutions > 0) options.revolutions = args.revolutions;
  if (args.settle_revolutions >= 0) options.settle_revolutions = args.settle_revolutions;
  options.mass_scaling = args.mass_scaling;
  if (!options.IsValid(&why)) throw OptionError("roll options", "", why, "see --help");
  if (args.snapshots_per_revolution < 0 || args.snapshots_per_revolution > 1000) {
    throw OptionError("--snapshots", std::to_string(args.snapshots_per_revolution), "out of range",
                      "0 to 1000 per revolution");
  }
  contact::RollingSetup setup = contact::SetupFromCase(c.operating);
  setup.free_rolling_omega_rad_s = args.free_rolling_omega;
  const std::filesystem::path out = args.out.empty()
                                        ? std::filesystem::path("results") / c.name / "roll"
                                        : std::filesystem::path(args.out);
  const pavement::Surface surface =
      pavement::SurfaceFromCase(c.pavement, c.source_file.parent_path());
  const structure::TireStructure tire = structure::BuildTireStructure(c);
  fmt::print("{}: {} tire, {:.0f} kPa, {:.0f} N, {:.1f} km/h, μ = {:g}, on {}\n", args.case_file,
             c.tire_spec.name, tire.inflation_Pa * 1e-3, setup.load_N, setup.speed_m_s * 3.6,
             c.operating.friction, surface.Describe());
  fmt::print("mesh: {} × {} nodes, {} shells, {} DOFs\n", tire.mesh.circumferential_divisions,
             tire.mesh.meridional_nodes, tire.model.quads.size(), tire.model.DofCount());
  std::fflush(stdout);

  // Output sampled during the run: the crown centre line and the field snapshots. The folders are
  // made when the first snapshot is written (a run refused before it starts writes nothing).
  const int stations = tire.mesh.circumferential_divisions;
  const int crown = tire.mesh.meridional_nodes / 2;
  std::vector<std::vector<std::string>> motion_rows;
  std::vector<io::PvdEntry> snapshots;
  const double sample_s = c.run.time_step_s;
  double next_sample_t = 0.0;
  double next_snapshot_t = 0.0;
  double snapshot_s = 0.0;
  const contact::RollingObserver observer = [&](const contact::RollingFrame& f) {
    if (!f.recording) return;
    const double t = f.integrator.Time();
    if (snapshot_s == 0.0) {
      const double omega = std::abs(f.integrator.Hub().angular_velocity_rad_s);
      snapshot_s = args.snapshots_per_revolution > 0
                       ? 2 * std::numbers::pi / omega / args.snapshots_per_revolution
                       : 1e300;
      next_snapshot_t = t;
      next_sample_t = t;
    }
    if (t + 1e-12 >= next_sample_t) {
      next_sample_t += sample_s;
      std::vector<std::string> row{fmt::format("{:.7f}", t)};
      for (int j = 0; j < stations; ++j) {
        const int n = tire.mesh.NodeId(j, crown);
        const Eigen::Vector3d& v = f.integrator.Velocities()[n];
        const Eigen::Vector3d& a = f.integrator.Accelerations()[n];
        row.push_back(fmt::format("{:.5g}", v.x()));
        row.push_back(fmt::format("{:.5g}", v.z()));
        row.push_back(fmt::format("{:.5g}", a.x()));
        row.push_back(fmt::format("{:.5g}", a.z()));
      }
      motion_rows.push_back(std::move(row));
    }
    if (t + 1e-12 >= next_snapshot_t) {
      next_snapshot_t += snapshot_s;
      io::VtuGrid grid = ShellGrid(tire.mesh);
      const std::size_t nodes = tire.mesh.nodes_m.size();
      io::VtuVectorArray u{"displacement_m", {}};
      io::VtuVectorArray v{"velocity_m_s", {}};
      io::VtuVectorArray a{"acceleration_m_s2", {}};
      io::VtuScalarArray p{"vertical_stress_kPa", std::vector<double>(nodes, 0.0)};
      for (std::size_t n = 0; n < nodes; ++n) {
        u.values.push_back(ToArray(f.integrator.State().displacement_m[n]));
        v.values.push_back(ToArray(f.integrator.Velocities()[n]));
        a.values.push_back(ToArray(f.integrator.Accelerations()[n]));
      }
      for (std::size_t k = 0; k < f.contact.nodes.size(); ++k)
        p.values[f.surface.nodes[k]] = f.contact.nodes[k].pressure_Pa * 1e-3;
      grid.point_scalars.push_back(std::move(p));
      grid.point_vectors.push_back(std::move(u));
      grid.point_vectors.push_back(std::move(v));
      grid.point_vectors.push_back(std::move(a));
      if (snapshots.empty()) io::CreateOutputDirectory(out / "fields");
      const std::string name = fmt::format("roll_{:04d}.vtu", snapshots.size());
      io::WriteVtu(out / "fields" / name, grid);
      snapshots.push_back({t, std::filesystem::path(name)});
    }
  };
  const auto t0 = std::chrono::steady_clock::now();
  const contact::RollingResult r = contact::Roll(
      tire, surface, setup, options,
      [](const std::string& line) {
        fmt::print("  {}\n", line);
        std::fflush(stdout);
      },
      observer);

  std::vector<std::string> motion_header{"t_s"};
  for (int j = 0; j < stations; ++j) {
    for (const char* q : {"vx", "vz", "ax", "az"})
      motion_header.push_back(fmt::format("{}_{}", q, j));
  }
  io::CreateOutputDirectory(out / "fields");
  io::WriteFileAtomically(out / "forces.csv", RollingForcesCsv(r));
  io::WriteFileAtomically(out / "tread_motion.csv", io::FormatCsv(motion_header, motion_rows));
  io::WriteFileAtomically(out / "patch.csv", PatchCsv(r));
  io::WritePvd(out / "fields" / "roll.pvd", snapshots);

  nlohmann::ordered_json j;
  j["tpn_version"] = kVersion;
  j["command"] = "roll";
  j["case"] = args.case_file;
  j["operating"] = {{"speed_kmh", setup.speed_m_s * 3.6},
                    {"load_N", setup.load_N},
                    {"friction", c.operating.friction},
                    {"slip_ratio", setup.slip_ratio},
                    {"slip_angle_deg", setup.slip_angle_rad * 180 / std::numbers::pi},
                    {"turning", c.operating.turning == core::Turning::kStraight ? "straight"
                                : c.operating.turning == core::Turning::kLeft   ? "left"
                                                                                : "right"},
                    {"turning_radius_m", setup.turning_radius_m},
                    {"free_hub", setup.free_hub}};
  j["pavement"] = {{"surface", surface.Describe()},
                   {"mpd_mm", 1e3 * pavement::MeanProfileDepth_m(surface)}};
  const contact::Footprint& fp = r.footprint.footprints.front();
  j["static_footprint"] = {{"length_mm", fp.patch.length_m * 1e3},
                           {"width_mm", fp.patch.width_m * 1e3},
                           {"area_mm2", fp.patch.area_m2 * 1e6},
                           {"deflection_mm", fp.deflection_m * 1e3},
                           {"vertical_stiffness_N_mm", fp.vertical_stiffness_N_m * 1e-3}};
  j["dynamics"] = {{"time_step_s", r.time_step_s},
                   {"critical_step_s", r.stable_step.critical_s},
                   {"limited_by", r.stable_step.limited_by},
                   {"mass_scaling", options.mass_scaling},
                   {"steps", r.dynamics.steps},
                   {"max_energy_balance_error", r.dynamics.max_balance_error},
                   {"settled_s", r.settle_s},
                   {"recorded_s", r.recorded_s}};
  j["rolling"] = {{"omega_start_rad_s", r.omega_start_rad_s},
                  {"mean_omega_rad_s", r.mean_omega_rad_s},
                  {"effective_radius_m", r.effective_radius_m},
                  {"effective_radius_estimated", r.effective_radius_estimated},
                  {"mean_Fx_N", r.mean_force_N.x()},
                  {"mean_Fy_N", r.mean_force_N.y()},
                  {"mean_Fz_N", r.mean_force_N.z()},
                  {"mean_Mz_Nm", r.mean_moment_z_Nm},
                  {"Fz_relative_fluctuation", r.fz_relative_fluctuation},
                  {"Fz_fluctuation_per_element_passing", r.fz_smoothed_fluctuation}};
  // Wall-clock times go to their own file, so that a rerun gives summary.json byte for byte.
  const nlohmann::ordered_json timings = {{"total", r.total_s},
                                          {"internal_force", r.dynamics.internal_force_s},
                                          {"contact", r.dynamics.callback_s}};
  io::WriteFileAtomically(out / "timings.json", timings.dump(2) + "\n");
  io::WriteFileAtomically(out / "summary.json", j.dump(2) + "\n");
  const double total_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  fmt::print(
      "\nmean forces over {:.4f} s: Fx {:.1f} N, Fy {:.1f} N, Fz {:.1f} N, Mz {:.2f} N·m; "
      "ω {:.3f} rad/s (r_e {:.4f} m)\nFz range {:.1f} % of its mean ({:.1f} % averaged over each "
      "element-passing period: the faceted tread's impacts, DESIGN.md §5 (e))\n",
      r.recorded_s, r.mean_force_N.x(), r.mean_force_N.y(), r.mean_force_N.z(), r.mean_moment_z_Nm,
      r.mean_omega_rad_s, r.effective_radius_m, 100 * r.fz_relative_fluctuation,
      100 * r.fz_smoothed_fluctuation);
  fmt::print(
      "total {:.1f} s; wrote {}/forces.csv, tread_motion.csv, patch.csv, summary.json, "
      "timings.json, "
      "fields/roll.pvd\n",
      total_s, out.string());
  return 0;
}

}  // namespace

Runner AddRollCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "roll",
      "The rolling tire in time: static footprint at the load, then explicit dynamics with the\n"
      "pavement moving under the fixed axle (straight or turning), the rim free (free rolling,\n"
      "S = 0) or driven at the slip ratio's ω. Writes forces.csv, tread_motion.csv, patch.csv,\n"
      "summary.json, timings.json and fields/roll.pvd (ParaView).");
  auto a = std::make_shared<RollArgs>();
  cmd->add_option("CASE", a->case_file, "Case file (TOML)")->required();
  cmd->add_option("--revolutions", a->revolutions, "Revolutions recorded (default: the case's)");
  cmd->add_option("--settle-revolutions", a->settle_revolutions,
                  "Revolutions rolled before recording (default: the case's)");
  cmd->add_option("--slip-ratio", a->slip_ratio,
                  "S = 1 − ωr/v: > 0 braking, < 0 driving, 0 free rolling (free hub)");
  cmd->add_option("--slip-angle-deg", a->slip_angle_deg, "Slip angle α (tire yaw), degrees");
  cmd->add_option("--turn", a->turn, "straight, left or right")
      ->check(CLI::IsMember({"straight", "left", "right"}));
  cmd->add_option("--turn-radius-m", a->turn_radius_m,
                  "Turning radius r′ of the pavement (implies --turn left unless given)");
  cmd->add_option("--speed-kmh", a->speed_kmh, "Vehicle speed (default: the case's)");
  cmd->add_option("--load-N", a->load_N, "Wheel load (default: the case's)");
  cmd->add_option("--surface", a->surface_file,
                  "Texture profile CSV (x_m,z_m or x_mm,z_mm) replacing the case's pavement");
  cmd->add_option("--free-rolling-omega", a->free_rolling_omega,
                  "Free-rolling ω (rad/s) for a prescribed slip ratio (default: R − δ/3 estimate)");
  cmd->add_option("--mass-scaling", a->mass_scaling,
                  "s ≥ 1: masses × s², time step × s (slow, quasi-static rolling only)");
  cmd->add_option("--snapshots", a->snapshots_per_revolution,
                  "VTK snapshots per revolution in fields/ (default 20; 0 = none)");
  cmd->add_option("--preset", a->preset,
                  "Mesh preset, overriding the case: quick, standard or fine");
  cmd->add_option("--out", a->out, "Output folder (default: results/<case name>/roll/)");
  cmd->footer(
      "Example:\n  tpn roll data/cases/quick_70kmh.toml --revolutions 1 --out results/roll\n"
      "  tpn roll data/cases/quick_70kmh.toml --slip-ratio 0.1 --speed-kmh 10 --mass-scaling 4");
  return [a]() { return RunRoll(*a); };
}

}  // namespace tpn::cli
