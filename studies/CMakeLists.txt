# tpn::studies — sweeps of whole analyses over operating conditions (DESIGN.md §4): study files,
# designs (full factorial, one factor at a time, Latin hypercube), the resumable runner (oneTBB in
# a node, MPI across processes), the regressions of thesis Ch 5–7 and the study report.
# Headers are included as "studies/<name>.hpp".
tpn_add_module(NAME studies
  INCLUDE_ROOT "${PROJECT_SOURCE_DIR}"
  SOURCES
    results.cpp
    study_file.cpp
    design.cpp
    plan.cpp
    runner.cpp
    outputs.cpp
    process_group.cpp
    analysis.cpp
    analysis_speed_load.cpp
    analysis_tire_road.cpp
    analysis_turning.cpp
    report.cpp
  DEPS tpn::calibrate tpn::core tpn::io
  PRIVATE_DEPS tpn::acoustics fmt::fmt TBB::tbb tomlplusplus::tomlplusplus nlohmann_json::nlohmann_json)
if(TPN_WITH_MPI)
  target_link_libraries(tpn_studies PRIVATE MPI::MPI_CXX)
  target_compile_definitions(tpn_studies PRIVATE TPN_WITH_MPI=1)
endif()
