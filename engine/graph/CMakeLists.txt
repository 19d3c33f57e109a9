# tpn::graph — the oneTBB flow graph that runs one coupled time step (DESIGN.md §2): the nodes'
# bodies come from the coupled run (fsi/coupled_run.cpp), the graph's shape from here.
tpn_add_module(NAME graph
  SOURCES
    step_graph.cpp
  DEPS tpn::core TBB::tbb
  PRIVATE_DEPS fmt::fmt)
