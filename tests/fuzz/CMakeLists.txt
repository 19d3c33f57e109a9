# Fuzz targets of the readers of user files (issue 9): each defines LLVMFuzzerTestOneInput.
# With TPN_FUZZ (clang, `make fuzz`) they link libFuzzer; otherwise they link replay_main.cpp and
# ctest replays tests/fuzz/corpus/<target> and tests/fuzz/regressions/<target> through them.
set(tpn_fuzz_targets
    "case_toml tpn::core"
    "tire_toml tpn::core"
    "study_toml tpn::studies"
    "footprint_csv tpn::calibrate"
    "record_csv tpn::io"
    "wav tpn::io")

add_library(tpn_fuzz_input STATIC fuzz_input.cpp)
target_compile_definitions(tpn_fuzz_input PRIVATE TPN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(tpn_fuzz_input PUBLIC tpn::core PRIVATE tpn_build_flags)

foreach(entry IN LISTS tpn_fuzz_targets)
  string(REPLACE " " ";" parts "${entry}")
  list(GET parts 0 name)
  list(GET parts 1 dep)
  set(target fuzz_${name})
  add_executable(${target} fuzz_${name}.cpp)
  target_link_libraries(${target} PRIVATE ${dep} tpn_fuzz_input tpn_build_flags)
  if(TPN_FUZZ)
    target_compile_options(${target} PRIVATE -fsanitize=fuzzer)
    target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  else()
    target_sources(${target} PRIVATE replay_main.cpp)
    set(inputs "${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name}")
    if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name}")
      list(APPEND inputs "${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name}")
    endif()
    add_test(NAME fuzz.replay.${name} COMMAND ${target} ${inputs})
    set_tests_properties(fuzz.replay.${name} PROPERTIES LABELS "fuzz")
  endif()
endforeach()
