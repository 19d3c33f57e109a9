# Benchmarks (Google Benchmark). Executables are named bench_* so `make bench` runs them all.
add_executable(bench_acoustics bench_acoustics.cpp)
target_link_libraries(bench_acoustics PRIVATE tpn::acoustics benchmark::benchmark_main tpn_build_flags)

# Whole-process timer of `tpn spectrum` on a 10 s, 50 kHz record (issue 2 budget: 0.2 s).
add_executable(bench_spectrum_process bench_spectrum_process.cpp)
target_link_libraries(bench_spectrum_process PRIVATE tpn::record_synth fmt::fmt tpn_build_flags)
target_compile_definitions(bench_spectrum_process PRIVATE TPN_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                                          TPN_EXECUTABLE="$<TARGET_FILE:tpn>")
add_dependencies(bench_spectrum_process tpn)

# Shell assembly and factorisation on the standard 80 × 51 tire-sized mesh (issue 3: assembly ≤ 0.5 s).
add_executable(bench_structure bench_structure.cpp)
target_link_libraries(bench_structure PRIVATE tpn::structure benchmark::benchmark_main tpn_build_flags)

# 30 lowest modes by shift-invert Lanczos on ~24 500-DOF pencils (issue 3 budget: ≤ 5 s).
add_executable(bench_modal bench_modal.cpp)
target_link_libraries(bench_modal PRIVATE tpn::structure benchmark::benchmark_main tpn_build_flags)

# Direct FRF sweep (complex SparseLU per frequency) on the quick and standard tire, against one real
# LDLT of K in the same process; `bench_frf N` runs N standard-mesh points (default 20).
add_executable(bench_frf bench_frf.cpp)
target_link_libraries(bench_frf PRIVATE tpn::structure tpn::core fmt::fmt TBB::tbb tpn_build_flags)
target_compile_definitions(bench_frf PRIVATE TPN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# Whole-run timers of the inflated tire on the standard mesh (issue 3 budgets: assembly ≤ 0.5 s,
# inflation ≤ 3 s, 30 modes ≤ 5 s), with the linear inflation solve in the same process as baseline.
add_executable(bench_tire_inflation bench_tire_inflation.cpp)
target_link_libraries(bench_tire_inflation PRIVATE tpn::structure tpn::core fmt::fmt TBB::tbb
                                                   tpn_build_flags)
target_compile_definitions(bench_tire_inflation PRIVATE TPN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# Explicit central-difference rolling steps of the standard tire (issue 4 budget: one revolution
# at 70 km/h with output every 2·10⁻⁵ s ≤ 3 min), against one internal-force evaluation.
add_executable(bench_explicit bench_explicit.cpp)
target_link_libraries(bench_explicit PRIVATE tpn::structure tpn::core fmt::fmt TBB::tbb
                                             tpn_build_flags)
target_compile_definitions(bench_explicit PRIVATE TPN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# Static footprint of the standard tire at one load (issue 4 budget: ≤ 10 s), with the inflation
# alone as the baseline in the same process.
add_executable(bench_footprint bench_footprint.cpp)
target_link_libraries(bench_footprint PRIVATE tpn::contact tpn::structure tpn::core fmt::fmt
                                              TBB::tbb tpn_build_flags)
target_compile_definitions(bench_footprint PRIVATE TPN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# Air step on a ~200 000-cell box with STREAM-triad bandwidth in the same process (issue 5 budget:
# one revolution at 70 km/h, 0.1076 s of air, ≤ 5 min on 2 cores); `--cells N --threads T`.
add_executable(bench_fluid bench_fluid.cpp)
target_link_libraries(bench_fluid PRIVATE tpn::fluid fmt::fmt TBB::tbb tpn_build_flags)

# The air alone around the rigid rolling tire, standard preset (issue 5 budget: one revolution at
# 70 km/h ≤ 5 min on 2 cores), against a bare fluid step on the same grid in the same process.
add_executable(bench_air bench_air.cpp)
target_link_libraries(bench_air PRIVATE tpn::fsi tpn::fluid tpn::core fmt::fmt TBB::tbb
                                        tpn_build_flags)
target_compile_definitions(bench_air PRIVATE TPN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# Whole-run timer of the coupled analysis (issue 6 budgets: one standard revolution ≤ 15 min,
# the speed-up from 1 to 2 threads ≥ 1.7×), with the thesis's 150 hours as the ratio's reference.
add_executable(bench_run bench_run.cpp)
target_link_libraries(bench_run PRIVATE tpn::fsi tpn::core fmt::fmt TBB::tbb tpn_build_flags)
target_compile_definitions(bench_run PRIVATE TPN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# Whole-run timer of the stiffness calibration against Table 3.4 (issue 7 budgets: ≤ 3 min quick,
# ≤ 30 min standard), with one footprint evaluation as the baseline; `bench_calibrate [quick|standard]`.
add_executable(bench_calibrate bench_calibrate.cpp)
target_link_libraries(bench_calibrate PRIVATE tpn::calibrate tpn::core fmt::fmt tpn_build_flags)
target_compile_definitions(bench_calibrate PRIVATE TPN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# Whole-run timers of the studies (issue 8 budgets: the runner ≤ 1 s per case; the Ch 7 speed ×
# load study ≤ 15 min on the quick preset); `bench_study overhead|speed_load`.
add_executable(bench_study bench_study.cpp)
target_link_libraries(bench_study PRIVATE tpn::studies tpn::core fmt::fmt tpn_build_flags)
target_compile_definitions(bench_study PRIVATE TPN_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                               TPN_EXECUTABLE="$<TARGET_FILE:tpn>")
add_dependencies(bench_study tpn)
