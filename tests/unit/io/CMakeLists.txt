tpn_add_gtest(NAME unit_io
  SOURCES
    record_test.cpp
    csv_record_test.cpp
    wav_record_test.cpp
    atomic_file_test.cpp
    archive_test.cpp
    csv_writer_test.cpp
    csv_table_test.cpp
    svg_plot_test.cpp
    svg_map_test.cpp
    vtk_test.cpp
  DEPS tpn::io tpn::core fmt::fmt PkgConfig::SNDFILE
  LABELS unit)
# Options are set with designated initializers naming only the fields under test (see engine/io).
target_compile_options(unit_io PRIVATE -Wno-missing-field-initializers)
