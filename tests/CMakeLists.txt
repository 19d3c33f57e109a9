# Tests mirror the tree: unit/<module>, verification (analytic solutions), validation (thesis data);
# browser: the HTML report rendered in headless Chromium; fuzz: the readers of user files, fuzzed
# (`make fuzz`) and replayed over their corpus.
add_subdirectory(unit)
# `make test-tsan` builds only these: the unit suites of the modules with parallel code (structure,
# fluid, remesh, graph, fsi, calibrate, studies), labelled parallel.
get_property(tpn_parallel_test_targets GLOBAL PROPERTY TPN_PARALLEL_TEST_TARGETS)
add_custom_target(parallel_unit_tests)
add_dependencies(parallel_unit_tests ${tpn_parallel_test_targets})
add_subdirectory(verification)
add_subdirectory(validation)
add_subdirectory(browser)
add_subdirectory(fuzz)
