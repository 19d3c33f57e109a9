# Unit tests of tpn::acoustics: bands, weightings, level helpers, option checks, band powers,
# microphone placement, probe recording and SPL maps.
tpn_add_gtest(NAME unit_acoustics
  SOURCES
    analysis_options_test.cpp
    bands_test.cpp
    levels_test.cpp
    microphones_test.cpp
    probes_test.cpp
    spectrum_options_test.cpp
    spl_map_test.cpp
    weighting_test.cpp
  DEPS tpn::acoustics
  LABELS unit)
