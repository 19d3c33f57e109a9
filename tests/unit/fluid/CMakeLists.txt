# Unit tests of tpn::fluid: grid, Smagorinsky model, boundary conditions, solver pieces.
tpn_add_gtest(NAME unit_fluid
  SOURCES
    grid_test.cpp
    les_test.cpp
    solver_test.cpp
    immersed_test.cpp
  DEPS tpn::fluid tpn::core
  LABELS unit parallel)
