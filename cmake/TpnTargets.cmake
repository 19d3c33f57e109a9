# Helpers that give every tpn target the same warnings, standard and sanitizer flags.

# Compile options every tpn target gets; warnings are errors nowhere, but the tree builds clean.
add_library(tpn_build_flags INTERFACE)
target_compile_features(tpn_build_flags INTERFACE cxx_std_20)
target_compile_options(tpn_build_flags INTERFACE -Wall -Wextra -Wpedantic)
if(TPN_SANITIZE)
  target_compile_options(tpn_build_flags INTERFACE -fsanitize=${TPN_SANITIZE} -fno-omit-frame-pointer
                                                   -fno-sanitize-recover=all)
  target_link_options(tpn_build_flags INTERFACE -fsanitize=${TPN_SANITIZE})
endif()

# tpn_add_module(NAME <name> SOURCES <files...> [DEPS <targets...>])
# Creates the library tpn_<name> with alias tpn::<name>; its public headers live in
# engine/<name>/ and are included as "<name>/<header>.hpp" from the engine/ include root.
function(tpn_add_module)
  cmake_parse_arguments(ARG "" "NAME;INCLUDE_ROOT" "SOURCES;DEPS;PRIVATE_DEPS" ${ARGN})
  add_library(tpn_${ARG_NAME} ${ARG_SOURCES})
  add_library(tpn::${ARG_NAME} ALIAS tpn_${ARG_NAME})
  if(NOT ARG_INCLUDE_ROOT)
    set(ARG_INCLUDE_ROOT "${PROJECT_SOURCE_DIR}/engine")
  endif()
  target_include_directories(tpn_${ARG_NAME} PUBLIC "${ARG_INCLUDE_ROOT}")
  target_link_libraries(tpn_${ARG_NAME} PUBLIC ${ARG_DEPS} PRIVATE tpn_build_flags ${ARG_PRIVATE_DEPS})
endfunction()

# tpn_add_gtest(NAME <name> SOURCES <files...> DEPS <targets...> [LABELS <labels...>]
#               [PREFIX <prefix>] [RESOURCE_LOCK <name>] [COST <seconds>]
#               [TIMEOUT <seconds>])
# One GoogleTest executable registered with ctest test by test (gtest_discover_tests); PREFIX goes
# before each ctest name (e.g. "browser." so that `ctest -R browser` selects them). RESOURCE_LOCK:
# its tests never run at the same time (they share a folder). COST: ctest -j starts costlier tests
# first; on a clean clone (no timings yet) a long test given none starts in number order, late,
# and then runs alone at the end. TIMEOUT: the test's own limit, in place of the default that
# `make test` gives ctest (--timeout 600). LABELS parallel: the suite tests a module with parallel
# code; `make test-tsan` builds and runs these (target parallel_unit_tests, ctest -L parallel).
function(tpn_add_gtest)
  cmake_parse_arguments(ARG "" "NAME;PREFIX;RESOURCE_LOCK;COST;TIMEOUT" "SOURCES;DEPS;LABELS"
                        ${ARGN})
  set(lock "")
  if(ARG_RESOURCE_LOCK)
    set(lock RESOURCE_LOCK "${ARG_RESOURCE_LOCK}")
  endif()
  if(ARG_COST)
    list(APPEND lock COST "${ARG_COST}")
  endif()
  if(ARG_TIMEOUT)
    list(APPEND lock TIMEOUT "${ARG_TIMEOUT}")
  endif()
  add_executable(${ARG_NAME} ${ARG_SOURCES})
  target_link_libraries(${ARG_NAME} PRIVATE ${ARG_DEPS} GTest::gtest GTest::gtest_main tpn_build_flags)
  # tests/ is an include root for the shared test support ("support/sanitizers.hpp").
  target_include_directories(${ARG_NAME} PRIVATE "${PROJECT_SOURCE_DIR}/tests")
  target_compile_definitions(${ARG_NAME} PRIVATE TPN_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                                 TPN_BINARY_DIR="${PROJECT_BINARY_DIR}")
  if("parallel" IN_LIST ARG_LABELS)
    set_property(GLOBAL APPEND PROPERTY TPN_PARALLEL_TEST_TARGETS ${ARG_NAME})
  endif()
  include(GoogleTest)
  # The labels go on the folder, which gives them to every test in it: gtest_discover_tests
  # flattens a list given in PROPERTIES, so a second label would be lost.
  set_property(DIRECTORY APPEND PROPERTY LABELS ${ARG_LABELS})
  gtest_discover_tests(${ARG_NAME} DISCOVERY_TIMEOUT 60 TEST_PREFIX "${ARG_PREFIX}"
                       PROPERTIES ${lock})
endfunction()
