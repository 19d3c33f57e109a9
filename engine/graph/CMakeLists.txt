# tpn::graph — the oneTBB flow graph that runs one coupled time step (DESIGN.md §2): the nodes'
# bodies come from the coupled run (fsi/coupled_run.cpp), the graph's shape from here.
tpn_add_module(NAME graph
  SOURCES
    step_graph.cpp
  DEPS tpn::core TBB::tbb
  PRIVATE_DEPS fmt::fmt)
# Under UndefinedBehaviorSanitizer this file, the only one that instantiates oneTBB's flow graph
# (step_graph.hpp keeps it out of every other), is built without the vptr check: oneTBB 2021.8's
# graph_task::destruct_and_deallocate (oneapi/tbb/detail/_flow_graph_impl.h:368) destroys each
# finished task and then casts `this` to the task's type to give its memory back, a downcast of a
# destroyed object that the check reports on every graph run. No run-time suppression can match it
# (the object has no type left to match), and the memory is only freed, never used.
if(TPN_SANITIZE MATCHES "undefined")
  set_source_files_properties(step_graph.cpp PROPERTIES COMPILE_OPTIONS -fno-sanitize=vptr)
endif()
