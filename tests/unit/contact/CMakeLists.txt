# Unit tests of tpn::contact: normal law, friction return map, resultants, patch outline.
tpn_add_gtest(NAME unit_contact
  SOURCES
    contact_test.cpp
    face_contact_test.cpp
    normal_damping_test.cpp
    rolling_start_test.cpp
    rolling_faults_test.cpp
    patch_test.cpp
  DEPS tpn::contact tpn::structure tpn::pavement tpn::tire tpn::core
  LABELS unit)
