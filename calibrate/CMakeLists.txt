# tpn::calibrate — the calibration layer (DESIGN.md §4): measured footprints, the footprint
# objective of Eq 3.38, the genetic search (pagmo sga, Table 3.2) and the gradient refinements
# (Ceres least squares when TPN_WITH_CERES, Ipopt epigraph minimax); the effective friction
# from a measured noise level (§6.3) over coupled runs. Headers are included as "calibrate/<name>.hpp".
tpn_add_module(NAME calibrate
  INCLUDE_ROOT "${PROJECT_SOURCE_DIR}"
  SOURCES
    measured_footprints.cpp
    stiffness_parameters.cpp
    footprint_objective.cpp
    genetic.cpp
    stiffness_calibration.cpp
    refine.cpp
    friction_search.cpp
    noise_level.cpp
  DEPS tpn::fsi tpn::acoustics tpn::contact tpn::structure tpn::pavement tpn::core tpn::io Eigen3::Eigen TBB::tbb
  PRIVATE_DEPS fmt::fmt Pagmo::pagmo PkgConfig::IPOPT)
if(TPN_WITH_CERES)
  target_link_libraries(tpn_calibrate PRIVATE Ceres::ceres)
  target_compile_definitions(tpn_calibrate PRIVATE TPN_WITH_CERES=1)
endif()
