# Unit tests of tpn::pavement: surfaces, texture files and generation, MPD, motion.
tpn_add_gtest(NAME unit_pavement
  SOURCES
    surface_test.cpp
    texture_test.cpp
    motion_test.cpp
  DEPS tpn::pavement tpn::core
  LABELS unit)
