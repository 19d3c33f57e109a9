// Tire stiffness from measured footprints (thesis §3.5, Fig 3.10): the stages of a calibration
// and what it reports. Methods:
//   ga        the genetic search alone (genetic.hpp, Table 3.2);
//   ceres     Ceres bounded least squares from the expected values (refine.hpp);
//   ipopt     Ipopt on the epigraph form of the minimax from the expected values;
//   ga+ipopt  the genetic search, then Ipopt from its best candidate (the default).
//
// Multi-fidelity (optional, `search_mesh`): the genetic search evaluates a coarser mesh (e.g. the
// quick preset, ~25× cheaper) with the residuals shifted by the case mesh's minus the coarse
// mesh's at the expected values (FootprintObjectiveOptions::residual_offset, an additive
// output-space correction), so it aims at the case mesh's answer; the refinement, and every
// figure reported, are on the case's own mesh.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "calibrate/footprint_objective.hpp"
#include "calibrate/genetic.hpp"
#include "calibrate/measured_footprints.hpp"
#include "calibrate/refine.hpp"
#include "calibrate/stiffness_parameters.hpp"
#include "core/case.hpp"

namespace tpn::calibrate {

enum class Method { kGa, kCeres, kIpopt, kGaIpopt };

// "ga", "ceres", "ipopt", "ga+ipopt"; Parse returns nothing for another name.
std::string MethodName(Method method);
std::optional<Method> ParseMethod(std::string_view name);

struct StiffnessCalibrationOptions {
  Method method = Method::kGaIpopt;
  ParameterChoice parameters;
  ObjectiveKind objective = ObjectiveKind::kMinimax;  // of the genetic search (Eq 3.38)
  GeneticOptions genetic;
  RefineOptions refine;
  FootprintObjectiveOptions footprint;  // its contact options are replaced by the case's
  // The mesh of the genetic search when it differs from the case's (header); nothing: the case's.
  std::optional<core::MeshSpec> search_mesh;
};

// One line of the calibration's history (calibration.csv).
struct CalibrationRecord {
  std::string stage;     // "start", "ga", "ceres", "ipopt"
  int iteration = 0;     // generation or iteration within the stage
  long evaluations = 0;  // footprint evaluations so far, all stages and meshes
  double worst = 0.0;    // max |e| (Eq 3.38) on the stage's mesh
  double sum_squares = 0.0;
  double seconds = 0.0;  // since the calibration began
  std::vector<double> x;
};

struct StiffnessCalibrationResult {
  std::vector<StiffnessParameter> parameters;
  std::vector<MeasuredFootprint> measured;
  Evaluation start;     // at the expected values, on the case's mesh
  Evaluation best;      // the calibrated constants, on the case's mesh
  core::TireSpec tire;  // the case's tire with the calibrated constants
  std::vector<CalibrationRecord> history;
  std::vector<std::string> stop_reasons;  // one per stage
  long evaluations = 0;
  double seconds = 0.0;
};

struct CalibrationHooks {
  std::function<void(const CalibrationRecord&)> on_record;  // progress
  // Resuming the genetic search: the state and records of its last completed generation.
  const GeneticState* resume = nullptr;
  std::vector<GenerationRecord> resume_history;
  std::function<void(const GenerationRecord&, const GeneticState&)> on_generation;  // checkpoint
};

// The calibration of the constants of `options.parameters` of the case's tire, seeded by the
// constants of `expected` (Table 3.1: the scale and the centre of the initial population), against
// `measured`. Throws core::InputError for invalid options, core::NumericalError if the footprint at
// the expected values does not converge.
StiffnessCalibrationResult CalibrateStiffness(const core::Case& c, const core::TireSpec& expected,
                                              const std::vector<MeasuredFootprint>& measured,
                                              const StiffnessCalibrationOptions& options,
                                              const CalibrationHooks& hooks = {});

}  // namespace tpn::calibrate
