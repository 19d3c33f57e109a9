# tpn::io — pressure records (CSV, WAV), atomic output files, checkpoint archives, CSV tables
# (written and read back), SVG charts and maps, VTK files.
tpn_add_module(NAME io
  SOURCES
    record.cpp
    csv_record.cpp
    wav_record.cpp
    file_bytes.cpp
    atomic_file.cpp
    archive.cpp
    csv_writer.cpp
    csv_table.cpp
    svg_plot.cpp
    svg_map.cpp
    vtk.cpp
    xml.cpp
  DEPS tpn::core Eigen3::Eigen
  PRIVATE_DEPS fmt::fmt PkgConfig::SNDFILE)
# InputErrorInfo is filled with designated initializers that name only the fields that apply; the
# others keep their documented empty defaults. GCC 12 still reports those as missing.
target_compile_options(tpn_io PRIVATE -Wno-missing-field-initializers)
