# tpn — tire-pavement noise simulator. One project; see ../shared/DESIGN.md §3 for the layout.
cmake_minimum_required(VERSION 3.25)
project(tpn VERSION 0.1.0 DESCRIPTION "Tire-pavement noise simulator" LANGUAGES CXX)

option(TPN_WITH_MPI "MPI distribution of study cases (`mpirun -n N tpn study`; OpenMPI)" ON)
option(TPN_BUILD_TESTS "Build the GoogleTest suites under tests/" ON)
option(TPN_BUILD_BENCH "Build the benchmarks under bench/" ON)
# Debian 12's libceres needs libspqr (GPL-2+) and libcholmod with its GPL Supernodal module; tpn is
# Apache-2.0 and links nothing GPL-only, so the Ceres refinement of the calibration is built only
# on request, against a Ceres built without SuiteSparse.
option(TPN_WITH_CERES "Ceres least-squares refinement in tpn::calibrate (needs a Ceres without SuiteSparse)" OFF)
# `make fuzz`: clang builds the fuzz targets of tests/fuzz with libFuzzer (TPN_SANITIZE then holds
# address,undefined,fuzzer-no-link); without it they are replayed over their corpus by ctest.
option(TPN_FUZZ "Build tests/fuzz as libFuzzer targets (clang; see `make fuzz`)" OFF)
set(TPN_SANITIZE "" CACHE STRING
    "Comma-separated sanitizers passed to -fsanitize= (e.g. address,undefined); empty for none")

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(TpnDependencies)
include(TpnTargets)

add_subdirectory(engine)
add_subdirectory(calibrate)
add_subdirectory(studies)
add_subdirectory(tools)

if(TPN_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(TPN_BUILD_BENCH)
  add_subdirectory(bench)
endif()
