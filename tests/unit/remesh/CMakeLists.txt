# Unit tests of tpn::remesh: criterion, axis spacing, secant search, conservative transfer.
tpn_add_gtest(NAME unit_remesh
  SOURCES
    criterion_test.cpp
    transfer_test.cpp
  DEPS tpn::remesh tpn::core
  LABELS unit parallel)
