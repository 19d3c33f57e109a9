# Validation: comparisons with the thesis' tables and figures. One executable; append sources.
tpn_add_gtest(NAME validation_acoustics
  SOURCES
    a_weighting_table_1_2_test.cpp
  DEPS tpn::acoustics
  LABELS validation)

# The tire's inflated (n, 0) tread modes against the thesis model (Fig 3.13), quick mesh.
tpn_add_gtest(NAME validation_tire_modes
  SOURCES
    tire_modes_test.cpp
  DEPS tpn::structure tpn::tire tpn::core
  LABELS validation)

# Static footprints vs Table 3.4 and the §5.3 case (standard mesh graded to the patch, ~25 s).
tpn_add_gtest(NAME validation_footprint
  SOURCES
    footprint_test.cpp
  DEPS tpn::contact tpn::structure tpn::pavement tpn::core fmt::fmt
  LABELS validation)

# The rolling quick tire vs the thesis's Ch 5–6 findings (free rolling, Fx(ω), slip, cornering).
tpn_add_gtest(NAME validation_rolling
  SOURCES
    rolling_test.cpp
  DEPS tpn::contact tpn::structure tpn::pavement tpn::core fmt::fmt
  LABELS validation)

# The coupled noise run vs the thesis's noise findings (contact vs in air, in air vs speed), on
# the quick preset's air with 80 divisions (≈ 1.5 min: one rolling run, three in air).
tpn_add_gtest(NAME validation_noise
  SOURCES
    noise_test.cpp
  DEPS tpn::fsi tpn::acoustics tpn::core fmt::fmt
  LABELS validation)

# The Ch 5–7 trends from one `tpn study` on the quick preset's air with 80 divisions (width, load,
# cornering, radius, speed, friction, front/rear; eight coupled runs, once per build — the tests
# share its folder, one at a time). The first test runs the study: 410 s alone on 2 cores, 592 s
# beside the other tests on a clean clone, so it gets 1200 s in place of make test's 600.
tpn_add_gtest(NAME validation_study_trends
  SOURCES
    study_trends_test.cpp
    ${PROJECT_SOURCE_DIR}/tests/unit/tools/cli_harness.cpp
  DEPS tpn::io nlohmann_json::nlohmann_json fmt::fmt
  LABELS validation
  RESOURCE_LOCK validation_study_trends
  COST 300
  TIMEOUT 1200)
target_include_directories(validation_study_trends PRIVATE ${PROJECT_SOURCE_DIR}/tests/unit/tools)
target_compile_definitions(validation_study_trends PRIVATE TPN_EXECUTABLE="$<TARGET_FILE:tpn>")
add_dependencies(validation_study_trends tpn)
