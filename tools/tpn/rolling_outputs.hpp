// What `tpn roll`, `tpn footprint` and `tpn run` write about the structure: the force and hub
// history of a rolling run and the footprints' dimensions.
#pragma once

#include <string>

#include "contact/footprint.hpp"
#include "contact/rolling.hpp"

namespace tpn::cli {

// forces.csv: t_s, Fx_N, Fy_N, Fz_N, Mz_Nm, hub_omega_rad_s, hub_torque_Nm, nodes_in_contact,
// nodes_slipping, contact_area_mm2, pavement_height_mm, energy_balance (the recorded stage).
std::string RollingForcesCsv(const contact::RollingResult& r);

// footprints.csv: load_N, length_mm, width_mm, area_mm2, peak_kPa, mean_kPa per load.
std::string FootprintsCsv(const contact::FootprintRun& run);

}  // namespace tpn::cli
