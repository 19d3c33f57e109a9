// calibration_report.html of `tpn calibrate stiffness`: one self-contained page with the
// Table 3.4-style comparison, the parameters found against the expected ones, the convergence
// (worst relative error against footprint evaluations, per stage) and, per load, the simulated
// patch outline over the measured length × width box.
#pragma once

#include <string>

#include "calibrate/stiffness_calibration.hpp"

namespace tpn::cli {

std::string CalibrationReportHtml(const calibrate::StiffnessCalibrationResult& result,
                                  const std::string& method);

}  // namespace tpn::cli
