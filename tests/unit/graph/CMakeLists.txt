# Unit tests of tpn::graph: the step graph's order, its errors.
tpn_add_gtest(NAME unit_graph
  SOURCES
    step_graph_test.cpp
  DEPS tpn::graph tpn::core
  LABELS unit parallel)
