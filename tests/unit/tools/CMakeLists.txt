# Unit tests of the tools' libraries: tpn::record_synth (synthetic example records).
tpn_add_gtest(NAME unit_tools
  SOURCES
    record_synth_test.cpp
  DEPS tpn::record_synth tpn::acoustics tpn::io tpn::core
  LABELS unit)

# The `tpn` command line end to end (runs the built executable); `tpn study` apart, with mpirun.
tpn_add_gtest(NAME unit_tpn_cli SOURCES tpn_cli_test.cpp cli_harness.cpp
              DEPS nlohmann_json::nlohmann_json LABELS unit)
tpn_add_gtest(NAME unit_tpn_study_cli SOURCES tpn_study_cli_test.cpp cli_harness.cpp
              DEPS nlohmann_json::nlohmann_json LABELS unit)
# The README's table of bad inputs, row by row.
tpn_add_gtest(NAME unit_tpn_bad_input SOURCES tpn_bad_input_test.cpp cli_harness.cpp LABELS unit)
foreach(suite unit_tpn_cli unit_tpn_study_cli unit_tpn_bad_input)
  target_compile_definitions(${suite} PRIVATE TPN_EXECUTABLE="$<TARGET_FILE:tpn>"
                                              TPN_MPIEXEC="${MPIEXEC_EXECUTABLE}")
  add_dependencies(${suite} tpn)
endforeach()
