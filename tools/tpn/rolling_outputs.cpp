#include "rolling_outputs.hpp"

#include <fmt/format.h>

#include "io/csv_writer.hpp"

namespace tpn::cli {

std::string RollingForcesCsv(const contact::RollingResult& r) {
  std::vector<std::vector<std::string>> rows;
  for (const contact::RollingSample& s : r.samples) {
    rows.push_back(
        {fmt::format("{:.7f}", s.time_s), fmt::format("{:.3f}", s.contact.force_N.x()),
         fmt::format("{:.3f}", s.contact.force_N.y()), fmt::format("{:.3f}", s.contact.force_N.z()),
         fmt::format("{:.4f}", s.contact.moment_z_Nm), fmt::format("{:.5f}", s.hub_omega_rad_s),
         fmt::format("{:.4f}", s.hub_torque_N_m), std::to_string(s.contact.nodes_in_contact),
         std::to_string(s.contact.nodes_slipping),
         fmt::format("{:.1f}", s.contact.area_in_contact_m2 * 1e6),
         fmt::format("{:.5f}", s.pavement_height_m * 1e3),
         fmt::format("{:.3e}", s.energy_balance)});
  }
  return io::FormatCsv({"t_s", "Fx_N", "Fy_N", "Fz_N", "Mz_Nm", "hub_omega_rad_s", "hub_torque_Nm",
                        "nodes_in_contact", "nodes_slipping", "contact_area_mm2",
                        "pavement_height_mm", "energy_balance"},
                       rows);
}

std::string FootprintsCsv(const contact::FootprintRun& run) {
  std::vector<std::vector<std::string>> rows;
  for (const contact::Footprint& f : run.footprints) {
    rows.push_back(
        {fmt::format("{:.1f}", f.target_load_N), fmt::format("{:.2f}", f.patch.length_m * 1e3),
         fmt::format("{:.2f}", f.patch.width_m * 1e3), fmt::format("{:.1f}", f.patch.area_m2 * 1e6),
         fmt::format("{:.1f}", f.peak_pressure_Pa * 1e-3),
         fmt::format("{:.1f}", f.mean_pressure_Pa * 1e-3)});
  }
  return io::FormatCsv({"load_N", "length_mm", "width_mm", "area_mm2", "peak_kPa", "mean_kPa"},
                       rows);
}

}  // namespace tpn::cli
