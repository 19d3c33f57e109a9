# The `tpn` command line (CLI11): one file per command.
configure_file(version.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/tpn_version.hpp @ONLY)
add_executable(tpn main.cpp cli_options.cpp check_command.cpp spectrum_command.cpp mesh_command.cpp modes_command.cpp frf_command.cpp footprint_command.cpp roll_command.cpp air_command.cpp air_outputs.cpp rolling_outputs.cpp run_command.cpp verify_command.cpp
                   verify_checks.cpp verify_structure.cpp verify_contact.cpp verify_acoustics.cpp
                   verification_report.cpp vtk_convert.cpp report.cpp report_inputs.cpp
                   report_figures.cpp report_command.cpp calibrate_command.cpp calibration_report.cpp
                   calibrate_friction.cpp study_command.cpp child_process.cpp)
# The contact suite of `tpn verify` rolls the quick case's tire unless --tire-case names another.
target_compile_definitions(tpn PRIVATE
  TPN_DEFAULT_TIRE_CASE="${PROJECT_SOURCE_DIR}/data/cases/quick_70kmh.toml"
  TPN_DEFAULT_CALIBRATION_CASE="${PROJECT_SOURCE_DIR}/data/cases/standard_70kmh.toml"
  TPN_DEFAULT_EXPECTED_TIRE="${PROJECT_SOURCE_DIR}/data/tires/piarc_smooth_table_3_1.toml")
target_include_directories(tpn PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/generated)
# libmpi first: Ipopt's sequential MUMPS (libdmumps_seq, libmumps_common_seq) exports stub
# MPI_Comm_rank, MPI_Init and MPI_Finalize, and whichever library the loader meets first
# provides them. With MUMPS first, every rank of `mpirun -n 2 tpn study` was rank 0.
if(TPN_WITH_MPI)
  target_link_libraries(tpn PRIVATE MPI::MPI_CXX)
endif()
target_link_libraries(tpn PRIVATE tpn::core tpn::tire tpn::structure tpn::contact tpn::pavement tpn::acoustics tpn::io tpn::fluid tpn::fsi tpn::calibrate tpn::studies CLI11::CLI11 fmt::fmt TBB::tbb
                                  nlohmann_json::nlohmann_json tpn_build_flags)
